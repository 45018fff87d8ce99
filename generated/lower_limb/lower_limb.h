/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/header.h.j2
 * for chain 'lower_limb' (canonical chain sha256 cd905ee0aa86b9974bc7e711643ea75be9d7a86171dd22e1c6481ddf189fb795), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
#ifndef GIDSYM_LOWER_LIMB_H
#define GIDSYM_LOWER_LIMB_H

/* lower_limb: inverse dynamics of chain 'lower_limb' over batches of frames
 * The generic 3D inverse dynamic method (Dumas, Aissaoui & de Guise 2004) for chain
 * 'lower_limb', entry point 'quaternion': the wrench [F; M] exerted ON each segment AT its
 * proximal point P_i BY its proximal neighbour, in the ICS (and in the segment's SCS).
 * Loads (cop, grf, grm) are the measured action ON the segment BY the environment.
 *
 * Batch layout (frame outermost): a per-frame slot of S values holds T consecutive blocks of
 * S values, block t starting at element t*S; a constant slot holds one block of S values.
 * Within a block the values are column-major (rows x cols, CasADi's layout): a per-segment
 * slot "rows x n" is the C array [n][rows], segments in chain order, so a C-contiguous numpy
 * array of shape (T, n, rows) is exactly the slot's T blocks.
 *
 * Thread safety: nothing here writes static memory. Each thread passes its own work arrays
 * (sizes from <function>_batch_work) and its own output ranges; any frame range [t0, t1) may be
 * evaluated by any thread, so splitting frames over threads needs no other change.
 * NaN inputs of a frame give NaN only in that frame's outputs.
 *
 * Quaternions: the q inputs must be of unit norm (the model uses R(q) as given, not normalised).
 * The C functions do not check them: that is the caller's contract. gidsym's Python functions,
 * its MEX gateways and the standalone folder's example program refuse a frame with
 * | |q| - 1 | > 1e-06 (a NaN passes: a missing frame).
 *
 * The "canonical chain sha256" of the banners identifies the chain, not its file: it is the
 * SHA-256 of the chain's canonical text (gidsym's Chain.to_toml(), Chain.content_hash()), the
 * same for two files that differ only in comments, layout or number formatting.
 *
 * Unloaded frames: a force plate reports no centre of pressure (NaN) below its contact
 * threshold. In a frame where a load's grf and grm are all exactly 0 and its cop has a NaN,
 * the <function>_batch drivers apply that load at the proximal point P of the loaded segment
 * instead (the lever arm multiplies a zero force: the load contributes nothing), so a swing
 * phase gives finite wrenches, as gidsym.backends.batch.prepare does in Python. A NaN cop with a
 * non-zero grf or grm is missing data: NaN in that frame. The per-frame functions themselves
 * (CasADi's, below) do not apply this rule.
 */

/* ------------------------------------------------------------------------------------------
 * lower_limb: proximal wrenches F, M of the 3 segments of chain 'lower_limb' (entry 'quaternion', form 'lean')
 *
 *   in  slot          shape      size  layout     frame     unit      meaning
 *    0  p             3x3           9  per frame  ICS       m         proximal point P_i
 *    1  pddot         3x3           9  per frame  ICS       m/s^2     acceleration of P_i
 *    2  q             4x3          12  per frame  SCS->ICS  1         unit quaternion, scalar first
 *    3  qdot          4x3          12  per frame  -         1/s       first time derivative of q
 *    4  qddot         4x3          12  per frame  -         1/s^2     second time derivative of q
 *    5  gravity       3x1           3  constant   ICS       m/s^2     gravity
 *    6  mass          1x3           3  constant   -         kg        segment mass
 *    7  com           3x3           9  constant   SCS       m         centre of mass from P_i
 *    8  inertia       6x3          18  constant   SCS       kg*m^2    inertia at the CoM: xx yy zz xy xz yz
 *    9  cop_ground    3x1           3  per frame  ICS       m         point of application of load ground
 *   10  grf_ground    3x1           3  per frame  ICS       N         force ON the segment BY load ground
 *   11  grm_ground    3x1           3  per frame  ICS       N*m       moment of load ground about its cop
 *
 *   out slot          shape      size  layout     frame     unit      meaning
 *    0  F             3x3           9  per frame  ICS       N         force ON segment i AT P_i BY its proximal neighbour
 *    1  M             3x3           9  per frame  ICS       N*m       moment ON segment i AT P_i BY its proximal neighbour
 *   Operations per frame: 708.
 */
enum {
  lower_limb_N_IN = 12,
  lower_limb_N_OUT = 2,
  lower_limb_IN_p = 0,
  lower_limb_SIZE_IN_p = 9,
  lower_limb_PER_FRAME_IN_p = 1,
  lower_limb_IN_pddot = 1,
  lower_limb_SIZE_IN_pddot = 9,
  lower_limb_PER_FRAME_IN_pddot = 1,
  lower_limb_IN_q = 2,
  lower_limb_SIZE_IN_q = 12,
  lower_limb_PER_FRAME_IN_q = 1,
  lower_limb_IN_qdot = 3,
  lower_limb_SIZE_IN_qdot = 12,
  lower_limb_PER_FRAME_IN_qdot = 1,
  lower_limb_IN_qddot = 4,
  lower_limb_SIZE_IN_qddot = 12,
  lower_limb_PER_FRAME_IN_qddot = 1,
  lower_limb_IN_gravity = 5,
  lower_limb_SIZE_IN_gravity = 3,
  lower_limb_PER_FRAME_IN_gravity = 0,
  lower_limb_IN_mass = 6,
  lower_limb_SIZE_IN_mass = 3,
  lower_limb_PER_FRAME_IN_mass = 0,
  lower_limb_IN_com = 7,
  lower_limb_SIZE_IN_com = 9,
  lower_limb_PER_FRAME_IN_com = 0,
  lower_limb_IN_inertia = 8,
  lower_limb_SIZE_IN_inertia = 18,
  lower_limb_PER_FRAME_IN_inertia = 0,
  lower_limb_IN_cop_ground = 9,
  lower_limb_SIZE_IN_cop_ground = 3,
  lower_limb_PER_FRAME_IN_cop_ground = 1,
  lower_limb_IN_grf_ground = 10,
  lower_limb_SIZE_IN_grf_ground = 3,
  lower_limb_PER_FRAME_IN_grf_ground = 1,
  lower_limb_IN_grm_ground = 11,
  lower_limb_SIZE_IN_grm_ground = 3,
  lower_limb_PER_FRAME_IN_grm_ground = 1,
  lower_limb_OUT_F = 0,
  lower_limb_SIZE_OUT_F = 9,
  lower_limb_OUT_M = 1,
  lower_limb_SIZE_OUT_M = 9
};

/* ------------------------------------------------------------------------------------------
 * lower_limb_scs: proximal wrenches F, M, F_scs, M_scs of the 3 segments of chain 'lower_limb' (entry 'quaternion', form 'lean')
 *
 *   in  slot          shape      size  layout     frame     unit      meaning
 *    0  p             3x3           9  per frame  ICS       m         proximal point P_i
 *    1  pddot         3x3           9  per frame  ICS       m/s^2     acceleration of P_i
 *    2  q             4x3          12  per frame  SCS->ICS  1         unit quaternion, scalar first
 *    3  qdot          4x3          12  per frame  -         1/s       first time derivative of q
 *    4  qddot         4x3          12  per frame  -         1/s^2     second time derivative of q
 *    5  gravity       3x1           3  constant   ICS       m/s^2     gravity
 *    6  mass          1x3           3  constant   -         kg        segment mass
 *    7  com           3x3           9  constant   SCS       m         centre of mass from P_i
 *    8  inertia       6x3          18  constant   SCS       kg*m^2    inertia at the CoM: xx yy zz xy xz yz
 *    9  cop_ground    3x1           3  per frame  ICS       m         point of application of load ground
 *   10  grf_ground    3x1           3  per frame  ICS       N         force ON the segment BY load ground
 *   11  grm_ground    3x1           3  per frame  ICS       N*m       moment of load ground about its cop
 *
 *   out slot          shape      size  layout     frame     unit      meaning
 *    0  F             3x3           9  per frame  ICS       N         force ON segment i AT P_i BY its proximal neighbour
 *    1  M             3x3           9  per frame  ICS       N*m       moment ON segment i AT P_i BY its proximal neighbour
 *    2  F_scs         3x3           9  per frame  SCS       N         F in the segment's own SCS
 *    3  M_scs         3x3           9  per frame  SCS       N*m       M in the segment's own SCS
 *   Operations per frame: 798.
 */
enum {
  lower_limb_scs_N_IN = 12,
  lower_limb_scs_N_OUT = 4,
  lower_limb_scs_IN_p = 0,
  lower_limb_scs_SIZE_IN_p = 9,
  lower_limb_scs_PER_FRAME_IN_p = 1,
  lower_limb_scs_IN_pddot = 1,
  lower_limb_scs_SIZE_IN_pddot = 9,
  lower_limb_scs_PER_FRAME_IN_pddot = 1,
  lower_limb_scs_IN_q = 2,
  lower_limb_scs_SIZE_IN_q = 12,
  lower_limb_scs_PER_FRAME_IN_q = 1,
  lower_limb_scs_IN_qdot = 3,
  lower_limb_scs_SIZE_IN_qdot = 12,
  lower_limb_scs_PER_FRAME_IN_qdot = 1,
  lower_limb_scs_IN_qddot = 4,
  lower_limb_scs_SIZE_IN_qddot = 12,
  lower_limb_scs_PER_FRAME_IN_qddot = 1,
  lower_limb_scs_IN_gravity = 5,
  lower_limb_scs_SIZE_IN_gravity = 3,
  lower_limb_scs_PER_FRAME_IN_gravity = 0,
  lower_limb_scs_IN_mass = 6,
  lower_limb_scs_SIZE_IN_mass = 3,
  lower_limb_scs_PER_FRAME_IN_mass = 0,
  lower_limb_scs_IN_com = 7,
  lower_limb_scs_SIZE_IN_com = 9,
  lower_limb_scs_PER_FRAME_IN_com = 0,
  lower_limb_scs_IN_inertia = 8,
  lower_limb_scs_SIZE_IN_inertia = 18,
  lower_limb_scs_PER_FRAME_IN_inertia = 0,
  lower_limb_scs_IN_cop_ground = 9,
  lower_limb_scs_SIZE_IN_cop_ground = 3,
  lower_limb_scs_PER_FRAME_IN_cop_ground = 1,
  lower_limb_scs_IN_grf_ground = 10,
  lower_limb_scs_SIZE_IN_grf_ground = 3,
  lower_limb_scs_PER_FRAME_IN_grf_ground = 1,
  lower_limb_scs_IN_grm_ground = 11,
  lower_limb_scs_SIZE_IN_grm_ground = 3,
  lower_limb_scs_PER_FRAME_IN_grm_ground = 1,
  lower_limb_scs_OUT_F = 0,
  lower_limb_scs_SIZE_OUT_F = 9,
  lower_limb_scs_OUT_M = 1,
  lower_limb_scs_SIZE_OUT_M = 9,
  lower_limb_scs_OUT_F_scs = 2,
  lower_limb_scs_SIZE_OUT_F_scs = 9,
  lower_limb_scs_OUT_M_scs = 3,
  lower_limb_scs_SIZE_OUT_M_scs = 9
};

/* The chain: 3 segments in this order (every per-segment slot follows it). */
enum { lower_limb_N_SEGMENTS = 3 };
/*    0  foot         parent shank        loads ground */
/*    1  shank        parent thigh        loads - */
/*    2  thigh        parent (root)       loads - */

/* The chain file's body segment parameters (the values of the inputs mass, com, inertia:
 * kg, m in the SCS from P_i, kg*m^2 at the centre of mass in the SCS, xx yy zz xy xz yz);
 * NAN where the chain file declares a field "free" (a runtime input). */
extern const double lower_limb_default_mass[3];
extern const double lower_limb_default_com[9];
extern const double lower_limb_default_inertia[18];

/* ------------------------------------------------------------------------------------------
 * CasADi's declarations of the per-frame functions (one call evaluates one frame):
 *   int f(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
 * arg[i] points to input block i (NULL: zeros), res[j] to output block j (NULL: skipped). */
/* This file was automatically generated by CasADi.
 *  It consists of: 
 *   1) content generated by CasADi runtime: not copyrighted
 *   2) template code copied from CasADi source: permissively licensed (MIT-0)
 *   3) user code: owned by the user
 *
 */
#ifdef __cplusplus
extern "C" {
#endif

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

int lower_limb(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int lower_limb_checkout(void);
void lower_limb_release(int mem);
void lower_limb_incref(void);
void lower_limb_decref(void);
casadi_int lower_limb_n_in(void);
casadi_int lower_limb_n_out(void);
casadi_real lower_limb_default_in(casadi_int i);
const char* lower_limb_name_in(casadi_int i);
const char* lower_limb_name_out(casadi_int i);
const casadi_int* lower_limb_sparsity_in(casadi_int i);
const casadi_int* lower_limb_sparsity_out(casadi_int i);
int lower_limb_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int lower_limb_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define lower_limb_SZ_ARG 12
#define lower_limb_SZ_RES 2
#define lower_limb_SZ_IW 0
#define lower_limb_SZ_W 0
int lower_limb_scs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int lower_limb_scs_checkout(void);
void lower_limb_scs_release(int mem);
void lower_limb_scs_incref(void);
void lower_limb_scs_decref(void);
casadi_int lower_limb_scs_n_in(void);
casadi_int lower_limb_scs_n_out(void);
casadi_real lower_limb_scs_default_in(casadi_int i);
const char* lower_limb_scs_name_in(casadi_int i);
const char* lower_limb_scs_name_out(casadi_int i);
const casadi_int* lower_limb_scs_sparsity_in(casadi_int i);
const casadi_int* lower_limb_scs_sparsity_out(casadi_int i);
int lower_limb_scs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int lower_limb_scs_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define lower_limb_scs_SZ_ARG 12
#define lower_limb_scs_SZ_RES 4
#define lower_limb_scs_SZ_IW 0
#define lower_limb_scs_SZ_W 0
void lower_limb__casadi_version(int* major, int* minor, int* patch);
int lower_limb__casadi_int_size(void);
int lower_limb__casadi_real_size(void);
#ifdef __cplusplus
} /* extern "C" */
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Work arrays of lower_limb_batch: *sz_iw integers and *sz_w reals (either may be 0, then the
 * pointer may be NULL), owned by the caller, one set per concurrent call. */
void lower_limb_batch_work(casadi_int* sz_iw, casadi_int* sz_w);

/* Evaluate lower_limb on the frames t0 <= t < t1 of batch arrays that start at frame 0:
 * in[i] is input i in the batch layout (per-frame slots: T blocks; constants: one block; NULL:
 * zeros), out[j] output j (T blocks; NULL: not written). Returns 0 on success. */
int lower_limb_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
    casadi_real* const* out, casadi_int* iw, casadi_real* w);

/* Work arrays of lower_limb_scs_batch: *sz_iw integers and *sz_w reals (either may be 0, then the
 * pointer may be NULL), owned by the caller, one set per concurrent call. */
void lower_limb_scs_batch_work(casadi_int* sz_iw, casadi_int* sz_w);

/* Evaluate lower_limb_scs on the frames t0 <= t < t1 of batch arrays that start at frame 0:
 * in[i] is input i in the batch layout (per-frame slots: T blocks; constants: one block; NULL:
 * zeros), out[j] output j (T blocks; NULL: not written). Returns 0 on success. */
int lower_limb_scs_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
    casadi_real* const* out, casadi_int* iw, casadi_real* w);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* GIDSYM_LOWER_LIMB_H */
