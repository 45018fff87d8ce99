/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/batch.c.j2
 * for chain 'lower_limb' (canonical chain sha256 cd905ee0aa86b9974bc7e711643ea75be9d7a86171dd22e1c6481ddf189fb795), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
/* Batch drivers: loop the per-frame functions over frames laid out frame outermost
 * (see lower_limb.h). Re-entrant: no static mutable memory. The drivers' own names (helpers,
 * parameters, locals) carry the prefix gidsym_: only the names of lower_limb.h meet the chain's. */

#include "lower_limb.h"

#include <math.h> /* NAN */

const double lower_limb_default_mass[3] = {
  0.9, 3.6, 9.225
};
const double lower_limb_default_com[9] = {
  0.07028000000000001, -0.02786, 0.00476,
  -0.020640000000000002, -0.17629999999999998, 0.00301,
  -0.01722, -0.18017999999999998, 0.013859999999999999
};
const double lower_limb_default_inertia[18] = {
  0.0008537760000000002, 0.004235364000000001, 0.0040642560000000005, 0.0005097960000000001, -0.00021344400000000005, 0.0,
  0.052186175999999994, 0.0066564, 0.052186175999999994, -0.001065024, -0.000266256, 0.0016641,
  0.13685508899999999, 0.036614024999999994, 0.14645609999999998, 0.007973720999999998, -0.0006509159999999999, -0.007973720999999998
};

/* 1 when the 3 values at v are all exactly zero (NULL: zeros). */
static int gidsym_zero3(const casadi_real* v) {
  return !v || (v[0] == 0 && v[1] == 0 && v[2] == 0);
}

/* 1 when one of the 3 values at v is NaN. */
static int gidsym_nan3(const casadi_real* v) {
  return v && (v[0] != v[0] || v[1] != v[1] || v[2] != v[2]);
}

void lower_limb_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
}

int lower_limb_batch(casadi_int gidsym_t0, casadi_int gidsym_t1, const casadi_real* const* gidsym_in,
    casadi_real* const* gidsym_out, casadi_int* gidsym_iw, casadi_real* gidsym_w) {
  const casadi_real* gidsym_arg[12];
  casadi_real* gidsym_res[2];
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
  gidsym_res[1] = 0;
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
    gidsym_res[0] = gidsym_out[0] ? gidsym_out[0] + gidsym_t * 9 : 0; /* F */
    gidsym_res[1] = gidsym_out[1] ? gidsym_out[1] + gidsym_t * 9 : 0; /* M */
    if (lower_limb(gidsym_arg, gidsym_res, gidsym_iw, gidsym_w, 0)) return 1;
  }
  return 0;
}

void lower_limb_scs_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
}

int lower_limb_scs_batch(casadi_int gidsym_t0, casadi_int gidsym_t1, const casadi_real* const* gidsym_in,
    casadi_real* const* gidsym_out, casadi_int* gidsym_iw, casadi_real* gidsym_w) {
  const casadi_real* gidsym_arg[12];
  casadi_real* gidsym_res[4];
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
  gidsym_res[1] = 0;
  gidsym_res[2] = 0;
  gidsym_res[3] = 0;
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
    gidsym_res[0] = gidsym_out[0] ? gidsym_out[0] + gidsym_t * 9 : 0; /* F */
    gidsym_res[1] = gidsym_out[1] ? gidsym_out[1] + gidsym_t * 9 : 0; /* M */
    gidsym_res[2] = gidsym_out[2] ? gidsym_out[2] + gidsym_t * 9 : 0; /* F_scs */
    gidsym_res[3] = gidsym_out[3] ? gidsym_out[3] + gidsym_t * 9 : 0; /* M_scs */
    if (lower_limb_scs(gidsym_arg, gidsym_res, gidsym_iw, gidsym_w, 0)) return 1;
  }
  return 0;
}

