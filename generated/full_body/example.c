/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/example.c.j2
 * for chain 'full_body' (canonical chain sha256 5e8953f349e9214b5143a5d75de983ae5e173f382d6826135af3d123b39771f8), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
/* Example: read frames from a CSV file (default example_input.csv), evaluate full_body_batch over
 * all of them at once and print the proximal wrenches as CSV:
 *   frame,segment,F.x,F.y,F.z,M.x,M.y,M.z      (ICS, N and N*m; %.17g, exact doubles)
 * Input rows: the per-frame inputs in the batch layout of full_body.h, then gravity.x/y/z (taken
 * from the first row). Lines starting with '#' are comments. The body segment parameters are
 * the chain file's (full_body_default_mass, _com, _inertia). Build: make; run: make run.
 * A row whose quaternion of some segment is not of unit norm (| |q| - 1 | > 1e-06, as gidsym
 * checks it; a NaN passes: a missing frame) is refused, naming its line, frame and segment: the
 * C functions themselves do not check q (the caller's contract, full_body.h). Exit status 0, or
 * 1 on bad input (2: a chain with free parameters). */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "full_body.h"

/* The example's own names carry the prefix gidsym_ (GIDSYM_ for macros): only the names of
 * full_body.h can meet the chain's names. */
/* The expected header: these column names, separated by commas (an array, not one string:
 * ISO C99 compilers need not support string literals over 4095 characters). */
#define GIDSYM_N_COLUMNS 291
/* The quaternions' columns in a row (segment i: GIDSYM_Q_COLUMN + 4 i ...) and the tolerance of
 * their norm. */
#define GIDSYM_Q_COLUMN 90
#define GIDSYM_QUAT_TOL 1e-06
static const char* const gidsym_columns[GIDSYM_N_COLUMNS] = {
  "r_foot.p.x", "r_foot.p.y", "r_foot.p.z", "r_shank.p.x", "r_shank.p.y", "r_shank.p.z",
  "r_thigh.p.x", "r_thigh.p.y", "r_thigh.p.z", "l_foot.p.x", "l_foot.p.y", "l_foot.p.z",
  "l_shank.p.x", "l_shank.p.y", "l_shank.p.z", "l_thigh.p.x", "l_thigh.p.y", "l_thigh.p.z",
  "r_hand.p.x", "r_hand.p.y", "r_hand.p.z", "r_forearm.p.x", "r_forearm.p.y", "r_forearm.p.z",
  "r_arm.p.x", "r_arm.p.y", "r_arm.p.z", "l_hand.p.x", "l_hand.p.y", "l_hand.p.z",
  "l_forearm.p.x", "l_forearm.p.y", "l_forearm.p.z", "l_arm.p.x", "l_arm.p.y", "l_arm.p.z",
  "head.p.x", "head.p.y", "head.p.z", "torso.p.x", "torso.p.y", "torso.p.z",
  "pelvis.p.x", "pelvis.p.y", "pelvis.p.z", "r_foot.pddot.x", "r_foot.pddot.y", "r_foot.pddot.z",
  "r_shank.pddot.x", "r_shank.pddot.y", "r_shank.pddot.z", "r_thigh.pddot.x", "r_thigh.pddot.y", "r_thigh.pddot.z",
  "l_foot.pddot.x", "l_foot.pddot.y", "l_foot.pddot.z", "l_shank.pddot.x", "l_shank.pddot.y", "l_shank.pddot.z",
  "l_thigh.pddot.x", "l_thigh.pddot.y", "l_thigh.pddot.z", "r_hand.pddot.x", "r_hand.pddot.y", "r_hand.pddot.z",
  "r_forearm.pddot.x", "r_forearm.pddot.y", "r_forearm.pddot.z", "r_arm.pddot.x", "r_arm.pddot.y", "r_arm.pddot.z",
  "l_hand.pddot.x", "l_hand.pddot.y", "l_hand.pddot.z", "l_forearm.pddot.x", "l_forearm.pddot.y", "l_forearm.pddot.z",
  "l_arm.pddot.x", "l_arm.pddot.y", "l_arm.pddot.z", "head.pddot.x", "head.pddot.y", "head.pddot.z",
  "torso.pddot.x", "torso.pddot.y", "torso.pddot.z", "pelvis.pddot.x", "pelvis.pddot.y", "pelvis.pddot.z",
  "r_foot.q.s", "r_foot.q.x", "r_foot.q.y", "r_foot.q.z", "r_shank.q.s", "r_shank.q.x",
  "r_shank.q.y", "r_shank.q.z", "r_thigh.q.s", "r_thigh.q.x", "r_thigh.q.y", "r_thigh.q.z",
  "l_foot.q.s", "l_foot.q.x", "l_foot.q.y", "l_foot.q.z", "l_shank.q.s", "l_shank.q.x",
  "l_shank.q.y", "l_shank.q.z", "l_thigh.q.s", "l_thigh.q.x", "l_thigh.q.y", "l_thigh.q.z",
  "r_hand.q.s", "r_hand.q.x", "r_hand.q.y", "r_hand.q.z", "r_forearm.q.s", "r_forearm.q.x",
  "r_forearm.q.y", "r_forearm.q.z", "r_arm.q.s", "r_arm.q.x", "r_arm.q.y", "r_arm.q.z",
  "l_hand.q.s", "l_hand.q.x", "l_hand.q.y", "l_hand.q.z", "l_forearm.q.s", "l_forearm.q.x",
  "l_forearm.q.y", "l_forearm.q.z", "l_arm.q.s", "l_arm.q.x", "l_arm.q.y", "l_arm.q.z",
  "head.q.s", "head.q.x", "head.q.y", "head.q.z", "torso.q.s", "torso.q.x",
  "torso.q.y", "torso.q.z", "pelvis.q.s", "pelvis.q.x", "pelvis.q.y", "pelvis.q.z",
  "r_foot.qdot.s", "r_foot.qdot.x", "r_foot.qdot.y", "r_foot.qdot.z", "r_shank.qdot.s", "r_shank.qdot.x",
  "r_shank.qdot.y", "r_shank.qdot.z", "r_thigh.qdot.s", "r_thigh.qdot.x", "r_thigh.qdot.y", "r_thigh.qdot.z",
  "l_foot.qdot.s", "l_foot.qdot.x", "l_foot.qdot.y", "l_foot.qdot.z", "l_shank.qdot.s", "l_shank.qdot.x",
  "l_shank.qdot.y", "l_shank.qdot.z", "l_thigh.qdot.s", "l_thigh.qdot.x", "l_thigh.qdot.y", "l_thigh.qdot.z",
  "r_hand.qdot.s", "r_hand.qdot.x", "r_hand.qdot.y", "r_hand.qdot.z", "r_forearm.qdot.s", "r_forearm.qdot.x",
  "r_forearm.qdot.y", "r_forearm.qdot.z", "r_arm.qdot.s", "r_arm.qdot.x", "r_arm.qdot.y", "r_arm.qdot.z",
  "l_hand.qdot.s", "l_hand.qdot.x", "l_hand.qdot.y", "l_hand.qdot.z", "l_forearm.qdot.s", "l_forearm.qdot.x",
  "l_forearm.qdot.y", "l_forearm.qdot.z", "l_arm.qdot.s", "l_arm.qdot.x", "l_arm.qdot.y", "l_arm.qdot.z",
  "head.qdot.s", "head.qdot.x", "head.qdot.y", "head.qdot.z", "torso.qdot.s", "torso.qdot.x",
  "torso.qdot.y", "torso.qdot.z", "pelvis.qdot.s", "pelvis.qdot.x", "pelvis.qdot.y", "pelvis.qdot.z",
  "r_foot.qddot.s", "r_foot.qddot.x", "r_foot.qddot.y", "r_foot.qddot.z", "r_shank.qddot.s", "r_shank.qddot.x",
  "r_shank.qddot.y", "r_shank.qddot.z", "r_thigh.qddot.s", "r_thigh.qddot.x", "r_thigh.qddot.y", "r_thigh.qddot.z",
  "l_foot.qddot.s", "l_foot.qddot.x", "l_foot.qddot.y", "l_foot.qddot.z", "l_shank.qddot.s", "l_shank.qddot.x",
  "l_shank.qddot.y", "l_shank.qddot.z", "l_thigh.qddot.s", "l_thigh.qddot.x", "l_thigh.qddot.y", "l_thigh.qddot.z",
  "r_hand.qddot.s", "r_hand.qddot.x", "r_hand.qddot.y", "r_hand.qddot.z", "r_forearm.qddot.s", "r_forearm.qddot.x",
  "r_forearm.qddot.y", "r_forearm.qddot.z", "r_arm.qddot.s", "r_arm.qddot.x", "r_arm.qddot.y", "r_arm.qddot.z",
  "l_hand.qddot.s", "l_hand.qddot.x", "l_hand.qddot.y", "l_hand.qddot.z", "l_forearm.qddot.s", "l_forearm.qddot.x",
  "l_forearm.qddot.y", "l_forearm.qddot.z", "l_arm.qddot.s", "l_arm.qddot.x", "l_arm.qddot.y", "l_arm.qddot.z",
  "head.qddot.s", "head.qddot.x", "head.qddot.y", "head.qddot.z", "torso.qddot.s", "torso.qddot.x",
  "torso.qddot.y", "torso.qddot.z", "pelvis.qddot.s", "pelvis.qddot.x", "pelvis.qddot.y", "pelvis.qddot.z",
  "plate_r.cop.x", "plate_r.cop.y", "plate_r.cop.z", "plate_r.grf.x", "plate_r.grf.y", "plate_r.grf.z",
  "plate_r.grm.x", "plate_r.grm.y", "plate_r.grm.z", "plate_l.cop.x", "plate_l.cop.y", "plate_l.cop.z",
  "plate_l.grf.x", "plate_l.grf.y", "plate_l.grf.z", "plate_l.grm.x", "plate_l.grm.y", "plate_l.grm.z",
  "gravity.x", "gravity.y", "gravity.z"
};

static const char* const gidsym_segment_names[15] = {
  "r_foot",
  "r_shank",
  "r_thigh",
  "l_foot",
  "l_shank",
  "l_thigh",
  "r_hand",
  "r_forearm",
  "r_arm",
  "l_hand",
  "l_forearm",
  "l_arm",
  "head",
  "torso",
  "pelvis"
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
  double* gidsym_in_cop_plate_r = 0;
  double* gidsym_in_grf_plate_r = 0;
  double* gidsym_in_grm_plate_r = 0;
  double* gidsym_in_cop_plate_l = 0;
  double* gidsym_in_grf_plate_l = 0;
  double* gidsym_in_grm_plate_l = 0;
  double gravity[3];
  double *F = 0, *M = 0;
  const double* in[full_body_N_IN];
  double* out[full_body_N_OUT];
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
    for (i = 0; i < 15; ++i) { /* unit quaternions, as gidsym checks them in Python */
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
  gidsym_in_p = (double*)malloc(sizeof(double) * (size_t)(T * 45));
  gidsym_in_pddot = (double*)malloc(sizeof(double) * (size_t)(T * 45));
  gidsym_in_q = (double*)malloc(sizeof(double) * (size_t)(T * 60));
  gidsym_in_qdot = (double*)malloc(sizeof(double) * (size_t)(T * 60));
  gidsym_in_qddot = (double*)malloc(sizeof(double) * (size_t)(T * 60));
  gidsym_in_cop_plate_r = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  gidsym_in_grf_plate_r = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  gidsym_in_grm_plate_r = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  gidsym_in_cop_plate_l = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  gidsym_in_grf_plate_l = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  gidsym_in_grm_plate_l = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  F = (double*)malloc(sizeof(double) * (size_t)(T * full_body_SIZE_OUT_F));
  M = (double*)malloc(sizeof(double) * (size_t)(T * full_body_SIZE_OUT_M));
  full_body_batch_work(&sz_iw, &sz_w);
  iw = (casadi_int*)malloc(sizeof(casadi_int) * (size_t)(sz_iw > 0 ? sz_iw : 1));
  w = (double*)malloc(sizeof(double) * (size_t)(sz_w > 0 ? sz_w : 1));
  if (!F || !M || !iw || !w || !gidsym_in_p || !gidsym_in_pddot || !gidsym_in_q || !gidsym_in_qdot || !gidsym_in_qddot || !gidsym_in_cop_plate_r || !gidsym_in_grf_plate_r || !gidsym_in_grm_plate_r || !gidsym_in_cop_plate_l || !gidsym_in_grf_plate_l || !gidsym_in_grm_plate_l) {
    fprintf(stderr, "example: out of memory\n");
    goto done;
  }
  for (t = 0; t < T; ++t) {
    const double* row = rows + t * GIDSYM_N_COLUMNS;
    memcpy(gidsym_in_p + t * 45, row, sizeof(double) * 45);
    row += 45;
    memcpy(gidsym_in_pddot + t * 45, row, sizeof(double) * 45);
    row += 45;
    memcpy(gidsym_in_q + t * 60, row, sizeof(double) * 60);
    row += 60;
    memcpy(gidsym_in_qdot + t * 60, row, sizeof(double) * 60);
    row += 60;
    memcpy(gidsym_in_qddot + t * 60, row, sizeof(double) * 60);
    row += 60;
    memcpy(gidsym_in_cop_plate_r + t * 3, row, sizeof(double) * 3);
    row += 3;
    memcpy(gidsym_in_grf_plate_r + t * 3, row, sizeof(double) * 3);
    row += 3;
    memcpy(gidsym_in_grm_plate_r + t * 3, row, sizeof(double) * 3);
    row += 3;
    memcpy(gidsym_in_cop_plate_l + t * 3, row, sizeof(double) * 3);
    row += 3;
    memcpy(gidsym_in_grf_plate_l + t * 3, row, sizeof(double) * 3);
    row += 3;
    memcpy(gidsym_in_grm_plate_l + t * 3, row, sizeof(double) * 3);
    row += 3;
    if (t == 0) memcpy(gravity, row, sizeof gravity);
  }

  in[full_body_IN_p] = gidsym_in_p;
  in[full_body_IN_pddot] = gidsym_in_pddot;
  in[full_body_IN_q] = gidsym_in_q;
  in[full_body_IN_qdot] = gidsym_in_qdot;
  in[full_body_IN_qddot] = gidsym_in_qddot;
  in[full_body_IN_gravity] = gravity;
  in[full_body_IN_mass] = full_body_default_mass;
  in[full_body_IN_com] = full_body_default_com;
  in[full_body_IN_inertia] = full_body_default_inertia;
  in[full_body_IN_cop_plate_r] = gidsym_in_cop_plate_r;
  in[full_body_IN_grf_plate_r] = gidsym_in_grf_plate_r;
  in[full_body_IN_grm_plate_r] = gidsym_in_grm_plate_r;
  in[full_body_IN_cop_plate_l] = gidsym_in_cop_plate_l;
  in[full_body_IN_grf_plate_l] = gidsym_in_grf_plate_l;
  in[full_body_IN_grm_plate_l] = gidsym_in_grm_plate_l;
  out[full_body_OUT_F] = F;
  out[full_body_OUT_M] = M;

  if (full_body_batch(0, T, in, out, iw, w) != 0) {
    fprintf(stderr, "example: full_body_batch failed\n");
    goto done;
  }
  printf("frame,segment,F.x,F.y,F.z,M.x,M.y,M.z\n");
  for (t = 0; t < T; ++t) {
    for (i = 0; i < full_body_N_SEGMENTS; ++i) {
      const double* a = F + t * full_body_SIZE_OUT_F + 3 * i;
      const double* b = M + t * full_body_SIZE_OUT_M + 3 * i;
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
  free(gidsym_in_cop_plate_r);
  free(gidsym_in_grf_plate_r);
  free(gidsym_in_grm_plate_r);
  free(gidsym_in_cop_plate_l);
  free(gidsym_in_grf_plate_l);
  free(gidsym_in_grm_plate_l);
  free(F);
  free(M);
  free(iw);
  free(w);
  return status;
}
