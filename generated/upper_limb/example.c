/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/example.c.j2
 * for chain 'upper_limb' (canonical chain sha256 4880165d24fd406c826c30efe90b4b24e0e7d5ce24e34a8d1abdc94e3d82f392), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
/* Example: read frames from a CSV file (default example_input.csv), evaluate upper_limb_batch over
 * all of them at once and print the proximal wrenches as CSV:
 *   frame,segment,F.x,F.y,F.z,M.x,M.y,M.z      (ICS, N and N*m; %.17g, exact doubles)
 * Input rows: the per-frame inputs in the batch layout of upper_limb.h, then gravity.x/y/z (taken
 * from the first row). Lines starting with '#' are comments. The body segment parameters are
 * the chain file's (upper_limb_default_mass, _com, _inertia). Build: make; run: make run. */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "upper_limb.h"

static const char* const expected_header = "hand.p.x,hand.p.y,hand.p.z,forearm.p.x,forearm.p.y,forearm.p.z,arm.p.x,arm.p.y,arm.p.z,hand.pddot.x,hand.pddot.y,hand.pddot.z,forearm.pddot.x,forearm.pddot.y,forearm.pddot.z,arm.pddot.x,arm.pddot.y,arm.pddot.z,hand.q.s,hand.q.x,hand.q.y,hand.q.z,forearm.q.s,forearm.q.x,forearm.q.y,forearm.q.z,arm.q.s,arm.q.x,arm.q.y,arm.q.z,hand.qdot.s,hand.qdot.x,hand.qdot.y,hand.qdot.z,forearm.qdot.s,forearm.qdot.x,forearm.qdot.y,forearm.qdot.z,arm.qdot.s,arm.qdot.x,arm.qdot.y,arm.qdot.z,hand.qddot.s,hand.qddot.x,hand.qddot.y,hand.qddot.z,forearm.qddot.s,forearm.qddot.x,forearm.qddot.y,forearm.qddot.z,arm.qddot.s,arm.qddot.x,arm.qddot.y,arm.qddot.z,handrim.cop.x,handrim.cop.y,handrim.cop.z,handrim.grf.x,handrim.grf.y,handrim.grf.z,handrim.grm.x,handrim.grm.y,handrim.grm.z,gravity.x,gravity.y,gravity.z";
#define N_COLUMNS 66

static const char* const segment_names[3] = {
  "hand",
  "forearm",
  "arm"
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
  double* in_cop_handrim;
  double* in_grf_handrim;
  double* in_grm_handrim;
  double gravity[3];
  double *F, *M;
  const double* in[upper_limb_N_IN];
  double* out[upper_limb_N_OUT];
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
  in_cop_handrim = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  if (!in_cop_handrim) return 1;
  in_grf_handrim = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  if (!in_grf_handrim) return 1;
  in_grm_handrim = (double*)malloc(sizeof(double) * (size_t)(T * 3));
  if (!in_grm_handrim) return 1;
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
    memcpy(in_cop_handrim + t * 3, row, sizeof(double) * 3);
    row += 3;
    memcpy(in_grf_handrim + t * 3, row, sizeof(double) * 3);
    row += 3;
    memcpy(in_grm_handrim + t * 3, row, sizeof(double) * 3);
    row += 3;
    if (t == 0) memcpy(gravity, row, sizeof gravity);
  }

  in[upper_limb_IN_p] = in_p;
  in[upper_limb_IN_pddot] = in_pddot;
  in[upper_limb_IN_q] = in_q;
  in[upper_limb_IN_qdot] = in_qdot;
  in[upper_limb_IN_qddot] = in_qddot;
  in[upper_limb_IN_gravity] = gravity;
  in[upper_limb_IN_mass] = upper_limb_default_mass;
  in[upper_limb_IN_com] = upper_limb_default_com;
  in[upper_limb_IN_inertia] = upper_limb_default_inertia;
  in[upper_limb_IN_cop_handrim] = in_cop_handrim;
  in[upper_limb_IN_grf_handrim] = in_grf_handrim;
  in[upper_limb_IN_grm_handrim] = in_grm_handrim;
  F = (double*)malloc(sizeof(double) * (size_t)(T * upper_limb_SIZE_OUT_F));
  M = (double*)malloc(sizeof(double) * (size_t)(T * upper_limb_SIZE_OUT_M));
  upper_limb_batch_work(&sz_iw, &sz_w);
  iw = (casadi_int*)malloc(sizeof(casadi_int) * (size_t)(sz_iw > 0 ? sz_iw : 1));
  w = (double*)malloc(sizeof(double) * (size_t)(sz_w > 0 ? sz_w : 1));
  if (!F || !M || !iw || !w) return 1;
  out[upper_limb_OUT_F] = F;
  out[upper_limb_OUT_M] = M;

  if (upper_limb_batch(0, T, in, out, iw, w) != 0) {
    fprintf(stderr, "example: upper_limb_batch failed\n");
    status = 1;
  } else {
    printf("frame,segment,F.x,F.y,F.z,M.x,M.y,M.z\n");
    for (t = 0; t < T; ++t) {
      for (i = 0; i < upper_limb_N_SEGMENTS; ++i) {
        const double* a = F + t * upper_limb_SIZE_OUT_F + 3 * i;
        const double* b = M + t * upper_limb_SIZE_OUT_M + 3 * i;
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
  free(in_cop_handrim);
  free(in_grf_handrim);
  free(in_grm_handrim);
  free(rows);
  free(F);
  free(M);
  free(iw);
  free(w);
  return status;
}
