/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/batch.c.j2
 * for chain 'upper_limb' (canonical chain sha256 4880165d24fd406c826c30efe90b4b24e0e7d5ce24e34a8d1abdc94e3d82f392), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
/* Batch drivers: loop the per-frame functions over frames laid out frame outermost
 * (see upper_limb.h). Re-entrant: no static mutable memory. */

#include "upper_limb.h"

#include <math.h> /* NAN */

const double upper_limb_default_mass[3] = {
  0.45, 1.275, 1.8
};
const double upper_limb_default_com[9] = {
  0.006559999999999999, -0.06712000000000001, 0.005920000000000001,
  0.0026, -0.10842, 0.00364,
  0.0051, -0.1356, -0.0078000000000000005
};
const double upper_limb_default_inertia[18] = {
  0.0010716480000000001, 0.0004158720000000001, 0.0009031680000000001, 0.000139392, 6.48e-05, -0.00011520000000000001,
  0.006757296, 0.001042899, 0.006283251, 7.757099999999999e-05, 3.4476e-05, -0.000551616,
  0.0155682, 0.0031752, 0.0165888, 0.0005832000000000001, 0.00040500000000000003, 6.48e-05
};

/* 1 when the 3 values at v are all exactly zero (NULL: zeros). */
static int upper_limb_zero3(const casadi_real* v) {
  return !v || (v[0] == 0 && v[1] == 0 && v[2] == 0);
}

/* 1 when one of the 3 values at v is NaN. */
static int upper_limb_nan3(const casadi_real* v) {
  return v && (v[0] != v[0] || v[1] != v[1] || v[2] != v[2]);
}

void upper_limb_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
}

int upper_limb_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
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
    arg[9] = in[9] ? in[9] + t * 3 : 0; /* cop_handrim */
    arg[10] = in[10] ? in[10] + t * 3 : 0; /* grf_handrim */
    arg[11] = in[11] ? in[11] + t * 3 : 0; /* grm_handrim */
    /* load handrim without force and moment, cop NaN (swing phase): applied at P of hand */
    if (upper_limb_nan3(arg[9]) && upper_limb_zero3(arg[10]) && upper_limb_zero3(arg[11]))
      arg[9] = arg[0] ? arg[0] + 0 : 0;
    res[0] = out[0] ? out[0] + t * 9 : 0; /* F */
    res[1] = out[1] ? out[1] + t * 9 : 0; /* M */
    if (upper_limb(arg, res, iw, w, 0)) return 1;
  }
  return 0;
}

void upper_limb_scs_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
}

int upper_limb_scs_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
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
    arg[9] = in[9] ? in[9] + t * 3 : 0; /* cop_handrim */
    arg[10] = in[10] ? in[10] + t * 3 : 0; /* grf_handrim */
    arg[11] = in[11] ? in[11] + t * 3 : 0; /* grm_handrim */
    /* load handrim without force and moment, cop NaN (swing phase): applied at P of hand */
    if (upper_limb_nan3(arg[9]) && upper_limb_zero3(arg[10]) && upper_limb_zero3(arg[11]))
      arg[9] = arg[0] ? arg[0] + 0 : 0;
    res[0] = out[0] ? out[0] + t * 9 : 0; /* F */
    res[1] = out[1] ? out[1] + t * 9 : 0; /* M */
    res[2] = out[2] ? out[2] + t * 9 : 0; /* F_scs */
    res[3] = out[3] ? out[3] + t * 9 : 0; /* M_scs */
    if (upper_limb_scs(arg, res, iw, w, 0)) return 1;
  }
  return 0;
}

