/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/batch.c.j2
 * for chain 'lower_limb' (canonical chain sha256 cd905ee0aa86b9974bc7e711643ea75be9d7a86171dd22e1c6481ddf189fb795), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
/* Batch drivers: loop the per-frame functions over frames laid out frame outermost
 * (see lower_limb.h). Re-entrant: no static mutable memory. */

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
static int lower_limb_zero3(const casadi_real* v) {
  return !v || (v[0] == 0 && v[1] == 0 && v[2] == 0);
}

/* 1 when one of the 3 values at v is NaN. */
static int lower_limb_nan3(const casadi_real* v) {
  return v && (v[0] != v[0] || v[1] != v[1] || v[2] != v[2]);
}

void lower_limb_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
}

int lower_limb_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
    casadi_real* const* out, casadi_int* iw, casadi_real* w) {
  const casadi_real* arg[12];
  casadi_real* res[2];
  casadi_int t;
  arg[0] = 0;
  arg[1] = 0;
  arg[2] = 0;
  arg[3] = 0;
  arg[4] = 0;
  arg[5] = in[5];
  arg[6] = in[6];
  arg[7] = in[7];
  arg[8] = in[8];
  arg[9] = 0;
  arg[10] = 0;
  arg[11] = 0;
  res[0] = 0;
  res[1] = 0;
  for (t = t0; t < t1; ++t) {
    arg[0] = in[0] ? in[0] + t * 9 : 0; /* p */
    arg[1] = in[1] ? in[1] + t * 9 : 0; /* pddot */
    arg[2] = in[2] ? in[2] + t * 12 : 0; /* q */
    arg[3] = in[3] ? in[3] + t * 12 : 0; /* qdot */
    arg[4] = in[4] ? in[4] + t * 12 : 0; /* qddot */
    arg[9] = in[9] ? in[9] + t * 3 : 0; /* cop_ground */
    arg[10] = in[10] ? in[10] + t * 3 : 0; /* grf_ground */
    arg[11] = in[11] ? in[11] + t * 3 : 0; /* grm_ground */
    /* load ground without force and moment, cop NaN (swing phase): applied at P of foot */
    if (lower_limb_nan3(arg[9]) && lower_limb_zero3(arg[10]) && lower_limb_zero3(arg[11]))
      arg[9] = arg[0] ? arg[0] + 0 : 0;
    res[0] = out[0] ? out[0] + t * 9 : 0; /* F */
    res[1] = out[1] ? out[1] + t * 9 : 0; /* M */
    if (lower_limb(arg, res, iw, w, 0)) return 1;
  }
  return 0;
}

void lower_limb_scs_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
}

int lower_limb_scs_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
    casadi_real* const* out, casadi_int* iw, casadi_real* w) {
  const casadi_real* arg[12];
  casadi_real* res[4];
  casadi_int t;
  arg[0] = 0;
  arg[1] = 0;
  arg[2] = 0;
  arg[3] = 0;
  arg[4] = 0;
  arg[5] = in[5];
  arg[6] = in[6];
  arg[7] = in[7];
  arg[8] = in[8];
  arg[9] = 0;
  arg[10] = 0;
  arg[11] = 0;
  res[0] = 0;
  res[1] = 0;
  res[2] = 0;
  res[3] = 0;
  for (t = t0; t < t1; ++t) {
    arg[0] = in[0] ? in[0] + t * 9 : 0; /* p */
    arg[1] = in[1] ? in[1] + t * 9 : 0; /* pddot */
    arg[2] = in[2] ? in[2] + t * 12 : 0; /* q */
    arg[3] = in[3] ? in[3] + t * 12 : 0; /* qdot */
    arg[4] = in[4] ? in[4] + t * 12 : 0; /* qddot */
    arg[9] = in[9] ? in[9] + t * 3 : 0; /* cop_ground */
    arg[10] = in[10] ? in[10] + t * 3 : 0; /* grf_ground */
    arg[11] = in[11] ? in[11] + t * 3 : 0; /* grm_ground */
    /* load ground without force and moment, cop NaN (swing phase): applied at P of foot */
    if (lower_limb_nan3(arg[9]) && lower_limb_zero3(arg[10]) && lower_limb_zero3(arg[11]))
      arg[9] = arg[0] ? arg[0] + 0 : 0;
    res[0] = out[0] ? out[0] + t * 9 : 0; /* F */
    res[1] = out[1] ? out[1] + t * 9 : 0; /* M */
    res[2] = out[2] ? out[2] + t * 9 : 0; /* F_scs */
    res[3] = out[3] ? out[3] + t * 9 : 0; /* M_scs */
    if (lower_limb_scs(arg, res, iw, w, 0)) return 1;
  }
  return 0;
}

