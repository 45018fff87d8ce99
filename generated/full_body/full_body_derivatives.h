/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/header.h.j2
 * for chain 'full_body' (canonical chain sha256 5e8953f349e9214b5143a5d75de983ae5e173f382d6826135af3d123b39771f8), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
#ifndef GIDSYM_FULL_BODY_DERIVATIVES_H
#define GIDSYM_FULL_BODY_DERIVATIVES_H

/* full_body_derivatives: exact derivatives of chain 'full_body' over batches of frames
 * Exact derivatives (CasADi automatic differentiation) of the proximal wrenches of chain 'full_body'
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
 * full_body_jacobian_bsp: exact Jacobian of the proximal wrenches with respect to the bsp inputs (150 columns)
 *
 *   in  slot          shape      size  layout     frame     unit      meaning
 *    0  p             3x15         45  per frame  ICS       m         proximal point P_i
 *    1  pddot         3x15         45  per frame  ICS       m/s^2     acceleration of P_i
 *    2  q             4x15         60  per frame  SCS->ICS  1         unit quaternion, scalar first
 *    3  qdot          4x15         60  per frame  -         1/s       first time derivative of q
 *    4  qddot         4x15         60  per frame  -         1/s^2     second time derivative of q
 *    5  gravity       3x1           3  constant   ICS       m/s^2     gravity
 *    6  mass          1x15         15  constant   -         kg        segment mass
 *    7  com           3x15         45  constant   SCS       m         centre of mass from P_i
 *    8  inertia       6x15         90  constant   SCS       kg*m^2    inertia at the CoM: xx yy zz xy xz yz
 *    9  cop_plate_r   3x1           3  per frame  ICS       m         point of application of load plate_r
 *   10  grf_plate_r   3x1           3  per frame  ICS       N         force ON the segment BY load plate_r
 *   11  grm_plate_r   3x1           3  per frame  ICS       N*m       moment of load plate_r about its cop
 *   12  cop_plate_l   3x1           3  per frame  ICS       m         point of application of load plate_l
 *   13  grf_plate_l   3x1           3  per frame  ICS       N         force ON the segment BY load plate_l
 *   14  grm_plate_l   3x1           3  per frame  ICS       N*m       moment of load plate_l about its cop
 *
 *   out slot          shape      size  layout     frame     unit      meaning
 *    0  J             90x150    13500  per frame  ICS       mixed     dW/dx: rows and columns listed below
 *   Operations per frame: 7461.
 *
 *   J per frame: dense column-major 90 x 150 (13500 values: entry (row, col) at col*90 + row); 2016 structural nonzeros of 13500.
 *   Rows: 0:r_foot.F.x 1:r_foot.F.y 2:r_foot.F.z 3:r_foot.M.x 4:r_foot.M.y 5:r_foot.M.z
 *         6:r_shank.F.x 7:r_shank.F.y 8:r_shank.F.z 9:r_shank.M.x 10:r_shank.M.y 11:r_shank.M.z
 *         12:r_thigh.F.x 13:r_thigh.F.y 14:r_thigh.F.z 15:r_thigh.M.x 16:r_thigh.M.y
 *         17:r_thigh.M.z 18:l_foot.F.x 19:l_foot.F.y 20:l_foot.F.z 21:l_foot.M.x 22:l_foot.M.y
 *         23:l_foot.M.z 24:l_shank.F.x 25:l_shank.F.y 26:l_shank.F.z 27:l_shank.M.x
 *         28:l_shank.M.y 29:l_shank.M.z 30:l_thigh.F.x 31:l_thigh.F.y 32:l_thigh.F.z
 *         33:l_thigh.M.x 34:l_thigh.M.y 35:l_thigh.M.z 36:r_hand.F.x 37:r_hand.F.y 38:r_hand.F.z
 *         39:r_hand.M.x 40:r_hand.M.y 41:r_hand.M.z 42:r_forearm.F.x 43:r_forearm.F.y
 *         44:r_forearm.F.z 45:r_forearm.M.x 46:r_forearm.M.y 47:r_forearm.M.z 48:r_arm.F.x
 *         49:r_arm.F.y 50:r_arm.F.z 51:r_arm.M.x 52:r_arm.M.y 53:r_arm.M.z 54:l_hand.F.x
 *         55:l_hand.F.y 56:l_hand.F.z 57:l_hand.M.x 58:l_hand.M.y 59:l_hand.M.z 60:l_forearm.F.x
 *         61:l_forearm.F.y 62:l_forearm.F.z 63:l_forearm.M.x 64:l_forearm.M.y 65:l_forearm.M.z
 *         66:l_arm.F.x 67:l_arm.F.y 68:l_arm.F.z 69:l_arm.M.x 70:l_arm.M.y 71:l_arm.M.z
 *         72:head.F.x 73:head.F.y 74:head.F.z 75:head.M.x 76:head.M.y 77:head.M.z 78:torso.F.x
 *         79:torso.F.y 80:torso.F.z 81:torso.M.x 82:torso.M.y 83:torso.M.z 84:pelvis.F.x
 *         85:pelvis.F.y 86:pelvis.F.z 87:pelvis.M.x 88:pelvis.M.y 89:pelvis.M.z
 *   Columns: 0:r_foot.mass 1:r_foot.com.x 2:r_foot.com.y 3:r_foot.com.z 4:r_foot.inertia.xx
 *            5:r_foot.inertia.yy 6:r_foot.inertia.zz 7:r_foot.inertia.xy 8:r_foot.inertia.xz
 *            9:r_foot.inertia.yz 10:r_shank.mass 11:r_shank.com.x 12:r_shank.com.y
 *            13:r_shank.com.z 14:r_shank.inertia.xx 15:r_shank.inertia.yy 16:r_shank.inertia.zz
 *            17:r_shank.inertia.xy 18:r_shank.inertia.xz 19:r_shank.inertia.yz 20:r_thigh.mass
 *            21:r_thigh.com.x 22:r_thigh.com.y 23:r_thigh.com.z 24:r_thigh.inertia.xx
 *            25:r_thigh.inertia.yy 26:r_thigh.inertia.zz 27:r_thigh.inertia.xy
 *            28:r_thigh.inertia.xz 29:r_thigh.inertia.yz 30:l_foot.mass 31:l_foot.com.x
 *            32:l_foot.com.y 33:l_foot.com.z 34:l_foot.inertia.xx 35:l_foot.inertia.yy
 *            36:l_foot.inertia.zz 37:l_foot.inertia.xy 38:l_foot.inertia.xz 39:l_foot.inertia.yz
 *            40:l_shank.mass 41:l_shank.com.x 42:l_shank.com.y 43:l_shank.com.z
 *            44:l_shank.inertia.xx 45:l_shank.inertia.yy 46:l_shank.inertia.zz
 *            47:l_shank.inertia.xy 48:l_shank.inertia.xz 49:l_shank.inertia.yz 50:l_thigh.mass
 *            51:l_thigh.com.x 52:l_thigh.com.y 53:l_thigh.com.z 54:l_thigh.inertia.xx
 *            55:l_thigh.inertia.yy 56:l_thigh.inertia.zz 57:l_thigh.inertia.xy
 *            58:l_thigh.inertia.xz 59:l_thigh.inertia.yz 60:r_hand.mass 61:r_hand.com.x
 *            62:r_hand.com.y 63:r_hand.com.z 64:r_hand.inertia.xx 65:r_hand.inertia.yy
 *            66:r_hand.inertia.zz 67:r_hand.inertia.xy 68:r_hand.inertia.xz 69:r_hand.inertia.yz
 *            70:r_forearm.mass 71:r_forearm.com.x 72:r_forearm.com.y 73:r_forearm.com.z
 *            74:r_forearm.inertia.xx 75:r_forearm.inertia.yy 76:r_forearm.inertia.zz
 *            77:r_forearm.inertia.xy 78:r_forearm.inertia.xz 79:r_forearm.inertia.yz
 *            80:r_arm.mass 81:r_arm.com.x 82:r_arm.com.y 83:r_arm.com.z 84:r_arm.inertia.xx
 *            85:r_arm.inertia.yy 86:r_arm.inertia.zz 87:r_arm.inertia.xy 88:r_arm.inertia.xz
 *            89:r_arm.inertia.yz 90:l_hand.mass 91:l_hand.com.x 92:l_hand.com.y 93:l_hand.com.z
 *            94:l_hand.inertia.xx 95:l_hand.inertia.yy 96:l_hand.inertia.zz 97:l_hand.inertia.xy
 *            98:l_hand.inertia.xz 99:l_hand.inertia.yz 100:l_forearm.mass 101:l_forearm.com.x
 *            102:l_forearm.com.y 103:l_forearm.com.z 104:l_forearm.inertia.xx
 *            105:l_forearm.inertia.yy 106:l_forearm.inertia.zz 107:l_forearm.inertia.xy
 *            108:l_forearm.inertia.xz 109:l_forearm.inertia.yz 110:l_arm.mass 111:l_arm.com.x
 *            112:l_arm.com.y 113:l_arm.com.z 114:l_arm.inertia.xx 115:l_arm.inertia.yy
 *            116:l_arm.inertia.zz 117:l_arm.inertia.xy 118:l_arm.inertia.xz 119:l_arm.inertia.yz
 *            120:head.mass 121:head.com.x 122:head.com.y 123:head.com.z 124:head.inertia.xx
 *            125:head.inertia.yy 126:head.inertia.zz 127:head.inertia.xy 128:head.inertia.xz
 *            129:head.inertia.yz 130:torso.mass 131:torso.com.x 132:torso.com.y 133:torso.com.z
 *            134:torso.inertia.xx 135:torso.inertia.yy 136:torso.inertia.zz 137:torso.inertia.xy
 *            138:torso.inertia.xz 139:torso.inertia.yz 140:pelvis.mass 141:pelvis.com.x
 *            142:pelvis.com.y 143:pelvis.com.z 144:pelvis.inertia.xx 145:pelvis.inertia.yy
 *            146:pelvis.inertia.zz 147:pelvis.inertia.xy 148:pelvis.inertia.xz
 *            149:pelvis.inertia.yz
 *   inertia.xy etc.: the independent tensor elements (a change of I_xy moves I[0][1] and
 *   I[1][0]); q.s etc.: the quaternion as a free 4-vector, qdot and qddot likewise. A
 *   physical perturbation (dq, dqdot, dqddot) keeps |q| = 1, q.qdot = 0 and
 *   q.qddot + |qdot|^2 = 0: q.dq = 0, dq.qdot + q.dqdot = 0 and
 *   dq.qddot + q.dqddot + 2 qdot.dqdot = 0 (projecting dq alone is not enough: off those
 *   directions the lean and paper forms, equal on the manifold, differ).
 */
enum {
  full_body_jacobian_bsp_N_IN = 15,
  full_body_jacobian_bsp_N_OUT = 1,
  full_body_jacobian_bsp_IN_p = 0,
  full_body_jacobian_bsp_SIZE_IN_p = 45,
  full_body_jacobian_bsp_PER_FRAME_IN_p = 1,
  full_body_jacobian_bsp_IN_pddot = 1,
  full_body_jacobian_bsp_SIZE_IN_pddot = 45,
  full_body_jacobian_bsp_PER_FRAME_IN_pddot = 1,
  full_body_jacobian_bsp_IN_q = 2,
  full_body_jacobian_bsp_SIZE_IN_q = 60,
  full_body_jacobian_bsp_PER_FRAME_IN_q = 1,
  full_body_jacobian_bsp_IN_qdot = 3,
  full_body_jacobian_bsp_SIZE_IN_qdot = 60,
  full_body_jacobian_bsp_PER_FRAME_IN_qdot = 1,
  full_body_jacobian_bsp_IN_qddot = 4,
  full_body_jacobian_bsp_SIZE_IN_qddot = 60,
  full_body_jacobian_bsp_PER_FRAME_IN_qddot = 1,
  full_body_jacobian_bsp_IN_gravity = 5,
  full_body_jacobian_bsp_SIZE_IN_gravity = 3,
  full_body_jacobian_bsp_PER_FRAME_IN_gravity = 0,
  full_body_jacobian_bsp_IN_mass = 6,
  full_body_jacobian_bsp_SIZE_IN_mass = 15,
  full_body_jacobian_bsp_PER_FRAME_IN_mass = 0,
  full_body_jacobian_bsp_IN_com = 7,
  full_body_jacobian_bsp_SIZE_IN_com = 45,
  full_body_jacobian_bsp_PER_FRAME_IN_com = 0,
  full_body_jacobian_bsp_IN_inertia = 8,
  full_body_jacobian_bsp_SIZE_IN_inertia = 90,
  full_body_jacobian_bsp_PER_FRAME_IN_inertia = 0,
  full_body_jacobian_bsp_IN_cop_plate_r = 9,
  full_body_jacobian_bsp_SIZE_IN_cop_plate_r = 3,
  full_body_jacobian_bsp_PER_FRAME_IN_cop_plate_r = 1,
  full_body_jacobian_bsp_IN_grf_plate_r = 10,
  full_body_jacobian_bsp_SIZE_IN_grf_plate_r = 3,
  full_body_jacobian_bsp_PER_FRAME_IN_grf_plate_r = 1,
  full_body_jacobian_bsp_IN_grm_plate_r = 11,
  full_body_jacobian_bsp_SIZE_IN_grm_plate_r = 3,
  full_body_jacobian_bsp_PER_FRAME_IN_grm_plate_r = 1,
  full_body_jacobian_bsp_IN_cop_plate_l = 12,
  full_body_jacobian_bsp_SIZE_IN_cop_plate_l = 3,
  full_body_jacobian_bsp_PER_FRAME_IN_cop_plate_l = 1,
  full_body_jacobian_bsp_IN_grf_plate_l = 13,
  full_body_jacobian_bsp_SIZE_IN_grf_plate_l = 3,
  full_body_jacobian_bsp_PER_FRAME_IN_grf_plate_l = 1,
  full_body_jacobian_bsp_IN_grm_plate_l = 14,
  full_body_jacobian_bsp_SIZE_IN_grm_plate_l = 3,
  full_body_jacobian_bsp_PER_FRAME_IN_grm_plate_l = 1,
  full_body_jacobian_bsp_OUT_J = 0,
  full_body_jacobian_bsp_SIZE_OUT_J = 13500
};

/* ------------------------------------------------------------------------------------------
 * full_body_jacobian_kinematics: exact Jacobian of the proximal wrenches with respect to the kinematics inputs (270 columns)
 *
 *   in  slot          shape      size  layout     frame     unit      meaning
 *    0  p             3x15         45  per frame  ICS       m         proximal point P_i
 *    1  pddot         3x15         45  per frame  ICS       m/s^2     acceleration of P_i
 *    2  q             4x15         60  per frame  SCS->ICS  1         unit quaternion, scalar first
 *    3  qdot          4x15         60  per frame  -         1/s       first time derivative of q
 *    4  qddot         4x15         60  per frame  -         1/s^2     second time derivative of q
 *    5  gravity       3x1           3  constant   ICS       m/s^2     gravity
 *    6  mass          1x15         15  constant   -         kg        segment mass
 *    7  com           3x15         45  constant   SCS       m         centre of mass from P_i
 *    8  inertia       6x15         90  constant   SCS       kg*m^2    inertia at the CoM: xx yy zz xy xz yz
 *    9  cop_plate_r   3x1           3  per frame  ICS       m         point of application of load plate_r
 *   10  grf_plate_r   3x1           3  per frame  ICS       N         force ON the segment BY load plate_r
 *   11  grm_plate_r   3x1           3  per frame  ICS       N*m       moment of load plate_r about its cop
 *   12  cop_plate_l   3x1           3  per frame  ICS       m         point of application of load plate_l
 *   13  grf_plate_l   3x1           3  per frame  ICS       N         force ON the segment BY load plate_l
 *   14  grm_plate_l   3x1           3  per frame  ICS       N*m       moment of load plate_l about its cop
 *
 *   out slot          shape      size  layout     frame     unit      meaning
 *    0  J             90x270    24300  per frame  ICS       mixed     dW/dx: rows and columns listed below
 *   Operations per frame: 28083.
 *
 *   J per frame: dense column-major 90 x 270 (24300 values: entry (row, col) at col*90 + row); 4158 structural nonzeros of 24300.
 *   Rows: 0:r_foot.F.x 1:r_foot.F.y 2:r_foot.F.z 3:r_foot.M.x 4:r_foot.M.y 5:r_foot.M.z
 *         6:r_shank.F.x 7:r_shank.F.y 8:r_shank.F.z 9:r_shank.M.x 10:r_shank.M.y 11:r_shank.M.z
 *         12:r_thigh.F.x 13:r_thigh.F.y 14:r_thigh.F.z 15:r_thigh.M.x 16:r_thigh.M.y
 *         17:r_thigh.M.z 18:l_foot.F.x 19:l_foot.F.y 20:l_foot.F.z 21:l_foot.M.x 22:l_foot.M.y
 *         23:l_foot.M.z 24:l_shank.F.x 25:l_shank.F.y 26:l_shank.F.z 27:l_shank.M.x
 *         28:l_shank.M.y 29:l_shank.M.z 30:l_thigh.F.x 31:l_thigh.F.y 32:l_thigh.F.z
 *         33:l_thigh.M.x 34:l_thigh.M.y 35:l_thigh.M.z 36:r_hand.F.x 37:r_hand.F.y 38:r_hand.F.z
 *         39:r_hand.M.x 40:r_hand.M.y 41:r_hand.M.z 42:r_forearm.F.x 43:r_forearm.F.y
 *         44:r_forearm.F.z 45:r_forearm.M.x 46:r_forearm.M.y 47:r_forearm.M.z 48:r_arm.F.x
 *         49:r_arm.F.y 50:r_arm.F.z 51:r_arm.M.x 52:r_arm.M.y 53:r_arm.M.z 54:l_hand.F.x
 *         55:l_hand.F.y 56:l_hand.F.z 57:l_hand.M.x 58:l_hand.M.y 59:l_hand.M.z 60:l_forearm.F.x
 *         61:l_forearm.F.y 62:l_forearm.F.z 63:l_forearm.M.x 64:l_forearm.M.y 65:l_forearm.M.z
 *         66:l_arm.F.x 67:l_arm.F.y 68:l_arm.F.z 69:l_arm.M.x 70:l_arm.M.y 71:l_arm.M.z
 *         72:head.F.x 73:head.F.y 74:head.F.z 75:head.M.x 76:head.M.y 77:head.M.z 78:torso.F.x
 *         79:torso.F.y 80:torso.F.z 81:torso.M.x 82:torso.M.y 83:torso.M.z 84:pelvis.F.x
 *         85:pelvis.F.y 86:pelvis.F.z 87:pelvis.M.x 88:pelvis.M.y 89:pelvis.M.z
 *   Columns: 0:r_foot.p.x 1:r_foot.p.y 2:r_foot.p.z 3:r_foot.pddot.x 4:r_foot.pddot.y
 *            5:r_foot.pddot.z 6:r_foot.q.s 7:r_foot.q.x 8:r_foot.q.y 9:r_foot.q.z
 *            10:r_foot.qdot.s 11:r_foot.qdot.x 12:r_foot.qdot.y 13:r_foot.qdot.z
 *            14:r_foot.qddot.s 15:r_foot.qddot.x 16:r_foot.qddot.y 17:r_foot.qddot.z
 *            18:r_shank.p.x 19:r_shank.p.y 20:r_shank.p.z 21:r_shank.pddot.x 22:r_shank.pddot.y
 *            23:r_shank.pddot.z 24:r_shank.q.s 25:r_shank.q.x 26:r_shank.q.y 27:r_shank.q.z
 *            28:r_shank.qdot.s 29:r_shank.qdot.x 30:r_shank.qdot.y 31:r_shank.qdot.z
 *            32:r_shank.qddot.s 33:r_shank.qddot.x 34:r_shank.qddot.y 35:r_shank.qddot.z
 *            36:r_thigh.p.x 37:r_thigh.p.y 38:r_thigh.p.z 39:r_thigh.pddot.x 40:r_thigh.pddot.y
 *            41:r_thigh.pddot.z 42:r_thigh.q.s 43:r_thigh.q.x 44:r_thigh.q.y 45:r_thigh.q.z
 *            46:r_thigh.qdot.s 47:r_thigh.qdot.x 48:r_thigh.qdot.y 49:r_thigh.qdot.z
 *            50:r_thigh.qddot.s 51:r_thigh.qddot.x 52:r_thigh.qddot.y 53:r_thigh.qddot.z
 *            54:l_foot.p.x 55:l_foot.p.y 56:l_foot.p.z 57:l_foot.pddot.x 58:l_foot.pddot.y
 *            59:l_foot.pddot.z 60:l_foot.q.s 61:l_foot.q.x 62:l_foot.q.y 63:l_foot.q.z
 *            64:l_foot.qdot.s 65:l_foot.qdot.x 66:l_foot.qdot.y 67:l_foot.qdot.z
 *            68:l_foot.qddot.s 69:l_foot.qddot.x 70:l_foot.qddot.y 71:l_foot.qddot.z
 *            72:l_shank.p.x 73:l_shank.p.y 74:l_shank.p.z 75:l_shank.pddot.x 76:l_shank.pddot.y
 *            77:l_shank.pddot.z 78:l_shank.q.s 79:l_shank.q.x 80:l_shank.q.y 81:l_shank.q.z
 *            82:l_shank.qdot.s 83:l_shank.qdot.x 84:l_shank.qdot.y 85:l_shank.qdot.z
 *            86:l_shank.qddot.s 87:l_shank.qddot.x 88:l_shank.qddot.y 89:l_shank.qddot.z
 *            90:l_thigh.p.x 91:l_thigh.p.y 92:l_thigh.p.z 93:l_thigh.pddot.x 94:l_thigh.pddot.y
 *            95:l_thigh.pddot.z 96:l_thigh.q.s 97:l_thigh.q.x 98:l_thigh.q.y 99:l_thigh.q.z
 *            100:l_thigh.qdot.s 101:l_thigh.qdot.x 102:l_thigh.qdot.y 103:l_thigh.qdot.z
 *            104:l_thigh.qddot.s 105:l_thigh.qddot.x 106:l_thigh.qddot.y 107:l_thigh.qddot.z
 *            108:r_hand.p.x 109:r_hand.p.y 110:r_hand.p.z 111:r_hand.pddot.x 112:r_hand.pddot.y
 *            113:r_hand.pddot.z 114:r_hand.q.s 115:r_hand.q.x 116:r_hand.q.y 117:r_hand.q.z
 *            118:r_hand.qdot.s 119:r_hand.qdot.x 120:r_hand.qdot.y 121:r_hand.qdot.z
 *            122:r_hand.qddot.s 123:r_hand.qddot.x 124:r_hand.qddot.y 125:r_hand.qddot.z
 *            126:r_forearm.p.x 127:r_forearm.p.y 128:r_forearm.p.z 129:r_forearm.pddot.x
 *            130:r_forearm.pddot.y 131:r_forearm.pddot.z 132:r_forearm.q.s 133:r_forearm.q.x
 *            134:r_forearm.q.y 135:r_forearm.q.z 136:r_forearm.qdot.s 137:r_forearm.qdot.x
 *            138:r_forearm.qdot.y 139:r_forearm.qdot.z 140:r_forearm.qddot.s
 *            141:r_forearm.qddot.x 142:r_forearm.qddot.y 143:r_forearm.qddot.z 144:r_arm.p.x
 *            145:r_arm.p.y 146:r_arm.p.z 147:r_arm.pddot.x 148:r_arm.pddot.y 149:r_arm.pddot.z
 *            150:r_arm.q.s 151:r_arm.q.x 152:r_arm.q.y 153:r_arm.q.z 154:r_arm.qdot.s
 *            155:r_arm.qdot.x 156:r_arm.qdot.y 157:r_arm.qdot.z 158:r_arm.qddot.s
 *            159:r_arm.qddot.x 160:r_arm.qddot.y 161:r_arm.qddot.z 162:l_hand.p.x 163:l_hand.p.y
 *            164:l_hand.p.z 165:l_hand.pddot.x 166:l_hand.pddot.y 167:l_hand.pddot.z
 *            168:l_hand.q.s 169:l_hand.q.x 170:l_hand.q.y 171:l_hand.q.z 172:l_hand.qdot.s
 *            173:l_hand.qdot.x 174:l_hand.qdot.y 175:l_hand.qdot.z 176:l_hand.qddot.s
 *            177:l_hand.qddot.x 178:l_hand.qddot.y 179:l_hand.qddot.z 180:l_forearm.p.x
 *            181:l_forearm.p.y 182:l_forearm.p.z 183:l_forearm.pddot.x 184:l_forearm.pddot.y
 *            185:l_forearm.pddot.z 186:l_forearm.q.s 187:l_forearm.q.x 188:l_forearm.q.y
 *            189:l_forearm.q.z 190:l_forearm.qdot.s 191:l_forearm.qdot.x 192:l_forearm.qdot.y
 *            193:l_forearm.qdot.z 194:l_forearm.qddot.s 195:l_forearm.qddot.x
 *            196:l_forearm.qddot.y 197:l_forearm.qddot.z 198:l_arm.p.x 199:l_arm.p.y
 *            200:l_arm.p.z 201:l_arm.pddot.x 202:l_arm.pddot.y 203:l_arm.pddot.z 204:l_arm.q.s
 *            205:l_arm.q.x 206:l_arm.q.y 207:l_arm.q.z 208:l_arm.qdot.s 209:l_arm.qdot.x
 *            210:l_arm.qdot.y 211:l_arm.qdot.z 212:l_arm.qddot.s 213:l_arm.qddot.x
 *            214:l_arm.qddot.y 215:l_arm.qddot.z 216:head.p.x 217:head.p.y 218:head.p.z
 *            219:head.pddot.x 220:head.pddot.y 221:head.pddot.z 222:head.q.s 223:head.q.x
 *            224:head.q.y 225:head.q.z 226:head.qdot.s 227:head.qdot.x 228:head.qdot.y
 *            229:head.qdot.z 230:head.qddot.s 231:head.qddot.x 232:head.qddot.y 233:head.qddot.z
 *            234:torso.p.x 235:torso.p.y 236:torso.p.z 237:torso.pddot.x 238:torso.pddot.y
 *            239:torso.pddot.z 240:torso.q.s 241:torso.q.x 242:torso.q.y 243:torso.q.z
 *            244:torso.qdot.s 245:torso.qdot.x 246:torso.qdot.y 247:torso.qdot.z
 *            248:torso.qddot.s 249:torso.qddot.x 250:torso.qddot.y 251:torso.qddot.z
 *            252:pelvis.p.x 253:pelvis.p.y 254:pelvis.p.z 255:pelvis.pddot.x 256:pelvis.pddot.y
 *            257:pelvis.pddot.z 258:pelvis.q.s 259:pelvis.q.x 260:pelvis.q.y 261:pelvis.q.z
 *            262:pelvis.qdot.s 263:pelvis.qdot.x 264:pelvis.qdot.y 265:pelvis.qdot.z
 *            266:pelvis.qddot.s 267:pelvis.qddot.x 268:pelvis.qddot.y 269:pelvis.qddot.z
 *   inertia.xy etc.: the independent tensor elements (a change of I_xy moves I[0][1] and
 *   I[1][0]); q.s etc.: the quaternion as a free 4-vector, qdot and qddot likewise. A
 *   physical perturbation (dq, dqdot, dqddot) keeps |q| = 1, q.qdot = 0 and
 *   q.qddot + |qdot|^2 = 0: q.dq = 0, dq.qdot + q.dqdot = 0 and
 *   dq.qddot + q.dqddot + 2 qdot.dqdot = 0 (projecting dq alone is not enough: off those
 *   directions the lean and paper forms, equal on the manifold, differ).
 */
enum {
  full_body_jacobian_kinematics_N_IN = 15,
  full_body_jacobian_kinematics_N_OUT = 1,
  full_body_jacobian_kinematics_IN_p = 0,
  full_body_jacobian_kinematics_SIZE_IN_p = 45,
  full_body_jacobian_kinematics_PER_FRAME_IN_p = 1,
  full_body_jacobian_kinematics_IN_pddot = 1,
  full_body_jacobian_kinematics_SIZE_IN_pddot = 45,
  full_body_jacobian_kinematics_PER_FRAME_IN_pddot = 1,
  full_body_jacobian_kinematics_IN_q = 2,
  full_body_jacobian_kinematics_SIZE_IN_q = 60,
  full_body_jacobian_kinematics_PER_FRAME_IN_q = 1,
  full_body_jacobian_kinematics_IN_qdot = 3,
  full_body_jacobian_kinematics_SIZE_IN_qdot = 60,
  full_body_jacobian_kinematics_PER_FRAME_IN_qdot = 1,
  full_body_jacobian_kinematics_IN_qddot = 4,
  full_body_jacobian_kinematics_SIZE_IN_qddot = 60,
  full_body_jacobian_kinematics_PER_FRAME_IN_qddot = 1,
  full_body_jacobian_kinematics_IN_gravity = 5,
  full_body_jacobian_kinematics_SIZE_IN_gravity = 3,
  full_body_jacobian_kinematics_PER_FRAME_IN_gravity = 0,
  full_body_jacobian_kinematics_IN_mass = 6,
  full_body_jacobian_kinematics_SIZE_IN_mass = 15,
  full_body_jacobian_kinematics_PER_FRAME_IN_mass = 0,
  full_body_jacobian_kinematics_IN_com = 7,
  full_body_jacobian_kinematics_SIZE_IN_com = 45,
  full_body_jacobian_kinematics_PER_FRAME_IN_com = 0,
  full_body_jacobian_kinematics_IN_inertia = 8,
  full_body_jacobian_kinematics_SIZE_IN_inertia = 90,
  full_body_jacobian_kinematics_PER_FRAME_IN_inertia = 0,
  full_body_jacobian_kinematics_IN_cop_plate_r = 9,
  full_body_jacobian_kinematics_SIZE_IN_cop_plate_r = 3,
  full_body_jacobian_kinematics_PER_FRAME_IN_cop_plate_r = 1,
  full_body_jacobian_kinematics_IN_grf_plate_r = 10,
  full_body_jacobian_kinematics_SIZE_IN_grf_plate_r = 3,
  full_body_jacobian_kinematics_PER_FRAME_IN_grf_plate_r = 1,
  full_body_jacobian_kinematics_IN_grm_plate_r = 11,
  full_body_jacobian_kinematics_SIZE_IN_grm_plate_r = 3,
  full_body_jacobian_kinematics_PER_FRAME_IN_grm_plate_r = 1,
  full_body_jacobian_kinematics_IN_cop_plate_l = 12,
  full_body_jacobian_kinematics_SIZE_IN_cop_plate_l = 3,
  full_body_jacobian_kinematics_PER_FRAME_IN_cop_plate_l = 1,
  full_body_jacobian_kinematics_IN_grf_plate_l = 13,
  full_body_jacobian_kinematics_SIZE_IN_grf_plate_l = 3,
  full_body_jacobian_kinematics_PER_FRAME_IN_grf_plate_l = 1,
  full_body_jacobian_kinematics_IN_grm_plate_l = 14,
  full_body_jacobian_kinematics_SIZE_IN_grm_plate_l = 3,
  full_body_jacobian_kinematics_PER_FRAME_IN_grm_plate_l = 1,
  full_body_jacobian_kinematics_OUT_J = 0,
  full_body_jacobian_kinematics_SIZE_OUT_J = 24300
};

/* ------------------------------------------------------------------------------------------
 * full_body_jacobian_loads: exact Jacobian of the proximal wrenches with respect to the loads inputs (18 columns)
 *
 *   in  slot          shape      size  layout     frame     unit      meaning
 *    0  p             3x15         45  per frame  ICS       m         proximal point P_i
 *    1  pddot         3x15         45  per frame  ICS       m/s^2     acceleration of P_i
 *    2  q             4x15         60  per frame  SCS->ICS  1         unit quaternion, scalar first
 *    3  qdot          4x15         60  per frame  -         1/s       first time derivative of q
 *    4  qddot         4x15         60  per frame  -         1/s^2     second time derivative of q
 *    5  gravity       3x1           3  constant   ICS       m/s^2     gravity
 *    6  mass          1x15         15  constant   -         kg        segment mass
 *    7  com           3x15         45  constant   SCS       m         centre of mass from P_i
 *    8  inertia       6x15         90  constant   SCS       kg*m^2    inertia at the CoM: xx yy zz xy xz yz
 *    9  cop_plate_r   3x1           3  per frame  ICS       m         point of application of load plate_r
 *   10  grf_plate_r   3x1           3  per frame  ICS       N         force ON the segment BY load plate_r
 *   11  grm_plate_r   3x1           3  per frame  ICS       N*m       moment of load plate_r about its cop
 *   12  cop_plate_l   3x1           3  per frame  ICS       m         point of application of load plate_l
 *   13  grf_plate_l   3x1           3  per frame  ICS       N         force ON the segment BY load plate_l
 *   14  grm_plate_l   3x1           3  per frame  ICS       N*m       moment of load plate_l about its cop
 *
 *   out slot          shape      size  layout     frame     unit      meaning
 *    0  J             90x18      1620  per frame  ICS       mixed     dW/dx: rows and columns listed below
 *   Operations per frame: 72.
 *
 *   J per frame: dense column-major 90 x 18 (1620 values: entry (row, col) at col*90 + row); 144 structural nonzeros of 1620.
 *   Rows: 0:r_foot.F.x 1:r_foot.F.y 2:r_foot.F.z 3:r_foot.M.x 4:r_foot.M.y 5:r_foot.M.z
 *         6:r_shank.F.x 7:r_shank.F.y 8:r_shank.F.z 9:r_shank.M.x 10:r_shank.M.y 11:r_shank.M.z
 *         12:r_thigh.F.x 13:r_thigh.F.y 14:r_thigh.F.z 15:r_thigh.M.x 16:r_thigh.M.y
 *         17:r_thigh.M.z 18:l_foot.F.x 19:l_foot.F.y 20:l_foot.F.z 21:l_foot.M.x 22:l_foot.M.y
 *         23:l_foot.M.z 24:l_shank.F.x 25:l_shank.F.y 26:l_shank.F.z 27:l_shank.M.x
 *         28:l_shank.M.y 29:l_shank.M.z 30:l_thigh.F.x 31:l_thigh.F.y 32:l_thigh.F.z
 *         33:l_thigh.M.x 34:l_thigh.M.y 35:l_thigh.M.z 36:r_hand.F.x 37:r_hand.F.y 38:r_hand.F.z
 *         39:r_hand.M.x 40:r_hand.M.y 41:r_hand.M.z 42:r_forearm.F.x 43:r_forearm.F.y
 *         44:r_forearm.F.z 45:r_forearm.M.x 46:r_forearm.M.y 47:r_forearm.M.z 48:r_arm.F.x
 *         49:r_arm.F.y 50:r_arm.F.z 51:r_arm.M.x 52:r_arm.M.y 53:r_arm.M.z 54:l_hand.F.x
 *         55:l_hand.F.y 56:l_hand.F.z 57:l_hand.M.x 58:l_hand.M.y 59:l_hand.M.z 60:l_forearm.F.x
 *         61:l_forearm.F.y 62:l_forearm.F.z 63:l_forearm.M.x 64:l_forearm.M.y 65:l_forearm.M.z
 *         66:l_arm.F.x 67:l_arm.F.y 68:l_arm.F.z 69:l_arm.M.x 70:l_arm.M.y 71:l_arm.M.z
 *         72:head.F.x 73:head.F.y 74:head.F.z 75:head.M.x 76:head.M.y 77:head.M.z 78:torso.F.x
 *         79:torso.F.y 80:torso.F.z 81:torso.M.x 82:torso.M.y 83:torso.M.z 84:pelvis.F.x
 *         85:pelvis.F.y 86:pelvis.F.z 87:pelvis.M.x 88:pelvis.M.y 89:pelvis.M.z
 *   Columns: 0:plate_r.cop.x 1:plate_r.cop.y 2:plate_r.cop.z 3:plate_r.grf.x 4:plate_r.grf.y
 *            5:plate_r.grf.z 6:plate_r.grm.x 7:plate_r.grm.y 8:plate_r.grm.z 9:plate_l.cop.x
 *            10:plate_l.cop.y 11:plate_l.cop.z 12:plate_l.grf.x 13:plate_l.grf.y
 *            14:plate_l.grf.z 15:plate_l.grm.x 16:plate_l.grm.y 17:plate_l.grm.z
 *   inertia.xy etc.: the independent tensor elements (a change of I_xy moves I[0][1] and
 *   I[1][0]); q.s etc.: the quaternion as a free 4-vector, qdot and qddot likewise. A
 *   physical perturbation (dq, dqdot, dqddot) keeps |q| = 1, q.qdot = 0 and
 *   q.qddot + |qdot|^2 = 0: q.dq = 0, dq.qdot + q.dqdot = 0 and
 *   dq.qddot + q.dqddot + 2 qdot.dqdot = 0 (projecting dq alone is not enough: off those
 *   directions the lean and paper forms, equal on the manifold, differ).
 */
enum {
  full_body_jacobian_loads_N_IN = 15,
  full_body_jacobian_loads_N_OUT = 1,
  full_body_jacobian_loads_IN_p = 0,
  full_body_jacobian_loads_SIZE_IN_p = 45,
  full_body_jacobian_loads_PER_FRAME_IN_p = 1,
  full_body_jacobian_loads_IN_pddot = 1,
  full_body_jacobian_loads_SIZE_IN_pddot = 45,
  full_body_jacobian_loads_PER_FRAME_IN_pddot = 1,
  full_body_jacobian_loads_IN_q = 2,
  full_body_jacobian_loads_SIZE_IN_q = 60,
  full_body_jacobian_loads_PER_FRAME_IN_q = 1,
  full_body_jacobian_loads_IN_qdot = 3,
  full_body_jacobian_loads_SIZE_IN_qdot = 60,
  full_body_jacobian_loads_PER_FRAME_IN_qdot = 1,
  full_body_jacobian_loads_IN_qddot = 4,
  full_body_jacobian_loads_SIZE_IN_qddot = 60,
  full_body_jacobian_loads_PER_FRAME_IN_qddot = 1,
  full_body_jacobian_loads_IN_gravity = 5,
  full_body_jacobian_loads_SIZE_IN_gravity = 3,
  full_body_jacobian_loads_PER_FRAME_IN_gravity = 0,
  full_body_jacobian_loads_IN_mass = 6,
  full_body_jacobian_loads_SIZE_IN_mass = 15,
  full_body_jacobian_loads_PER_FRAME_IN_mass = 0,
  full_body_jacobian_loads_IN_com = 7,
  full_body_jacobian_loads_SIZE_IN_com = 45,
  full_body_jacobian_loads_PER_FRAME_IN_com = 0,
  full_body_jacobian_loads_IN_inertia = 8,
  full_body_jacobian_loads_SIZE_IN_inertia = 90,
  full_body_jacobian_loads_PER_FRAME_IN_inertia = 0,
  full_body_jacobian_loads_IN_cop_plate_r = 9,
  full_body_jacobian_loads_SIZE_IN_cop_plate_r = 3,
  full_body_jacobian_loads_PER_FRAME_IN_cop_plate_r = 1,
  full_body_jacobian_loads_IN_grf_plate_r = 10,
  full_body_jacobian_loads_SIZE_IN_grf_plate_r = 3,
  full_body_jacobian_loads_PER_FRAME_IN_grf_plate_r = 1,
  full_body_jacobian_loads_IN_grm_plate_r = 11,
  full_body_jacobian_loads_SIZE_IN_grm_plate_r = 3,
  full_body_jacobian_loads_PER_FRAME_IN_grm_plate_r = 1,
  full_body_jacobian_loads_IN_cop_plate_l = 12,
  full_body_jacobian_loads_SIZE_IN_cop_plate_l = 3,
  full_body_jacobian_loads_PER_FRAME_IN_cop_plate_l = 1,
  full_body_jacobian_loads_IN_grf_plate_l = 13,
  full_body_jacobian_loads_SIZE_IN_grf_plate_l = 3,
  full_body_jacobian_loads_PER_FRAME_IN_grf_plate_l = 1,
  full_body_jacobian_loads_IN_grm_plate_l = 14,
  full_body_jacobian_loads_SIZE_IN_grm_plate_l = 3,
  full_body_jacobian_loads_PER_FRAME_IN_grm_plate_l = 1,
  full_body_jacobian_loads_OUT_J = 0,
  full_body_jacobian_loads_SIZE_OUT_J = 1620
};

/* ------------------------------------------------------------------------------------------
 * full_body_regressor: inertial-parameter regressor: W = Y pi + W_loads
 *
 *   in  slot          shape      size  layout     frame     unit      meaning
 *    0  p             3x15         45  per frame  ICS       m         proximal point P_i
 *    1  pddot         3x15         45  per frame  ICS       m/s^2     acceleration of P_i
 *    2  q             4x15         60  per frame  SCS->ICS  1         unit quaternion, scalar first
 *    3  qdot          4x15         60  per frame  -         1/s       first time derivative of q
 *    4  qddot         4x15         60  per frame  -         1/s^2     second time derivative of q
 *    5  gravity       3x1           3  constant   ICS       m/s^2     gravity
 *    6  cop_plate_r   3x1           3  per frame  ICS       m         point of application of load plate_r
 *    7  grf_plate_r   3x1           3  per frame  ICS       N         force ON the segment BY load plate_r
 *    8  grm_plate_r   3x1           3  per frame  ICS       N*m       moment of load plate_r about its cop
 *    9  cop_plate_l   3x1           3  per frame  ICS       m         point of application of load plate_l
 *   10  grf_plate_l   3x1           3  per frame  ICS       N         force ON the segment BY load plate_l
 *   11  grm_plate_l   3x1           3  per frame  ICS       N*m       moment of load plate_l about its cop
 *
 *   out slot          shape      size  layout     frame     unit      meaning
 *    0  Y             90x150    13500  per frame  ICS       mixed     regressor dW/dpi: rows and columns listed below
 *    1  W_loads       90x1         90  per frame  ICS       N, N*m    external loads carried to each proximal point (rows as Y)
 *   Operations per frame: 5736.
 *
 *   Y per frame: dense column-major 90 x 150 (13500 values: entry (row, col) at col*90 + row); 1971 structural nonzeros of 13500.
 *   W_loads per frame: dense column-major 90 x 1 (90 values: entry (row, col) at col*90 + row); 90 structural nonzeros of 90.
 *   Rows: 0:r_foot.F.x 1:r_foot.F.y 2:r_foot.F.z 3:r_foot.M.x 4:r_foot.M.y 5:r_foot.M.z
 *         6:r_shank.F.x 7:r_shank.F.y 8:r_shank.F.z 9:r_shank.M.x 10:r_shank.M.y 11:r_shank.M.z
 *         12:r_thigh.F.x 13:r_thigh.F.y 14:r_thigh.F.z 15:r_thigh.M.x 16:r_thigh.M.y
 *         17:r_thigh.M.z 18:l_foot.F.x 19:l_foot.F.y 20:l_foot.F.z 21:l_foot.M.x 22:l_foot.M.y
 *         23:l_foot.M.z 24:l_shank.F.x 25:l_shank.F.y 26:l_shank.F.z 27:l_shank.M.x
 *         28:l_shank.M.y 29:l_shank.M.z 30:l_thigh.F.x 31:l_thigh.F.y 32:l_thigh.F.z
 *         33:l_thigh.M.x 34:l_thigh.M.y 35:l_thigh.M.z 36:r_hand.F.x 37:r_hand.F.y 38:r_hand.F.z
 *         39:r_hand.M.x 40:r_hand.M.y 41:r_hand.M.z 42:r_forearm.F.x 43:r_forearm.F.y
 *         44:r_forearm.F.z 45:r_forearm.M.x 46:r_forearm.M.y 47:r_forearm.M.z 48:r_arm.F.x
 *         49:r_arm.F.y 50:r_arm.F.z 51:r_arm.M.x 52:r_arm.M.y 53:r_arm.M.z 54:l_hand.F.x
 *         55:l_hand.F.y 56:l_hand.F.z 57:l_hand.M.x 58:l_hand.M.y 59:l_hand.M.z 60:l_forearm.F.x
 *         61:l_forearm.F.y 62:l_forearm.F.z 63:l_forearm.M.x 64:l_forearm.M.y 65:l_forearm.M.z
 *         66:l_arm.F.x 67:l_arm.F.y 68:l_arm.F.z 69:l_arm.M.x 70:l_arm.M.y 71:l_arm.M.z
 *         72:head.F.x 73:head.F.y 74:head.F.z 75:head.M.x 76:head.M.y 77:head.M.z 78:torso.F.x
 *         79:torso.F.y 80:torso.F.z 81:torso.M.x 82:torso.M.y 83:torso.M.z 84:pelvis.F.x
 *         85:pelvis.F.y 86:pelvis.F.z 87:pelvis.M.x 88:pelvis.M.y 89:pelvis.M.z
 *   Columns of Y (pi_i per segment): 0:r_foot.mass 1:r_foot.mcom.x 2:r_foot.mcom.y
 *                                    3:r_foot.mcom.z 4:r_foot.inertia_P.xx 5:r_foot.inertia_P.yy
 *                                    6:r_foot.inertia_P.zz 7:r_foot.inertia_P.xy
 *                                    8:r_foot.inertia_P.xz 9:r_foot.inertia_P.yz 10:r_shank.mass
 *                                    11:r_shank.mcom.x 12:r_shank.mcom.y 13:r_shank.mcom.z
 *                                    14:r_shank.inertia_P.xx 15:r_shank.inertia_P.yy
 *                                    16:r_shank.inertia_P.zz 17:r_shank.inertia_P.xy
 *                                    18:r_shank.inertia_P.xz 19:r_shank.inertia_P.yz
 *                                    20:r_thigh.mass 21:r_thigh.mcom.x 22:r_thigh.mcom.y
 *                                    23:r_thigh.mcom.z 24:r_thigh.inertia_P.xx
 *                                    25:r_thigh.inertia_P.yy 26:r_thigh.inertia_P.zz
 *                                    27:r_thigh.inertia_P.xy 28:r_thigh.inertia_P.xz
 *                                    29:r_thigh.inertia_P.yz 30:l_foot.mass 31:l_foot.mcom.x
 *                                    32:l_foot.mcom.y 33:l_foot.mcom.z 34:l_foot.inertia_P.xx
 *                                    35:l_foot.inertia_P.yy 36:l_foot.inertia_P.zz
 *                                    37:l_foot.inertia_P.xy 38:l_foot.inertia_P.xz
 *                                    39:l_foot.inertia_P.yz 40:l_shank.mass 41:l_shank.mcom.x
 *                                    42:l_shank.mcom.y 43:l_shank.mcom.z 44:l_shank.inertia_P.xx
 *                                    45:l_shank.inertia_P.yy 46:l_shank.inertia_P.zz
 *                                    47:l_shank.inertia_P.xy 48:l_shank.inertia_P.xz
 *                                    49:l_shank.inertia_P.yz 50:l_thigh.mass 51:l_thigh.mcom.x
 *                                    52:l_thigh.mcom.y 53:l_thigh.mcom.z 54:l_thigh.inertia_P.xx
 *                                    55:l_thigh.inertia_P.yy 56:l_thigh.inertia_P.zz
 *                                    57:l_thigh.inertia_P.xy 58:l_thigh.inertia_P.xz
 *                                    59:l_thigh.inertia_P.yz 60:r_hand.mass 61:r_hand.mcom.x
 *                                    62:r_hand.mcom.y 63:r_hand.mcom.z 64:r_hand.inertia_P.xx
 *                                    65:r_hand.inertia_P.yy 66:r_hand.inertia_P.zz
 *                                    67:r_hand.inertia_P.xy 68:r_hand.inertia_P.xz
 *                                    69:r_hand.inertia_P.yz 70:r_forearm.mass
 *                                    71:r_forearm.mcom.x 72:r_forearm.mcom.y 73:r_forearm.mcom.z
 *                                    74:r_forearm.inertia_P.xx 75:r_forearm.inertia_P.yy
 *                                    76:r_forearm.inertia_P.zz 77:r_forearm.inertia_P.xy
 *                                    78:r_forearm.inertia_P.xz 79:r_forearm.inertia_P.yz
 *                                    80:r_arm.mass 81:r_arm.mcom.x 82:r_arm.mcom.y
 *                                    83:r_arm.mcom.z 84:r_arm.inertia_P.xx 85:r_arm.inertia_P.yy
 *                                    86:r_arm.inertia_P.zz 87:r_arm.inertia_P.xy
 *                                    88:r_arm.inertia_P.xz 89:r_arm.inertia_P.yz 90:l_hand.mass
 *                                    91:l_hand.mcom.x 92:l_hand.mcom.y 93:l_hand.mcom.z
 *                                    94:l_hand.inertia_P.xx 95:l_hand.inertia_P.yy
 *                                    96:l_hand.inertia_P.zz 97:l_hand.inertia_P.xy
 *                                    98:l_hand.inertia_P.xz 99:l_hand.inertia_P.yz
 *                                    100:l_forearm.mass 101:l_forearm.mcom.x
 *                                    102:l_forearm.mcom.y 103:l_forearm.mcom.z
 *                                    104:l_forearm.inertia_P.xx 105:l_forearm.inertia_P.yy
 *                                    106:l_forearm.inertia_P.zz 107:l_forearm.inertia_P.xy
 *                                    108:l_forearm.inertia_P.xz 109:l_forearm.inertia_P.yz
 *                                    110:l_arm.mass 111:l_arm.mcom.x 112:l_arm.mcom.y
 *                                    113:l_arm.mcom.z 114:l_arm.inertia_P.xx
 *                                    115:l_arm.inertia_P.yy 116:l_arm.inertia_P.zz
 *                                    117:l_arm.inertia_P.xy 118:l_arm.inertia_P.xz
 *                                    119:l_arm.inertia_P.yz 120:head.mass 121:head.mcom.x
 *                                    122:head.mcom.y 123:head.mcom.z 124:head.inertia_P.xx
 *                                    125:head.inertia_P.yy 126:head.inertia_P.zz
 *                                    127:head.inertia_P.xy 128:head.inertia_P.xz
 *                                    129:head.inertia_P.yz 130:torso.mass 131:torso.mcom.x
 *                                    132:torso.mcom.y 133:torso.mcom.z 134:torso.inertia_P.xx
 *                                    135:torso.inertia_P.yy 136:torso.inertia_P.zz
 *                                    137:torso.inertia_P.xy 138:torso.inertia_P.xz
 *                                    139:torso.inertia_P.yz 140:pelvis.mass 141:pelvis.mcom.x
 *                                    142:pelvis.mcom.y 143:pelvis.mcom.z 144:pelvis.inertia_P.xx
 *                                    145:pelvis.inertia_P.yy 146:pelvis.inertia_P.zz
 *                                    147:pelvis.inertia_P.xy 148:pelvis.inertia_P.xz
 *                                    149:pelvis.inertia_P.yz
 *   pi_i = (m, m c, I_P): I_P the inertia about P_i in the SCS, tensor elements; exact for
 *   unit quaternions. W_loads: the wrench of the massless chain (rows as Y).
 */
enum {
  full_body_regressor_N_IN = 12,
  full_body_regressor_N_OUT = 2,
  full_body_regressor_IN_p = 0,
  full_body_regressor_SIZE_IN_p = 45,
  full_body_regressor_PER_FRAME_IN_p = 1,
  full_body_regressor_IN_pddot = 1,
  full_body_regressor_SIZE_IN_pddot = 45,
  full_body_regressor_PER_FRAME_IN_pddot = 1,
  full_body_regressor_IN_q = 2,
  full_body_regressor_SIZE_IN_q = 60,
  full_body_regressor_PER_FRAME_IN_q = 1,
  full_body_regressor_IN_qdot = 3,
  full_body_regressor_SIZE_IN_qdot = 60,
  full_body_regressor_PER_FRAME_IN_qdot = 1,
  full_body_regressor_IN_qddot = 4,
  full_body_regressor_SIZE_IN_qddot = 60,
  full_body_regressor_PER_FRAME_IN_qddot = 1,
  full_body_regressor_IN_gravity = 5,
  full_body_regressor_SIZE_IN_gravity = 3,
  full_body_regressor_PER_FRAME_IN_gravity = 0,
  full_body_regressor_IN_cop_plate_r = 6,
  full_body_regressor_SIZE_IN_cop_plate_r = 3,
  full_body_regressor_PER_FRAME_IN_cop_plate_r = 1,
  full_body_regressor_IN_grf_plate_r = 7,
  full_body_regressor_SIZE_IN_grf_plate_r = 3,
  full_body_regressor_PER_FRAME_IN_grf_plate_r = 1,
  full_body_regressor_IN_grm_plate_r = 8,
  full_body_regressor_SIZE_IN_grm_plate_r = 3,
  full_body_regressor_PER_FRAME_IN_grm_plate_r = 1,
  full_body_regressor_IN_cop_plate_l = 9,
  full_body_regressor_SIZE_IN_cop_plate_l = 3,
  full_body_regressor_PER_FRAME_IN_cop_plate_l = 1,
  full_body_regressor_IN_grf_plate_l = 10,
  full_body_regressor_SIZE_IN_grf_plate_l = 3,
  full_body_regressor_PER_FRAME_IN_grf_plate_l = 1,
  full_body_regressor_IN_grm_plate_l = 11,
  full_body_regressor_SIZE_IN_grm_plate_l = 3,
  full_body_regressor_PER_FRAME_IN_grm_plate_l = 1,
  full_body_regressor_OUT_Y = 0,
  full_body_regressor_SIZE_OUT_Y = 13500,
  full_body_regressor_OUT_W_loads = 1,
  full_body_regressor_SIZE_OUT_W_loads = 90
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

int full_body_jacobian_bsp(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int full_body_jacobian_bsp_checkout(void);
void full_body_jacobian_bsp_release(int mem);
void full_body_jacobian_bsp_incref(void);
void full_body_jacobian_bsp_decref(void);
casadi_int full_body_jacobian_bsp_n_in(void);
casadi_int full_body_jacobian_bsp_n_out(void);
casadi_real full_body_jacobian_bsp_default_in(casadi_int i);
const char* full_body_jacobian_bsp_name_in(casadi_int i);
const char* full_body_jacobian_bsp_name_out(casadi_int i);
const casadi_int* full_body_jacobian_bsp_sparsity_in(casadi_int i);
const casadi_int* full_body_jacobian_bsp_sparsity_out(casadi_int i);
int full_body_jacobian_bsp_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int full_body_jacobian_bsp_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define full_body_jacobian_bsp_SZ_ARG 15
#define full_body_jacobian_bsp_SZ_RES 1
#define full_body_jacobian_bsp_SZ_IW 0
#define full_body_jacobian_bsp_SZ_W 0
int full_body_jacobian_kinematics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int full_body_jacobian_kinematics_checkout(void);
void full_body_jacobian_kinematics_release(int mem);
void full_body_jacobian_kinematics_incref(void);
void full_body_jacobian_kinematics_decref(void);
casadi_int full_body_jacobian_kinematics_n_in(void);
casadi_int full_body_jacobian_kinematics_n_out(void);
casadi_real full_body_jacobian_kinematics_default_in(casadi_int i);
const char* full_body_jacobian_kinematics_name_in(casadi_int i);
const char* full_body_jacobian_kinematics_name_out(casadi_int i);
const casadi_int* full_body_jacobian_kinematics_sparsity_in(casadi_int i);
const casadi_int* full_body_jacobian_kinematics_sparsity_out(casadi_int i);
int full_body_jacobian_kinematics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int full_body_jacobian_kinematics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define full_body_jacobian_kinematics_SZ_ARG 15
#define full_body_jacobian_kinematics_SZ_RES 1
#define full_body_jacobian_kinematics_SZ_IW 0
#define full_body_jacobian_kinematics_SZ_W 0
int full_body_jacobian_loads(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int full_body_jacobian_loads_checkout(void);
void full_body_jacobian_loads_release(int mem);
void full_body_jacobian_loads_incref(void);
void full_body_jacobian_loads_decref(void);
casadi_int full_body_jacobian_loads_n_in(void);
casadi_int full_body_jacobian_loads_n_out(void);
casadi_real full_body_jacobian_loads_default_in(casadi_int i);
const char* full_body_jacobian_loads_name_in(casadi_int i);
const char* full_body_jacobian_loads_name_out(casadi_int i);
const casadi_int* full_body_jacobian_loads_sparsity_in(casadi_int i);
const casadi_int* full_body_jacobian_loads_sparsity_out(casadi_int i);
int full_body_jacobian_loads_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int full_body_jacobian_loads_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define full_body_jacobian_loads_SZ_ARG 15
#define full_body_jacobian_loads_SZ_RES 1
#define full_body_jacobian_loads_SZ_IW 0
#define full_body_jacobian_loads_SZ_W 0
int full_body_regressor(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int full_body_regressor_checkout(void);
void full_body_regressor_release(int mem);
void full_body_regressor_incref(void);
void full_body_regressor_decref(void);
casadi_int full_body_regressor_n_in(void);
casadi_int full_body_regressor_n_out(void);
casadi_real full_body_regressor_default_in(casadi_int i);
const char* full_body_regressor_name_in(casadi_int i);
const char* full_body_regressor_name_out(casadi_int i);
const casadi_int* full_body_regressor_sparsity_in(casadi_int i);
const casadi_int* full_body_regressor_sparsity_out(casadi_int i);
int full_body_regressor_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int full_body_regressor_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define full_body_regressor_SZ_ARG 12
#define full_body_regressor_SZ_RES 2
#define full_body_regressor_SZ_IW 0
#define full_body_regressor_SZ_W 0
void full_body_derivatives__casadi_version(int* major, int* minor, int* patch);
int full_body_derivatives__casadi_int_size(void);
int full_body_derivatives__casadi_real_size(void);
#ifdef __cplusplus
} /* extern "C" */
#endif

/* The structural nonzeros of full_body_jacobian_bsp's output J (90 x 150), CasADi's compressed
 * columns (0-based): column c holds the rows full_body_jacobian_bsp_J_row[full_body_jacobian_bsp_J_colind[c] ..
 * full_body_jacobian_bsp_J_colind[c + 1] - 1]. */
enum { full_body_jacobian_bsp_NNZ_OUT_J = 2016 };
static const casadi_int full_body_jacobian_bsp_J_colind[151] = {
  0, 24, 48, 72, 96, 108, 120, 132, 144, 156, 168, 186, 204, 222, 240, 249,
  258, 267, 276, 285, 294, 306, 318, 330, 342, 348, 354, 360, 366, 372, 378, 402,
  426, 450, 474, 486, 498, 510, 522, 534, 546, 564, 582, 600, 618, 627, 636, 645,
  654, 663, 672, 684, 696, 708, 720, 726, 732, 738, 744, 750, 756, 786, 816, 846,
  876, 891, 906, 921, 936, 951, 966, 990, 1014, 1038, 1062, 1074, 1086, 1098, 1110, 1122,
  1134, 1152, 1170, 1188, 1206, 1215, 1224, 1233, 1242, 1251, 1260, 1290, 1320, 1350, 1380, 1395,
  1410, 1425, 1440, 1455, 1470, 1494, 1518, 1542, 1566, 1578, 1590, 1602, 1614, 1626, 1638, 1656,
  1674, 1692, 1710, 1719, 1728, 1737, 1746, 1755, 1764, 1782, 1800, 1818, 1836, 1845, 1854, 1863,
  1872, 1881, 1890, 1902, 1914, 1926, 1938, 1944, 1950, 1956, 1962, 1968, 1974, 1980, 1986, 1992,
  1998, 2001, 2004, 2007, 2010, 2013, 2016
};
static const casadi_int full_body_jacobian_bsp_J_row[2016] = {
  0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,
  16, 17, 84, 85, 86, 87, 88, 89, 0, 1, 2, 3, 4, 5, 6, 7,
  8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89,
  0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,
  16, 17, 84, 85, 86, 87, 88, 89, 0, 1, 2, 3, 4, 5, 6, 7,
  8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89,
  3, 4, 5, 9, 10, 11, 15, 16, 17, 87, 88, 89, 3, 4, 5, 9,
  10, 11, 15, 16, 17, 87, 88, 89, 3, 4, 5, 9, 10, 11, 15, 16,
  17, 87, 88, 89, 3, 4, 5, 9, 10, 11, 15, 16, 17, 87, 88, 89,
  3, 4, 5, 9, 10, 11, 15, 16, 17, 87, 88, 89, 3, 4, 5, 9,
  10, 11, 15, 16, 17, 87, 88, 89, 6, 7, 8, 9, 10, 11, 12, 13,
  14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 6, 7, 8, 9, 10, 11,
  12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 6, 7, 8, 9,
  10, 11, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 6, 7,
  8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89,
  9, 10, 11, 15, 16, 17, 87, 88, 89, 9, 10, 11, 15, 16, 17, 87,
  88, 89, 9, 10, 11, 15, 16, 17, 87, 88, 89, 9, 10, 11, 15, 16,
  17, 87, 88, 89, 9, 10, 11, 15, 16, 17, 87, 88, 89, 9, 10, 11,
  15, 16, 17, 87, 88, 89, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87,
  88, 89, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 12, 13,
  14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 12, 13, 14, 15, 16, 17,
  84, 85, 86, 87, 88, 89, 15, 16, 17, 87, 88, 89, 15, 16, 17, 87,
  88, 89, 15, 16, 17, 87, 88, 89, 15, 16, 17, 87, 88, 89, 15, 16,
  17, 87, 88, 89, 15, 16, 17, 87, 88, 89, 18, 19, 20, 21, 22, 23,
  24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87,
  88, 89, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31,
  32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 18, 19, 20, 21, 22, 23,
  24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87,
  88, 89, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31,
  32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 21, 22, 23, 27, 28, 29,
  33, 34, 35, 87, 88, 89, 21, 22, 23, 27, 28, 29, 33, 34, 35, 87,
  88, 89, 21, 22, 23, 27, 28, 29, 33, 34, 35, 87, 88, 89, 21, 22,
  23, 27, 28, 29, 33, 34, 35, 87, 88, 89, 21, 22, 23, 27, 28, 29,
  33, 34, 35, 87, 88, 89, 21, 22, 23, 27, 28, 29, 33, 34, 35, 87,
  88, 89, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 84, 85,
  86, 87, 88, 89, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35,
  84, 85, 86, 87, 88, 89, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33,
  34, 35, 84, 85, 86, 87, 88, 89, 24, 25, 26, 27, 28, 29, 30, 31,
  32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 27, 28, 29, 33, 34, 35,
  87, 88, 89, 27, 28, 29, 33, 34, 35, 87, 88, 89, 27, 28, 29, 33,
  34, 35, 87, 88, 89, 27, 28, 29, 33, 34, 35, 87, 88, 89, 27, 28,
  29, 33, 34, 35, 87, 88, 89, 27, 28, 29, 33, 34, 35, 87, 88, 89,
  30, 31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 30, 31, 32, 33,
  34, 35, 84, 85, 86, 87, 88, 89, 30, 31, 32, 33, 34, 35, 84, 85,
  86, 87, 88, 89, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89,
  33, 34, 35, 87, 88, 89, 33, 34, 35, 87, 88, 89, 33, 34, 35, 87,
  88, 89, 33, 34, 35, 87, 88, 89, 33, 34, 35, 87, 88, 89, 33, 34,
  35, 87, 88, 89, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47,
  48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87,
  88, 89, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49,
  50, 51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89,
  36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51,
  52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 36, 37,
  38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53,
  78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 39, 40, 41, 45,
  46, 47, 51, 52, 53, 81, 82, 83, 87, 88, 89, 39, 40, 41, 45, 46,
  47, 51, 52, 53, 81, 82, 83, 87, 88, 89, 39, 40, 41, 45, 46, 47,
  51, 52, 53, 81, 82, 83, 87, 88, 89, 39, 40, 41, 45, 46, 47, 51,
  52, 53, 81, 82, 83, 87, 88, 89, 39, 40, 41, 45, 46, 47, 51, 52,
  53, 81, 82, 83, 87, 88, 89, 39, 40, 41, 45, 46, 47, 51, 52, 53,
  81, 82, 83, 87, 88, 89, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51,
  52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 42, 43,
  44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51,
  52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 42, 43,
  44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 45, 46, 47, 51, 52, 53, 81, 82, 83, 87,
  88, 89, 45, 46, 47, 51, 52, 53, 81, 82, 83, 87, 88, 89, 45, 46,
  47, 51, 52, 53, 81, 82, 83, 87, 88, 89, 45, 46, 47, 51, 52, 53,
  81, 82, 83, 87, 88, 89, 45, 46, 47, 51, 52, 53, 81, 82, 83, 87,
  88, 89, 45, 46, 47, 51, 52, 53, 81, 82, 83, 87, 88, 89, 48, 49,
  50, 51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89,
  48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87,
  88, 89, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85,
  86, 87, 88, 89, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 51, 52, 53, 81, 82, 83, 87, 88, 89, 51,
  52, 53, 81, 82, 83, 87, 88, 89, 51, 52, 53, 81, 82, 83, 87, 88,
  89, 51, 52, 53, 81, 82, 83, 87, 88, 89, 51, 52, 53, 81, 82, 83,
  87, 88, 89, 51, 52, 53, 81, 82, 83, 87, 88, 89, 54, 55, 56, 57,
  58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79,
  80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 54, 55, 56, 57, 58, 59,
  60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81,
  82, 83, 84, 85, 86, 87, 88, 89, 54, 55, 56, 57, 58, 59, 60, 61,
  62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63,
  64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84, 85,
  86, 87, 88, 89, 57, 58, 59, 63, 64, 65, 69, 70, 71, 81, 82, 83,
  87, 88, 89, 57, 58, 59, 63, 64, 65, 69, 70, 71, 81, 82, 83, 87,
  88, 89, 57, 58, 59, 63, 64, 65, 69, 70, 71, 81, 82, 83, 87, 88,
  89, 57, 58, 59, 63, 64, 65, 69, 70, 71, 81, 82, 83, 87, 88, 89,
  57, 58, 59, 63, 64, 65, 69, 70, 71, 81, 82, 83, 87, 88, 89, 57,
  58, 59, 63, 64, 65, 69, 70, 71, 81, 82, 83, 87, 88, 89, 60, 61,
  62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69,
  70, 71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 60, 61,
  62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69,
  70, 71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 63, 64,
  65, 69, 70, 71, 81, 82, 83, 87, 88, 89, 63, 64, 65, 69, 70, 71,
  81, 82, 83, 87, 88, 89, 63, 64, 65, 69, 70, 71, 81, 82, 83, 87,
  88, 89, 63, 64, 65, 69, 70, 71, 81, 82, 83, 87, 88, 89, 63, 64,
  65, 69, 70, 71, 81, 82, 83, 87, 88, 89, 63, 64, 65, 69, 70, 71,
  81, 82, 83, 87, 88, 89, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81,
  82, 83, 84, 85, 86, 87, 88, 89, 66, 67, 68, 69, 70, 71, 78, 79,
  80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 66, 67, 68, 69, 70, 71,
  78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 66, 67, 68, 69,
  70, 71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 69, 70,
  71, 81, 82, 83, 87, 88, 89, 69, 70, 71, 81, 82, 83, 87, 88, 89,
  69, 70, 71, 81, 82, 83, 87, 88, 89, 69, 70, 71, 81, 82, 83, 87,
  88, 89, 69, 70, 71, 81, 82, 83, 87, 88, 89, 69, 70, 71, 81, 82,
  83, 87, 88, 89, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81,
  82, 83, 84, 85, 86, 87, 88, 89, 72, 73, 74, 75, 76, 77, 78, 79,
  80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 72, 73, 74, 75, 76, 77,
  78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 75, 76, 77, 81,
  82, 83, 87, 88, 89, 75, 76, 77, 81, 82, 83, 87, 88, 89, 75, 76,
  77, 81, 82, 83, 87, 88, 89, 75, 76, 77, 81, 82, 83, 87, 88, 89,
  75, 76, 77, 81, 82, 83, 87, 88, 89, 75, 76, 77, 81, 82, 83, 87,
  88, 89, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 78, 79,
  80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87,
  88, 89, 81, 82, 83, 87, 88, 89, 81, 82, 83, 87, 88, 89, 81, 82,
  83, 87, 88, 89, 81, 82, 83, 87, 88, 89, 81, 82, 83, 87, 88, 89,
  81, 82, 83, 87, 88, 89, 84, 85, 86, 87, 88, 89, 84, 85, 86, 87,
  88, 89, 84, 85, 86, 87, 88, 89, 84, 85, 86, 87, 88, 89, 87, 88,
  89, 87, 88, 89, 87, 88, 89, 87, 88, 89, 87, 88, 89, 87, 88, 89
};

/* The structural nonzeros of full_body_jacobian_kinematics's output J (90 x 270), CasADi's compressed
 * columns (0-based): column c holds the rows full_body_jacobian_kinematics_J_row[full_body_jacobian_kinematics_J_colind[c] ..
 * full_body_jacobian_kinematics_J_colind[c + 1] - 1]. */
enum { full_body_jacobian_kinematics_NNZ_OUT_J = 4158 };
static const casadi_int full_body_jacobian_kinematics_J_colind[271] = {
  0, 8, 16, 24, 36, 48, 60, 84, 108, 132, 156, 180, 204, 228, 252, 276,
  300, 324, 348, 354, 360, 366, 375, 384, 393, 411, 429, 447, 465, 483, 501, 519,
  537, 555, 573, 591, 609, 613, 617, 621, 627, 633, 639, 651, 663, 675, 687, 699,
  711, 723, 735, 747, 759, 771, 783, 791, 799, 807, 819, 831, 843, 867, 891, 915,
  939, 963, 987, 1011, 1035, 1059, 1083, 1107, 1131, 1137, 1143, 1149, 1158, 1167, 1176, 1194,
  1212, 1230, 1248, 1266, 1284, 1302, 1320, 1338, 1356, 1374, 1392, 1396, 1400, 1404, 1410, 1416,
  1422, 1434, 1446, 1458, 1470, 1482, 1494, 1506, 1518, 1530, 1542, 1554, 1566, 1574, 1582, 1590,
  1605, 1620, 1635, 1665, 1695, 1725, 1755, 1785, 1815, 1845, 1875, 1905, 1935, 1965, 1995, 2003,
  2011, 2019, 2031, 2043, 2055, 2079, 2103, 2127, 2151, 2175, 2199, 2223, 2247, 2271, 2295, 2319,
  2343, 2349, 2355, 2361, 2370, 2379, 2388, 2406, 2424, 2442, 2460, 2478, 2496, 2514, 2532, 2550,
  2568, 2586, 2604, 2612, 2620, 2628, 2643, 2658, 2673, 2703, 2733, 2763, 2793, 2823, 2853, 2883,
  2913, 2943, 2973, 3003, 3033, 3041, 3049, 3057, 3069, 3081, 3093, 3117, 3141, 3165, 3189, 3213,
  3237, 3261, 3285, 3309, 3333, 3357, 3381, 3387, 3393, 3399, 3408, 3417, 3426, 3444, 3462, 3480,
  3498, 3516, 3534, 3552, 3570, 3588, 3606, 3624, 3642, 3646, 3650, 3654, 3663, 3672, 3681, 3699,
  3717, 3735, 3753, 3771, 3789, 3807, 3825, 3843, 3861, 3879, 3897, 3901, 3905, 3909, 3915, 3921,
  3927, 3939, 3951, 3963, 3975, 3987, 3999, 4011, 4023, 4035, 4047, 4059, 4071, 4073, 4075, 4077,
  4080, 4083, 4086, 4092, 4098, 4104, 4110, 4116, 4122, 4128, 4134, 4140, 4146, 4152, 4158
};
static const casadi_int full_body_jacobian_kinematics_J_row[4158] = {
  4, 5, 10, 11, 16, 17, 88, 89, 3, 5, 9, 11, 15, 17, 87, 89,
  3, 4, 9, 10, 15, 16, 87, 88, 0, 4, 5, 6, 10, 11, 12, 16,
  17, 84, 88, 89, 1, 3, 5, 7, 9, 11, 13, 15, 17, 85, 87, 89,
  2, 3, 4, 8, 9, 10, 14, 15, 16, 86, 87, 88, 0, 1, 2, 3,
  4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84, 85,
  86, 87, 88, 89, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11,
  12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 0, 1, 2, 3,
  4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84, 85,
  86, 87, 88, 89, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11,
  12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 0, 1, 2, 3,
  4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84, 85,
  86, 87, 88, 89, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11,
  12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 0, 1, 2, 3,
  4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84, 85,
  86, 87, 88, 89, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11,
  12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 0, 1, 2, 3,
  4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84, 85,
  86, 87, 88, 89, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11,
  12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 0, 1, 2, 3,
  4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84, 85,
  86, 87, 88, 89, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11,
  12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 10, 11, 16, 17,
  88, 89, 9, 11, 15, 17, 87, 89, 9, 10, 15, 16, 87, 88, 6, 10,
  11, 12, 16, 17, 84, 88, 89, 7, 9, 11, 13, 15, 17, 85, 87, 89,
  8, 9, 10, 14, 15, 16, 86, 87, 88, 6, 7, 8, 9, 10, 11, 12,
  13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 6, 7, 8, 9, 10,
  11, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 6, 7, 8,
  9, 10, 11, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 6,
  7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88,
  89, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84, 85, 86,
  87, 88, 89, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84,
  85, 86, 87, 88, 89, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16,
  17, 84, 85, 86, 87, 88, 89, 6, 7, 8, 9, 10, 11, 12, 13, 14,
  15, 16, 17, 84, 85, 86, 87, 88, 89, 6, 7, 8, 9, 10, 11, 12,
  13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 6, 7, 8, 9, 10,
  11, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 6, 7, 8,
  9, 10, 11, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 6,
  7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88,
  89, 16, 17, 88, 89, 15, 17, 87, 89, 15, 16, 87, 88, 12, 16, 17,
  84, 88, 89, 13, 15, 17, 85, 87, 89, 14, 15, 16, 86, 87, 88, 12,
  13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 12, 13, 14, 15, 16,
  17, 84, 85, 86, 87, 88, 89, 12, 13, 14, 15, 16, 17, 84, 85, 86,
  87, 88, 89, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 12,
  13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 12, 13, 14, 15, 16,
  17, 84, 85, 86, 87, 88, 89, 12, 13, 14, 15, 16, 17, 84, 85, 86,
  87, 88, 89, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 12,
  13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 12, 13, 14, 15, 16,
  17, 84, 85, 86, 87, 88, 89, 12, 13, 14, 15, 16, 17, 84, 85, 86,
  87, 88, 89, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 22,
  23, 28, 29, 34, 35, 88, 89, 21, 23, 27, 29, 33, 35, 87, 89, 21,
  22, 27, 28, 33, 34, 87, 88, 18, 22, 23, 24, 28, 29, 30, 34, 35,
  84, 88, 89, 19, 21, 23, 25, 27, 29, 31, 33, 35, 85, 87, 89, 20,
  21, 22, 26, 27, 28, 32, 33, 34, 86, 87, 88, 18, 19, 20, 21, 22,
  23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86,
  87, 88, 89, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30,
  31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 18, 19, 20, 21, 22,
  23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86,
  87, 88, 89, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30,
  31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 18, 19, 20, 21, 22,
  23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86,
  87, 88, 89, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30,
  31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 18, 19, 20, 21, 22,
  23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86,
  87, 88, 89, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30,
  31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 18, 19, 20, 21, 22,
  23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86,
  87, 88, 89, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30,
  31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 18, 19, 20, 21, 22,
  23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86,
  87, 88, 89, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30,
  31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 28, 29, 34, 35, 88,
  89, 27, 29, 33, 35, 87, 89, 27, 28, 33, 34, 87, 88, 24, 28, 29,
  30, 34, 35, 84, 88, 89, 25, 27, 29, 31, 33, 35, 85, 87, 89, 26,
  27, 28, 32, 33, 34, 86, 87, 88, 24, 25, 26, 27, 28, 29, 30, 31,
  32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 24, 25, 26, 27, 28, 29,
  30, 31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 24, 25, 26, 27,
  28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 24, 25,
  26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89,
  24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87,
  88, 89, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 84, 85,
  86, 87, 88, 89, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35,
  84, 85, 86, 87, 88, 89, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33,
  34, 35, 84, 85, 86, 87, 88, 89, 24, 25, 26, 27, 28, 29, 30, 31,
  32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 24, 25, 26, 27, 28, 29,
  30, 31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 24, 25, 26, 27,
  28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 24, 25,
  26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89,
  34, 35, 88, 89, 33, 35, 87, 89, 33, 34, 87, 88, 30, 34, 35, 84,
  88, 89, 31, 33, 35, 85, 87, 89, 32, 33, 34, 86, 87, 88, 30, 31,
  32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 30, 31, 32, 33, 34, 35,
  84, 85, 86, 87, 88, 89, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87,
  88, 89, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 30, 31,
  32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 30, 31, 32, 33, 34, 35,
  84, 85, 86, 87, 88, 89, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87,
  88, 89, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 30, 31,
  32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 30, 31, 32, 33, 34, 35,
  84, 85, 86, 87, 88, 89, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87,
  88, 89, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 46, 47,
  52, 53, 82, 83, 88, 89, 45, 47, 51, 53, 81, 83, 87, 89, 45, 46,
  51, 52, 81, 82, 87, 88, 36, 40, 41, 42, 46, 47, 48, 52, 53, 78,
  82, 83, 84, 88, 89, 37, 39, 41, 43, 45, 47, 49, 51, 53, 79, 81,
  83, 85, 87, 89, 38, 39, 40, 44, 45, 46, 50, 51, 52, 80, 81, 82,
  86, 87, 88, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48,
  49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88,
  89, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50,
  51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 36,
  37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52,
  53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 36, 37, 38,
  39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78,
  79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 36, 37, 38, 39, 40,
  41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78, 79, 80,
  81, 82, 83, 84, 85, 86, 87, 88, 89, 36, 37, 38, 39, 40, 41, 42,
  43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 36, 37, 38, 39, 40, 41, 42, 43, 44,
  45, 46, 47, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83, 84,
  85, 86, 87, 88, 89, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46,
  47, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86,
  87, 88, 89, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48,
  49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88,
  89, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50,
  51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 36,
  37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52,
  53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 36, 37, 38,
  39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78,
  79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 46, 47, 52, 53, 82,
  83, 88, 89, 45, 47, 51, 53, 81, 83, 87, 89, 45, 46, 51, 52, 81,
  82, 87, 88, 42, 46, 47, 48, 52, 53, 78, 82, 83, 84, 88, 89, 43,
  45, 47, 49, 51, 53, 79, 81, 83, 85, 87, 89, 44, 45, 46, 50, 51,
  52, 80, 81, 82, 86, 87, 88, 42, 43, 44, 45, 46, 47, 48, 49, 50,
  51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 42,
  43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 42, 43, 44, 45, 46, 47, 48, 49, 50,
  51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 42,
  43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 42, 43, 44, 45, 46, 47, 48, 49, 50,
  51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 42,
  43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 42, 43, 44, 45, 46, 47, 48, 49, 50,
  51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 42,
  43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 42, 43, 44, 45, 46, 47, 48, 49, 50,
  51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 42,
  43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 42, 43, 44, 45, 46, 47, 48, 49, 50,
  51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 42,
  43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 52, 53, 82, 83, 88, 89, 51, 53, 81,
  83, 87, 89, 51, 52, 81, 82, 87, 88, 48, 52, 53, 78, 82, 83, 84,
  88, 89, 49, 51, 53, 79, 81, 83, 85, 87, 89, 50, 51, 52, 80, 81,
  82, 86, 87, 88, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81,
  82, 83, 84, 85, 86, 87, 88, 89, 48, 49, 50, 51, 52, 53, 78, 79,
  80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 48, 49, 50, 51, 52, 53,
  78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 48, 49, 50, 51,
  52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 48, 49,
  50, 51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89,
  48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87,
  88, 89, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83, 84, 85,
  86, 87, 88, 89, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81,
  82, 83, 84, 85, 86, 87, 88, 89, 48, 49, 50, 51, 52, 53, 78, 79,
  80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 48, 49, 50, 51, 52, 53,
  78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 64, 65, 70, 71,
  82, 83, 88, 89, 63, 65, 69, 71, 81, 83, 87, 89, 63, 64, 69, 70,
  81, 82, 87, 88, 54, 58, 59, 60, 64, 65, 66, 70, 71, 78, 82, 83,
  84, 88, 89, 55, 57, 59, 61, 63, 65, 67, 69, 71, 79, 81, 83, 85,
  87, 89, 56, 57, 58, 62, 63, 64, 68, 69, 70, 80, 81, 82, 86, 87,
  88, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68,
  69, 70, 71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 54,
  55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70,
  71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 54, 55, 56,
  57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 78,
  79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 54, 55, 56, 57, 58,
  59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80,
  81, 82, 83, 84, 85, 86, 87, 88, 89, 54, 55, 56, 57, 58, 59, 60,
  61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 54, 55, 56, 57, 58, 59, 60, 61, 62,
  63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84,
  85, 86, 87, 88, 89, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64,
  65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84, 85, 86,
  87, 88, 89, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66,
  67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88,
  89, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68,
  69, 70, 71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 54,
  55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70,
  71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 54, 55, 56,
  57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 78,
  79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 54, 55, 56, 57, 58,
  59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80,
  81, 82, 83, 84, 85, 86, 87, 88, 89, 64, 65, 70, 71, 82, 83, 88,
  89, 63, 65, 69, 71, 81, 83, 87, 89, 63, 64, 69, 70, 81, 82, 87,
  88, 60, 64, 65, 66, 70, 71, 78, 82, 83, 84, 88, 89, 61, 63, 65,
  67, 69, 71, 79, 81, 83, 85, 87, 89, 62, 63, 64, 68, 69, 70, 80,
  81, 82, 86, 87, 88, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70,
  71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 60, 61, 62,
  63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84,
  85, 86, 87, 88, 89, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70,
  71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 60, 61, 62,
  63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84,
  85, 86, 87, 88, 89, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70,
  71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 60, 61, 62,
  63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84,
  85, 86, 87, 88, 89, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70,
  71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 60, 61, 62,
  63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84,
  85, 86, 87, 88, 89, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70,
  71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 60, 61, 62,
  63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84,
  85, 86, 87, 88, 89, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70,
  71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 60, 61, 62,
  63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84,
  85, 86, 87, 88, 89, 70, 71, 82, 83, 88, 89, 69, 71, 81, 83, 87,
  89, 69, 70, 81, 82, 87, 88, 66, 70, 71, 78, 82, 83, 84, 88, 89,
  67, 69, 71, 79, 81, 83, 85, 87, 89, 68, 69, 70, 80, 81, 82, 86,
  87, 88, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84, 85,
  86, 87, 88, 89, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81,
  82, 83, 84, 85, 86, 87, 88, 89, 66, 67, 68, 69, 70, 71, 78, 79,
  80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 66, 67, 68, 69, 70, 71,
  78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 66, 67, 68, 69,
  70, 71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 66, 67,
  68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89,
  66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87,
  88, 89, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84, 85,
  86, 87, 88, 89, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81,
  82, 83, 84, 85, 86, 87, 88, 89, 66, 67, 68, 69, 70, 71, 78, 79,
  80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 82, 83, 88, 89, 81, 83,
  87, 89, 81, 82, 87, 88, 72, 76, 77, 78, 82, 83, 84, 88, 89, 73,
  75, 77, 79, 81, 83, 85, 87, 89, 74, 75, 76, 80, 81, 82, 86, 87,
  88, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86,
  87, 88, 89, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84,
  85, 86, 87, 88, 89, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 72, 73, 74, 75, 76, 77, 78, 79, 80,
  81, 82, 83, 84, 85, 86, 87, 88, 89, 72, 73, 74, 75, 76, 77, 78,
  79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 72, 73, 74, 75, 76,
  77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 72, 73, 74,
  75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 72,
  73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88,
  89, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86,
  87, 88, 89, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84,
  85, 86, 87, 88, 89, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 72, 73, 74, 75, 76, 77, 78, 79, 80,
  81, 82, 83, 84, 85, 86, 87, 88, 89, 82, 83, 88, 89, 81, 83, 87,
  89, 81, 82, 87, 88, 78, 82, 83, 84, 88, 89, 79, 81, 83, 85, 87,
  89, 80, 81, 82, 86, 87, 88, 78, 79, 80, 81, 82, 83, 84, 85, 86,
  87, 88, 89, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 78,
  79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 78, 79, 80, 81, 82, 83, 84, 85, 86,
  87, 88, 89, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 78,
  79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 78, 79, 80, 81, 82, 83, 84, 85, 86,
  87, 88, 89, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 78,
  79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 88, 89, 87, 89, 87, 88, 84, 88, 89,
  85, 87, 89, 86, 87, 88, 84, 85, 86, 87, 88, 89, 84, 85, 86, 87,
  88, 89, 84, 85, 86, 87, 88, 89, 84, 85, 86, 87, 88, 89, 84, 85,
  86, 87, 88, 89, 84, 85, 86, 87, 88, 89, 84, 85, 86, 87, 88, 89,
  84, 85, 86, 87, 88, 89, 84, 85, 86, 87, 88, 89, 84, 85, 86, 87,
  88, 89, 84, 85, 86, 87, 88, 89, 84, 85, 86, 87, 88, 89
};

/* The structural nonzeros of full_body_jacobian_loads's output J (90 x 18), CasADi's compressed
 * columns (0-based): column c holds the rows full_body_jacobian_loads_J_row[full_body_jacobian_loads_J_colind[c] ..
 * full_body_jacobian_loads_J_colind[c + 1] - 1]. */
enum { full_body_jacobian_loads_NNZ_OUT_J = 144 };
static const casadi_int full_body_jacobian_loads_J_colind[19] = {
  0, 8, 16, 24, 36, 48, 60, 64, 68, 72, 80, 88, 96, 108, 120, 132,
  136, 140, 144
};
static const casadi_int full_body_jacobian_loads_J_row[144] = {
  4, 5, 10, 11, 16, 17, 88, 89, 3, 5, 9, 11, 15, 17, 87, 89,
  3, 4, 9, 10, 15, 16, 87, 88, 0, 4, 5, 6, 10, 11, 12, 16,
  17, 84, 88, 89, 1, 3, 5, 7, 9, 11, 13, 15, 17, 85, 87, 89,
  2, 3, 4, 8, 9, 10, 14, 15, 16, 86, 87, 88, 3, 9, 15, 87,
  4, 10, 16, 88, 5, 11, 17, 89, 22, 23, 28, 29, 34, 35, 88, 89,
  21, 23, 27, 29, 33, 35, 87, 89, 21, 22, 27, 28, 33, 34, 87, 88,
  18, 22, 23, 24, 28, 29, 30, 34, 35, 84, 88, 89, 19, 21, 23, 25,
  27, 29, 31, 33, 35, 85, 87, 89, 20, 21, 22, 26, 27, 28, 32, 33,
  34, 86, 87, 88, 21, 27, 33, 87, 22, 28, 34, 88, 23, 29, 35, 89
};

/* The structural nonzeros of full_body_regressor's output Y (90 x 150), CasADi's compressed
 * columns (0-based): column c holds the rows full_body_regressor_Y_row[full_body_regressor_Y_colind[c] ..
 * full_body_regressor_Y_colind[c + 1] - 1]. */
enum { full_body_regressor_NNZ_OUT_Y = 1971 };
static const casadi_int full_body_regressor_Y_colind[151] = {
  0, 21, 45, 69, 93, 105, 117, 129, 141, 153, 165, 180, 198, 216, 234, 243,
  252, 261, 270, 279, 288, 297, 309, 321, 333, 339, 345, 351, 357, 363, 369, 390,
  414, 438, 462, 474, 486, 498, 510, 522, 534, 549, 567, 585, 603, 612, 621, 630,
  639, 648, 657, 666, 678, 690, 702, 708, 714, 720, 726, 732, 738, 765, 795, 825,
  855, 870, 885, 900, 915, 930, 945, 966, 990, 1014, 1038, 1050, 1062, 1074, 1086, 1098,
  1110, 1125, 1143, 1161, 1179, 1188, 1197, 1206, 1215, 1224, 1233, 1260, 1290, 1320, 1350, 1365,
  1380, 1395, 1410, 1425, 1440, 1461, 1485, 1509, 1533, 1545, 1557, 1569, 1581, 1593, 1605, 1620,
  1638, 1656, 1674, 1683, 1692, 1701, 1710, 1719, 1728, 1743, 1761, 1779, 1797, 1806, 1815, 1824,
  1833, 1842, 1851, 1860, 1872, 1884, 1896, 1902, 1908, 1914, 1920, 1926, 1932, 1935, 1941, 1947,
  1953, 1956, 1959, 1962, 1965, 1968, 1971
};
static const casadi_int full_body_regressor_Y_row[1971] = {
  0, 1, 2, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84,
  85, 86, 87, 88, 89, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10,
  11, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 0, 1, 2,
  3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 84,
  85, 86, 87, 88, 89, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10,
  11, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 3, 4, 5,
  9, 10, 11, 15, 16, 17, 87, 88, 89, 3, 4, 5, 9, 10, 11, 15,
  16, 17, 87, 88, 89, 3, 4, 5, 9, 10, 11, 15, 16, 17, 87, 88,
  89, 3, 4, 5, 9, 10, 11, 15, 16, 17, 87, 88, 89, 3, 4, 5,
  9, 10, 11, 15, 16, 17, 87, 88, 89, 3, 4, 5, 9, 10, 11, 15,
  16, 17, 87, 88, 89, 6, 7, 8, 12, 13, 14, 15, 16, 17, 84, 85,
  86, 87, 88, 89, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17,
  84, 85, 86, 87, 88, 89, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,
  16, 17, 84, 85, 86, 87, 88, 89, 6, 7, 8, 9, 10, 11, 12, 13,
  14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 9, 10, 11, 15, 16, 17,
  87, 88, 89, 9, 10, 11, 15, 16, 17, 87, 88, 89, 9, 10, 11, 15,
  16, 17, 87, 88, 89, 9, 10, 11, 15, 16, 17, 87, 88, 89, 9, 10,
  11, 15, 16, 17, 87, 88, 89, 9, 10, 11, 15, 16, 17, 87, 88, 89,
  12, 13, 14, 84, 85, 86, 87, 88, 89, 12, 13, 14, 15, 16, 17, 84,
  85, 86, 87, 88, 89, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88,
  89, 12, 13, 14, 15, 16, 17, 84, 85, 86, 87, 88, 89, 15, 16, 17,
  87, 88, 89, 15, 16, 17, 87, 88, 89, 15, 16, 17, 87, 88, 89, 15,
  16, 17, 87, 88, 89, 15, 16, 17, 87, 88, 89, 15, 16, 17, 87, 88,
  89, 18, 19, 20, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35,
  84, 85, 86, 87, 88, 89, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27,
  28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 18, 19,
  20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35,
  84, 85, 86, 87, 88, 89, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27,
  28, 29, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 21, 22,
  23, 27, 28, 29, 33, 34, 35, 87, 88, 89, 21, 22, 23, 27, 28, 29,
  33, 34, 35, 87, 88, 89, 21, 22, 23, 27, 28, 29, 33, 34, 35, 87,
  88, 89, 21, 22, 23, 27, 28, 29, 33, 34, 35, 87, 88, 89, 21, 22,
  23, 27, 28, 29, 33, 34, 35, 87, 88, 89, 21, 22, 23, 27, 28, 29,
  33, 34, 35, 87, 88, 89, 24, 25, 26, 30, 31, 32, 33, 34, 35, 84,
  85, 86, 87, 88, 89, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34,
  35, 84, 85, 86, 87, 88, 89, 24, 25, 26, 27, 28, 29, 30, 31, 32,
  33, 34, 35, 84, 85, 86, 87, 88, 89, 24, 25, 26, 27, 28, 29, 30,
  31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 27, 28, 29, 33, 34,
  35, 87, 88, 89, 27, 28, 29, 33, 34, 35, 87, 88, 89, 27, 28, 29,
  33, 34, 35, 87, 88, 89, 27, 28, 29, 33, 34, 35, 87, 88, 89, 27,
  28, 29, 33, 34, 35, 87, 88, 89, 27, 28, 29, 33, 34, 35, 87, 88,
  89, 30, 31, 32, 84, 85, 86, 87, 88, 89, 30, 31, 32, 33, 34, 35,
  84, 85, 86, 87, 88, 89, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87,
  88, 89, 30, 31, 32, 33, 34, 35, 84, 85, 86, 87, 88, 89, 33, 34,
  35, 87, 88, 89, 33, 34, 35, 87, 88, 89, 33, 34, 35, 87, 88, 89,
  33, 34, 35, 87, 88, 89, 33, 34, 35, 87, 88, 89, 33, 34, 35, 87,
  88, 89, 36, 37, 38, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52,
  53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 36, 37, 38,
  39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78,
  79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 36, 37, 38, 39, 40,
  41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78, 79, 80,
  81, 82, 83, 84, 85, 86, 87, 88, 89, 36, 37, 38, 39, 40, 41, 42,
  43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 39, 40, 41, 45, 46, 47, 51, 52, 53,
  81, 82, 83, 87, 88, 89, 39, 40, 41, 45, 46, 47, 51, 52, 53, 81,
  82, 83, 87, 88, 89, 39, 40, 41, 45, 46, 47, 51, 52, 53, 81, 82,
  83, 87, 88, 89, 39, 40, 41, 45, 46, 47, 51, 52, 53, 81, 82, 83,
  87, 88, 89, 39, 40, 41, 45, 46, 47, 51, 52, 53, 81, 82, 83, 87,
  88, 89, 39, 40, 41, 45, 46, 47, 51, 52, 53, 81, 82, 83, 87, 88,
  89, 42, 43, 44, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51,
  52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 42, 43,
  44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51,
  52, 53, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 45, 46,
  47, 51, 52, 53, 81, 82, 83, 87, 88, 89, 45, 46, 47, 51, 52, 53,
  81, 82, 83, 87, 88, 89, 45, 46, 47, 51, 52, 53, 81, 82, 83, 87,
  88, 89, 45, 46, 47, 51, 52, 53, 81, 82, 83, 87, 88, 89, 45, 46,
  47, 51, 52, 53, 81, 82, 83, 87, 88, 89, 45, 46, 47, 51, 52, 53,
  81, 82, 83, 87, 88, 89, 48, 49, 50, 78, 79, 80, 81, 82, 83, 84,
  85, 86, 87, 88, 89, 48, 49, 50, 51, 52, 53, 78, 79, 80, 81, 82,
  83, 84, 85, 86, 87, 88, 89, 48, 49, 50, 51, 52, 53, 78, 79, 80,
  81, 82, 83, 84, 85, 86, 87, 88, 89, 48, 49, 50, 51, 52, 53, 78,
  79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 51, 52, 53, 81, 82,
  83, 87, 88, 89, 51, 52, 53, 81, 82, 83, 87, 88, 89, 51, 52, 53,
  81, 82, 83, 87, 88, 89, 51, 52, 53, 81, 82, 83, 87, 88, 89, 51,
  52, 53, 81, 82, 83, 87, 88, 89, 51, 52, 53, 81, 82, 83, 87, 88,
  89, 54, 55, 56, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71,
  78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 54, 55, 56, 57,
  58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79,
  80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 54, 55, 56, 57, 58, 59,
  60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81,
  82, 83, 84, 85, 86, 87, 88, 89, 54, 55, 56, 57, 58, 59, 60, 61,
  62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 57, 58, 59, 63, 64, 65, 69, 70, 71, 81,
  82, 83, 87, 88, 89, 57, 58, 59, 63, 64, 65, 69, 70, 71, 81, 82,
  83, 87, 88, 89, 57, 58, 59, 63, 64, 65, 69, 70, 71, 81, 82, 83,
  87, 88, 89, 57, 58, 59, 63, 64, 65, 69, 70, 71, 81, 82, 83, 87,
  88, 89, 57, 58, 59, 63, 64, 65, 69, 70, 71, 81, 82, 83, 87, 88,
  89, 57, 58, 59, 63, 64, 65, 69, 70, 71, 81, 82, 83, 87, 88, 89,
  60, 61, 62, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84,
  85, 86, 87, 88, 89, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70,
  71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 60, 61, 62,
  63, 64, 65, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83, 84,
  85, 86, 87, 88, 89, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70,
  71, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 63, 64, 65,
  69, 70, 71, 81, 82, 83, 87, 88, 89, 63, 64, 65, 69, 70, 71, 81,
  82, 83, 87, 88, 89, 63, 64, 65, 69, 70, 71, 81, 82, 83, 87, 88,
  89, 63, 64, 65, 69, 70, 71, 81, 82, 83, 87, 88, 89, 63, 64, 65,
  69, 70, 71, 81, 82, 83, 87, 88, 89, 63, 64, 65, 69, 70, 71, 81,
  82, 83, 87, 88, 89, 66, 67, 68, 78, 79, 80, 81, 82, 83, 84, 85,
  86, 87, 88, 89, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81, 82, 83,
  84, 85, 86, 87, 88, 89, 66, 67, 68, 69, 70, 71, 78, 79, 80, 81,
  82, 83, 84, 85, 86, 87, 88, 89, 66, 67, 68, 69, 70, 71, 78, 79,
  80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 69, 70, 71, 81, 82, 83,
  87, 88, 89, 69, 70, 71, 81, 82, 83, 87, 88, 89, 69, 70, 71, 81,
  82, 83, 87, 88, 89, 69, 70, 71, 81, 82, 83, 87, 88, 89, 69, 70,
  71, 81, 82, 83, 87, 88, 89, 69, 70, 71, 81, 82, 83, 87, 88, 89,
  72, 73, 74, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 72,
  73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88,
  89, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86,
  87, 88, 89, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84,
  85, 86, 87, 88, 89, 75, 76, 77, 81, 82, 83, 87, 88, 89, 75, 76,
  77, 81, 82, 83, 87, 88, 89, 75, 76, 77, 81, 82, 83, 87, 88, 89,
  75, 76, 77, 81, 82, 83, 87, 88, 89, 75, 76, 77, 81, 82, 83, 87,
  88, 89, 75, 76, 77, 81, 82, 83, 87, 88, 89, 78, 79, 80, 84, 85,
  86, 87, 88, 89, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89,
  78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 78, 79, 80, 81,
  82, 83, 84, 85, 86, 87, 88, 89, 81, 82, 83, 87, 88, 89, 81, 82,
  83, 87, 88, 89, 81, 82, 83, 87, 88, 89, 81, 82, 83, 87, 88, 89,
  81, 82, 83, 87, 88, 89, 81, 82, 83, 87, 88, 89, 84, 85, 86, 84,
  85, 86, 87, 88, 89, 84, 85, 86, 87, 88, 89, 84, 85, 86, 87, 88,
  89, 87, 88, 89, 87, 88, 89, 87, 88, 89, 87, 88, 89, 87, 88, 89,
  87, 88, 89
};
/* The structural nonzeros of full_body_regressor's output W_loads (90 x 1), CasADi's compressed
 * columns (0-based): column c holds the rows full_body_regressor_W_loads_row[full_body_regressor_W_loads_colind[c] ..
 * full_body_regressor_W_loads_colind[c + 1] - 1]. */
enum { full_body_regressor_NNZ_OUT_W_loads = 90 };
static const casadi_int full_body_regressor_W_loads_colind[2] = {
  0, 90
};
static const casadi_int full_body_regressor_W_loads_row[90] = {
  0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,
  16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31,
  32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47,
  48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63,
  64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79,
  80, 81, 82, 83, 84, 85, 86, 87, 88, 89
};

#ifdef __cplusplus
extern "C" {
#endif

/* Work arrays of full_body_jacobian_bsp_batch: *sz_iw integers and *sz_w reals (either may be 0, then the
 * pointer may be NULL), owned by the caller, one set per concurrent call. */
void full_body_jacobian_bsp_batch_work(casadi_int* sz_iw, casadi_int* sz_w);

/* Evaluate full_body_jacobian_bsp on the frames t0 <= t < t1 of batch arrays that start at frame 0:
 * in[i] is input i in the batch layout (per-frame slots: T blocks; constants: one block; NULL:
 * zeros), out[j] output j (T blocks; NULL: not written). Returns 0 on success. */
int full_body_jacobian_bsp_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
    casadi_real* const* out, casadi_int* iw, casadi_real* w);

/* Work arrays of full_body_jacobian_kinematics_batch: *sz_iw integers and *sz_w reals (either may be 0, then the
 * pointer may be NULL), owned by the caller, one set per concurrent call. */
void full_body_jacobian_kinematics_batch_work(casadi_int* sz_iw, casadi_int* sz_w);

/* Evaluate full_body_jacobian_kinematics on the frames t0 <= t < t1 of batch arrays that start at frame 0:
 * in[i] is input i in the batch layout (per-frame slots: T blocks; constants: one block; NULL:
 * zeros), out[j] output j (T blocks; NULL: not written). Returns 0 on success. */
int full_body_jacobian_kinematics_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
    casadi_real* const* out, casadi_int* iw, casadi_real* w);

/* Work arrays of full_body_jacobian_loads_batch: *sz_iw integers and *sz_w reals (either may be 0, then the
 * pointer may be NULL), owned by the caller, one set per concurrent call. */
void full_body_jacobian_loads_batch_work(casadi_int* sz_iw, casadi_int* sz_w);

/* Evaluate full_body_jacobian_loads on the frames t0 <= t < t1 of batch arrays that start at frame 0:
 * in[i] is input i in the batch layout (per-frame slots: T blocks; constants: one block; NULL:
 * zeros), out[j] output j (T blocks; NULL: not written). Returns 0 on success. */
int full_body_jacobian_loads_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
    casadi_real* const* out, casadi_int* iw, casadi_real* w);

/* Work arrays of full_body_regressor_batch: *sz_iw integers and *sz_w reals (either may be 0, then the
 * pointer may be NULL), owned by the caller, one set per concurrent call. */
void full_body_regressor_batch_work(casadi_int* sz_iw, casadi_int* sz_w);

/* Evaluate full_body_regressor on the frames t0 <= t < t1 of batch arrays that start at frame 0:
 * in[i] is input i in the batch layout (per-frame slots: T blocks; constants: one block; NULL:
 * zeros), out[j] output j (T blocks; NULL: not written). Returns 0 on success. */
int full_body_regressor_batch(casadi_int t0, casadi_int t1, const casadi_real* const* in,
    casadi_real* const* out, casadi_int* iw, casadi_real* w);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* GIDSYM_FULL_BODY_DERIVATIVES_H */
