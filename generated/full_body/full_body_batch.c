/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/batch.c.j2
 * for chain 'full_body' (canonical chain sha256 5e8953f349e9214b5143a5d75de983ae5e173f382d6826135af3d123b39771f8), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
/* Batch drivers: loop the per-frame functions over frames laid out frame outermost
 * (see full_body.h). Re-entrant: no static mutable memory. */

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
static int full_body_zero3(const casadi_real* v) {
  return !v || (v[0] == 0 && v[1] == 0 && v[2] == 0);
}

/* 1 when one of the 3 values at v is NaN. */
static int full_body_nan3(const casadi_real* v) {
  return v && (v[0] != v[0] || v[1] != v[1] || v[2] != v[2]);
}

void full_body_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
}

int full_body_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
    casadi_real* const* out, casadi_int* iw, casadi_real* w) {
  const casadi_real* arg[15];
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
  arg[12] = 0;
  arg[13] = 0;
  arg[14] = 0;
  res[0] = 0;
  res[1] = 0;
  for (t = t0; t < t1; ++t) {
    arg[0] = in[0] ? in[0] + t * 45 : 0; /* p */
    arg[1] = in[1] ? in[1] + t * 45 : 0; /* pddot */
    arg[2] = in[2] ? in[2] + t * 60 : 0; /* q */
    arg[3] = in[3] ? in[3] + t * 60 : 0; /* qdot */
    arg[4] = in[4] ? in[4] + t * 60 : 0; /* qddot */
    arg[9] = in[9] ? in[9] + t * 3 : 0; /* cop_plate_r */
    arg[10] = in[10] ? in[10] + t * 3 : 0; /* grf_plate_r */
    arg[11] = in[11] ? in[11] + t * 3 : 0; /* grm_plate_r */
    arg[12] = in[12] ? in[12] + t * 3 : 0; /* cop_plate_l */
    arg[13] = in[13] ? in[13] + t * 3 : 0; /* grf_plate_l */
    arg[14] = in[14] ? in[14] + t * 3 : 0; /* grm_plate_l */
    /* load plate_r without force and moment, cop NaN (swing phase): applied at P of r_foot */
    if (full_body_nan3(arg[9]) && full_body_zero3(arg[10]) && full_body_zero3(arg[11]))
      arg[9] = arg[0] ? arg[0] + 0 : 0;
    /* load plate_l without force and moment, cop NaN (swing phase): applied at P of l_foot */
    if (full_body_nan3(arg[12]) && full_body_zero3(arg[13]) && full_body_zero3(arg[14]))
      arg[12] = arg[0] ? arg[0] + 9 : 0;
    res[0] = out[0] ? out[0] + t * 45 : 0; /* F */
    res[1] = out[1] ? out[1] + t * 45 : 0; /* M */
    if (full_body(arg, res, iw, w, 0)) return 1;
  }
  return 0;
}

void full_body_scs_batch_work(casadi_int* sz_iw, casadi_int* sz_w) {
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
}

int full_body_scs_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
    casadi_real* const* out, casadi_int* iw, casadi_real* w) {
  const casadi_real* arg[15];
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
  arg[12] = 0;
  arg[13] = 0;
  arg[14] = 0;
  res[0] = 0;
  res[1] = 0;
  res[2] = 0;
  res[3] = 0;
  for (t = t0; t < t1; ++t) {
    arg[0] = in[0] ? in[0] + t * 45 : 0; /* p */
    arg[1] = in[1] ? in[1] + t * 45 : 0; /* pddot */
    arg[2] = in[2] ? in[2] + t * 60 : 0; /* q */
    arg[3] = in[3] ? in[3] + t * 60 : 0; /* qdot */
    arg[4] = in[4] ? in[4] + t * 60 : 0; /* qddot */
    arg[9] = in[9] ? in[9] + t * 3 : 0; /* cop_plate_r */
    arg[10] = in[10] ? in[10] + t * 3 : 0; /* grf_plate_r */
    arg[11] = in[11] ? in[11] + t * 3 : 0; /* grm_plate_r */
    arg[12] = in[12] ? in[12] + t * 3 : 0; /* cop_plate_l */
    arg[13] = in[13] ? in[13] + t * 3 : 0; /* grf_plate_l */
    arg[14] = in[14] ? in[14] + t * 3 : 0; /* grm_plate_l */
    /* load plate_r without force and moment, cop NaN (swing phase): applied at P of r_foot */
    if (full_body_nan3(arg[9]) && full_body_zero3(arg[10]) && full_body_zero3(arg[11]))
      arg[9] = arg[0] ? arg[0] + 0 : 0;
    /* load plate_l without force and moment, cop NaN (swing phase): applied at P of l_foot */
    if (full_body_nan3(arg[12]) && full_body_zero3(arg[13]) && full_body_zero3(arg[14]))
      arg[12] = arg[0] ? arg[0] + 9 : 0;
    res[0] = out[0] ? out[0] + t * 45 : 0; /* F */
    res[1] = out[1] ? out[1] + t * 45 : 0; /* M */
    res[2] = out[2] ? out[2] + t * 45 : 0; /* F_scs */
    res[3] = out[3] ? out[3] + t * 45 : 0; /* M_scs */
    if (full_body_scs(arg, res, iw, w, 0)) return 1;
  }
  return 0;
}

