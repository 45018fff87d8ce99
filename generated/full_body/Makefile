# GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/Makefile.j2
# for chain 'full_body' (canonical chain sha256 5e8953f349e9214b5143a5d75de983ae5e173f382d6826135af3d123b39771f8), entry 'quaternion', form 'lean'.
# Edit the chain file or the template and regenerate (gidsym generate) instead.
#
# Builds the example program and the static library libfull_body.a from standard C99 and
# libm only. Honours CC, CFLAGS and LDFLAGS, e.g.
#   make CC=clang CFLAGS="-std=c99 -O3 -march=native"
#   make CFLAGS="-std=c99 -Wall -Wextra -Werror -pedantic -O2"
# make check: builds and runs the self-test full_body_check.c (exit status 0 when every check passes).

CC ?= cc
CFLAGS ?= -std=c99 -O2 -Wall -Wextra -pedantic
LDFLAGS ?=
LDLIBS = -lm
AR ?= ar

OBJS = full_body.o full_body_batch.o full_body_derivatives.o full_body_derivatives_batch.o

all: example libfull_body.a

example: example.o $(OBJS)
	$(CC) $(CFLAGS) $(LDFLAGS) -o example example.o $(OBJS) $(LDLIBS)

libfull_body.a: $(OBJS)
	$(AR) rcs libfull_body.a $(OBJS)

full_body.o: full_body.c
	$(CC) $(CFLAGS) -c -o full_body.o full_body.c

full_body_batch.o: full_body_batch.c full_body.h
	$(CC) $(CFLAGS) -c -o full_body_batch.o full_body_batch.c

full_body_derivatives.o: full_body_derivatives.c
	$(CC) $(CFLAGS) -c -o full_body_derivatives.o full_body_derivatives.c

full_body_derivatives_batch.o: full_body_derivatives_batch.c full_body_derivatives.h
	$(CC) $(CFLAGS) -c -o full_body_derivatives_batch.o full_body_derivatives_batch.c

example.o: example.c full_body.h
	$(CC) $(CFLAGS) -c -o example.o example.c

run: example
	./example example_input.csv

full_body_check.o: full_body_check.c full_body.h full_body_derivatives.h
	$(CC) $(CFLAGS) -c -o full_body_check.o full_body_check.c

full_body_check: full_body_check.o $(OBJS)
	$(CC) $(CFLAGS) $(LDFLAGS) -o full_body_check full_body_check.o $(OBJS) $(LDLIBS)

check: full_body_check
	./full_body_check

clean:
	rm -f example example.o $(OBJS) libfull_body.a full_body_check full_body_check.o

.PHONY: all run clean check
