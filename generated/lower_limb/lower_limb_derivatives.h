/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/header.h.j2
 * for chain 'lower_limb' (canonical chain sha256 cd905ee0aa86b9974bc7e711643ea75be9d7a86171dd22e1c6481ddf189fb795), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
#ifndef GIDSYM_LOWER_LIMB_DERIVATIVES_H
#define GIDSYM_LOWER_LIMB_DERIVATIVES_H

/* lower_limb_derivatives: exact derivatives of chain 'lower_limb' over batches of frames
 * Exact derivatives (CasADi automatic differentiation) of the proximal wrenches of chain 'lower_limb'
 * (entry 'quaternion', form 'lean'), one frame per call, in the batch layout of the model's header.
 * Rows of every matrix: segment by segment in chain order, force x y z then moment x y z of the
 * wrench ON segment i AT P_i BY its proximal neighbour, ICS: row 6i+a is F_i[a], 6i+3+a is M_i[a].
 * Output layout: dense (see each function). The pattern of every output is given below as
 * <function>_<output>_colind (cols + 1) and _row (nnz): CasADi's compressed-column sparsity.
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
 * lower_limb_jacobian_bsp: exact Jacobian of the proximal wrenches with respect to the bsp inputs (30 columns)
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
 *    0  J             18x30       540  per frame  ICS       mixed     dW/dx: rows and columns listed below
 *   Operations per frame: 1317.
 *
 *   J per frame: dense column-major 18 x 30 (540 values: entry (row, col) at col*18 + row); 252 structural nonzeros of 540.
 *   Rows: 0:foot.F.x 1:foot.F.y 2:foot.F.z 3:foot.M.x 4:foot.M.y 5:foot.M.z 6:shank.F.x
 *         7:shank.F.y 8:shank.F.z 9:shank.M.x 10:shank.M.y 11:shank.M.z 12:thigh.F.x
 *         13:thigh.F.y 14:thigh.F.z 15:thigh.M.x 16:thigh.M.y 17:thigh.M.z
 *   Columns: 0:foot.mass 1:foot.com.x 2:foot.com.y 3:foot.com.z 4:foot.inertia.xx
 *            5:foot.inertia.yy 6:foot.inertia.zz 7:foot.inertia.xy 8:foot.inertia.xz
 *            9:foot.inertia.yz 10:shank.mass 11:shank.com.x 12:shank.com.y 13:shank.com.z
 *            14:shank.inertia.xx 15:shank.inertia.yy 16:shank.inertia.zz 17:shank.inertia.xy
 *            18:shank.inertia.xz 19:shank.inertia.yz 20:thigh.mass 21:thigh.com.x 22:thigh.com.y
 *            23:thigh.com.z 24:thigh.inertia.xx 25:thigh.inertia.yy 26:thigh.inertia.zz
 *            27:thigh.inertia.xy 28:thigh.inertia.xz 29:thigh.inertia.yz
 *   inertia.xy etc.: the independent tensor elements (a change of I_xy moves I[0][1] and
 *   I[1][0]); q.s etc.: the quaternion as a free 4-vector, qdot and qddot likewise. A
 *   physical perturbation (dq, dqdot, dqddot) keeps |q| = 1, q.qdot = 0 and
 *   q.qddot + |qdot|^2 = 0: q.dq = 0, dq.qdot + q.dqdot = 0 and
 *   dq.qddot + q.dqddot + 2 qdot.dqdot = 0 (projecting dq alone is not enough: off those
 *   directions the lean and paper forms, equal on the manifold, differ).
 */
enum {
  lower_limb_jacobian_bsp_N_IN = 12,
  lower_limb_jacobian_bsp_N_OUT = 1,
  lower_limb_jacobian_bsp_IN_p = 0,
  lower_limb_jacobian_bsp_SIZE_IN_p = 9,
  lower_limb_jacobian_bsp_PER_FRAME_IN_p = 1,
  lower_limb_jacobian_bsp_IN_pddot = 1,
  lower_limb_jacobian_bsp_SIZE_IN_pddot = 9,
  lower_limb_jacobian_bsp_PER_FRAME_IN_pddot = 1,
  lower_limb_jacobian_bsp_IN_q = 2,
  lower_limb_jacobian_bsp_SIZE_IN_q = 12,
  lower_limb_jacobian_bsp_PER_FRAME_IN_q = 1,
  lower_limb_jacobian_bsp_IN_qdot = 3,
  lower_limb_jacobian_bsp_SIZE_IN_qdot = 12,
  lower_limb_jacobian_bsp_PER_FRAME_IN_qdot = 1,
  lower_limb_jacobian_bsp_IN_qddot = 4,
  lower_limb_jacobian_bsp_SIZE_IN_qddot = 12,
  lower_limb_jacobian_bsp_PER_FRAME_IN_qddot = 1,
  lower_limb_jacobian_bsp_IN_gravity = 5,
  lower_limb_jacobian_bsp_SIZE_IN_gravity = 3,
  lower_limb_jacobian_bsp_PER_FRAME_IN_gravity = 0,
  lower_limb_jacobian_bsp_IN_mass = 6,
  lower_limb_jacobian_bsp_SIZE_IN_mass = 3,
  lower_limb_jacobian_bsp_PER_FRAME_IN_mass = 0,
  lower_limb_jacobian_bsp_IN_com = 7,
  lower_limb_jacobian_bsp_SIZE_IN_com = 9,
  lower_limb_jacobian_bsp_PER_FRAME_IN_com = 0,
  lower_limb_jacobian_bsp_IN_inertia = 8,
  lower_limb_jacobian_bsp_SIZE_IN_inertia = 18,
  lower_limb_jacobian_bsp_PER_FRAME_IN_inertia = 0,
  lower_limb_jacobian_bsp_IN_cop_ground = 9,
  lower_limb_jacobian_bsp_SIZE_IN_cop_ground = 3,
  lower_limb_jacobian_bsp_PER_FRAME_IN_cop_ground = 1,
  lower_limb_jacobian_bsp_IN_grf_ground = 10,
  lower_limb_jacobian_bsp_SIZE_IN_grf_ground = 3,
  lower_limb_jacobian_bsp_PER_FRAME_IN_grf_ground = 1,
  lower_limb_jacobian_bsp_IN_grm_ground = 11,
  lower_limb_jacobian_bsp_SIZE_IN_grm_ground = 3,
  lower_limb_jacobian_bsp_PER_FRAME_IN_grm_ground = 1,
  lower_limb_jacobian_bsp_OUT_J = 0,
  lower_limb_jacobian_bsp_SIZE_OUT_J = 540
};

/* ------------------------------------------------------------------------------------------
 * lower_limb_jacobian_kinematics: exact Jacobian of the proximal wrenches with respect to the kinematics inputs (54 columns)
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
 *    0  J             18x54       972  per frame  ICS       mixed     dW/dx: rows and columns listed below
 *   Operations per frame: 5061.
 *
 *   J per frame: dense column-major 18 x 54 (972 values: entry (row, col) at col*18 + row); 522 structural nonzeros of 972.
 *   Rows: 0:foot.F.x 1:foot.F.y 2:foot.F.z 3:foot.M.x 4:foot.M.y 5:foot.M.z 6:shank.F.x
 *         7:shank.F.y 8:shank.F.z 9:shank.M.x 10:shank.M.y 11:shank.M.z 12:thigh.F.x
 *         13:thigh.F.y 14:thigh.F.z 15:thigh.M.x 16:thigh.M.y 17:thigh.M.z
 *   Columns: 0:foot.p.x 1:foot.p.y 2:foot.p.z 3:foot.pddot.x 4:foot.pddot.y 5:foot.pddot.z
 *            6:foot.q.s 7:foot.q.x 8:foot.q.y 9:foot.q.z 10:foot.qdot.s 11:foot.qdot.x
 *            12:foot.qdot.y 13:foot.qdot.z 14:foot.qddot.s 15:foot.qddot.x 16:foot.qddot.y
 *            17:foot.qddot.z 18:shank.p.x 19:shank.p.y 20:shank.p.z 21:shank.pddot.x
 *            22:shank.pddot.y 23:shank.pddot.z 24:shank.q.s 25:shank.q.x 26:shank.q.y
 *            27:shank.q.z 28:shank.qdot.s 29:shank.qdot.x 30:shank.qdot.y 31:shank.qdot.z
 *            32:shank.qddot.s 33:shank.qddot.x 34:shank.qddot.y 35:shank.qddot.z 36:thigh.p.x
 *            37:thigh.p.y 38:thigh.p.z 39:thigh.pddot.x 40:thigh.pddot.y 41:thigh.pddot.z
 *            42:thigh.q.s 43:thigh.q.x 44:thigh.q.y 45:thigh.q.z 46:thigh.qdot.s 47:thigh.qdot.x
 *            48:thigh.qdot.y 49:thigh.qdot.z 50:thigh.qddot.s 51:thigh.qddot.x 52:thigh.qddot.y
 *            53:thigh.qddot.z
 *   inertia.xy etc.: the independent tensor elements (a change of I_xy moves I[0][1] and
 *   I[1][0]); q.s etc.: the quaternion as a free 4-vector, qdot and qddot likewise. A
 *   physical perturbation (dq, dqdot, dqddot) keeps |q| = 1, q.qdot = 0 and
 *   q.qddot + |qdot|^2 = 0: q.dq = 0, dq.qdot + q.dqdot = 0 and
 *   dq.qddot + q.dqddot + 2 qdot.dqdot = 0 (projecting dq alone is not enough: off those
 *   directions the lean and paper forms, equal on the manifold, differ).
 */
enum {
  lower_limb_jacobian_kinematics_N_IN = 12,
  lower_limb_jacobian_kinematics_N_OUT = 1,
  lower_limb_jacobian_kinematics_IN_p = 0,
  lower_limb_jacobian_kinematics_SIZE_IN_p = 9,
  lower_limb_jacobian_kinematics_PER_FRAME_IN_p = 1,
  lower_limb_jacobian_kinematics_IN_pddot = 1,
  lower_limb_jacobian_kinematics_SIZE_IN_pddot = 9,
  lower_limb_jacobian_kinematics_PER_FRAME_IN_pddot = 1,
  lower_limb_jacobian_kinematics_IN_q = 2,
  lower_limb_jacobian_kinematics_SIZE_IN_q = 12,
  lower_limb_jacobian_kinematics_PER_FRAME_IN_q = 1,
  lower_limb_jacobian_kinematics_IN_qdot = 3,
  lower_limb_jacobian_kinematics_SIZE_IN_qdot = 12,
  lower_limb_jacobian_kinematics_PER_FRAME_IN_qdot = 1,
  lower_limb_jacobian_kinematics_IN_qddot = 4,
  lower_limb_jacobian_kinematics_SIZE_IN_qddot = 12,
  lower_limb_jacobian_kinematics_PER_FRAME_IN_qddot = 1,
  lower_limb_jacobian_kinematics_IN_gravity = 5,
  lower_limb_jacobian_kinematics_SIZE_IN_gravity = 3,
  lower_limb_jacobian_kinematics_PER_FRAME_IN_gravity = 0,
  lower_limb_jacobian_kinematics_IN_mass = 6,
  lower_limb_jacobian_kinematics_SIZE_IN_mass = 3,
  lower_limb_jacobian_kinematics_PER_FRAME_IN_mass = 0,
  lower_limb_jacobian_kinematics_IN_com = 7,
  lower_limb_jacobian_kinematics_SIZE_IN_com = 9,
  lower_limb_jacobian_kinematics_PER_FRAME_IN_com = 0,
  lower_limb_jacobian_kinematics_IN_inertia = 8,
  lower_limb_jacobian_kinematics_SIZE_IN_inertia = 18,
  lower_limb_jacobian_kinematics_PER_FRAME_IN_inertia = 0,
  lower_limb_jacobian_kinematics_IN_cop_ground = 9,
  lower_limb_jacobian_kinematics_SIZE_IN_cop_ground = 3,
  lower_limb_jacobian_kinematics_PER_FRAME_IN_cop_ground = 1,
  lower_limb_jacobian_kinematics_IN_grf_ground = 10,
  lower_limb_jacobian_kinematics_SIZE_IN_grf_ground = 3,
  lower_limb_jacobian_kinematics_PER_FRAME_IN_grf_ground = 1,
  lower_limb_jacobian_kinematics_IN_grm_ground = 11,
  lower_limb_jacobian_kinematics_SIZE_IN_grm_ground = 3,
  lower_limb_jacobian_kinematics_PER_FRAME_IN_grm_ground = 1,
  lower_limb_jacobian_kinematics_OUT_J = 0,
  lower_limb_jacobian_kinematics_SIZE_OUT_J = 972
};

/* ------------------------------------------------------------------------------------------
 * lower_limb_jacobian_loads: exact Jacobian of the proximal wrenches with respect to the loads inputs (9 columns)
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
 *    0  J             18x9        162  per frame  ICS       mixed     dW/dx: rows and columns listed below
 *   Operations per frame: 27.
 *
 *   J per frame: dense column-major 18 x 9 (162 values: entry (row, col) at col*18 + row); 54 structural nonzeros of 162.
 *   Rows: 0:foot.F.x 1:foot.F.y 2:foot.F.z 3:foot.M.x 4:foot.M.y 5:foot.M.z 6:shank.F.x
 *         7:shank.F.y 8:shank.F.z 9:shank.M.x 10:shank.M.y 11:shank.M.z 12:thigh.F.x
 *         13:thigh.F.y 14:thigh.F.z 15:thigh.M.x 16:thigh.M.y 17:thigh.M.z
 *   Columns: 0:ground.cop.x 1:ground.cop.y 2:ground.cop.z 3:ground.grf.x 4:ground.grf.y
 *            5:ground.grf.z 6:ground.grm.x 7:ground.grm.y 8:ground.grm.z
 *   inertia.xy etc.: the independent tensor elements (a change of I_xy moves I[0][1] and
 *   I[1][0]); q.s etc.: the quaternion as a free 4-vector, qdot and qddot likewise. A
 *   physical perturbation (dq, dqdot, dqddot) keeps |q| = 1, q.qdot = 0 and
 *   q.qddot + |qdot|^2 = 0: q.dq = 0, dq.qdot + q.dqdot = 0 and
 *   dq.qddot + q.dqddot + 2 qdot.dqdot = 0 (projecting dq alone is not enough: off those
 *   directions the lean and paper forms, equal on the manifold, differ).
 */
enum {
  lower_limb_jacobian_loads_N_IN = 12,
  lower_limb_jacobian_loads_N_OUT = 1,
  lower_limb_jacobian_loads_IN_p = 0,
  lower_limb_jacobian_loads_SIZE_IN_p = 9,
  lower_limb_jacobian_loads_PER_FRAME_IN_p = 1,
  lower_limb_jacobian_loads_IN_pddot = 1,
  lower_limb_jacobian_loads_SIZE_IN_pddot = 9,
  lower_limb_jacobian_loads_PER_FRAME_IN_pddot = 1,
  lower_limb_jacobian_loads_IN_q = 2,
  lower_limb_jacobian_loads_SIZE_IN_q = 12,
  lower_limb_jacobian_loads_PER_FRAME_IN_q = 1,
  lower_limb_jacobian_loads_IN_qdot = 3,
  lower_limb_jacobian_loads_SIZE_IN_qdot = 12,
  lower_limb_jacobian_loads_PER_FRAME_IN_qdot = 1,
  lower_limb_jacobian_loads_IN_qddot = 4,
  lower_limb_jacobian_loads_SIZE_IN_qddot = 12,
  lower_limb_jacobian_loads_PER_FRAME_IN_qddot = 1,
  lower_limb_jacobian_loads_IN_gravity = 5,
  lower_limb_jacobian_loads_SIZE_IN_gravity = 3,
  lower_limb_jacobian_loads_PER_FRAME_IN_gravity = 0,
  lower_limb_jacobian_loads_IN_mass = 6,
  lower_limb_jacobian_loads_SIZE_IN_mass = 3,
  lower_limb_jacobian_loads_PER_FRAME_IN_mass = 0,
  lower_limb_jacobian_loads_IN_com = 7,
  lower_limb_jacobian_loads_SIZE_IN_com = 9,
  lower_limb_jacobian_loads_PER_FRAME_IN_com = 0,
  lower_limb_jacobian_loads_IN_inertia = 8,
  lower_limb_jacobian_loads_SIZE_IN_inertia = 18,
  lower_limb_jacobian_loads_PER_FRAME_IN_inertia = 0,
  lower_limb_jacobian_loads_IN_cop_ground = 9,
  lower_limb_jacobian_loads_SIZE_IN_cop_ground = 3,
  lower_limb_jacobian_loads_PER_FRAME_IN_cop_ground = 1,
  lower_limb_jacobian_loads_IN_grf_ground = 10,
  lower_limb_jacobian_loads_SIZE_IN_grf_ground = 3,
  lower_limb_jacobian_loads_PER_FRAME_IN_grf_ground = 1,
  lower_limb_jacobian_loads_IN_grm_ground = 11,
  lower_limb_jacobian_loads_SIZE_IN_grm_ground = 3,
  lower_limb_jacobian_loads_PER_FRAME_IN_grm_ground = 1,
  lower_limb_jacobian_loads_OUT_J = 0,
  lower_limb_jacobian_loads_SIZE_OUT_J = 162
};

/* ------------------------------------------------------------------------------------------
 * lower_limb_regressor: inertial-parameter regressor: W = Y pi + W_loads
 *
 *   in  slot          shape      size  layout     frame     unit      meaning
 *    0  p             3x3           9  per frame  ICS       m         proximal point P_i
 *    1  pddot         3x3           9  per frame  ICS       m/s^2     acceleration of P_i
 *    2  q             4x3          12  per frame  SCS->ICS  1         unit quaternion, scalar first
 *    3  qdot          4x3          12  per frame  -         1/s       first time derivative of q
 *    4  qddot         4x3          12  per frame  -         1/s^2     second time derivative of q
 *    5  gravity       3x1           3  constant   ICS       m/s^2     gravity
 *    6  cop_ground    3x1           3  per frame  ICS       m         point of application of load ground
 *    7  grf_ground    3x1           3  per frame  ICS       N         force ON the segment BY load ground
 *    8  grm_ground    3x1           3  per frame  ICS       N*m       moment of load ground about its cop
 *
 *   out slot          shape      size  layout     frame     unit      meaning
 *    0  Y             18x30       540  per frame  ICS       mixed     regressor dW/dpi: rows and columns listed below
 *    1  W_loads       18x1         18  per frame  ICS       N, N*m    external loads carried to each proximal point (rows as Y)
 *   Operations per frame: 993.
 *
 *   Y per frame: dense column-major 18 x 30 (540 values: entry (row, col) at col*18 + row); 243 structural nonzeros of 540.
 *   W_loads per frame: dense column-major 18 x 1 (18 values: entry (row, col) at col*18 + row); 18 structural nonzeros of 18.
 *   Rows: 0:foot.F.x 1:foot.F.y 2:foot.F.z 3:foot.M.x 4:foot.M.y 5:foot.M.z 6:shank.F.x
 *         7:shank.F.y 8:shank.F.z 9:shank.M.x 10:shank.M.y 11:shank.M.z 12:thigh.F.x
 *         13:thigh.F.y 14:thigh.F.z 15:thigh.M.x 16:thigh.M.y 17:thigh.M.z
 *   Columns of Y (pi_i per segment): 0:foot.mass 1:foot.mcom.x 2:foot.mcom.y 3:foot.mcom.z
 *                                    4:foot.inertia_P.xx 5:foot.inertia_P.yy 6:foot.inertia_P.zz
 *                                    7:foot.inertia_P.xy 8:foot.inertia_P.xz 9:foot.inertia_P.yz
 *                                    10:shank.mass 11:shank.mcom.x 12:shank.mcom.y
 *                                    13:shank.mcom.z 14:shank.inertia_P.xx 15:shank.inertia_P.yy
 *                                    16:shank.inertia_P.zz 17:shank.inertia_P.xy
 *                                    18:shank.inertia_P.xz 19:shank.inertia_P.yz 20:thigh.mass
 *                                    21:thigh.mcom.x 22:thigh.mcom.y 23:thigh.mcom.z
 *                                    24:thigh.inertia_P.xx 25:thigh.inertia_P.yy
 *                                    26:thigh.inertia_P.zz 27:thigh.inertia_P.xy
 *                                    28:thigh.inertia_P.xz 29:thigh.inertia_P.yz
 *   pi_i = (m, m c, I_P): I_P the inertia about P_i in the SCS, tensor elements; exact for
 *   unit quaternions. W_loads: the wrench of the massless chain (rows as Y).
 */
enum {
  lower_limb_regressor_N_IN = 9,
  lower_limb_regressor_N_OUT = 2,
  lower_limb_regressor_IN_p = 0,
  lower_limb_regressor_SIZE_IN_p = 9,
  lower_limb_regressor_PER_FRAME_IN_p = 1,
  lower_limb_regressor_IN_pddot = 1,
  lower_limb_regressor_SIZE_IN_pddot = 9,
  lower_limb_regressor_PER_FRAME_IN_pddot = 1,
  lower_limb_regressor_IN_q = 2,
  lower_limb_regressor_SIZE_IN_q = 12,
  lower_limb_regressor_PER_FRAME_IN_q = 1,
  lower_limb_regressor_IN_qdot = 3,
  lower_limb_regressor_SIZE_IN_qdot = 12,
  lower_limb_regressor_PER_FRAME_IN_qdot = 1,
  lower_limb_regressor_IN_qddot = 4,
  lower_limb_regressor_SIZE_IN_qddot = 12,
  lower_limb_regressor_PER_FRAME_IN_qddot = 1,
  lower_limb_regressor_IN_gravity = 5,
  lower_limb_regressor_SIZE_IN_gravity = 3,
  lower_limb_regressor_PER_FRAME_IN_gravity = 0,
  lower_limb_regressor_IN_cop_ground = 6,
  lower_limb_regressor_SIZE_IN_cop_ground = 3,
  lower_limb_regressor_PER_FRAME_IN_cop_ground = 1,
  lower_limb_regressor_IN_grf_ground = 7,
  lower_limb_regressor_SIZE_IN_grf_ground = 3,
  lower_limb_regressor_PER_FRAME_IN_grf_ground = 1,
  lower_limb_regressor_IN_grm_ground = 8,
  lower_limb_regressor_SIZE_IN_grm_ground = 3,
  lower_limb_regressor_PER_FRAME_IN_grm_ground = 1,
  lower_limb_regressor_OUT_Y = 0,
  lower_limb_regressor_SIZE_OUT_Y = 540,
  lower_limb_regressor_OUT_W_loads = 1,
  lower_limb_regressor_SIZE_OUT_W_loads = 18
};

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

int lower_limb_jacobian_bsp(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int lower_limb_jacobian_bsp_checkout(void);
void lower_limb_jacobian_bsp_release(int mem);
void lower_limb_jacobian_bsp_incref(void);
void lower_limb_jacobian_bsp_decref(void);
casadi_int lower_limb_jacobian_bsp_n_in(void);
casadi_int lower_limb_jacobian_bsp_n_out(void);
casadi_real lower_limb_jacobian_bsp_default_in(casadi_int i);
const char* lower_limb_jacobian_bsp_name_in(casadi_int i);
const char* lower_limb_jacobian_bsp_name_out(casadi_int i);
const casadi_int* lower_limb_jacobian_bsp_sparsity_in(casadi_int i);
const casadi_int* lower_limb_jacobian_bsp_sparsity_out(casadi_int i);
int lower_limb_jacobian_bsp_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int lower_limb_jacobian_bsp_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define lower_limb_jacobian_bsp_SZ_ARG 12
#define lower_limb_jacobian_bsp_SZ_RES 1
#define lower_limb_jacobian_bsp_SZ_IW 0
#define lower_limb_jacobian_bsp_SZ_W 0
int lower_limb_jacobian_kinematics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int lower_limb_jacobian_kinematics_checkout(void);
void lower_limb_jacobian_kinematics_release(int mem);
void lower_limb_jacobian_kinematics_incref(void);
void lower_limb_jacobian_kinematics_decref(void);
casadi_int lower_limb_jacobian_kinematics_n_in(void);
casadi_int lower_limb_jacobian_kinematics_n_out(void);
casadi_real lower_limb_jacobian_kinematics_default_in(casadi_int i);
const char* lower_limb_jacobian_kinematics_name_in(casadi_int i);
const char* lower_limb_jacobian_kinematics_name_out(casadi_int i);
const casadi_int* lower_limb_jacobian_kinematics_sparsity_in(casadi_int i);
const casadi_int* lower_limb_jacobian_kinematics_sparsity_out(casadi_int i);
int lower_limb_jacobian_kinematics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int lower_limb_jacobian_kinematics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define lower_limb_jacobian_kinematics_SZ_ARG 12
#define lower_limb_jacobian_kinematics_SZ_RES 1
#define lower_limb_jacobian_kinematics_SZ_IW 0
#define lower_limb_jacobian_kinematics_SZ_W 0
int lower_limb_jacobian_loads(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int lower_limb_jacobian_loads_checkout(void);
void lower_limb_jacobian_loads_release(int mem);
void lower_limb_jacobian_loads_incref(void);
void lower_limb_jacobian_loads_decref(void);
casadi_int lower_limb_jacobian_loads_n_in(void);
casadi_int lower_limb_jacobian_loads_n_out(void);
casadi_real lower_limb_jacobian_loads_default_in(casadi_int i);
const char* lower_limb_jacobian_loads_name_in(casadi_int i);
const char* lower_limb_jacobian_loads_name_out(casadi_int i);
const casadi_int* lower_limb_jacobian_loads_sparsity_in(casadi_int i);
const casadi_int* lower_limb_jacobian_loads_sparsity_out(casadi_int i);
int lower_limb_jacobian_loads_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int lower_limb_jacobian_loads_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define lower_limb_jacobian_loads_SZ_ARG 12
#define lower_limb_jacobian_loads_SZ_RES 1
#define lower_limb_jacobian_loads_SZ_IW 0
#define lower_limb_jacobian_loads_SZ_W 0
int lower_limb_regressor(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int lower_limb_regressor_checkout(void);
void lower_limb_regressor_release(int mem);
void lower_limb_regressor_incref(void);
void lower_limb_regressor_decref(void);
casadi_int lower_limb_regressor_n_in(void);
casadi_int lower_limb_regressor_n_out(void);
casadi_real lower_limb_regressor_default_in(casadi_int i);
const char* lower_limb_regressor_name_in(casadi_int i);
const char* lower_limb_regressor_name_out(casadi_int i);
const casadi_int* lower_limb_regressor_sparsity_in(casadi_int i);
const casadi_int* lower_limb_regressor_sparsity_out(casadi_int i);
int lower_limb_regressor_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int lower_limb_regressor_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define lower_limb_regressor_SZ_ARG 9
#define lower_limb_regressor_SZ_RES 2
#define lower_limb_regressor_SZ_IW 0
#define lower_limb_regressor_SZ_W 0
void lower_limb_derivatives__casadi_version(int* major, int* minor, int* patch);
int lower_limb_derivatives__casadi_int_size(void);
int lower_limb_derivatives__casadi_real_size(void);
#ifdef __cplusplus
} /* extern "C" */
#endif

/* The structural nonzeros of lower_limb_jacobian_bsp's output J (18 x 30), CasADi's compressed
 * columns (0-based): column c holds the rows lower_limb_jacobian_bsp_J_row[lower_limb_jacobian_bsp_J_colind[c] ..
 * lower_limb_jacobian_bsp_J_colind[c + 1] - 1]. */
enum { lower_limb_jacobian_bsp_NNZ_OUT_J = 252 };
static const casadi_int lower_limb_jacobian_bsp_J_colind[31] = {
  0, 18, 36, 54, 72, 81, 90, 99, 108, 117, 126, 138, 150, 162, 174, 180,
  186, 192, 198, 204, 210, 216, 222, 228, 234, 237, 240, 243, 246, 249, 252
};
static const casadi_int lower_limb_jacobian_bsp_J_row[252] = {
  0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,
  16, 17, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13,
  14, 15, 16, 17, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11,
  12, 13, 14, 15, 16, 17, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9,
  10, 11, 12, 13, 14, 15, 16, 17, 3, 4, 5, 9, 10, 11, 15, 16,
  17, 3, 4, 5, 9, 10, 11, 15, 16, 17, 3, 4, 5, 9, 10, 11,
  15, 16, 17, 3, 4, 5, 9, 10, 11, 15, 16, 17, 3, 4, 5, 9,
  10, 11, 15, 16, 17, 3, 4, 5, 9, 10, 11, 15, 16, 17, 6, 7,
  8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 6, 7, 8, 9, 10, 11,
  12, 13, 14, 15, 16, 17, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,
  16, 17, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 9, 10,
  11, 15, 16, 17, 9, 10, 11, 15, 16, 17, 9, 10, 11, 15, 16, 17,
  9, 10, 11, 15, 16, 17, 9, 10, 11, 15, 16, 17, 9, 10, 11, 15,
  16, 17, 12, 13, 14, 15, 16, 17, 12, 13, 14, 15, 16, 17, 12, 13,
  14, 15, 16, 17, 12, 13, 14, 15, 16, 17, 15, 16, 17, 15, 16, 17,
  15, 16, 17, 15, 16, 17, 15, 16, 17, 15, 16, 17
};

/* The structural nonzeros of lower_limb_jacobian_kinematics's output J (18 x 54), CasADi's compressed
 * columns (0-based): column c holds the rows lower_limb_jacobian_kinematics_J_row[lower_limb_jacobian_kinematics_J_colind[c] ..
 * lower_limb_jacobian_kinematics_J_colind[c + 1] - 1]. */
enum { lower_limb_jacobian_kinematics_NNZ_OUT_J = 522 };
static const casadi_int lower_limb_jacobian_kinematics_J_colind[55] = {
  0, 6, 12, 18, 27, 36, 45, 63, 81, 99, 117, 135, 153, 171, 189, 207,
  225, 243, 261, 265, 269, 273, 279, 285, 291, 303, 315, 327, 339, 351, 363, 375,
  387, 399, 411, 423, 435, 437, 439, 441, 444, 447, 450, 456, 462, 468, 474, 480,
  486, 492, 498, 504, 510, 516, 522
};
static const casadi_int lower_limb_jacobian_kinematics_J_row[522] = {
  4, 5, 10, 11, 16, 17, 3, 5, 9, 11, 15, 17, 3, 4, 9, 10,
  15, 16, 0, 4, 5, 6, 10, 11, 12, 16, 17, 1, 3, 5, 7, 9,
  11, 13, 15, 17, 2, 3, 4, 8, 9, 10, 14, 15, 16, 0, 1, 2,
  3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 0,
  1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16,
  17, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14,
  15, 16, 17, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12,
  13, 14, 15, 16, 17, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10,
  11, 12, 13, 14, 15, 16, 17, 0, 1, 2, 3, 4, 5, 6, 7, 8,
  9, 10, 11, 12, 13, 14, 15, 16, 17, 0, 1, 2, 3, 4, 5, 6,
  7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 0, 1, 2, 3, 4,
  5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 0, 1, 2,
  3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 0,
  1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16,
  17, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14,
  15, 16, 17, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12,
  13, 14, 15, 16, 17, 10, 11, 16, 17, 9, 11, 15, 17, 9, 10, 15,
  16, 6, 10, 11, 12, 16, 17, 7, 9, 11, 13, 15, 17, 8, 9, 10,
  14, 15, 16, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 6,
  7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 6, 7, 8, 9, 10,
  11, 12, 13, 14, 15, 16, 17, 6, 7, 8, 9, 10, 11, 12, 13, 14,
  15, 16, 17, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 6,
  7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 6, 7, 8, 9, 10,
  11, 12, 13, 14, 15, 16, 17, 6, 7, 8, 9, 10, 11, 12, 13, 14,
  15, 16, 17, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 6,
  7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 6, 7, 8, 9, 10,
  11, 12, 13, 14, 15, 16, 17, 6, 7, 8, 9, 10, 11, 12, 13, 14,
  15, 16, 17, 16, 17, 15, 17, 15, 16, 12, 16, 17, 13, 15, 17, 14,
  15, 16, 12, 13, 14, 15, 16, 17, 12, 13, 14, 15, 16, 17, 12, 13,
  14, 15, 16, 17, 12, 13, 14, 15, 16, 17, 12, 13, 14, 15, 16, 17,
  12, 13, 14, 15, 16, 17, 12, 13, 14, 15, 16, 17, 12, 13, 14, 15,
  16, 17, 12, 13, 14, 15, 16, 17, 12, 13, 14, 15, 16, 17, 12, 13,
  14, 15, 16, 17, 12, 13, 14, 15, 16, 17
};

/* The structural nonzeros of lower_limb_jacobian_loads's output J (18 x 9), CasADi's compressed
 * columns (0-based): column c holds the rows lower_limb_jacobian_loads_J_row[lower_limb_jacobian_loads_J_colind[c] ..
 * lower_limb_jacobian_loads_J_colind[c + 1] - 1]. */
enum { lower_limb_jacobian_loads_NNZ_OUT_J = 54 };
static const casadi_int lower_limb_jacobian_loads_J_colind[10] = {
  0, 6, 12, 18, 27, 36, 45, 48, 51, 54
};
static const casadi_int lower_limb_jacobian_loads_J_row[54] = {
  4, 5, 10, 11, 16, 17, 3, 5, 9, 11, 15, 17, 3, 4, 9, 10,
  15, 16, 0, 4, 5, 6, 10, 11, 12, 16, 17, 1, 3, 5, 7, 9,
  11, 13, 15, 17, 2, 3, 4, 8, 9, 10, 14, 15, 16, 3, 9, 15,
  4, 10, 16, 5, 11, 17
};

/* The structural nonzeros of lower_limb_regressor's output Y (18 x 30), CasADi's compressed
 * columns (0-based): column c holds the rows lower_limb_regressor_Y_row[lower_limb_regressor_Y_colind[c] ..
 * lower_limb_regressor_Y_colind[c + 1] - 1]. */
enum { lower_limb_regressor_NNZ_OUT_Y = 243 };
static const casadi_int lower_limb_regressor_Y_colind[31] = {
  0, 15, 33, 51, 69, 78, 87, 96, 105, 114, 123, 132, 144, 156, 168, 174,
  180, 186, 192, 198, 204, 207, 213, 219, 225, 228, 231, 234, 237, 240, 243
};
static const casadi_int lower_limb_regressor_Y_row[243] = {
  0, 1, 2, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 0,
  1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16,
  17, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14,
  15, 16, 17, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12,
  13, 14, 15, 16, 17, 3, 4, 5, 9, 10, 11, 15, 16, 17, 3, 4,
  5, 9, 10, 11, 15, 16, 17, 3, 4, 5, 9, 10, 11, 15, 16, 17,
  3, 4, 5, 9, 10, 11, 15, 16, 17, 3, 4, 5, 9, 10, 11, 15,
  16, 17, 3, 4, 5, 9, 10, 11, 15, 16, 17, 6, 7, 8, 12, 13,
  14, 15, 16, 17, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17,
  6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 6, 7, 8, 9,
  10, 11, 12, 13, 14, 15, 16, 17, 9, 10, 11, 15, 16, 17, 9, 10,
  11, 15, 16, 17, 9, 10, 11, 15, 16, 17, 9, 10, 11, 15, 16, 17,
  9, 10, 11, 15, 16, 17, 9, 10, 11, 15, 16, 17, 12, 13, 14, 12,
  13, 14, 15, 16, 17, 12, 13, 14, 15, 16, 17, 12, 13, 14, 15, 16,
  17, 15, 16, 17, 15, 16, 17, 15, 16, 17, 15, 16, 17, 15, 16, 17,
  15, 16, 17
};
/* The structural nonzeros of lower_limb_regressor's output W_loads (18 x 1), CasADi's compressed
 * columns (0-based): column c holds the rows lower_limb_regressor_W_loads_row[lower_limb_regressor_W_loads_colind[c] ..
 * lower_limb_regressor_W_loads_colind[c + 1] - 1]. */
enum { lower_limb_regressor_NNZ_OUT_W_loads = 18 };
static const casadi_int lower_limb_regressor_W_loads_colind[2] = {
  0, 18
};
static const casadi_int lower_limb_regressor_W_loads_row[18] = {
  0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,
  16, 17
};

#ifdef __cplusplus
extern "C" {
#endif

/* Work arrays of lower_limb_jacobian_bsp_batch: *sz_iw integers and *sz_w reals (either may be 0, then the
 * pointer may be NULL), owned by the caller, one set per concurrent call. */
void lower_limb_jacobian_bsp_batch_work(casadi_int* sz_iw, casadi_int* sz_w);

/* Evaluate lower_limb_jacobian_bsp on the frames t0 <= t < t1 of batch arrays that start at frame 0:
 * in[i] is input i in the batch layout (per-frame slots: T blocks; constants: one block; NULL:
 * zeros), out[j] output j (T blocks; NULL: not written). Returns 0 on success. */
int lower_limb_jacobian_bsp_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
    casadi_real* const* out, casadi_int* iw, casadi_real* w);

/* Work arrays of lower_limb_jacobian_kinematics_batch: *sz_iw integers and *sz_w reals (either may be 0, then the
 * pointer may be NULL), owned by the caller, one set per concurrent call. */
void lower_limb_jacobian_kinematics_batch_work(casadi_int* sz_iw, casadi_int* sz_w);

/* Evaluate lower_limb_jacobian_kinematics on the frames t0 <= t < t1 of batch arrays that start at frame 0:
 * in[i] is input i in the batch layout (per-frame slots: T blocks; constants: one block; NULL:
 * zeros), out[j] output j (T blocks; NULL: not written). Returns 0 on success. */
int lower_limb_jacobian_kinematics_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
    casadi_real* const* out, casadi_int* iw, casadi_real* w);

/* Work arrays of lower_limb_jacobian_loads_batch: *sz_iw integers and *sz_w reals (either may be 0, then the
 * pointer may be NULL), owned by the caller, one set per concurrent call. */
void lower_limb_jacobian_loads_batch_work(casadi_int* sz_iw, casadi_int* sz_w);

/* Evaluate lower_limb_jacobian_loads on the frames t0 <= t < t1 of batch arrays that start at frame 0:
 * in[i] is input i in the batch layout (per-frame slots: T blocks; constants: one block; NULL:
 * zeros), out[j] output j (T blocks; NULL: not written). Returns 0 on success. */
int lower_limb_jacobian_loads_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
    casadi_real* const* out, casadi_int* iw, casadi_real* w);

/* Work arrays of lower_limb_regressor_batch: *sz_iw integers and *sz_w reals (either may be 0, then the
 * pointer may be NULL), owned by the caller, one set per concurrent call. */
void lower_limb_regressor_batch_work(casadi_int* sz_iw, casadi_int* sz_w);

/* Evaluate lower_limb_regressor on the frames t0 <= t < t1 of batch arrays that start at frame 0:
 * in[i] is input i in the batch layout (per-frame slots: T blocks; constants: one block; NULL:
 * zeros), out[j] output j (T blocks; NULL: not written). Returns 0 on success. */
int lower_limb_regressor_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
    casadi_real* const* out, casadi_int* iw, casadi_real* w);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* GIDSYM_LOWER_LIMB_DERIVATIVES_H */
