# GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/Makefile.j2
# for chain 'lower_limb' (canonical chain sha256 cd905ee0aa86b9974bc7e711643ea75be9d7a86171dd22e1c6481ddf189fb795), entry 'quaternion', form 'lean'.
# Edit the chain file or the template and regenerate (gidsym generate) instead.
#
# Builds the example program and the static library liblower_limb.a from standard C99 and
# libm only. Honours CC, CFLAGS and LDFLAGS, e.g.
#   make CC=clang CFLAGS="-std=c99 -O3 -march=native"
#   make CFLAGS="-std=c99 -Wall -Wextra -Werror -pedantic -O2"
# make check: builds and runs the self-test lower_limb_check.c (exit status 0 when every check passes).

CC ?= cc
CFLAGS ?= -std=c99 -O2 -Wall -Wextra -pedantic
LDFLAGS ?=
LDLIBS = -lm
AR ?= ar

OBJS = lower_limb.o lower_limb_batch.o lower_limb_derivatives.o lower_limb_derivatives_batch.o

all: example liblower_limb.a

example: example.o $(OBJS)
	$(CC) $(CFLAGS) $(LDFLAGS) -o example example.o $(OBJS) $(LDLIBS)

liblower_limb.a: $(OBJS)
	$(AR) rcs liblower_limb.a $(OBJS)

lower_limb.o: lower_limb.c
	$(CC) $(CFLAGS) -c -o lower_limb.o lower_limb.c

lower_limb_batch.o: lower_limb_batch.c lower_limb.h
	$(CC) $(CFLAGS) -c -o lower_limb_batch.o lower_limb_batch.c

lower_limb_derivatives.o: lower_limb_derivatives.c
	$(CC) $(CFLAGS) -c -o lower_limb_derivatives.o lower_limb_derivatives.c

lower_limb_derivatives_batch.o: lower_limb_derivatives_batch.c lower_limb_derivatives.h
	$(CC) $(CFLAGS) -c -o lower_limb_derivatives_batch.o lower_limb_derivatives_batch.c

example.o: example.c lower_limb.h
	$(CC) $(CFLAGS) -c -o example.o example.c

run: example
	./example example_input.csv

lower_limb_check.o: lower_limb_check.c lower_limb.h lower_limb_derivatives.h
	$(CC) $(CFLAGS) -c -o lower_limb_check.o lower_limb_check.c

lower_limb_check: lower_limb_check.o $(OBJS)
	$(CC) $(CFLAGS) $(LDFLAGS) -o lower_limb_check lower_limb_check.o $(OBJS) $(LDLIBS)

check: lower_limb_check
	./lower_limb_check

clean:
	rm -f example example.o $(OBJS) liblower_limb.a lower_limb_check lower_limb_check.o

.PHONY: all run clean check
