"""The Pinocchio reference: gidsym's joint wrenches computed independently, by Pinocchio.

It needs the ``pin`` package (Pinocchio's Python bindings, in gidsym's ``test`` extra:
``pip install -e ".[test]"``), and it does NOT import gidsym: the tests and the benchmarks
hold gidsym's results against it. It reproduces, with Pinocchio's recursive
Newton-Euler algorithm (``pin.rnea``), the quantity gidsym computes by the
Dumas 2004 method (see ``docs/method.md`` §1-4): the wrench
exerted ON each segment AT its proximal point ``P_i`` BY its proximal
neighbour (its parent in the tree; for the root, the world), in the ICS.

Conventions (plain numpy arrays, no gidsym objects)
---------------------------------------------------
n segments, indexed ``0..n-1``; T frames.

``parent``  int sequence (n,): parent index of each segment, ``-1`` for the
            single root. Any order (a parent may have a larger index than its
            child); a topological order is computed internally.
``mass``    (n,) kg.
``com``     (n, 3) centre of mass in the segment frame (SCS), from ``P_i``
            (the SCS origin), m.
``inertia`` (n, 3, 3) full symmetric inertia tensor at the CoM, SCS axes, kg m^2.
``p``       (T, n, 3) position of ``P_i`` in the ICS; ``pdot``, ``pddot`` its
            first and second time derivatives (``pddot`` is the CLASSICAL
            acceleration of the point, d^2 p / dt^2).
``q``       (T, n, 4) unit quaternions, SCALAR FIRST ``[qs, qx, qy, qz]``,
            rotating SCS vectors into the ICS: ``[0; v_ics] = q ⊗ [0; v_scs] ⊗ q*``;
            ``qdot``, ``qddot`` (T, n, 4) their exact time derivatives, so
            ``omega_ics = vec(2 qdot ⊗ q*)`` and ``alpha_ics = vec(2 qddot ⊗ q*)``.
``loads``   dict ``name -> (segment_index, cop (T,3), grf (T,3), grm (T,3))``:
            force ``grf`` and moment ``grm`` exerted ON the segment BY the
            environment (e.g. ground on foot, the measured ground reaction),
            moment taken about the point ``cop``, everything in the ICS.
            Several loads may act on one segment.
``gravity`` (3,) ICS vector, e.g. ``[0, 0, -9.81]``.
Output      ``F, M`` (T, n, 3): wrench ON segment i AT ``P_i`` BY its parent
            (root: by the world), ICS. For a serial chain foot <- shank <- thigh
            (foot's parent is the shank, ...) these are the ankle, knee and hip
            joint force and moment.

Pinocchio model and state
-------------------------
``build_model`` gives every segment a FreeFlyer joint (6 dof) on its parent
(root: on the universe), named ``"seg<i>"``, with identity joint placement, so
the joint frame of segment i IS its SCS, origin ``P_i``. Joints are added in
topological order; ``joint_ids(model, n)`` maps segment index -> joint id.

Pinocchio state vectors (one frame): ``qpin`` (nq = 7n), ``vpin`` (nv = 6n),
``apin`` (nv = 6n), laid out by joint (``model.joints[j].idx_q / idx_v``):
- FreeFlyer configuration = ``[x, y, z, qx, qy, qz, qw]``: the placement of
  the child SCS in the parent SCS, quaternion SCALAR LAST (Pinocchio/Eigen);
- FreeFlyer velocity ``v_J = [lin; ang]`` (6,): velocity of the child frame
  relative to the parent frame, expressed in the CHILD frame;
- FreeFlyer acceleration ``a_J`` = d v_J / dt (6,).
Pinocchio's spatial velocity of body i in its own frame, ``V_i = [R^T pdot;
R^T omega]``, and spatial acceleration ``A_i = dV_i/dt = [R^T pddot -
w_b x v_b; R^T alpha]`` (a spatial, not classical, linear acceleration).
The recursion (FreeFlyer: S = identity, bias c = 0) is
``V_i = iXp V_p + v_J``, ``A_i = iXp A_p + a_J + V_i x v_J``.

``pin.rnea(model, data, q, v, a, fext)`` with gravity in ``model.gravity``
returns in ``data.f[j]`` the spatial force transmitted through joint j from
its parent to body j, in joint frame j, moment about the frame origin ``P_i``;
``fext[j]`` is the external force on body j in frame j, moment about the
origin (it enters as ``f[j] = I A + V x* I V - fext[j]``).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

__all__ = [
    "topological_order",
    "quat_mul",
    "quat_conj",
    "quat_to_matrix",
    "matrix_to_quat",
    "joint_ids",
    "build_model",
    "absolute_kinematics",
    "wrenches_from_relative",
    "wrenches_from_absolute",
    "relative_state",
    "random_case",
]


# --------------------------------------------------------------------------
# small numpy helpers (quaternions scalar first, docs/method.md §1)
# --------------------------------------------------------------------------


def topological_order(parent) -> list[int]:
    """Segment indices ordered so that every parent precedes its children.

    ``parent`` (n,) ints, -1 for the single root. Raises ``ValueError`` if
    there is not exactly one root, an index is out of range, or there is a cycle.
    """
    parent = [int(x) for x in parent]
    n = len(parent)
    roots = [i for i, pa in enumerate(parent) if pa == -1]
    if len(roots) != 1:
        raise ValueError(f"need exactly one root (parent -1), got {roots}")
    for i, pa in enumerate(parent):
        if pa != -1 and not 0 <= pa < n:
            raise ValueError(f"segment {i}: parent {pa} out of range")
        if pa == i:
            raise ValueError(f"segment {i} is its own parent")
    children: list[list[int]] = [[] for _ in range(n)]
    for i, pa in enumerate(parent):
        if pa >= 0:
            children[pa].append(i)
    order, stack = [], [roots[0]]
    while stack:
        i = stack.pop()
        order.append(i)
        stack.extend(reversed(children[i]))
    if len(order) != n:
        raise ValueError("parent array has a cycle / unreachable segments")
    return order


def quat_mul(a, b):
    """Quaternion product a ⊗ b (Eq. A1), scalar first, broadcasting over (..., 4)."""
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    sa, va = a[..., :1], a[..., 1:]
    sb, vb = b[..., :1], b[..., 1:]
    s = sa * sb - np.sum(va * vb, axis=-1, keepdims=True)
    v = sa * vb + sb * va + np.cross(va, vb)
    return np.concatenate([s, v], axis=-1)


def quat_conj(a):
    """Conjugate [s; -v] of (..., 4) scalar-first quaternions."""
    a = np.asarray(a, float)
    return np.concatenate([a[..., :1], -a[..., 1:]], axis=-1)


def quat_to_matrix(q):
    """Attitude matrix SCS -> ICS (Eq. 24) of unit scalar-first quaternions (..., 4) -> (..., 3, 3)."""
    q = np.asarray(q, float)
    s, v = q[..., 0], q[..., 1:]
    eye = np.eye(3)
    vv = np.einsum("...i,...j->...ij", v, v)
    skew = np.zeros(q.shape[:-1] + (3, 3))
    skew[..., 0, 1], skew[..., 0, 2] = -v[..., 2], v[..., 1]
    skew[..., 1, 0], skew[..., 1, 2] = v[..., 2], -v[..., 0]
    skew[..., 2, 0], skew[..., 2, 1] = -v[..., 1], v[..., 0]
    sq = (s * s - np.sum(v * v, axis=-1))[..., None, None]
    return sq * eye + 2.0 * vv + 2.0 * s[..., None, None] * skew


def matrix_to_quat(R):
    """Scalar-first unit quaternion [qs, qx, qy, qz] of one rotation matrix (3,3), qs >= 0.

    Uses Pinocchio/Eigen (``pin.Quaternion(R).coeffs()`` is x, y, z, w).
    """
    c = pin.Quaternion(np.asarray(R, float)).coeffs()  # x y z w
    q = np.array([c[3], c[0], c[1], c[2]])
    q /= np.linalg.norm(q)
    return -q if q[0] < 0 else q


def _random_unit_quat(rng):
    q = rng.standard_normal(4)
    return q / np.linalg.norm(q)


# --------------------------------------------------------------------------
# model
# --------------------------------------------------------------------------


def _joint_name(i: int) -> str:
    return f"seg{i}"


def joint_ids(model: pin.Model, n: int) -> list[int]:
    """Pinocchio joint id of each segment index 0..n-1 of a model from :func:`build_model`.

    A list of Python ints: Pinocchio's containers (``model.joints``,
    ``data.oMi``, ...) reject numpy integer indices.
    """
    ids = [int(model.getJointId(_joint_name(i))) for i in range(n)]
    if any(j >= model.njoints for j in ids):  # getJointId returns njoints if unknown
        raise ValueError("model was not built by build_model for these n segments")
    return ids


def build_model(mass, com, inertia, parent) -> pin.Model:
    """Pinocchio model of the segment tree.

    Each segment i gets a FreeFlyer joint named ``"seg<i>"`` on its parent's
    joint (root: on the universe, joint 0), with identity joint placement, and
    the body inertia ``pin.Inertia(mass[i], com[i], inertia[i])`` (CoM and
    rotational inertia at the CoM, both in the SCS = joint frame). Joints are
    added in topological order (see :func:`joint_ids`). ``model.gravity`` is
    left at Pinocchio's default; the wrench functions set it.

    mass (n,), com (n,3), inertia (n,3,3), parent (n,) with -1 for the root.
    """
    mass = np.asarray(mass, float)
    com = np.asarray(com, float)
    inertia = np.asarray(inertia, float)
    n = len(parent)
    if mass.shape != (n,) or com.shape != (n, 3) or inertia.shape != (n, 3, 3):
        raise ValueError("mass (n,), com (n,3), inertia (n,3,3) expected")
    model = pin.Model()
    jid = {-1: 0}
    for i in topological_order(parent):
        j = model.addJoint(
            jid[int(parent[i])], pin.JointModelFreeFlyer(), pin.SE3.Identity(), _joint_name(i)
        )
        jid[i] = j
        Ii = 0.5 * (inertia[i] + inertia[i].T)
        model.appendBodyToJoint(j, pin.Inertia(float(mass[i]), com[i].copy(), Ii), pin.SE3.Identity())
    return model


def _set_gravity(model, gravity):
    model.gravity = pin.Motion(np.asarray(gravity, float).reshape(3).copy(), np.zeros(3))


def _fext_frame(model, data, jids, loads, t):
    """StdVec_Force of external loads at frame t, moved to each joint origin, local coordinates.

    Requires ``data.oMi`` to be up to date for the configuration of frame t.
    """
    fext = pin.StdVec_Force()
    for _ in range(model.njoints):
        fext.append(pin.Force.Zero())
    for _name, (seg, cop, grf, grm) in loads.items():
        j = int(jids[int(seg)])
        oMi = data.oMi[j]
        R, p = oMi.rotation, oMi.translation
        f = np.asarray(grf, float)[t]
        m_p = np.asarray(grm, float)[t] + np.cross(np.asarray(cop, float)[t] - p, f)
        fext[j] = fext[j] + pin.Force(R.T @ f, R.T @ m_p)
    return fext


def _check_loads(loads, n, T):
    for name, (seg, cop, grf, grm) in loads.items():
        if not 0 <= int(seg) < n:
            raise ValueError(f"load {name!r}: segment {seg} out of range")
        for a in (cop, grf, grm):
            if np.shape(a) != (T, 3):
                raise ValueError(f"load {name!r}: arrays must be (T,3)=({T},3), got {np.shape(a)}")


# --------------------------------------------------------------------------
# forward: relative (Pinocchio) state -> absolute kinematics / wrenches
# --------------------------------------------------------------------------


def absolute_kinematics(model, n, qpin, vpin, apin) -> dict:
    """Absolute kinematics of every segment from the Pinocchio state.

    qpin (T, nq), vpin (T, nv), apin (T, nv) in Pinocchio layout (module doc).
    Returns dict of (T, n, 3) ``p, pdot, pddot`` (classical acceleration of
    P_i, ICS), (T, n, 4) ``q, qdot, qddot`` (scalar first, SCS -> ICS, exact
    derivatives), and (T, n, 3) ``omega, alpha`` (ICS).
    """
    qpin, vpin, apin = (np.atleast_2d(np.asarray(x, float)) for x in (qpin, vpin, apin))
    T = qpin.shape[0]
    jids = joint_ids(model, n)
    data = model.createData()
    out = {k: np.zeros((T, n, 3)) for k in ("p", "pdot", "pddot", "omega", "alpha")}
    out["q"] = np.zeros((T, n, 4))
    for t in range(T):
        pin.forwardKinematics(model, data, qpin[t], vpin[t], apin[t])
        for i in range(n):
            j = jids[i]
            oMi = data.oMi[j]
            R = oMi.rotation
            V, A = data.v[j], data.a[j]  # local spatial velocity / acceleration
            out["p"][t, i] = oMi.translation
            out["pdot"][t, i] = R @ V.linear
            out["pddot"][t, i] = R @ (A.linear + np.cross(V.angular, V.linear))
            out["omega"][t, i] = R @ V.angular
            out["alpha"][t, i] = R @ A.angular
            out["q"][t, i] = matrix_to_quat(R)
    zero = np.zeros((T, n, 1))
    w4 = np.concatenate([zero, out["omega"]], axis=-1)
    a4 = np.concatenate([zero, out["alpha"]], axis=-1)
    out["qdot"] = 0.5 * quat_mul(w4, out["q"])
    out["qddot"] = 0.5 * (quat_mul(a4, out["q"]) + quat_mul(w4, out["qdot"]))
    return out


def wrenches_from_relative(model, parent, qpin, vpin, apin, loads, gravity):
    """Joint wrenches by ``pin.rnea`` from a Pinocchio state.

    model: from :func:`build_model` (same ``parent``); qpin (T, nq), vpin
    (T, nv), apin (T, nv) Pinocchio layout (module doc); loads dict as in the
    module doc (ICS); gravity (3,) ICS. Sets ``model.gravity``.
    Returns F, M (T, n, 3): wrench ON segment i AT P_i BY its parent, ICS.
    """
    n = len(parent)
    jids = joint_ids(model, n)
    for i in range(n):  # model and parent array must agree
        pj = model.parents[jids[i]]
        if pj != (0 if parent[i] == -1 else jids[parent[i]]):
            raise ValueError(f"model does not match parent array at segment {i}")
    qpin, vpin, apin = (np.atleast_2d(np.asarray(x, float)) for x in (qpin, vpin, apin))
    T = qpin.shape[0]
    _check_loads(loads, n, T)
    _set_gravity(model, gravity)
    data = model.createData()
    F = np.zeros((T, n, 3))
    M = np.zeros((T, n, 3))
    for t in range(T):
        pin.forwardKinematics(model, data, qpin[t])
        fext = _fext_frame(model, data, jids, loads, t)
        pin.rnea(model, data, qpin[t], vpin[t], apin[t], fext)
        for i in range(n):
            j = jids[i]
            R = data.oMi[j].rotation
            F[t, i] = R @ data.f[j].linear
            M[t, i] = R @ data.f[j].angular
    return F, M


# --------------------------------------------------------------------------
# reverse: absolute kinematics -> relative (Pinocchio) state
# --------------------------------------------------------------------------


def relative_state(model, parent, p, pdot, pddot, q, qdot, qddot):
    """Pinocchio state (qpin, vpin, apin) from absolute segment kinematics.

    p, pdot, pddot (T, n, 3) ICS (pddot classical); q, qdot, qddot (T, n, 4)
    scalar first, exact derivatives of unit quaternions (they need not be
    exactly unit: q is normalised for the attitude, omega = vec(2 qdot ⊗ q*),
    alpha = vec(2 qddot ⊗ q*)). Returns qpin (T, nq), vpin (T, nv), apin (T, nv).

    Per segment i (frame b = SCS, R its attitude) the body-frame spatial
    velocity and acceleration are ``V = [R^T pdot; R^T omega]`` and
    ``A = [R^T pddot - w_b x v_b; R^T alpha]``. With parent P (root: universe,
    V = A = 0), relative placement ``pMi = oMp^-1 oMi``, the FreeFlyer joint
    velocity is ``v_J = V_i - pMi.actInv(V_p)`` and its acceleration
    ``a_J = A_i - pMi.actInv(A_p) - V_i x v_J``.
    """
    n = len(parent)
    p, pdot, pddot = (np.asarray(x, float).reshape(-1, n, 3) for x in (p, pdot, pddot))
    q, qdot, qddot = (np.asarray(x, float).reshape(-1, n, 4) for x in (q, qdot, qddot))
    T = p.shape[0]
    qn = q / np.linalg.norm(q, axis=-1, keepdims=True)
    R = quat_to_matrix(qn)
    omega = 2.0 * quat_mul(qdot, quat_conj(q))[..., 1:] / np.sum(q * q, axis=-1, keepdims=True)
    alpha = 2.0 * quat_mul(qddot, quat_conj(q))[..., 1:] / np.sum(q * q, axis=-1, keepdims=True)
    jids = joint_ids(model, n)
    qpin = np.zeros((T, model.nq))
    vpin = np.zeros((T, model.nv))
    apin = np.zeros((T, model.nv))
    for t in range(T):
        oM, V, A = [], [], []
        for i in range(n):
            Rt = R[t, i].T
            wb, vb = Rt @ omega[t, i], Rt @ pdot[t, i]
            oM.append(pin.SE3(R[t, i].copy(), p[t, i].copy()))
            V.append(pin.Motion(vb, wb))
            A.append(pin.Motion(Rt @ pddot[t, i] - np.cross(wb, vb), Rt @ alpha[t, i]))
        for i in range(n):
            pa = int(parent[i])
            if pa < 0:
                pMi, Vp, Ap = oM[i], pin.Motion.Zero(), pin.Motion.Zero()
            else:
                pMi, Vp, Ap = oM[pa].actInv(oM[i]), V[pa], A[pa]
            vJ = V[i] - pMi.actInv(Vp)
            aJ = A[i] - pMi.actInv(Ap) - V[i].cross(vJ)
            jm = model.joints[jids[i]]
            qpin[t, jm.idx_q : jm.idx_q + 7] = pin.SE3ToXYZQUAT(pMi)
            vpin[t, jm.idx_v : jm.idx_v + 6] = vJ.vector
            apin[t, jm.idx_v : jm.idx_v + 6] = aJ.vector
    return qpin, vpin, apin


def wrenches_from_absolute(mass, com, inertia, parent, p, pdot, pddot, q, qdot, qddot, loads, gravity):
    """Joint wrenches by ``pin.rnea`` from ABSOLUTE segment kinematics.

    Arrays as in the module doc: mass (n,), com (n,3), inertia (n,3,3),
    parent (n,), p/pdot/pddot (T,n,3), q/qdot/qddot (T,n,4) scalar first,
    loads dict (ICS), gravity (3,). Builds the model, converts to the relative
    FreeFlyer state (:func:`relative_state`) and runs
    :func:`wrenches_from_relative`. Returns F, M (T, n, 3), ICS, wrench ON
    segment i AT P_i BY its parent.
    """
    model = build_model(mass, com, inertia, parent)
    qpin, vpin, apin = relative_state(model, parent, p, pdot, pddot, q, qdot, qddot)
    return wrenches_from_relative(model, parent, qpin, vpin, apin, loads, gravity)


# --------------------------------------------------------------------------
# random test cases
# --------------------------------------------------------------------------


def random_case(mass, com, inertia, parent, load_segments, T, rng, translate=0.02, gravity=None):
    """T random states of the tree, their absolute kinematics, random loads and the expected wrenches.

    mass (n,), com (n,3), inertia (n,3,3), parent (n,); load_segments: dict
    name -> segment index (one load per name); T frames; rng a
    ``numpy.random.Generator``; translate: std (m) of the per-frame random
    joint translation added to each child's fixed offset (0 for ball joints).

    Each frame is an independent state (no time continuity). Root: position
    ~N(0, 0.5 m), random attitude, velocity ~1 m/s, angular velocity ~3 rad/s,
    accelerations ~10 m/s^2 and ~30 rad/s^2. Other segments: origin at a fixed
    random offset of 0.4 m (drawn once per segment) plus ~N(0, translate) in
    the parent frame, random relative attitude, relative angular velocity
    ~3 rad/s and acceleration ~30 rad/s^2, relative linear velocity / acceleration
    scaled by ``translate`` (x 10 / x 100). Loads: cop = CoM + ~N(0, 0.05 m),
    grf ~ 600 N against gravity + ~N(0, 100 N), grm ~N(0, 2 N m) (ICS).

    Returns a dict with the module-doc arrays ``p, pdot, pddot`` (T,n,3),
    ``q, qdot, qddot`` (T,n,4), ``gravity`` (3,), ``loads`` (dict name ->
    (seg, cop, grf, grm)), the expected ``F, M`` (T,n,3) from ``pin.rnea``,
    and extras ``model``, ``qpin`` (T,nq), ``vpin``, ``apin`` (T,nv),
    ``omega``, ``alpha`` (T,n,3) ICS.
    ``gravity`` (3,) ICS; None (default) draws 9.81 m/s^2 along a random
    one of +-X, +-Y, +-Z (the same for all frames).
    """
    n = len(parent)
    model = build_model(mass, com, inertia, parent)
    jids = joint_ids(model, n)
    if gravity is None:
        gravity = np.zeros(3)
        gravity[rng.integers(3)] = -9.81 if rng.random() < 0.7 else 9.81
    else:
        gravity = np.asarray(gravity, float).reshape(3).copy()
    offsets = rng.standard_normal((n, 3))
    offsets *= 0.4 / np.linalg.norm(offsets, axis=1, keepdims=True)
    qpin = np.zeros((T, model.nq))
    vpin = np.zeros((T, model.nv))
    apin = np.zeros((T, model.nv))
    for t in range(T):
        for i in range(n):
            jm = model.joints[jids[i]]
            Rrel = quat_to_matrix(_random_unit_quat(rng))
            if parent[i] == -1:
                trans = rng.normal(0, 0.5, 3)
                vlin, alin = rng.normal(0, 1.0, 3), rng.normal(0, 10.0, 3)
            else:
                trans = offsets[i] + rng.normal(0, 1.0, 3) * translate
                vlin = rng.normal(0, 1.0, 3) * translate * 10
                alin = rng.normal(0, 1.0, 3) * translate * 100
            qpin[t, jm.idx_q : jm.idx_q + 7] = pin.SE3ToXYZQUAT(pin.SE3(Rrel, trans))
            vpin[t, jm.idx_v : jm.idx_v + 6] = np.r_[vlin, rng.normal(0, 3.0, 3)]
            apin[t, jm.idx_v : jm.idx_v + 6] = np.r_[alin, rng.normal(0, 30.0, 3)]
    kin = absolute_kinematics(model, n, qpin, vpin, apin)
    gn = np.linalg.norm(gravity)
    up = -gravity / gn if gn > 0 else np.array([0.0, 0.0, 1.0])
    R = quat_to_matrix(kin["q"])
    loads = {}
    for name, seg in load_segments.items():
        seg = int(seg)
        c_ics = np.einsum("tij,j->ti", R[:, seg], np.asarray(com, float)[seg])
        cop = kin["p"][:, seg] + c_ics + rng.normal(0, 0.05, (T, 3))
        grf = 600.0 * up + rng.normal(0, 100.0, (T, 3))
        grm = rng.normal(0, 2.0, (T, 3))
        loads[name] = (seg, cop, grf, grm)
    F, M = wrenches_from_relative(model, parent, qpin, vpin, apin, loads, gravity)
    out = dict(kin)
    out.update(gravity=gravity, loads=loads, F=F, M=M, model=model, qpin=qpin, vpin=vpin, apin=apin)
    return out
