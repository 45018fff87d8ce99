/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/check.c.j2
 * for chain 'lower_limb' (canonical chain sha256 cd905ee0aa86b9974bc7e711643ea75be9d7a86171dd22e1c6481ddf189fb795), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
/* Self-test of this folder (make check): on 4 deterministic frames (example_input.csv's,
 * quaternions normalised, their rates made consistent with |q| = 1) and the BSPs below,
 *   lower_limb_jacobian_bsp: every column against central finite differences of lower_limb_batch,
 *   lower_limb_jacobian_kinematics: every column against central finite differences of lower_limb_batch,
 *   lower_limb_jacobian_loads: every column against central finite differences of lower_limb_batch,
 *   lower_limb_regressor: Y pi + W_loads against the wrench of lower_limb_batch (pi from the BSPs),
 * printing one line per check; exit status 0 when all pass, 1 otherwise. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lower_limb.h"
#include "lower_limb_derivatives.h"

#define GIDSYM_T 4
#define GIDSYM_ROWS 18
/* central differences: step cbrt(DBL_EPSILON) * max(1, |x|); a column passes when
 * max |J - difference| <= GIDSYM_FD_TOL * max(1, max |J|, max |W|) */
#define GIDSYM_FD_STEP 6.0554544523933395e-06
#define GIDSYM_FD_TOL 1e-8
/* W = Y pi + W_loads holds to rounding for unit quaternions with consistent rates */
#define GIDSYM_PI_TOL 1e-12

static const double gidsym_x_p[36] = {
  -0.788500437, -0.541831711, -0.963124408, 0.690331735, -0.0114404843, 0.542538967,
  -0.81806961, -0.795450006, 0.914151232, -0.285910252, 0.543453852, -0.206433237,
  0.172967039, -0.331250007, -0.756613475, 0.529381556, -0.552392598, -0.217710107,
  0.962343978, 0.626121289, -0.303532201, -0.796682002, 0.228739112, -0.556797421,
  0.520866459, -0.247621125, 0.987583634, 0.583810418, -0.774850136, -0.0829929918,
  0.807998043, 0.265332588, -0.326168121, 0.181438438, 0.983508666, 0.933091215
};
static const double gidsym_x_pddot[36] = {
  -9.97408284, 2.95913802, -4.53121129, 6.84809688, -0.793944993, 6.32482114,
  0.679677354, -2.9902692, -9.64548237, 0.655434678, -1.77859095, -4.35458481,
  1.95784701, 6.99972278, 1.19955928, -5.68689896, -0.580971879, 0.569129,
  -8.77462144, -0.402031092, -1.35208617, -2.29377475, 0.220063029, -4.2920491,
  6.11678193, -8.94476143, 4.63562028, -0.309567576, 1.62170688, -8.32680675,
  -1.15505061, -0.519905692, 1.85917726, -1.27014884, 4.65193749, 1.45805322
};
static const double gidsym_x_q[48] = {
  0.228045941, 0.708926156, 0.556382991, 0.368587468, -0.274448113, -0.56133714,
  0.776975822, 0.0767295267, 0.110576288, -0.254893753, 0.842757601, 0.461044125,
  0.0155741859, -0.250678497, 0.899174163, -0.358334424, -0.227555234, 0.878158308,
  0.297782966, 0.297290946, 0.379874117, 0.346153488, -0.0460338872, 0.856594594,
  -0.317608866, 0.76576858, -0.354246542, -0.432703683, -0.668977258, -0.66865109,
  -0.250163103, 0.206866067, -0.674294995, -0.69080063, -0.0110545354, 0.260765309,
  -0.0221530194, -0.816718821, -0.432231059, 0.381648952, -0.657461428, -0.161089097,
  -0.565911963, -0.470678684, 0.145374807, -0.26393277, 0.936502094, 0.179358542
};
static const double gidsym_x_qdot[48] = {
  1.65917523, -0.452049696, -0.136643131, 0.0491812482, -1.03535461, 0.71052814,
  0.0383014499, 1.10694562, -0.481579552, -0.908307303, -0.296928897, 0.156098956,
  -1.00023514, 0.818091544, 0.491654421, 0.617934342, -0.875451446, -0.167169585,
  0.323579102, -0.500413973, -0.808720436, -0.492154242, 1.2867792, 0.626677219,
  -1.11082658, 0.201005604, -0.384545376, 1.48590373, -0.232097024, 0.0550732901,
  -0.42388071, -1.08515685, 0.327916533, -0.265173159, -0.619129997, 0.119212552,
  -1.21389393, 0.0280327741, -0.505839407, -0.583352902, -1.08542425, 0.641500755,
  -0.101745265, 1.41893968, -0.67653393, -0.8070681, -0.131545375, 0.0475683476
};
static const double gidsym_x_qddot[48] = {
  3.63174708, 0.643938418, -12.2780662, 6.96794094, -1.81243121, 11.2224027,
  4.28752225, -4.33696187, -9.39178689, -4.69798195, -1.67949563, 0.188606045,
  -8.71314511, 3.45266316, 0.604145396, 5.12184786, 0.760798099, -1.42253876,
  -5.60104427, 6.52813325, -4.43908163, -2.23092082, -3.68851787, -0.765861899,
  8.10324463, 7.33203018, 7.12716378, 9.58237012, -9.36384306, 8.00465539,
  2.23160735, -8.5453987, 2.76777102, -4.13109693, -2.08886178, -6.08187211,
  -6.68699198, 1.1501543, 1.7047336, -1.42131663, -3.33162452, 1.39746112,
  4.51303711, 6.4263121, 5.88789325, -8.13097684, -5.16844618, 3.95662266
};
static const double gidsym_x_gravity[3] = {
  0.0, 0.0, -9.81
};
static const double gidsym_x_mass[3] = {
  0.9, 3.6, 9.225
};
static const double gidsym_x_com[9] = {
  0.07028000000000001, -0.02786, 0.00476, -0.020640000000000002, -0.17629999999999998, 0.00301,
  -0.01722, -0.18017999999999998, 0.013859999999999999
};
static const double gidsym_x_inertia[18] = {
  0.0008537760000000002, 0.004235364000000001, 0.0040642560000000005, 0.0005097960000000001, -0.00021344400000000005, 0.0,
  0.052186175999999994, 0.0066564, 0.052186175999999994, -0.001065024, -0.000266256, 0.0016641,
  0.13685508899999999, 0.036614024999999994, 0.14645609999999998, 0.007973720999999998, -0.0006509159999999999, -0.007973720999999998
};
static const double gidsym_x_cop_ground[12] = {
  -0.266699099, 0.0627118245, -0.0826069598, -0.498569605, 0.184701167, -0.320645052,
  0.380819857, 0.338583714, -0.377264224, 0.0487371956, 0.127443795, -0.0897282018
};
static const double gidsym_x_grf_ground[12] = {
  47.8658673, 43.4500834, 727.936059, -2.73975534, 21.5127224, 601.340336,
  40.9405142, -69.3450854, 614.113746, -78.8327911, 39.8024488, 710.945853
};
static const double gidsym_x_grm_ground[12] = {
  2.06192591, -4.39637395, -2.88685758, 0.860817628, -3.87328653, 3.35441534,
  0.986422486, -0.768815817, 1.92036931, 1.83981721, -0.0117946385, -2.60238473
};

/* Working copies of the inputs (perturbed by the checks), by lower_limb's slot index; the
 * slots' sizes and whether they are per frame. */
static double* gidsym_in[lower_limb_N_IN];
static const casadi_int gidsym_size[lower_limb_N_IN] = {
  lower_limb_SIZE_IN_p,
  lower_limb_SIZE_IN_pddot,
  lower_limb_SIZE_IN_q,
  lower_limb_SIZE_IN_qdot,
  lower_limb_SIZE_IN_qddot,
  lower_limb_SIZE_IN_gravity,
  lower_limb_SIZE_IN_mass,
  lower_limb_SIZE_IN_com,
  lower_limb_SIZE_IN_inertia,
  lower_limb_SIZE_IN_cop_ground,
  lower_limb_SIZE_IN_grf_ground,
  lower_limb_SIZE_IN_grm_ground
};
static const int gidsym_per_frame[lower_limb_N_IN] = {
  lower_limb_PER_FRAME_IN_p,
  lower_limb_PER_FRAME_IN_pddot,
  lower_limb_PER_FRAME_IN_q,
  lower_limb_PER_FRAME_IN_qdot,
  lower_limb_PER_FRAME_IN_qddot,
  lower_limb_PER_FRAME_IN_gravity,
  lower_limb_PER_FRAME_IN_mass,
  lower_limb_PER_FRAME_IN_com,
  lower_limb_PER_FRAME_IN_inertia,
  lower_limb_PER_FRAME_IN_cop_ground,
  lower_limb_PER_FRAME_IN_grf_ground,
  lower_limb_PER_FRAME_IN_grm_ground
};

static double gidsym_max(double a, double b) { return a > b ? a : b; }

/* The wrench rows W (6n) of frame t: segment by segment, F x y z then M x y z. */
static int gidsym_wrench(casadi_int t, double* W, double* F, double* M, casadi_int* iw, double* w) {
  const double* in[lower_limb_N_IN];
  double* out[lower_limb_N_OUT];
  int i, a;
  for (i = 0; i < lower_limb_N_IN; ++i) in[i] = gidsym_in[i];
  out[lower_limb_OUT_F] = F;
  out[lower_limb_OUT_M] = M;
  if (lower_limb_batch(t, t + 1, in, out, iw, w)) return 1;
  for (i = 0; i < 3; ++i)
    for (a = 0; a < 3; ++a) {
      W[6 * i + a] = F[t * 9 + 3 * i + a];
      W[6 * i + 3 + a] = M[t * 9 + 3 * i + a];
    }
  return 0;
}

/* Frame t of an output (nrow x ncol, pattern colind/row) as a dense column-major block. */
static void gidsym_frame_dense(const double* out, casadi_int t, const casadi_int* colind, const casadi_int* row,
    casadi_int nrow, casadi_int ncol, double* d) {
  casadi_int c, k;
  (void)colind;
  (void)row;
  for (k = 0; k < nrow * ncol; ++k) d[k] = out[t * nrow * ncol + k];
  (void)c;
}

/* lower_limb_jacobian_bsp: column j is entry gidsym_lower_limb_jacobian_bsp_entry[j] of lower_limb's input gidsym_lower_limb_jacobian_bsp_slot[j]. */
static const int gidsym_lower_limb_jacobian_bsp_slot[30] = {
  lower_limb_IN_mass, lower_limb_IN_com, lower_limb_IN_com, lower_limb_IN_com,
  lower_limb_IN_inertia, lower_limb_IN_inertia, lower_limb_IN_inertia, lower_limb_IN_inertia,
  lower_limb_IN_inertia, lower_limb_IN_inertia, lower_limb_IN_mass, lower_limb_IN_com,
  lower_limb_IN_com, lower_limb_IN_com, lower_limb_IN_inertia, lower_limb_IN_inertia,
  lower_limb_IN_inertia, lower_limb_IN_inertia, lower_limb_IN_inertia, lower_limb_IN_inertia,
  lower_limb_IN_mass, lower_limb_IN_com, lower_limb_IN_com, lower_limb_IN_com,
  lower_limb_IN_inertia, lower_limb_IN_inertia, lower_limb_IN_inertia, lower_limb_IN_inertia,
  lower_limb_IN_inertia, lower_limb_IN_inertia
};
static const int gidsym_lower_limb_jacobian_bsp_entry[30] = {
  0, 0, 1, 2, 0, 1, 2, 3, 4, 5, 1, 3, 4, 5, 6, 7,
  8, 9, 10, 11, 2, 6, 7, 8, 12, 13, 14, 15, 16, 17
};
static const char* const gidsym_lower_limb_jacobian_bsp_columns[30] = {
  "foot.mass", "foot.com.x", "foot.com.y", "foot.com.z",
  "foot.inertia.xx", "foot.inertia.yy", "foot.inertia.zz", "foot.inertia.xy",
  "foot.inertia.xz", "foot.inertia.yz", "shank.mass", "shank.com.x",
  "shank.com.y", "shank.com.z", "shank.inertia.xx", "shank.inertia.yy",
  "shank.inertia.zz", "shank.inertia.xy", "shank.inertia.xz", "shank.inertia.yz",
  "thigh.mass", "thigh.com.x", "thigh.com.y", "thigh.com.z",
  "thigh.inertia.xx", "thigh.inertia.yy", "thigh.inertia.zz", "thigh.inertia.xy",
  "thigh.inertia.xz", "thigh.inertia.yz"
};

static int gidsym_check_lower_limb_jacobian_bsp(double* F, double* M, casadi_int* iw, double* w) {
  const double* in[lower_limb_jacobian_bsp_N_IN];
  double* out[1];
  double *J, *Jt, Wp[GIDSYM_ROWS], Wm[GIDSYM_ROWS], W[GIDSYM_ROWS];
  double err = 0, scale = 1;
  casadi_int t;
  int j, r, worst_j = 0, worst_r = 0, ok;
  J = (double*)malloc(sizeof(double) * (size_t)(GIDSYM_T * lower_limb_jacobian_bsp_SIZE_OUT_J));
  Jt = (double*)malloc(sizeof(double) * 540);
  if (!J || !Jt) {
    free(J);
    free(Jt);
    printf("%s: out of memory\n", "lower_limb_jacobian_bsp");
    return 1;
  }
  in[lower_limb_jacobian_bsp_IN_p] = gidsym_in[lower_limb_IN_p];
  in[lower_limb_jacobian_bsp_IN_pddot] = gidsym_in[lower_limb_IN_pddot];
  in[lower_limb_jacobian_bsp_IN_q] = gidsym_in[lower_limb_IN_q];
  in[lower_limb_jacobian_bsp_IN_qdot] = gidsym_in[lower_limb_IN_qdot];
  in[lower_limb_jacobian_bsp_IN_qddot] = gidsym_in[lower_limb_IN_qddot];
  in[lower_limb_jacobian_bsp_IN_gravity] = gidsym_in[lower_limb_IN_gravity];
  in[lower_limb_jacobian_bsp_IN_mass] = gidsym_in[lower_limb_IN_mass];
  in[lower_limb_jacobian_bsp_IN_com] = gidsym_in[lower_limb_IN_com];
  in[lower_limb_jacobian_bsp_IN_inertia] = gidsym_in[lower_limb_IN_inertia];
  in[lower_limb_jacobian_bsp_IN_cop_ground] = gidsym_in[lower_limb_IN_cop_ground];
  in[lower_limb_jacobian_bsp_IN_grf_ground] = gidsym_in[lower_limb_IN_grf_ground];
  in[lower_limb_jacobian_bsp_IN_grm_ground] = gidsym_in[lower_limb_IN_grm_ground];
  out[lower_limb_jacobian_bsp_OUT_J] = J;
  if (lower_limb_jacobian_bsp_batch(0, GIDSYM_T, in, out, iw, w)) {
    printf("lower_limb_jacobian_bsp: the batch driver failed\n");
    free(J);
    free(Jt);
    return 1;
  }
  for (t = 0; t < GIDSYM_T; ++t) {
    gidsym_frame_dense(J, t, lower_limb_jacobian_bsp_J_colind, lower_limb_jacobian_bsp_J_row, GIDSYM_ROWS, 30, Jt);
    if (gidsym_wrench(t, W, F, M, iw, w)) return 1;
    for (r = 0; r < GIDSYM_ROWS; ++r) scale = gidsym_max(scale, fabs(W[r]));
    for (j = 0; j < 30; ++j) {
      int s = gidsym_lower_limb_jacobian_bsp_slot[j];
      double* x = gidsym_in[s] + (gidsym_per_frame[s] ? t * gidsym_size[s] : 0) + gidsym_lower_limb_jacobian_bsp_entry[j];
      double x0 = *x, h = GIDSYM_FD_STEP * gidsym_max(1.0, fabs(x0));
      *x = x0 + h;
      if (gidsym_wrench(t, Wp, F, M, iw, w)) return 1;
      *x = x0 - h;
      if (gidsym_wrench(t, Wm, F, M, iw, w)) return 1;
      *x = x0;
      for (r = 0; r < GIDSYM_ROWS; ++r) {
        double fd = (Wp[r] - Wm[r]) / (2 * h), e = fabs(fd - Jt[j * GIDSYM_ROWS + r]);
        scale = gidsym_max(scale, fabs(Jt[j * GIDSYM_ROWS + r]));
        if (!(e <= err)) {
          err = e;
          worst_j = j;
          worst_r = r;
        }
      }
    }
  }
  ok = err <= GIDSYM_FD_TOL * scale;
  printf("%s: max |J - central difference| = %.3g at row %d, column %s (tolerance %.3g): %s\n", "lower_limb_jacobian_bsp", err,
         worst_r, gidsym_lower_limb_jacobian_bsp_columns[worst_j], GIDSYM_FD_TOL * scale, ok ? "ok" : "FAILED");
  free(J);
  free(Jt);
  return !ok;
}

/* lower_limb_jacobian_kinematics: column j is entry gidsym_lower_limb_jacobian_kinematics_entry[j] of lower_limb's input gidsym_lower_limb_jacobian_kinematics_slot[j]. */
static const int gidsym_lower_limb_jacobian_kinematics_slot[54] = {
  lower_limb_IN_p, lower_limb_IN_p, lower_limb_IN_p, lower_limb_IN_pddot,
  lower_limb_IN_pddot, lower_limb_IN_pddot, lower_limb_IN_q, lower_limb_IN_q,
  lower_limb_IN_q, lower_limb_IN_q, lower_limb_IN_qdot, lower_limb_IN_qdot,
  lower_limb_IN_qdot, lower_limb_IN_qdot, lower_limb_IN_qddot, lower_limb_IN_qddot,
  lower_limb_IN_qddot, lower_limb_IN_qddot, lower_limb_IN_p, lower_limb_IN_p,
  lower_limb_IN_p, lower_limb_IN_pddot, lower_limb_IN_pddot, lower_limb_IN_pddot,
  lower_limb_IN_q, lower_limb_IN_q, lower_limb_IN_q, lower_limb_IN_q,
  lower_limb_IN_qdot, lower_limb_IN_qdot, lower_limb_IN_qdot, lower_limb_IN_qdot,
  lower_limb_IN_qddot, lower_limb_IN_qddot, lower_limb_IN_qddot, lower_limb_IN_qddot,
  lower_limb_IN_p, lower_limb_IN_p, lower_limb_IN_p, lower_limb_IN_pddot,
  lower_limb_IN_pddot, lower_limb_IN_pddot, lower_limb_IN_q, lower_limb_IN_q,
  lower_limb_IN_q, lower_limb_IN_q, lower_limb_IN_qdot, lower_limb_IN_qdot,
  lower_limb_IN_qdot, lower_limb_IN_qdot, lower_limb_IN_qddot, lower_limb_IN_qddot,
  lower_limb_IN_qddot, lower_limb_IN_qddot
};
static const int gidsym_lower_limb_jacobian_kinematics_entry[54] = {
  0, 1, 2, 0, 1, 2, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1,
  2, 3, 3, 4, 5, 3, 4, 5, 4, 5, 6, 7, 4, 5, 6, 7,
  4, 5, 6, 7, 6, 7, 8, 6, 7, 8, 8, 9, 10, 11, 8, 9,
  10, 11, 8, 9, 10, 11
};
static const char* const gidsym_lower_limb_jacobian_kinematics_columns[54] = {
  "foot.p.x", "foot.p.y", "foot.p.z", "foot.pddot.x",
  "foot.pddot.y", "foot.pddot.z", "foot.q.s", "foot.q.x",
  "foot.q.y", "foot.q.z", "foot.qdot.s", "foot.qdot.x",
  "foot.qdot.y", "foot.qdot.z", "foot.qddot.s", "foot.qddot.x",
  "foot.qddot.y", "foot.qddot.z", "shank.p.x", "shank.p.y",
  "shank.p.z", "shank.pddot.x", "shank.pddot.y", "shank.pddot.z",
  "shank.q.s", "shank.q.x", "shank.q.y", "shank.q.z",
  "shank.qdot.s", "shank.qdot.x", "shank.qdot.y", "shank.qdot.z",
  "shank.qddot.s", "shank.qddot.x", "shank.qddot.y", "shank.qddot.z",
  "thigh.p.x", "thigh.p.y", "thigh.p.z", "thigh.pddot.x",
  "thigh.pddot.y", "thigh.pddot.z", "thigh.q.s", "thigh.q.x",
  "thigh.q.y", "thigh.q.z", "thigh.qdot.s", "thigh.qdot.x",
  "thigh.qdot.y", "thigh.qdot.z", "thigh.qddot.s", "thigh.qddot.x",
  "thigh.qddot.y", "thigh.qddot.z"
};

static int gidsym_check_lower_limb_jacobian_kinematics(double* F, double* M, casadi_int* iw, double* w) {
  const double* in[lower_limb_jacobian_kinematics_N_IN];
  double* out[1];
  double *J, *Jt, Wp[GIDSYM_ROWS], Wm[GIDSYM_ROWS], W[GIDSYM_ROWS];
  double err = 0, scale = 1;
  casadi_int t;
  int j, r, worst_j = 0, worst_r = 0, ok;
  J = (double*)malloc(sizeof(double) * (size_t)(GIDSYM_T * lower_limb_jacobian_kinematics_SIZE_OUT_J));
  Jt = (double*)malloc(sizeof(double) * 972);
  if (!J || !Jt) {
    free(J);
    free(Jt);
    printf("%s: out of memory\n", "lower_limb_jacobian_kinematics");
    return 1;
  }
  in[lower_limb_jacobian_kinematics_IN_p] = gidsym_in[lower_limb_IN_p];
  in[lower_limb_jacobian_kinematics_IN_pddot] = gidsym_in[lower_limb_IN_pddot];
  in[lower_limb_jacobian_kinematics_IN_q] = gidsym_in[lower_limb_IN_q];
  in[lower_limb_jacobian_kinematics_IN_qdot] = gidsym_in[lower_limb_IN_qdot];
  in[lower_limb_jacobian_kinematics_IN_qddot] = gidsym_in[lower_limb_IN_qddot];
  in[lower_limb_jacobian_kinematics_IN_gravity] = gidsym_in[lower_limb_IN_gravity];
  in[lower_limb_jacobian_kinematics_IN_mass] = gidsym_in[lower_limb_IN_mass];
  in[lower_limb_jacobian_kinematics_IN_com] = gidsym_in[lower_limb_IN_com];
  in[lower_limb_jacobian_kinematics_IN_inertia] = gidsym_in[lower_limb_IN_inertia];
  in[lower_limb_jacobian_kinematics_IN_cop_ground] = gidsym_in[lower_limb_IN_cop_ground];
  in[lower_limb_jacobian_kinematics_IN_grf_ground] = gidsym_in[lower_limb_IN_grf_ground];
  in[lower_limb_jacobian_kinematics_IN_grm_ground] = gidsym_in[lower_limb_IN_grm_ground];
  out[lower_limb_jacobian_kinematics_OUT_J] = J;
  if (lower_limb_jacobian_kinematics_batch(0, GIDSYM_T, in, out, iw, w)) {
    printf("lower_limb_jacobian_kinematics: the batch driver failed\n");
    free(J);
    free(Jt);
    return 1;
  }
  for (t = 0; t < GIDSYM_T; ++t) {
    gidsym_frame_dense(J, t, lower_limb_jacobian_kinematics_J_colind, lower_limb_jacobian_kinematics_J_row, GIDSYM_ROWS, 54, Jt);
    if (gidsym_wrench(t, W, F, M, iw, w)) return 1;
    for (r = 0; r < GIDSYM_ROWS; ++r) scale = gidsym_max(scale, fabs(W[r]));
    for (j = 0; j < 54; ++j) {
      int s = gidsym_lower_limb_jacobian_kinematics_slot[j];
      double* x = gidsym_in[s] + (gidsym_per_frame[s] ? t * gidsym_size[s] : 0) + gidsym_lower_limb_jacobian_kinematics_entry[j];
      double x0 = *x, h = GIDSYM_FD_STEP * gidsym_max(1.0, fabs(x0));
      *x = x0 + h;
      if (gidsym_wrench(t, Wp, F, M, iw, w)) return 1;
      *x = x0 - h;
      if (gidsym_wrench(t, Wm, F, M, iw, w)) return 1;
      *x = x0;
      for (r = 0; r < GIDSYM_ROWS; ++r) {
        double fd = (Wp[r] - Wm[r]) / (2 * h), e = fabs(fd - Jt[j * GIDSYM_ROWS + r]);
        scale = gidsym_max(scale, fabs(Jt[j * GIDSYM_ROWS + r]));
        if (!(e <= err)) {
          err = e;
          worst_j = j;
          worst_r = r;
        }
      }
    }
  }
  ok = err <= GIDSYM_FD_TOL * scale;
  printf("%s: max |J - central difference| = %.3g at row %d, column %s (tolerance %.3g): %s\n", "lower_limb_jacobian_kinematics", err,
         worst_r, gidsym_lower_limb_jacobian_kinematics_columns[worst_j], GIDSYM_FD_TOL * scale, ok ? "ok" : "FAILED");
  free(J);
  free(Jt);
  return !ok;
}

/* lower_limb_jacobian_loads: column j is entry gidsym_lower_limb_jacobian_loads_entry[j] of lower_limb's input gidsym_lower_limb_jacobian_loads_slot[j]. */
static const int gidsym_lower_limb_jacobian_loads_slot[9] = {
  lower_limb_IN_cop_ground, lower_limb_IN_cop_ground, lower_limb_IN_cop_ground, lower_limb_IN_grf_ground,
  lower_limb_IN_grf_ground, lower_limb_IN_grf_ground, lower_limb_IN_grm_ground, lower_limb_IN_grm_ground,
  lower_limb_IN_grm_ground
};
static const int gidsym_lower_limb_jacobian_loads_entry[9] = {
  0, 1, 2, 0, 1, 2, 0, 1, 2
};
static const char* const gidsym_lower_limb_jacobian_loads_columns[9] = {
  "ground.cop.x", "ground.cop.y", "ground.cop.z", "ground.grf.x",
  "ground.grf.y", "ground.grf.z", "ground.grm.x", "ground.grm.y",
  "ground.grm.z"
};

static int gidsym_check_lower_limb_jacobian_loads(double* F, double* M, casadi_int* iw, double* w) {
  const double* in[lower_limb_jacobian_loads_N_IN];
  double* out[1];
  double *J, *Jt, Wp[GIDSYM_ROWS], Wm[GIDSYM_ROWS], W[GIDSYM_ROWS];
  double err = 0, scale = 1;
  casadi_int t;
  int j, r, worst_j = 0, worst_r = 0, ok;
  J = (double*)malloc(sizeof(double) * (size_t)(GIDSYM_T * lower_limb_jacobian_loads_SIZE_OUT_J));
  Jt = (double*)malloc(sizeof(double) * 162);
  if (!J || !Jt) {
    free(J);
    free(Jt);
    printf("%s: out of memory\n", "lower_limb_jacobian_loads");
    return 1;
  }
  in[lower_limb_jacobian_loads_IN_p] = gidsym_in[lower_limb_IN_p];
  in[lower_limb_jacobian_loads_IN_pddot] = gidsym_in[lower_limb_IN_pddot];
  in[lower_limb_jacobian_loads_IN_q] = gidsym_in[lower_limb_IN_q];
  in[lower_limb_jacobian_loads_IN_qdot] = gidsym_in[lower_limb_IN_qdot];
  in[lower_limb_jacobian_loads_IN_qddot] = gidsym_in[lower_limb_IN_qddot];
  in[lower_limb_jacobian_loads_IN_gravity] = gidsym_in[lower_limb_IN_gravity];
  in[lower_limb_jacobian_loads_IN_mass] = gidsym_in[lower_limb_IN_mass];
  in[lower_limb_jacobian_loads_IN_com] = gidsym_in[lower_limb_IN_com];
  in[lower_limb_jacobian_loads_IN_inertia] = gidsym_in[lower_limb_IN_inertia];
  in[lower_limb_jacobian_loads_IN_cop_ground] = gidsym_in[lower_limb_IN_cop_ground];
  in[lower_limb_jacobian_loads_IN_grf_ground] = gidsym_in[lower_limb_IN_grf_ground];
  in[lower_limb_jacobian_loads_IN_grm_ground] = gidsym_in[lower_limb_IN_grm_ground];
  out[lower_limb_jacobian_loads_OUT_J] = J;
  if (lower_limb_jacobian_loads_batch(0, GIDSYM_T, in, out, iw, w)) {
    printf("lower_limb_jacobian_loads: the batch driver failed\n");
    free(J);
    free(Jt);
    return 1;
  }
  for (t = 0; t < GIDSYM_T; ++t) {
    gidsym_frame_dense(J, t, lower_limb_jacobian_loads_J_colind, lower_limb_jacobian_loads_J_row, GIDSYM_ROWS, 9, Jt);
    if (gidsym_wrench(t, W, F, M, iw, w)) return 1;
    for (r = 0; r < GIDSYM_ROWS; ++r) scale = gidsym_max(scale, fabs(W[r]));
    for (j = 0; j < 9; ++j) {
      int s = gidsym_lower_limb_jacobian_loads_slot[j];
      double* x = gidsym_in[s] + (gidsym_per_frame[s] ? t * gidsym_size[s] : 0) + gidsym_lower_limb_jacobian_loads_entry[j];
      double x0 = *x, h = GIDSYM_FD_STEP * gidsym_max(1.0, fabs(x0));
      *x = x0 + h;
      if (gidsym_wrench(t, Wp, F, M, iw, w)) return 1;
      *x = x0 - h;
      if (gidsym_wrench(t, Wm, F, M, iw, w)) return 1;
      *x = x0;
      for (r = 0; r < GIDSYM_ROWS; ++r) {
        double fd = (Wp[r] - Wm[r]) / (2 * h), e = fabs(fd - Jt[j * GIDSYM_ROWS + r]);
        scale = gidsym_max(scale, fabs(Jt[j * GIDSYM_ROWS + r]));
        if (!(e <= err)) {
          err = e;
          worst_j = j;
          worst_r = r;
        }
      }
    }
  }
  ok = err <= GIDSYM_FD_TOL * scale;
  printf("%s: max |J - central difference| = %.3g at row %d, column %s (tolerance %.3g): %s\n", "lower_limb_jacobian_loads", err,
         worst_r, gidsym_lower_limb_jacobian_loads_columns[worst_j], GIDSYM_FD_TOL * scale, ok ? "ok" : "FAILED");
  free(J);
  free(Jt);
  return !ok;
}

/* pi of segment i from the BSPs: m, m c, I_P = I + m (|c|^2 E - c c^T) (xx yy zz xy xz yz). */
static void gidsym_pi(int i, double* pi) {
  const double m = gidsym_in[lower_limb_IN_mass][i];
  const double* c = gidsym_in[lower_limb_IN_com] + 3 * i;
  const double* I = gidsym_in[lower_limb_IN_inertia] + 6 * i;
  pi[0] = m;
  pi[1] = m * c[0];
  pi[2] = m * c[1];
  pi[3] = m * c[2];
  pi[4] = I[0] + m * (c[1] * c[1] + c[2] * c[2]);
  pi[5] = I[1] + m * (c[0] * c[0] + c[2] * c[2]);
  pi[6] = I[2] + m * (c[0] * c[0] + c[1] * c[1]);
  pi[7] = I[3] - m * c[0] * c[1];
  pi[8] = I[4] - m * c[0] * c[2];
  pi[9] = I[5] - m * c[1] * c[2];
}

static int gidsym_check_regressor(double* F, double* M, casadi_int* iw, double* w) {
  const double* in[lower_limb_regressor_N_IN];
  double* out[2];
  double *Y, *L, *Yt, Lt[GIDSYM_ROWS], W[GIDSYM_ROWS], pi[30];
  double err = 0, scale = 1;
  casadi_int t;
  int i, r, c, worst_r = 0, ok;
  Y = (double*)malloc(sizeof(double) * (size_t)(GIDSYM_T * lower_limb_regressor_SIZE_OUT_Y));
  L = (double*)malloc(sizeof(double) * (size_t)(GIDSYM_T * lower_limb_regressor_SIZE_OUT_W_loads));
  Yt = (double*)malloc(sizeof(double) * 540);
  if (!Y || !L || !Yt) {
    free(Y);
    free(L);
    free(Yt);
    printf("lower_limb_regressor: out of memory\n");
    return 1;
  }
  in[lower_limb_regressor_IN_p] = gidsym_in[lower_limb_IN_p];
  in[lower_limb_regressor_IN_pddot] = gidsym_in[lower_limb_IN_pddot];
  in[lower_limb_regressor_IN_q] = gidsym_in[lower_limb_IN_q];
  in[lower_limb_regressor_IN_qdot] = gidsym_in[lower_limb_IN_qdot];
  in[lower_limb_regressor_IN_qddot] = gidsym_in[lower_limb_IN_qddot];
  in[lower_limb_regressor_IN_gravity] = gidsym_in[lower_limb_IN_gravity];
  in[lower_limb_regressor_IN_cop_ground] = gidsym_in[lower_limb_IN_cop_ground];
  in[lower_limb_regressor_IN_grf_ground] = gidsym_in[lower_limb_IN_grf_ground];
  in[lower_limb_regressor_IN_grm_ground] = gidsym_in[lower_limb_IN_grm_ground];
  out[lower_limb_regressor_OUT_Y] = Y;
  out[lower_limb_regressor_OUT_W_loads] = L;
  for (i = 0; i < 3; ++i) gidsym_pi(i, pi + 10 * i);
  if (lower_limb_regressor_batch(0, GIDSYM_T, in, out, iw, w)) {
    printf("lower_limb_regressor: the batch driver failed\n");
    free(Y);
    free(L);
    free(Yt);
    return 1;
  }
  for (t = 0; t < GIDSYM_T; ++t) {
    gidsym_frame_dense(Y, t, lower_limb_regressor_Y_colind, lower_limb_regressor_Y_row, GIDSYM_ROWS, 30, Yt);
    gidsym_frame_dense(L, t, lower_limb_regressor_W_loads_colind, lower_limb_regressor_W_loads_row, GIDSYM_ROWS, 1, Lt);
    if (gidsym_wrench(t, W, F, M, iw, w)) return 1;
    for (r = 0; r < GIDSYM_ROWS; ++r) {
      double v = Lt[r], e;
      for (c = 0; c < 30; ++c) v += Yt[c * GIDSYM_ROWS + r] * pi[c];
      e = fabs(v - W[r]);
      scale = gidsym_max(scale, fabs(W[r]));
      if (!(e <= err)) {
        err = e;
        worst_r = r;
      }
    }
  }
  ok = err <= GIDSYM_PI_TOL * scale;
  printf("%s: max |Y pi + W_loads - W| = %.3g at row %d (tolerance %.3g): %s\n", "lower_limb_regressor", err,
         worst_r, GIDSYM_PI_TOL * scale, ok ? "ok" : "FAILED");
  free(Y);
  free(L);
  free(Yt);
  return !ok;
}

int main(void) {
  casadi_int sz_iw = 0, sz_w = 0, a, b;
  casadi_int* iw = 0;
  double *w = 0, *F = 0, *M = 0;
  int i, failures = 0;
  casadi_int t;
  lower_limb_batch_work(&a, &b);
  sz_iw = a;
  sz_w = b;
  lower_limb_scs_batch_work(&a, &b);
  sz_iw = a > sz_iw ? a : sz_iw;
  sz_w = b > sz_w ? b : sz_w;
  lower_limb_jacobian_bsp_batch_work(&a, &b);
  sz_iw = a > sz_iw ? a : sz_iw;
  sz_w = b > sz_w ? b : sz_w;
  lower_limb_jacobian_kinematics_batch_work(&a, &b);
  sz_iw = a > sz_iw ? a : sz_iw;
  sz_w = b > sz_w ? b : sz_w;
  lower_limb_jacobian_loads_batch_work(&a, &b);
  sz_iw = a > sz_iw ? a : sz_iw;
  sz_w = b > sz_w ? b : sz_w;
  lower_limb_regressor_batch_work(&a, &b);
  sz_iw = a > sz_iw ? a : sz_iw;
  sz_w = b > sz_w ? b : sz_w;
  iw = (casadi_int*)malloc(sizeof(casadi_int) * (size_t)(sz_iw > 0 ? sz_iw : 1));
  w = (double*)malloc(sizeof(double) * (size_t)(sz_w > 0 ? sz_w : 1));
  F = (double*)malloc(sizeof(double) * GIDSYM_T * 9);
  M = (double*)malloc(sizeof(double) * GIDSYM_T * 9);
  failures = !iw || !w || !F || !M;
  gidsym_in[lower_limb_IN_p] = (double*)malloc(sizeof gidsym_x_p);
  if (gidsym_in[lower_limb_IN_p])
    memcpy(gidsym_in[lower_limb_IN_p], gidsym_x_p, sizeof gidsym_x_p);
  else
    failures = 1;
  gidsym_in[lower_limb_IN_pddot] = (double*)malloc(sizeof gidsym_x_pddot);
  if (gidsym_in[lower_limb_IN_pddot])
    memcpy(gidsym_in[lower_limb_IN_pddot], gidsym_x_pddot, sizeof gidsym_x_pddot);
  else
    failures = 1;
  gidsym_in[lower_limb_IN_q] = (double*)malloc(sizeof gidsym_x_q);
  if (gidsym_in[lower_limb_IN_q])
    memcpy(gidsym_in[lower_limb_IN_q], gidsym_x_q, sizeof gidsym_x_q);
  else
    failures = 1;
  gidsym_in[lower_limb_IN_qdot] = (double*)malloc(sizeof gidsym_x_qdot);
  if (gidsym_in[lower_limb_IN_qdot])
    memcpy(gidsym_in[lower_limb_IN_qdot], gidsym_x_qdot, sizeof gidsym_x_qdot);
  else
    failures = 1;
  gidsym_in[lower_limb_IN_qddot] = (double*)malloc(sizeof gidsym_x_qddot);
  if (gidsym_in[lower_limb_IN_qddot])
    memcpy(gidsym_in[lower_limb_IN_qddot], gidsym_x_qddot, sizeof gidsym_x_qddot);
  else
    failures = 1;
  gidsym_in[lower_limb_IN_gravity] = (double*)malloc(sizeof gidsym_x_gravity);
  if (gidsym_in[lower_limb_IN_gravity])
    memcpy(gidsym_in[lower_limb_IN_gravity], gidsym_x_gravity, sizeof gidsym_x_gravity);
  else
    failures = 1;
  gidsym_in[lower_limb_IN_mass] = (double*)malloc(sizeof gidsym_x_mass);
  if (gidsym_in[lower_limb_IN_mass])
    memcpy(gidsym_in[lower_limb_IN_mass], gidsym_x_mass, sizeof gidsym_x_mass);
  else
    failures = 1;
  gidsym_in[lower_limb_IN_com] = (double*)malloc(sizeof gidsym_x_com);
  if (gidsym_in[lower_limb_IN_com])
    memcpy(gidsym_in[lower_limb_IN_com], gidsym_x_com, sizeof gidsym_x_com);
  else
    failures = 1;
  gidsym_in[lower_limb_IN_inertia] = (double*)malloc(sizeof gidsym_x_inertia);
  if (gidsym_in[lower_limb_IN_inertia])
    memcpy(gidsym_in[lower_limb_IN_inertia], gidsym_x_inertia, sizeof gidsym_x_inertia);
  else
    failures = 1;
  gidsym_in[lower_limb_IN_cop_ground] = (double*)malloc(sizeof gidsym_x_cop_ground);
  if (gidsym_in[lower_limb_IN_cop_ground])
    memcpy(gidsym_in[lower_limb_IN_cop_ground], gidsym_x_cop_ground, sizeof gidsym_x_cop_ground);
  else
    failures = 1;
  gidsym_in[lower_limb_IN_grf_ground] = (double*)malloc(sizeof gidsym_x_grf_ground);
  if (gidsym_in[lower_limb_IN_grf_ground])
    memcpy(gidsym_in[lower_limb_IN_grf_ground], gidsym_x_grf_ground, sizeof gidsym_x_grf_ground);
  else
    failures = 1;
  gidsym_in[lower_limb_IN_grm_ground] = (double*)malloc(sizeof gidsym_x_grm_ground);
  if (gidsym_in[lower_limb_IN_grm_ground])
    memcpy(gidsym_in[lower_limb_IN_grm_ground], gidsym_x_grm_ground, sizeof gidsym_x_grm_ground);
  else
    failures = 1;
  if (failures) {
    printf("check: out of memory\n");
    goto done;
  }
  /* Unit quaternions (the example's are rounded to 9 digits) and rates consistent with |q| = 1:
   * q.qdot = 0 and q.qddot + |qdot|^2 = 0, the first two derivatives of |q|^2 = 1. Off them (by
   * the rounding, ~1e-9) the paper form, whose terms hold on that manifold only, departs from
   * W = Y pi + W_loads by ~1e-12 |W| while the lean form does not. */
  for (t = 0; t < GIDSYM_T * 3; ++t) {
    double* q = gidsym_in[lower_limb_IN_q] + 4 * t;
    double* qd = gidsym_in[lower_limb_IN_qdot] + 4 * t;
    double* qdd = gidsym_in[lower_limb_IN_qddot] + 4 * t;
    double s = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), a, b;
    for (i = 0; i < 4; ++i) q[i] /= s;
    a = q[0] * qd[0] + q[1] * qd[1] + q[2] * qd[2] + q[3] * qd[3];
    for (i = 0; i < 4; ++i) qd[i] -= a * q[i];
    b = q[0] * qdd[0] + q[1] * qdd[1] + q[2] * qdd[2] + q[3] * qdd[3] + qd[0] * qd[0] + qd[1] * qd[1] + qd[2] * qd[2] +
        qd[3] * qd[3];
    for (i = 0; i < 4; ++i) qdd[i] -= b * q[i];
  }
  failures += gidsym_check_lower_limb_jacobian_bsp(F, M, iw, w);
  failures += gidsym_check_lower_limb_jacobian_kinematics(F, M, iw, w);
  failures += gidsym_check_lower_limb_jacobian_loads(F, M, iw, w);
  failures += gidsym_check_regressor(F, M, iw, w);
  printf("%s: %d check(s) failed\n", failures ? "FAILED" : "ok", failures);
done:
  free(iw);
  free(w);
  free(F);
  free(M);
  for (i = 0; i < lower_limb_N_IN; ++i) free(gidsym_in[i]);
  return failures ? 1 : 0;
}
