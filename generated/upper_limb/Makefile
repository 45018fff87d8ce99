# GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/Makefile.j2
# for chain 'upper_limb' (canonical chain sha256 4880165d24fd406c826c30efe90b4b24e0e7d5ce24e34a8d1abdc94e3d82f392), entry 'quaternion', form 'lean'.
# Edit the chain file or the template and regenerate (gidsym generate) instead.
#
# Builds the example program and the static library libupper_limb.a from standard C99 and
# libm only. Honours CC, CFLAGS and LDFLAGS, e.g.
#   make CC=clang CFLAGS="-std=c99 -O3 -march=native"
#   make CFLAGS="-std=c99 -Wall -Wextra -Werror -pedantic -O2"
# make check: builds and runs the self-test upper_limb_check.c (exit status 0 when every check passes).

CC ?= cc
CFLAGS ?= -std=c99 -O2 -Wall -Wextra -pedantic
LDFLAGS ?=
LDLIBS = -lm
AR ?= ar

OBJS = upper_limb.o upper_limb_batch.o upper_limb_derivatives.o upper_limb_derivatives_batch.o

all: example libupper_limb.a

example: example.o $(OBJS)
	$(CC) $(CFLAGS) $(LDFLAGS) -o example example.o $(OBJS) $(LDLIBS)

libupper_limb.a: $(OBJS)
	$(AR) rcs libupper_limb.a $(OBJS)

upper_limb.o: upper_limb.c
	$(CC) $(CFLAGS) -c -o upper_limb.o upper_limb.c

upper_limb_batch.o: upper_limb_batch.c upper_limb.h
	$(CC) $(CFLAGS) -c -o upper_limb_batch.o upper_limb_batch.c

upper_limb_derivatives.o: upper_limb_derivatives.c
	$(CC) $(CFLAGS) -c -o upper_limb_derivatives.o upper_limb_derivatives.c

upper_limb_derivatives_batch.o: upper_limb_derivatives_batch.c upper_limb_derivatives.h
	$(CC) $(CFLAGS) -c -o upper_limb_derivatives_batch.o upper_limb_derivatives_batch.c

example.o: example.c upper_limb.h
	$(CC) $(CFLAGS) -c -o example.o example.c

run: example
	./example example_input.csv

upper_limb_check.o: upper_limb_check.c upper_limb.h upper_limb_derivatives.h
	$(CC) $(CFLAGS) -c -o upper_limb_check.o upper_limb_check.c

upper_limb_check: upper_limb_check.o $(OBJS)
	$(CC) $(CFLAGS) $(LDFLAGS) -o upper_limb_check upper_limb_check.o $(OBJS) $(LDLIBS)

check: upper_limb_check
	./upper_limb_check

clean:
	rm -f example example.o $(OBJS) libupper_limb.a upper_limb_check upper_limb_check.o

.PHONY: all run clean check
