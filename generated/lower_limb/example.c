/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/example.c.j2
 * for chain 'lower_limb' (canonical chain sha256 cd905ee0aa86b9974bc7e711643ea75be9d7a86171dd22e1c6481ddf189fb795), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
/* Example: read frames from a CSV file (default example_input.csv), evaluate lower_limb_batch over
 * all of them at once and print the proximal wrenches as CSV:
 *   frame,segment,F.x,F.y,F.z,M.x,M.y,M.z      (ICS, N and N*m; %.17g, exact doubles)
 * Input rows: the per-frame inputs in the batch layout of lower_limb.h, then gravity.x/y/z (taken
 * from the first row). Lines starting with '#' are comments. The body segment parameters are
 * the chain file's (lower_limb_default_mass, _com, _inertia). Build: make; run: make run. */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lower_limb.h"

static const char* const expected_header = "foot.p.x,foot.p.y,foot.p.z,shank.p.x,shank.p.y,shank.p.z,thigh.p.x,thigh.p.y,thigh.p.z,foot.pddot.x,foot.pddot.y,foot.pddot.z,shank.pddot.x,shank.pddot.y,shank.pddot.z,thigh.pddot.x,thigh.pddot.y,thigh.pddot.z,foot.q.s,foot.q.x,foot.q.y,foot.q.z,shank.q.s,shank.q.x,shank.q.y,shank.q.z,thigh.q.s,thigh.q.x,thigh.q.y,thigh.q.z,foot.qdot.s,foot.qdot.x,foot.qdot.y,foot.qdot.z,shank.qdot.s,shank.qdot.x,shank.qdot.y,shank.qdot.z,thigh.qdot.s,thigh.qdot.x,thigh.qdot.y,thigh.qdot.z,foot.qddot.s,foot.qddot.x,foot.qddot.y,foot.qddot.z,shank.qddot.s,shank.qddot.x,shank.qddot.y,shank.qddot.z,thigh.qddot.s,thigh.qddot.x,thigh.qddot.y,thigh.qddot.z,ground.cop.x,ground.cop.y,ground.cop.z,ground.grf.x,ground.grf.y,ground.grf.z,ground.grm.x,ground.grm.y,ground.grm.z,gravity.x,gravity.y,gravity.z";
#define N_COLUMNS 66

static const char* const segment_names[3] = {
  "foot",
  "shank",
  "thigh"
};

/* Read one line (without its newline) into *buf, growing it; returns 0 at end of file. */
static int read_line(FILE* f, char** buf, size_t* cap) {
  size_t len = 0;
  int c;
  while ((c = getc(f)) != EOF && c != '\n') {
    if (len + 2 > *cap) {
      size_t ncap = *cap ? 2 * *cap : 1024;
      char* nbuf = (char*)realloc(*buf, ncap);
      if (!nbuf) return -1;
      *buf = nbuf;
      *cap = ncap;
    }
    (*buf)[len++] = (char)c;
  }
  if (c == EOF && len == 0) return 0;
  if (!*buf) {
    *buf = (char*)malloc(1);
    if (!*buf) return -1;
    *cap = 1;
  }
  if (len > 0 && (*buf)[len - 1] == '\r') len--;
  (*buf)[len] = 0;
  return 1;
}

int main(int argc, char** argv) {
  const char* path = argc > 1 ? argv[1] : "example_input.csv";
  FILE* f = fopen(path, "r");
  char* line = 0;
  size_t cap = 0;
  double* rows = 0;
  casadi_int T = 0, rows_cap = 0, t;
  int have_header = 0, r, i, status = 0;
  double* in_p;
  double* in_pddot;
  double* in_q;
  double* in_qdot;
  double* in_qddot;
  double* in_cop_ground;
  double* in_grf_ground;
  double* in_grm_ground;
  double gravity[3];
  double *F, *M;
  const double* in[lower_limb_N_IN];
  double* out[lower_limb_N_OUT];
  casadi_int sz_iw, sz_w;
  casadi_int* iw;
  double* w;

  if (!f) {
    fprintf(stderr, "example: cannot open %s\n", path);
    return 1;
  }
  while ((r = read_line(f, &line, &cap)) == 1) {
    char* p = line;
    if (line[0] == '#' || line[0] == 0) continue;
    if (!have_header) {
      if (strcmp(line, expected_header) != 0) {
        fprintf(stderr, "example: %s: unexpected header; expected\n%s\n", path, expected_header);
        return 1;
      }
      have_header = 1;
      continue;
    }
    if (T == rows_cap) {
      casadi_int ncap = rows_cap ? 2 * rows_cap : 16;
      double* nrows = (double*)realloc(rows, sizeof(double) * (size_t)(ncap * N_COLUMNS));
      if (!nrows) return 1;
      rows = nrows;
      rows_cap = ncap;
    }
    for (i = 0; i < N_COLUMNS; ++i) {
      char* end;
      rows[T * N_COLUMNS + i] = strtod(p, &end);
      if (end == p || (*end != ',' && *end != 0) || (*end == 0 && i != N_COLUMNS - 1)) {
        fprintf(stderr, "example: %s: data row %lld, column %d: expected %d numbers\n",
                path, (long long)T + 1, i + 1, N_COLUMNS);
        return 1;
      }
      p = *end ? end + 1 : end;
    }
    T++;
  }
  fclose(f);
  free(line);
  if (r < 0 || T == 0) {
    fprintf(stderr, "example: %s: no frames read\n", path);
    return 1;
  }

  /* scatter the rows into the batch layout: one array per per-frame slot, frame outermost */
  in_p = (double*)malloc(sizeof(double) * (size_t)(T * 9));
  if (!in_p) return 1;
  in_pddot = (double*)malloc(sizeof(double) * (size_t)(T * 9));
  if (!in_pddot) return 1;
  in_q = (double*)malloc(sizeof(double) * (size_t)(T * 12));
  if (!in_q) return 1;
  in_qdot = (double*)malloc(sizeof(double) * (size_t)(T * 12));
  if (!in_qdot) return 1;
  in_qddot = (double*)malloc(sizeof(double) * (size_t)(T * 12));
  if (!in_qddot) return 1;
  in_cop_ground = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  if (!in_cop_ground) return 1;
  in_grf_ground = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  if (!in_grf_ground) return 1;
  in_grm_ground = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  if (!in_grm_ground) return 1;
  for (t = 0; t < T; ++t) {
    const double* row = rows + t * N_COLUMNS;
    memcpy(in_p + t * 9, row, sizeof(double) * 9);
    row += 9;
    memcpy(in_pddot + t * 9, row, sizeof(double) * 9);
    row += 9;
    memcpy(in_q + t * 12, row, sizeof(double) * 12);
    row += 12;
    memcpy(in_qdot + t * 12, row, sizeof(double) * 12);
    row += 12;
    memcpy(in_qddot + t * 12, row, sizeof(double) * 12);
    row += 12;
    memcpy(in_cop_ground + t * 3, row, sizeof(double) * 3);
    row += 3;
    memcpy(in_grf_ground + t * 3, row, sizeof(double) * 3);
    row += 3;
    memcpy(in_grm_ground + t * 3, row, sizeof(double) * 3);
    row += 3;
    if (t == 0) memcpy(gravity, row, sizeof gravity);
  }

  in[lower_limb_IN_p] = in_p;
  in[lower_limb_IN_pddot] = in_pddot;
  in[lower_limb_IN_q] = in_q;
  in[lower_limb_IN_qdot] = in_qdot;
  in[lower_limb_IN_qddot] = in_qddot;
  in[lower_limb_IN_gravity] = gravity;
  in[lower_limb_IN_mass] = lower_limb_default_mass;
  in[lower_limb_IN_com] = lower_limb_default_com;
  in[lower_limb_IN_inertia] = lower_limb_default_inertia;
  in[lower_limb_IN_cop_ground] = in_cop_ground;
  in[lower_limb_IN_grf_ground] = in_grf_ground;
  in[lower_limb_IN_grm_ground] = in_grm_ground;
  F = (double*)malloc(sizeof(double) * (size_t)(T * lower_limb_SIZE_OUT_F));
  M = (double*)malloc(sizeof(double) * (size_t)(T * lower_limb_SIZE_OUT_M));
  lower_limb_batch_work(&sz_iw, &sz_w);
  iw = (casadi_int*)malloc(sizeof(casadi_int) * (size_t)(sz_iw > 0 ? sz_iw : 1));
  w = (double*)malloc(sizeof(double) * (size_t)(sz_w > 0 ? sz_w : 1));
  if (!F || !M || !iw || !w) return 1;
  out[lower_limb_OUT_F] = F;
  out[lower_limb_OUT_M] = M;

  if (lower_limb_batch(0, T, in, out, iw, w) != 0) {
    fprintf(stderr, "example: lower_limb_batch failed\n");
    status = 1;
  } else {
    printf("frame,segment,F.x,F.y,F.z,M.x,M.y,M.z\n");
    for (t = 0; t < T; ++t) {
      for (i = 0; i < lower_limb_N_SEGMENTS; ++i) {
        const double* a = F + t * lower_limb_SIZE_OUT_F + 3 * i;
        const double* b = M + t * lower_limb_SIZE_OUT_M + 3 * i;
        printf("%lld,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", (long long)t, segment_names[i],
               a[0], a[1], a[2], b[0], b[1], b[2]);
      }
    }
  }
  free(in_p);
  free(in_pddot);
  free(in_q);
  free(in_qdot);
  free(in_qddot);
  free(in_cop_ground);
  free(in_grf_ground);
  free(in_grm_ground);
  free(rows);
  free(F);
  free(M);
  free(iw);
  free(w);
  return status;
}
