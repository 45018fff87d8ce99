/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/batch.c.j2
 * for chain 'full_body' (canonical chain sha256 5e8953f349e9214b5143a5d75de983ae5e173f382d6826135af3d123b39771f8), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
/* Batch drivers: loop the per-frame functions over frames laid out frame outermost
 * (see full_body.h). Re-entrant: no static mutable memory. The drivers' own names (helpers,
 * parameters, locals) carry the prefix gidsym_: only the names of full_body.h meet the chain's. */

#include "full_body.h"

#include <math.h> /* NAN */

const double full_body_default_mass[15] = {
  0.9, 3.6, 9.225, 0.9, 3.6, 9.225, 0.45, 1.275, 1.8, 0.45, 1.275, 1.8, 5.025, 24.975, 10.65
};
const double full_body_default_com[45] = {
  0.07028000000000001, -0.02786, 0.00476,
  -0.020640000000000002, -0.17629999999999998, 0.00301,
  -0.01722, -0.18017999999999998, 0.013859999999999999,
  0.07028000000000001, -0.02786, -0.00476,
  -0.020640000000000002, -0.17629999999999998, -0.00301,
  -0.01722, -0.18017999999999998, -0.013859999999999999,
  0.006559999999999999, -0.06712000000000001, 0.005920000000000001,
  0.0026, -0.10842, 0.00364,
  0.0051, -0.1356, -0.0078000000000000005,
  0.006559999999999999, -0.06712000000000001, -0.005920000000000001,
  0.0026, -0.10842, -0.00364,
  0.0051, -0.1356, 0.0078000000000000005,
  -0.014879999999999999, 0.1332, 0.00024,
  -0.01728, 0.2784, -0.00096,
  0.0027999999999999995, -0.028000000000000004, -0.0006
};
const double full_body_default_inertia[90] = {
  0.0008537760000000002, 0.004235364000000001, 0.0040642560000000005, 0.0005097960000000001, -0.00021344400000000005, 0.0,
  0.052186175999999994, 0.0066564, 0.052186175999999994, -0.001065024, -0.000266256, 0.0016641,
  0.13685508899999999, 0.036614024999999994, 0.14645609999999998, 0.007973720999999998, -0.0006509159999999999, -0.007973720999999998,
  0.0008537760000000002, 0.004235364000000001, 0.0040642560000000005, 0.0005097960000000001, 0.00021344400000000005, -0.0,
  0.052186175999999994, 0.0066564, 0.052186175999999994, -0.001065024, 0.000266256, -0.0016641,
  0.13685508899999999, 0.036614024999999994, 0.14645609999999998, 0.007973720999999998, 0.0006509159999999999, 0.007973720999999998,
  0.0010716480000000001, 0.0004158720000000001, 0.0009031680000000001, 0.000139392, 6.48e-05, -0.00011520000000000001,
  0.006757296, 0.001042899, 0.006283251, 7.757099999999999e-05, 3.4476e-05, -0.000551616,
  0.0155682, 0.0031752, 0.0165888, 0.0005832000000000001, 0.00040500000000000003, 6.48e-05,
  0.0010716480000000001, 0.0004158720000000001, 0.0009031680000000001, 0.000139392, -6.48e-05, 0.00011520000000000001,
  0.006757296, 0.001042899, 0.006283251, 7.757099999999999e-05, -3.4476e-05, 0.000551616,
  0.0155682, 0.0031752, 0.0165888, 0.0005832000000000001, -0.00040500000000000003, -6.48e-05,
  0.027815184000000003, 0.018090000000000002, 0.031520016000000005, -0.002344464, -0.00011577600000000001, 0.00026049600000000003,
  0.41948409600000003, 0.35964, 0.45113241600000004, 0.18643737600000002, 0.002301696, -0.009206784,
  0.10864065000000003, 0.11966340000000003, 0.09611625000000003, -0.006656250000000002, -0.0015336000000000004, -0.0006816000000000002
};

/* 1 when the 3 values at v are all exactly zero (NULL: zeros). */
static int gidsym_zero3(const casadi_real* v) {
  return !v || (v[0] == 0 && v[1] == 0 && v[2] == 0);
}

/* 1 when one of the 3 values at v is NaN. */
static int gidsym_nan3(const casadi_real* v) {
  return v && (v[0] != v[0] || v[1] != v[1] || v[2] != v[2]);
}

void full_body_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
}

int full_body_batch(casadi_int gidsym_t0, casadi_int gidsym_t1, const casadi_real* const* gidsym_in,
    casadi_real* const* gidsym_out, casadi_int* gidsym_iw, casadi_real* gidsym_w) {
  const casadi_real* gidsym_arg[15];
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
  gidsym_arg[12] = 0;
  gidsym_arg[13] = 0;
  gidsym_arg[14] = 0;
  gidsym_res[0] = 0;
  gidsym_res[1] = 0;
  for (gidsym_t = gidsym_t0; gidsym_t < gidsym_t1; ++gidsym_t) {
    gidsym_arg[0] = gidsym_in[0] ? gidsym_in[0] + gidsym_t * 45 : 0; /* p */
    gidsym_arg[1] = gidsym_in[1] ? gidsym_in[1] + gidsym_t * 45 : 0; /* pddot */
    gidsym_arg[2] = gidsym_in[2] ? gidsym_in[2] + gidsym_t * 60 : 0; /* q */
    gidsym_arg[3] = gidsym_in[3] ? gidsym_in[3] + gidsym_t * 60 : 0; /* qdot */
    gidsym_arg[4] = gidsym_in[4] ? gidsym_in[4] + gidsym_t * 60 : 0; /* qddot */
    gidsym_arg[9] = gidsym_in[9] ? gidsym_in[9] + gidsym_t * 3 : 0; /* cop_plate_r */
    gidsym_arg[10] = gidsym_in[10] ? gidsym_in[10] + gidsym_t * 3 : 0; /* grf_plate_r */
    gidsym_arg[11] = gidsym_in[11] ? gidsym_in[11] + gidsym_t * 3 : 0; /* grm_plate_r */
    gidsym_arg[12] = gidsym_in[12] ? gidsym_in[12] + gidsym_t * 3 : 0; /* cop_plate_l */
    gidsym_arg[13] = gidsym_in[13] ? gidsym_in[13] + gidsym_t * 3 : 0; /* grf_plate_l */
    gidsym_arg[14] = gidsym_in[14] ? gidsym_in[14] + gidsym_t * 3 : 0; /* grm_plate_l */
    /* load plate_r without force and moment, cop NaN (swing phase): applied at P of r_foot */
    if (gidsym_nan3(gidsym_arg[9]) && gidsym_zero3(gidsym_arg[10]) && gidsym_zero3(gidsym_arg[11]))
      gidsym_arg[9] = gidsym_arg[0] ? gidsym_arg[0] + 0 : 0;
    /* load plate_l without force and moment, cop NaN (swing phase): applied at P of l_foot */
    if (gidsym_nan3(gidsym_arg[12]) && gidsym_zero3(gidsym_arg[13]) && gidsym_zero3(gidsym_arg[14]))
      gidsym_arg[12] = gidsym_arg[0] ? gidsym_arg[0] + 9 : 0;
    gidsym_res[0] = gidsym_out[0] ? gidsym_out[0] + gidsym_t * 45 : 0; /* F */
    gidsym_res[1] = gidsym_out[1] ? gidsym_out[1] + gidsym_t * 45 : 0; /* M */
    if (full_body(gidsym_arg, gidsym_res, gidsym_iw, gidsym_w, 0)) return 1;
  }
  return 0;
}

void full_body_scs_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
}

int full_body_scs_batch(casadi_int gidsym_t0, casadi_int gidsym_t1, const casadi_real* const* gidsym_in,
    casadi_real* const* gidsym_out, casadi_int* gidsym_iw, casadi_real* gidsym_w) {
  const casadi_real* gidsym_arg[15];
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
  gidsym_arg[12] = 0;
  gidsym_arg[13] = 0;
  gidsym_arg[14] = 0;
  gidsym_res[0] = 0;
  gidsym_res[1] = 0;
  gidsym_res[2] = 0;
  gidsym_res[3] = 0;
  for (gidsym_t = gidsym_t0; gidsym_t < gidsym_t1; ++gidsym_t) {
    gidsym_arg[0] = gidsym_in[0] ? gidsym_in[0] + gidsym_t * 45 : 0; /* p */
    gidsym_arg[1] = gidsym_in[1] ? gidsym_in[1] + gidsym_t * 45 : 0; /* pddot */
    gidsym_arg[2] = gidsym_in[2] ? gidsym_in[2] + gidsym_t * 60 : 0; /* q */
    gidsym_arg[3] = gidsym_in[3] ? gidsym_in[3] + gidsym_t * 60 : 0; /* qdot */
    gidsym_arg[4] = gidsym_in[4] ? gidsym_in[4] + gidsym_t * 60 : 0; /* qddot */
    gidsym_arg[9] = gidsym_in[9] ? gidsym_in[9] + gidsym_t * 3 : 0; /* cop_plate_r */
    gidsym_arg[10] = gidsym_in[10] ? gidsym_in[10] + gidsym_t * 3 : 0; /* grf_plate_r */
    gidsym_arg[11] = gidsym_in[11] ? gidsym_in[11] + gidsym_t * 3 : 0; /* grm_plate_r */
    gidsym_arg[12] = gidsym_in[12] ? gidsym_in[12] + gidsym_t * 3 : 0; /* cop_plate_l */
    gidsym_arg[13] = gidsym_in[13] ? gidsym_in[13] + gidsym_t * 3 : 0; /* grf_plate_l */
    gidsym_arg[14] = gidsym_in[14] ? gidsym_in[14] + gidsym_t * 3 : 0; /* grm_plate_l */
    /* load plate_r without force and moment, cop NaN (swing phase): applied at P of r_foot */
    if (gidsym_nan3(gidsym_arg[9]) && gidsym_zero3(gidsym_arg[10]) && gidsym_zero3(gidsym_arg[11]))
      gidsym_arg[9] = gidsym_arg[0] ? gidsym_arg[0] + 0 : 0;
    /* load plate_l without force and moment, cop NaN (swing phase): applied at P of l_foot */
    if (gidsym_nan3(gidsym_arg[12]) && gidsym_zero3(gidsym_arg[13]) && gidsym_zero3(gidsym_arg[14]))
      gidsym_arg[12] = gidsym_arg[0] ? gidsym_arg[0] + 9 : 0;
    gidsym_res[0] = gidsym_out[0] ? gidsym_out[0] + gidsym_t * 45 : 0; /* F */
    gidsym_res[1] = gidsym_out[1] ? gidsym_out[1] + gidsym_t * 45 : 0; /* M */
    gidsym_res[2] = gidsym_out[2] ? gidsym_out[2] + gidsym_t * 45 : 0; /* F_scs */
    gidsym_res[3] = gidsym_out[3] ? gidsym_out[3] + gidsym_t * 45 : 0; /* M_scs */
    if (full_body_scs(gidsym_arg, gidsym_res, gidsym_iw, gidsym_w, 0)) return 1;
  }
  return 0;
}

