/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/example.c.j2
 * for chain 'upper_limb' (canonical chain sha256 4880165d24fd406c826c30efe90b4b24e0e7d5ce24e34a8d1abdc94e3d82f392), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
/* Example: read frames from a CSV file (default example_input.csv), evaluate upper_limb_batch over
 * all of them at once and print the proximal wrenches as CSV:
 *   frame,segment,F.x,F.y,F.z,M.x,M.y,M.z      (ICS, N and N*m; %.17g, exact doubles)
 * Input rows: the per-frame inputs in the batch layout of upper_limb.h, then gravity.x/y/z (taken
 * from the first row). Lines starting with '#' are comments. The body segment parameters are
 * the chain file's (upper_limb_default_mass, _com, _inertia). Build: make; run: make run.
 * A row whose quaternion of some segment is not of unit norm (| |q| - 1 | > 1e-06, as gidsym
 * checks it; a NaN passes: a missing frame) is refused, naming its line, frame and segment: the
 * C functions themselves do not check q (the caller's contract, upper_limb.h). Exit status 0, or
 * 1 on bad input (2: a chain with free parameters). */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "upper_limb.h"

/* The example's own names carry the prefix gidsym_ (GIDSYM_ for macros): only the names of
 * upper_limb.h can meet the chain's names. */
/* The expected header: these column names, separated by commas (an array, not one string:
 * ISO C99 compilers need not support string literals over 4095 characters). */
#define GIDSYM_N_COLUMNS 66
/* The quaternions' columns in a row (segment i: GIDSYM_Q_COLUMN + 4 i ...) and the tolerance of
 * their norm. */
#define GIDSYM_Q_COLUMN 18
#define GIDSYM_QUAT_TOL 1e-06
static const char* const gidsym_columns[GIDSYM_N_COLUMNS] = {
  "hand.p.x", "hand.p.y", "hand.p.z", "forearm.p.x", "forearm.p.y", "forearm.p.z",
  "arm.p.x", "arm.p.y", "arm.p.z", "hand.pddot.x", "hand.pddot.y", "hand.pddot.z",
  "forearm.pddot.x", "forearm.pddot.y", "forearm.pddot.z", "arm.pddot.x", "arm.pddot.y", "arm.pddot.z",
  "hand.q.s", "hand.q.x", "hand.q.y", "hand.q.z", "forearm.q.s", "forearm.q.x",
  "forearm.q.y", "forearm.q.z", "arm.q.s", "arm.q.x", "arm.q.y", "arm.q.z",
  "hand.qdot.s", "hand.qdot.x", "hand.qdot.y", "hand.qdot.z", "forearm.qdot.s", "forearm.qdot.x",
  "forearm.qdot.y", "forearm.qdot.z", "arm.qdot.s", "arm.qdot.x", "arm.qdot.y", "arm.qdot.z",
  "hand.qddot.s", "hand.qddot.x", "hand.qddot.y", "hand.qddot.z", "forearm.qddot.s", "forearm.qddot.x",
  "forearm.qddot.y", "forearm.qddot.z", "arm.qddot.s", "arm.qddot.x", "arm.qddot.y", "arm.qddot.z",
  "handrim.cop.x", "handrim.cop.y", "handrim.cop.z", "handrim.grf.x", "handrim.grf.y", "handrim.grf.z",
  "handrim.grm.x", "handrim.grm.y", "handrim.grm.z", "gravity.x", "gravity.y", "gravity.z"
};

static const char* const gidsym_segment_names[3] = {
  "hand",
  "forearm",
  "arm"
};

/* Read one line (without its newline) into *buf, growing it, its length (NUL bytes included)
 * in *len; returns 1, 0 at end of file, -1 out of memory. */
static int gidsym_read_line(FILE* f, char** buf, size_t* cap, size_t* len) {
  int c;
  *len = 0;
  while ((c = getc(f)) != EOF && c != '\n') {
    if (*len + 2 > *cap) {
      size_t ncap = *cap ? 2 * *cap : 1024;
      char* nbuf = (char*)realloc(*buf, ncap);
      if (!nbuf) return -1;
      *buf = nbuf;
      *cap = ncap;
    }
    (*buf)[(*len)++] = (char)c;
  }
  if (c == EOF && *len == 0) return 0;
  if (!*buf) {
    *buf = (char*)malloc(1);
    if (!*buf) return -1;
    *cap = 1;
  }
  if (*len > 0 && (*buf)[*len - 1] == '\r') (*len)--;
  (*buf)[*len] = 0;
  return 1;
}

/* 1 when the line (len bytes) is exactly the expected header. */
static int gidsym_is_header(const char* line, size_t len) {
  size_t pos = 0, n;
  int i;
  for (i = 0; i < GIDSYM_N_COLUMNS; ++i) {
    if (i > 0) {
      if (pos >= len || line[pos] != ',') return 0;
      pos++;
    }
    n = strlen(gidsym_columns[i]);
    if (pos + n > len || memcmp(line + pos, gidsym_columns[i], n) != 0) return 0;
    pos += n;
  }
  return pos == len;
}

/* The number of comma-separated fields of a line of len bytes. */
static long gidsym_fields(const char* line, size_t len) {
  long n = 1;
  size_t k;
  for (k = 0; k < len; ++k) n += line[k] == ',';
  return n;
}

/* Parse a data row of len bytes into row[0 .. GIDSYM_N_COLUMNS - 1]: exactly GIDSYM_N_COLUMNS
 * numbers separated by commas, nothing else (no NUL byte, no extra value). Returns 0, or the
 * 1-based column of the first field that is not a number. */
static int gidsym_parse_row(char* line, size_t len, double* row) {
  char* p = line;
  char* end;
  int i;
  for (i = 0; i < GIDSYM_N_COLUMNS; ++i) {
    row[i] = strtod(p, &end);
    if (end == p || *end != (i == GIDSYM_N_COLUMNS - 1 ? 0 : ',')) return i + 1;
    p = end + 1;
  }
  return (size_t)(end - line) == len ? 0 : GIDSYM_N_COLUMNS;
}

int main(int argc, char** argv) {
  const char* path = argc > 1 ? argv[1] : "example_input.csv";
  FILE* f = 0;
  char* line = 0;
  size_t cap = 0, len = 0;
  double* rows = 0;
  casadi_int T = 0, rows_cap = 0, t;
  long line_no = 0;
  int have_header = 0, r = 0, i, status = 1;
  double* gidsym_in_p = 0;
  double* gidsym_in_pddot = 0;
  double* gidsym_in_q = 0;
  double* gidsym_in_qdot = 0;
  double* gidsym_in_qddot = 0;
  double* gidsym_in_cop_handrim = 0;
  double* gidsym_in_grf_handrim = 0;
  double* gidsym_in_grm_handrim = 0;
  double gravity[3];
  double *F = 0, *M = 0;
  const double* in[upper_limb_N_IN];
  double* out[upper_limb_N_OUT];
  casadi_int sz_iw, sz_w;
  casadi_int* iw = 0;
  double* w = 0;

  f = fopen(path, "r");
  if (!f) {
    fprintf(stderr, "example: cannot open %s\n", path);
    goto done;
  }
  while ((r = gidsym_read_line(f, &line, &cap, &len)) == 1) {
    int bad;
    line_no++;
    if (line[0] == '#' || len == 0) continue;
    if (!have_header) {
      if (!gidsym_is_header(line, len)) {
        fprintf(stderr, "example: %s: line %ld: unexpected header; expected\n", path, line_no);
        for (i = 0; i < GIDSYM_N_COLUMNS; ++i) fprintf(stderr, "%s%s", i ? "," : "", gidsym_columns[i]);
        fprintf(stderr, "\n");
        goto done;
      }
      have_header = 1;
      continue;
    }
    if (T == rows_cap) {
      casadi_int ncap = rows_cap ? 2 * rows_cap : 16;
      double* nrows = (double*)realloc(rows, sizeof(double) * (size_t)(ncap * GIDSYM_N_COLUMNS));
      if (!nrows) {
        fprintf(stderr, "example: out of memory\n");
        goto done;
      }
      rows = nrows;
      rows_cap = ncap;
    }
    bad = gidsym_parse_row(line, len, rows + T * GIDSYM_N_COLUMNS);
    if (bad) {
      long found = gidsym_fields(line, len);
      if (found != GIDSYM_N_COLUMNS)
        fprintf(stderr, "example: %s: line %ld: expected %d values, found %ld\n", path, line_no,
                GIDSYM_N_COLUMNS, found);
      else if (strlen(line) != len)
        fprintf(stderr, "example: %s: line %ld: a NUL byte in the row (expected %d numbers)\n", path,
                line_no, GIDSYM_N_COLUMNS);
      else
        fprintf(stderr, "example: %s: line %ld, column %d: not a number (expected %d numbers)\n", path,
                line_no, bad, GIDSYM_N_COLUMNS);
      goto done;
    }
    for (i = 0; i < 3; ++i) { /* unit quaternions, as gidsym checks them in Python */
      const double* q = rows + T * GIDSYM_N_COLUMNS + GIDSYM_Q_COLUMN + 4 * i;
      double nq = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (fabs(nq - 1.0) > GIDSYM_QUAT_TOL) {
        fprintf(stderr, "example: %s: line %ld (frame %lld), segment '%s': quaternion norm %.9g; expected a unit "
                "quaternion (| |q| - 1 | <= %g)\n", path, line_no, (long long)T, gidsym_segment_names[i], nq,
                GIDSYM_QUAT_TOL);
        goto done;
      }
    }
    T++;
  }
  if (r < 0) {
    fprintf(stderr, "example: out of memory\n");
    goto done;
  }
  if (T == 0) {
    fprintf(stderr, "example: %s: no frames read\n", path);
    goto done;
  }

  /* scatter the rows into the batch layout: one array per per-frame slot, frame outermost */
  gidsym_in_p = (double*)malloc(sizeof(double) * (size_t)(T * 9));
  gidsym_in_pddot = (double*)malloc(sizeof(double) * (size_t)(T * 9));
  gidsym_in_q = (double*)malloc(sizeof(double) * (size_t)(T * 12));
  gidsym_in_qdot = (double*)malloc(sizeof(double) * (size_t)(T * 12));
  gidsym_in_qddot = (double*)malloc(sizeof(double) * (size_t)(T * 12));
  gidsym_in_cop_handrim = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  gidsym_in_grf_handrim = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  gidsym_in_grm_handrim = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  F = (double*)malloc(sizeof(double) * (size_t)(T * upper_limb_SIZE_OUT_F));
  M = (double*)malloc(sizeof(double) * (size_t)(T * upper_limb_SIZE_OUT_M));
  upper_limb_batch_work(&sz_iw, &sz_w);
  iw = (casadi_int*)malloc(sizeof(casadi_int) * (size_t)(sz_iw > 0 ? sz_iw : 1));
  w = (double*)malloc(sizeof(double) * (size_t)(sz_w > 0 ? sz_w : 1));
  if (!F || !M || !iw || !w || !gidsym_in_p || !gidsym_in_pddot || !gidsym_in_q || !gidsym_in_qdot || !gidsym_in_qddot || !gidsym_in_cop_handrim || !gidsym_in_grf_handrim || !gidsym_in_grm_handrim) {
    fprintf(stderr, "example: out of memory\n");
    goto done;
  }
  for (t = 0; t < T; ++t) {
    const double* row = rows + t * GIDSYM_N_COLUMNS;
    memcpy(gidsym_in_p + t * 9, row, sizeof(double) * 9);
    row += 9;
    memcpy(gidsym_in_pddot + t * 9, row, sizeof(double) * 9);
    row += 9;
    memcpy(gidsym_in_q + t * 12, row, sizeof(double) * 12);
    row += 12;
    memcpy(gidsym_in_qdot + t * 12, row, sizeof(double) * 12);
    row += 12;
    memcpy(gidsym_in_qddot + t * 12, row, sizeof(double) * 12);
    row += 12;
    memcpy(gidsym_in_cop_handrim + t * 3, row, sizeof(double) * 3);
    row += 3;
    memcpy(gidsym_in_grf_handrim + t * 3, row, sizeof(double) * 3);
    row += 3;
    memcpy(gidsym_in_grm_handrim + t * 3, row, sizeof(double) * 3);
    row += 3;
    if (t == 0) memcpy(gravity, row, sizeof gravity);
  }

  in[upper_limb_IN_p] = gidsym_in_p;
  in[upper_limb_IN_pddot] = gidsym_in_pddot;
  in[upper_limb_IN_q] = gidsym_in_q;
  in[upper_limb_IN_qdot] = gidsym_in_qdot;
  in[upper_limb_IN_qddot] = gidsym_in_qddot;
  in[upper_limb_IN_gravity] = gravity;
  in[upper_limb_IN_mass] = upper_limb_default_mass;
  in[upper_limb_IN_com] = upper_limb_default_com;
  in[upper_limb_IN_inertia] = upper_limb_default_inertia;
  in[upper_limb_IN_cop_handrim] = gidsym_in_cop_handrim;
  in[upper_limb_IN_grf_handrim] = gidsym_in_grf_handrim;
  in[upper_limb_IN_grm_handrim] = gidsym_in_grm_handrim;
  out[upper_limb_OUT_F] = F;
  out[upper_limb_OUT_M] = M;

  if (upper_limb_batch(0, T, in, out, iw, w) != 0) {
    fprintf(stderr, "example: upper_limb_batch failed\n");
    goto done;
  }
  printf("frame,segment,F.x,F.y,F.z,M.x,M.y,M.z\n");
  for (t = 0; t < T; ++t) {
    for (i = 0; i < upper_limb_N_SEGMENTS; ++i) {
      const double* a = F + t * upper_limb_SIZE_OUT_F + 3 * i;
      const double* b = M + t * upper_limb_SIZE_OUT_M + 3 * i;
      printf("%lld,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", (long long)t, gidsym_segment_names[i],
             a[0], a[1], a[2], b[0], b[1], b[2]);
    }
  }
  status = 0;

  done: /* every exit: free what was allocated */
  if (f) fclose(f);
  free(line);
  free(rows);
  free(gidsym_in_p);
  free(gidsym_in_pddot);
  free(gidsym_in_q);
  free(gidsym_in_qdot);
  free(gidsym_in_qddot);
  free(gidsym_in_cop_handrim);
  free(gidsym_in_grf_handrim);
  free(gidsym_in_grm_handrim);
  free(F);
  free(M);
  free(iw);
  free(w);
  return status;
}
