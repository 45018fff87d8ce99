/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/batch.c.j2
 * for chain 'lower_limb' (canonical chain sha256 cd905ee0aa86b9974bc7e711643ea75be9d7a86171dd22e1c6481ddf189fb795), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
/* Batch drivers: loop the per-frame functions over frames laid out frame outermost
 * (see lower_limb_derivatives.h). Re-entrant: no static mutable memory. The drivers' own names (helpers,
 * parameters, locals) carry the prefix gidsym_: only the names of lower_limb_derivatives.h meet the chain's. */

#include "lower_limb_derivatives.h"

/* 1 when the 3 values at v are all exactly zero (NULL: zeros). */
static int gidsym_zero3(const casadi_real* v) {
  return !v || (v[0] == 0 && v[1] == 0 && v[2] == 0);
}

/* 1 when one of the 3 values at v is NaN. */
static int gidsym_nan3(const casadi_real* v) {
  return v && (v[0] != v[0] || v[1] != v[1] || v[2] != v[2]);
}

/* The compressed-column nonzeros nz of an nrow x ncol pattern (colind, row) into the dense
 * column-major block d (structural zeros written as 0). */
static void gidsym_densify(const casadi_real* nz, const casadi_int* colind, const casadi_int* row,
    casadi_int nrow, casadi_int ncol, casadi_real* d) {
  casadi_int c, k;
  for (k = 0; k < nrow * ncol; ++k) d[k] = 0;
  for (c = 0; c < ncol; ++c)
    for (k = colind[c]; k < colind[c + 1]; ++k) d[c * nrow + row[k]] = nz[k];
}

void lower_limb_jacobian_bsp_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 252;
}

int lower_limb_jacobian_bsp_batch(casadi_int gidsym_t0, casadi_int gidsym_t1, const casadi_real* const* gidsym_in,
    casadi_real* const* gidsym_out, casadi_int* gidsym_iw, casadi_real* gidsym_w) {
  const casadi_real* gidsym_arg[12];
  casadi_real* gidsym_res[1];
  casadi_int gidsym_t;
  gidsym_arg[0] = 0;
  gidsym_arg[1] = 0;
  gidsym_arg[2] = 0;
  gidsym_arg[3] = 0;
  gidsym_arg[4] = 0;
  gidsym_arg[5] = gidsym_in[5];
  gidsym_arg[6] = gidsym_in[6];
  gidsym_arg[7] = gidsym_in[7];
  gidsym_arg[8] = gidsym_in[8];
  gidsym_arg[9] = 0;
  gidsym_arg[10] = 0;
  gidsym_arg[11] = 0;
  gidsym_res[0] = 0;
  for (gidsym_t = gidsym_t0; gidsym_t < gidsym_t1; ++gidsym_t) {
    gidsym_arg[0] = gidsym_in[0] ? gidsym_in[0] + gidsym_t * 9 : 0; /* p */
    gidsym_arg[1] = gidsym_in[1] ? gidsym_in[1] + gidsym_t * 9 : 0; /* pddot */
    gidsym_arg[2] = gidsym_in[2] ? gidsym_in[2] + gidsym_t * 12 : 0; /* q */
    gidsym_arg[3] = gidsym_in[3] ? gidsym_in[3] + gidsym_t * 12 : 0; /* qdot */
    gidsym_arg[4] = gidsym_in[4] ? gidsym_in[4] + gidsym_t * 12 : 0; /* qddot */
    gidsym_arg[9] = gidsym_in[9] ? gidsym_in[9] + gidsym_t * 3 : 0; /* cop_ground */
    gidsym_arg[10] = gidsym_in[10] ? gidsym_in[10] + gidsym_t * 3 : 0; /* grf_ground */
    gidsym_arg[11] = gidsym_in[11] ? gidsym_in[11] + gidsym_t * 3 : 0; /* grm_ground */
    /* load ground without force and moment, cop NaN (swing phase): applied at P of foot */
    if (gidsym_nan3(gidsym_arg[9]) && gidsym_zero3(gidsym_arg[10]) && gidsym_zero3(gidsym_arg[11]))
      gidsym_arg[9] = gidsym_arg[0] ? gidsym_arg[0] + 0 : 0;
    gidsym_res[0] = gidsym_out[0] ? gidsym_w + 0 : 0; /* J: its nonzeros, densified below */
    if (lower_limb_jacobian_bsp(gidsym_arg, gidsym_res, gidsym_iw, gidsym_w, 0)) return 1;
    if (gidsym_out[0])
      gidsym_densify(gidsym_w + 0, lower_limb_jacobian_bsp_J_colind, lower_limb_jacobian_bsp_J_row, 18, 30,
          gidsym_out[0] + gidsym_t * 540);
  }
  return 0;
}

void lower_limb_jacobian_kinematics_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 522;
}

int lower_limb_jacobian_kinematics_batch(casadi_int gidsym_t0, casadi_int gidsym_t1, const casadi_real* const* gidsym_in,
    casadi_real* const* gidsym_out, casadi_int* gidsym_iw, casadi_real* gidsym_w) {
  const casadi_real* gidsym_arg[12];
  casadi_real* gidsym_res[1];
  casadi_int gidsym_t;
  gidsym_arg[0] = 0;
  gidsym_arg[1] = 0;
  gidsym_arg[2] = 0;
  gidsym_arg[3] = 0;
  gidsym_arg[4] = 0;
  gidsym_arg[5] = gidsym_in[5];
  gidsym_arg[6] = gidsym_in[6];
  gidsym_arg[7] = gidsym_in[7];
  gidsym_arg[8] = gidsym_in[8];
  gidsym_arg[9] = 0;
  gidsym_arg[10] = 0;
  gidsym_arg[11] = 0;
  gidsym_res[0] = 0;
  for (gidsym_t = gidsym_t0; gidsym_t < gidsym_t1; ++gidsym_t) {
    gidsym_arg[0] = gidsym_in[0] ? gidsym_in[0] + gidsym_t * 9 : 0; /* p */
    gidsym_arg[1] = gidsym_in[1] ? gidsym_in[1] + gidsym_t * 9 : 0; /* pddot */
    gidsym_arg[2] = gidsym_in[2] ? gidsym_in[2] + gidsym_t * 12 : 0; /* q */
    gidsym_arg[3] = gidsym_in[3] ? gidsym_in[3] + gidsym_t * 12 : 0; /* qdot */
    gidsym_arg[4] = gidsym_in[4] ? gidsym_in[4] + gidsym_t * 12 : 0; /* qddot */
    gidsym_arg[9] = gidsym_in[9] ? gidsym_in[9] + gidsym_t * 3 : 0; /* cop_ground */
    gidsym_arg[10] = gidsym_in[10] ? gidsym_in[10] + gidsym_t * 3 : 0; /* grf_ground */
    gidsym_arg[11] = gidsym_in[11] ? gidsym_in[11] + gidsym_t * 3 : 0; /* grm_ground */
    /* load ground without force and moment, cop NaN (swing phase): applied at P of foot */
    if (gidsym_nan3(gidsym_arg[9]) && gidsym_zero3(gidsym_arg[10]) && gidsym_zero3(gidsym_arg[11]))
      gidsym_arg[9] = gidsym_arg[0] ? gidsym_arg[0] + 0 : 0;
    gidsym_res[0] = gidsym_out[0] ? gidsym_w + 0 : 0; /* J: its nonzeros, densified below */
    if (lower_limb_jacobian_kinematics(gidsym_arg, gidsym_res, gidsym_iw, gidsym_w, 0)) return 1;
    if (gidsym_out[0])
      gidsym_densify(gidsym_w + 0, lower_limb_jacobian_kinematics_J_colind, lower_limb_jacobian_kinematics_J_row, 18, 54,
          gidsym_out[0] + gidsym_t * 972);
  }
  return 0;
}

void lower_limb_jacobian_loads_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 54;
}

int lower_limb_jacobian_loads_batch(casadi_int gidsym_t0, casadi_int gidsym_t1, const casadi_real* const* gidsym_in,
    casadi_real* const* gidsym_out, casadi_int* gidsym_iw, casadi_real* gidsym_w) {
  const casadi_real* gidsym_arg[12];
  casadi_real* gidsym_res[1];
  casadi_int gidsym_t;
  gidsym_arg[0] = 0;
  gidsym_arg[1] = 0;
  gidsym_arg[2] = 0;
  gidsym_arg[3] = 0;
  gidsym_arg[4] = 0;
  gidsym_arg[5] = gidsym_in[5];
  gidsym_arg[6] = gidsym_in[6];
  gidsym_arg[7] = gidsym_in[7];
  gidsym_arg[8] = gidsym_in[8];
  gidsym_arg[9] = 0;
  gidsym_arg[10] = 0;
  gidsym_arg[11] = 0;
  gidsym_res[0] = 0;
  for (gidsym_t = gidsym_t0; gidsym_t < gidsym_t1; ++gidsym_t) {
    gidsym_arg[0] = gidsym_in[0] ? gidsym_in[0] + gidsym_t * 9 : 0; /* p */
    gidsym_arg[1] = gidsym_in[1] ? gidsym_in[1] + gidsym_t * 9 : 0; /* pddot */
    gidsym_arg[2] = gidsym_in[2] ? gidsym_in[2] + gidsym_t * 12 : 0; /* q */
    gidsym_arg[3] = gidsym_in[3] ? gidsym_in[3] + gidsym_t * 12 : 0; /* qdot */
    gidsym_arg[4] = gidsym_in[4] ? gidsym_in[4] + gidsym_t * 12 : 0; /* qddot */
    gidsym_arg[9] = gidsym_in[9] ? gidsym_in[9] + gidsym_t * 3 : 0; /* cop_ground */
    gidsym_arg[10] = gidsym_in[10] ? gidsym_in[10] + gidsym_t * 3 : 0; /* grf_ground */
    gidsym_arg[11] = gidsym_in[11] ? gidsym_in[11] + gidsym_t * 3 : 0; /* grm_ground */
    /* load ground without force and moment, cop NaN (swing phase): applied at P of foot */
    if (gidsym_nan3(gidsym_arg[9]) && gidsym_zero3(gidsym_arg[10]) && gidsym_zero3(gidsym_arg[11]))
      gidsym_arg[9] = gidsym_arg[0] ? gidsym_arg[0] + 0 : 0;
    gidsym_res[0] = gidsym_out[0] ? gidsym_w + 0 : 0; /* J: its nonzeros, densified below */
    if (lower_limb_jacobian_loads(gidsym_arg, gidsym_res, gidsym_iw, gidsym_w, 0)) return 1;
    if (gidsym_out[0])
      gidsym_densify(gidsym_w + 0, lower_limb_jacobian_loads_J_colind, lower_limb_jacobian_loads_J_row, 18, 9,
          gidsym_out[0] + gidsym_t * 162);
  }
  return 0;
}

void lower_limb_regressor_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 261;
}

int lower_limb_regressor_batch(casadi_int gidsym_t0, casadi_int gidsym_t1, const casadi_real* const* gidsym_in,
    casadi_real* const* gidsym_out, casadi_int* gidsym_iw, casadi_real* gidsym_w) {
  const casadi_real* gidsym_arg[9];
  casadi_real* gidsym_res[2];
  casadi_int gidsym_t;
  gidsym_arg[0] = 0;
  gidsym_arg[1] = 0;
  gidsym_arg[2] = 0;
  gidsym_arg[3] = 0;
  gidsym_arg[4] = 0;
  gidsym_arg[5] = gidsym_in[5];
  gidsym_arg[6] = 0;
  gidsym_arg[7] = 0;
  gidsym_arg[8] = 0;
  gidsym_res[0] = 0;
  gidsym_res[1] = 0;
  for (gidsym_t = gidsym_t0; gidsym_t < gidsym_t1; ++gidsym_t) {
    gidsym_arg[0] = gidsym_in[0] ? gidsym_in[0] + gidsym_t * 9 : 0; /* p */
    gidsym_arg[1] = gidsym_in[1] ? gidsym_in[1] + gidsym_t * 9 : 0; /* pddot */
    gidsym_arg[2] = gidsym_in[2] ? gidsym_in[2] + gidsym_t * 12 : 0; /* q */
    gidsym_arg[3] = gidsym_in[3] ? gidsym_in[3] + gidsym_t * 12 : 0; /* qdot */
    gidsym_arg[4] = gidsym_in[4] ? gidsym_in[4] + gidsym_t * 12 : 0; /* qddot */
    gidsym_arg[6] = gidsym_in[6] ? gidsym_in[6] + gidsym_t * 3 : 0; /* cop_ground */
    gidsym_arg[7] = gidsym_in[7] ? gidsym_in[7] + gidsym_t * 3 : 0; /* grf_ground */
    gidsym_arg[8] = gidsym_in[8] ? gidsym_in[8] + gidsym_t * 3 : 0; /* grm_ground */
    /* load ground without force and moment, cop NaN (swing phase): applied at P of foot */
    if (gidsym_nan3(gidsym_arg[6]) && gidsym_zero3(gidsym_arg[7]) && gidsym_zero3(gidsym_arg[8]))
      gidsym_arg[6] = gidsym_arg[0] ? gidsym_arg[0] + 0 : 0;
    gidsym_res[0] = gidsym_out[0] ? gidsym_w + 0 : 0; /* Y: its nonzeros, densified below */
    gidsym_res[1] = gidsym_out[1] ? gidsym_w + 243 : 0; /* W_loads: its nonzeros, densified below */
    if (lower_limb_regressor(gidsym_arg, gidsym_res, gidsym_iw, gidsym_w, 0)) return 1;
    if (gidsym_out[0])
      gidsym_densify(gidsym_w + 0, lower_limb_regressor_Y_colind, lower_limb_regressor_Y_row, 18, 30,
          gidsym_out[0] + gidsym_t * 540);
    if (gidsym_out[1])
      gidsym_densify(gidsym_w + 243, lower_limb_regressor_W_loads_colind, lower_limb_regressor_W_loads_row, 18, 1,
          gidsym_out[1] + gidsym_t * 18);
  }
  return 0;
}

