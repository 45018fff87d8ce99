/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/batch.c.j2
 * for chain 'upper_limb' (canonical chain sha256 4880165d24fd406c826c30efe90b4b24e0e7d5ce24e34a8d1abdc94e3d82f392), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
/* Batch drivers: loop the per-frame functions over frames laid out frame outermost
 * (see upper_limb.h). Re-entrant: no static mutable memory. The drivers' own names (helpers,
 * parameters, locals) carry the prefix gidsym_: only the names of upper_limb.h meet the chain's. */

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
static int gidsym_zero3(const casadi_real* v) {
  return !v || (v[0] == 0 && v[1] == 0 && v[2] == 0);
}

/* 1 when one of the 3 values at v is NaN. */
static int gidsym_nan3(const casadi_real* v) {
  return v && (v[0] != v[0] || v[1] != v[1] || v[2] != v[2]);
}

void upper_limb_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
}

int upper_limb_batch(casadi_int gidsym_t0, casadi_int gidsym_t1, const casadi_real* const* gidsym_in,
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
    gidsym_arg[9] = gidsym_in[9] ? gidsym_in[9] + gidsym_t * 3 : 0; /* cop_handrim */
    gidsym_arg[10] = gidsym_in[10] ? gidsym_in[10] + gidsym_t * 3 : 0; /* grf_handrim */
    gidsym_arg[11] = gidsym_in[11] ? gidsym_in[11] + gidsym_t * 3 : 0; /* grm_handrim */
    /* load handrim without force and moment, cop NaN (swing phase): applied at P of hand */
    if (gidsym_nan3(gidsym_arg[9]) && gidsym_zero3(gidsym_arg[10]) && gidsym_zero3(gidsym_arg[11]))
      gidsym_arg[9] = gidsym_arg[0] ? gidsym_arg[0] + 0 : 0;
    gidsym_res[0] = gidsym_out[0] ? gidsym_out[0] + gidsym_t * 9 : 0; /* F */
    gidsym_res[1] = gidsym_out[1] ? gidsym_out[1] + gidsym_t * 9 : 0; /* M */
    if (upper_limb(gidsym_arg, gidsym_res, gidsym_iw, gidsym_w, 0)) return 1;
  }
  return 0;
}

void upper_limb_scs_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
}

int upper_limb_scs_batch(casadi_int gidsym_t0, casadi_int gidsym_t1, const casadi_real* const* gidsym_in,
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
    gidsym_arg[9] = gidsym_in[9] ? gidsym_in[9] + gidsym_t * 3 : 0; /* cop_handrim */
    gidsym_arg[10] = gidsym_in[10] ? gidsym_in[10] + gidsym_t * 3 : 0; /* grf_handrim */
    gidsym_arg[11] = gidsym_in[11] ? gidsym_in[11] + gidsym_t * 3 : 0; /* grm_handrim */
    /* load handrim without force and moment, cop NaN (swing phase): applied at P of hand */
    if (gidsym_nan3(gidsym_arg[9]) && gidsym_zero3(gidsym_arg[10]) && gidsym_zero3(gidsym_arg[11]))
      gidsym_arg[9] = gidsym_arg[0] ? gidsym_arg[0] + 0 : 0;
    gidsym_res[0] = gidsym_out[0] ? gidsym_out[0] + gidsym_t * 9 : 0; /* F */
    gidsym_res[1] = gidsym_out[1] ? gidsym_out[1] + gidsym_t * 9 : 0; /* M */
    gidsym_res[2] = gidsym_out[2] ? gidsym_out[2] + gidsym_t * 9 : 0; /* F_scs */
    gidsym_res[3] = gidsym_out[3] ? gidsym_out[3] + gidsym_t * 9 : 0; /* M_scs */
    if (upper_limb_scs(gidsym_arg, gidsym_res, gidsym_iw, gidsym_w, 0)) return 1;
  }
  return 0;
}

