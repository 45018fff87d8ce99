"""The conventional three-step inverse dynamics method (Dumas et al. 2004, Eqs. 1-10).

This module is an independent numpy reference for cross-checking gidsym's quaternion /
wrench recursion (docs/method.md §4) against the textbook method of docs/method.md §5:

1. Newton in the ICS: ``F_ip = m a - m g - F_id``;
2. Euler about the centre of mass in the SCS:
   ``M^s_ip = Hdot^s - M^s_id - k^s x F^s_ip - sum_j l_j^s x F^s_jd``;
3. action/reaction: the proximal wrench of a segment, reversed, is a distal wrench of its
   parent, rotated into the parent's SCS (Eqs. 6-7).

Attitude is parameterised by Cardan angles, sequence XYZ on mobile axes (the paper's choice):
``R = Rx(t1) @ Ry(t2) @ Rz(t3)`` rotates SCS vectors into the ICS. Angular velocity and
acceleration come from the angle rates (Eqs. 8-10) and the centre-of-mass acceleration from
the chain-rule second derivative of ``R``: ``a = pddot + Rddot @ c^s``. No quaternion formula
is used by :func:`inverse_dynamics_conventional`; quaternions appear only in the conversion
helpers :func:`angles_from_quaternion` and :func:`quaternion_from_xyz`.

Quaternions are scalar first, ``[qs, qx, qy, qz]``, and rotate SCS vectors into the ICS.

This module depends on numpy only and imports no other gidsym module.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "GIMBAL_LOCK_TOLERANCE",
    "rotation_xyz",
    "rotation_xyz_derivatives",
    "angular_velocity_xyz",
    "angular_acceleration_xyz",
    "angles_from_quaternion",
    "quaternion_from_xyz",
    "inverse_dynamics_conventional",
]

Array = NDArray[np.float64]

#: ``|cos t2|`` below which the XYZ sequence is declared at gimbal lock.
GIMBAL_LOCK_TOLERANCE: float = 1e-6


# --------------------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------------------


def _as_float(name: str, x: ArrayLike) -> Array:
    try:
        arr = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError) as exc:  # pragma: no cover - message only
        raise ValueError(f"{name} must be a numeric array: {exc}") from exc
    return arr


def _check_last(name: str, arr: Array, size: int) -> None:
    if arr.ndim < 1 or arr.shape[-1] != size:
        raise ValueError(f"{name} must have shape (..., {size}); got {arr.shape}")


def _check_same_shape(names: Sequence[str], arrays: Sequence[Array]) -> None:
    shape = arrays[0].shape
    for nm, a in zip(names[1:], arrays[1:]):
        if a.shape != shape:
            raise ValueError(
                f"{nm} must have the same shape as {names[0]} {shape}; got {a.shape}"
            )


def _elementary(axis: int, t: Array) -> tuple[Array, Array, Array]:
    """Elementary rotation about ``axis`` (0, 1, 2) and its first two angle derivatives.

    ``t`` has shape (...); returns three (..., 3, 3) arrays ``E(t), dE/dt, d2E/dt2``.
    """
    c, s = np.cos(t), np.sin(t)
    z, o = np.zeros_like(t), np.ones_like(t)
    if axis == 0:
        e = [[o, z, z], [z, c, -s], [z, s, c]]
        d1 = [[z, z, z], [z, -s, -c], [z, c, -s]]
        d2 = [[z, z, z], [z, -c, s], [z, -s, -c]]
    elif axis == 1:
        e = [[c, z, s], [z, o, z], [-s, z, c]]
        d1 = [[-s, z, c], [z, z, z], [-c, z, -s]]
        d2 = [[-c, z, -s], [z, z, z], [s, z, -c]]
    else:
        e = [[c, -s, z], [s, c, z], [z, z, o]]
        d1 = [[-s, -c, z], [c, -s, z], [z, z, z]]
        d2 = [[-c, s, z], [-s, -c, z], [z, z, z]]

    def stack(m: list[list[Array]]) -> Array:
        return np.stack([np.stack(row, axis=-1) for row in m], axis=-2)

    return stack(e), stack(d1), stack(d2)


def _rate_matrices(angles: Array) -> tuple[Array, Array]:
    """Cardan XYZ rate matrices: ``omega_ics = J_ics @ tdot``, ``omega_scs = J_scs @ tdot``.

    ``angles`` (..., 3) -> two (..., 3, 3) arrays.
    Columns of ``J_ics``: ``X``, ``Rx(t1) Y``, ``Rx(t1) Ry(t2) Z``, all in the ICS;
    ``J_scs = R^T J_ics`` (the paper's Eqs. 8-10).
    """
    t1, t2, t3 = angles[..., 0], angles[..., 1], angles[..., 2]
    c1, s1, c2, s2, c3, s3 = (np.cos(t1), np.sin(t1), np.cos(t2), np.sin(t2),
                              np.cos(t3), np.sin(t3))
    z, o = np.zeros_like(t1), np.ones_like(t1)
    j_ics = np.stack(
        [
            np.stack([o, z, s2], axis=-1),
            np.stack([z, c1, -s1 * c2], axis=-1),
            np.stack([z, s1, c1 * c2], axis=-1),
        ],
        axis=-2,
    )
    j_scs = np.stack(
        [
            np.stack([c2 * c3, s3, z], axis=-1),
            np.stack([-c2 * s3, c3, z], axis=-1),
            np.stack([s2, z, o], axis=-1),
        ],
        axis=-2,
    )
    return j_ics, j_scs


def _rate_matrices_dot(angles: Array, angles_dot: Array) -> tuple[Array, Array]:
    """Time derivatives of the two rate matrices of :func:`_rate_matrices`, (..., 3, 3) each."""
    t1, t2, t3 = angles[..., 0], angles[..., 1], angles[..., 2]
    d1, d2, d3 = angles_dot[..., 0], angles_dot[..., 1], angles_dot[..., 2]
    c1, s1, c2, s2, c3, s3 = (np.cos(t1), np.sin(t1), np.cos(t2), np.sin(t2),
                              np.cos(t3), np.sin(t3))
    z = np.zeros_like(t1)
    jd_ics = np.stack(
        [
            np.stack([z, z, c2 * d2], axis=-1),
            np.stack([z, -s1 * d1, -c1 * c2 * d1 + s1 * s2 * d2], axis=-1),
            np.stack([z, c1 * d1, -s1 * c2 * d1 - c1 * s2 * d2], axis=-1),
        ],
        axis=-2,
    )
    jd_scs = np.stack(
        [
            np.stack([-s2 * c3 * d2 - c2 * s3 * d3, c3 * d3, z], axis=-1),
            np.stack([s2 * s3 * d2 - c2 * c3 * d3, -s3 * d3, z], axis=-1),
            np.stack([c2 * d2, z, z], axis=-1),
        ],
        axis=-2,
    )
    return jd_ics, jd_scs


def _matvec(m: Array, v: Array) -> Array:
    return np.einsum("...ij,...j->...i", m, v)


def _qmul(a: Array, b: Array) -> Array:
    """Quaternion product (Dumas et al. 2004, Eq. A1), scalar first, (..., 4) x (..., 4) -> (..., 4)."""
    sa, va = a[..., :1], a[..., 1:]
    sb, vb = b[..., :1], b[..., 1:]
    s = sa * sb - np.sum(va * vb, axis=-1, keepdims=True)
    v = sa * vb + sb * va + np.cross(va, vb)
    return np.concatenate([s, v], axis=-1)


def _qconj(q: Array) -> Array:
    return np.concatenate([q[..., :1], -q[..., 1:]], axis=-1)


def _rotation_from_quaternion(q: Array) -> Array:
    """Attitude matrix (Dumas et al. 2004, Eq. 24), SCS -> ICS: (..., 4) -> (..., 3, 3)."""
    qs, qv = q[..., 0], q[..., 1:]
    eye = np.eye(3)
    skew = np.zeros(q.shape[:-1] + (3, 3))
    skew[..., 0, 1], skew[..., 0, 2] = -qv[..., 2], qv[..., 1]
    skew[..., 1, 0], skew[..., 1, 2] = qv[..., 2], -qv[..., 0]
    skew[..., 2, 0], skew[..., 2, 1] = -qv[..., 1], qv[..., 0]
    a = (qs**2 - np.sum(qv * qv, axis=-1))[..., None, None]
    return a * eye + 2.0 * qv[..., :, None] * qv[..., None, :] + 2.0 * qs[..., None, None] * skew


# --------------------------------------------------------------------------------------
# Cardan XYZ kinematics
# --------------------------------------------------------------------------------------


def rotation_xyz(angles: ArrayLike) -> Array:
    """Rotation matrix of the Cardan XYZ sequence on mobile axes.

    Parameters
    ----------
    angles : (..., 3)
        ``(t1, t2, t3)`` in rad: rotation about X, then about the new Y, then about the new Z.

    Returns
    -------
    R : (..., 3, 3)
        ``Rx(t1) @ Ry(t2) @ Rz(t3)``, mapping SCS components to ICS components.
    """
    a = _as_float("angles", angles)
    _check_last("angles", a, 3)
    rx, _, _ = _elementary(0, a[..., 0])
    ry, _, _ = _elementary(1, a[..., 1])
    rz, _, _ = _elementary(2, a[..., 2])
    return rx @ ry @ rz


def rotation_xyz_derivatives(
    angles: ArrayLike, angles_dot: ArrayLike, angles_ddot: ArrayLike
) -> tuple[Array, Array, Array]:
    """``R``, ``Rdot`` and ``Rddot`` of the XYZ sequence, by the chain (product) rule.

    With ``R = A B C`` (``A = Rx(t1)``, ``B = Ry(t2)``, ``C = Rz(t3)``)::

        Rdot  = A'B C + A B'C + A B C'
        Rddot = A''B C + A B''C + A B C'' + 2 (A'B'C + A'B C' + A B'C')

    where ``A' = dA/dt1 * t1dot`` and ``A'' = d2A/dt1^2 * t1dot^2 + dA/dt1 * t1ddot``, etc.

    Parameters
    ----------
    angles, angles_dot, angles_ddot : (..., 3)
        Cardan angles (rad) and their first and second time derivatives.

    Returns
    -------
    R, Rdot, Rddot : (..., 3, 3)
        SCS -> ICS rotation and its first and second time derivatives.
    """
    a = _as_float("angles", angles)
    ad = _as_float("angles_dot", angles_dot)
    add = _as_float("angles_ddot", angles_ddot)
    _check_last("angles", a, 3)
    _check_same_shape(["angles", "angles_dot", "angles_ddot"], [a, ad, add])
    fac = []
    for k in range(3):
        e, d1, d2 = _elementary(k, a[..., k])
        w = ad[..., k][..., None, None]
        wd = add[..., k][..., None, None]
        fac.append((e, d1 * w, d2 * w**2 + d1 * wd))
    (A, Ad, Add), (B, Bd, Bdd), (C, Cd, Cdd) = fac
    R = A @ B @ C
    Rd = Ad @ B @ C + A @ Bd @ C + A @ B @ Cd
    Rdd = (
        Add @ B @ C
        + A @ Bdd @ C
        + A @ B @ Cdd
        + 2.0 * (Ad @ Bd @ C + Ad @ B @ Cd + A @ Bd @ Cd)
    )
    return R, Rd, Rdd


def angular_velocity_xyz(angles: ArrayLike, angles_dot: ArrayLike) -> tuple[Array, Array]:
    """Angular velocity from Cardan XYZ angle rates (mobile axes; the paper's Eqs. 8-10).

    ``omega = t1dot X + t2dot Rx(t1) Y + t3dot Rx(t1) Ry(t2) Z``, i.e. in components::

        omega_ics = [t1dot + s2 t3dot, c1 t2dot - s1 c2 t3dot, s1 t2dot + c1 c2 t3dot]
        omega_scs = [c2 c3 t1dot + s3 t2dot, -c2 s3 t1dot + c3 t2dot, s2 t1dot + t3dot]

    with ``ck = cos tk``, ``sk = sin tk``; ``omega_scs = R^T omega_ics``.

    Parameters
    ----------
    angles, angles_dot : (..., 3)

    Returns
    -------
    omega_ics, omega_scs : (..., 3)
        Angular velocity of the SCS relative to the ICS, in ICS and in SCS components (rad/s).
    """
    a = _as_float("angles", angles)
    ad = _as_float("angles_dot", angles_dot)
    _check_last("angles", a, 3)
    _check_same_shape(["angles", "angles_dot"], [a, ad])
    j_ics, j_scs = _rate_matrices(a)
    return _matvec(j_ics, ad), _matvec(j_scs, ad)


def angular_acceleration_xyz(
    angles: ArrayLike, angles_dot: ArrayLike, angles_ddot: ArrayLike
) -> tuple[Array, Array]:
    """Angular acceleration from Cardan XYZ angles, by analytic differentiation of the rates.

    ``alpha = J(t) tddot + Jdot(t, tdot) tdot`` with ``J`` the rate matrix of
    :func:`angular_velocity_xyz`, in either frame (``d/dt omega_scs = R^T alpha_ics`` because
    ``omega x omega = 0``).

    Parameters
    ----------
    angles, angles_dot, angles_ddot : (..., 3)

    Returns
    -------
    alpha_ics, alpha_scs : (..., 3)
        Angular acceleration in ICS and SCS components (rad/s^2).
    """
    a = _as_float("angles", angles)
    ad = _as_float("angles_dot", angles_dot)
    add = _as_float("angles_ddot", angles_ddot)
    _check_last("angles", a, 3)
    _check_same_shape(["angles", "angles_dot", "angles_ddot"], [a, ad, add])
    j_ics, j_scs = _rate_matrices(a)
    jd_ics, jd_scs = _rate_matrices_dot(a, ad)
    alpha_ics = _matvec(j_ics, add) + _matvec(jd_ics, ad)
    alpha_scs = _matvec(j_scs, add) + _matvec(jd_scs, ad)
    return alpha_ics, alpha_scs


# --------------------------------------------------------------------------------------
# quaternion <-> Cardan XYZ
# --------------------------------------------------------------------------------------


def angles_from_quaternion(
    q: ArrayLike, qdot: ArrayLike, qddot: ArrayLike
) -> tuple[Array, Array, Array]:
    """Cardan XYZ angles and their exact derivatives from a quaternion and its derivatives.

    ``R(q)`` by Dumas et al. 2004, Eq. 24, then ``t2 = atan2(R02, hypot(R00, R01))`` in [-pi/2, pi/2],
    ``t1 = atan2(-R12, R22)``, ``t3 = atan2(-R01, R00)`` in (-pi, pi]. Rates from
    ``omega_ics = vec(2 qdot ⊗ q*)`` and ``alpha_ics = vec(2 qddot ⊗ q*)`` by inverting the
    ICS rate relation: ``tdot = J^-1 omega``, ``tddot = J^-1 (alpha - Jdot tdot)``
    (``det J = cos t2``).

    Parameters
    ----------
    q, qdot, qddot : (..., 4)
        Unit quaternion (scalar first, SCS -> ICS) and its first and second time derivatives
        (``qdot`` consistent with the unit norm: ``q . qdot = 0``).

    Returns
    -------
    angles, angles_dot, angles_ddot : (..., 3)

    Raises
    ------
    ValueError
        On bad shapes, a quaternion whose norm is not 1 (within 1e-6), or near gimbal lock
        (``|cos t2| < GIMBAL_LOCK_TOLERANCE``) at any sample.
    """
    qa = _as_float("q", q)
    qd = _as_float("qdot", qdot)
    qdd = _as_float("qddot", qddot)
    _check_last("q", qa, 4)
    _check_same_shape(["q", "qdot", "qddot"], [qa, qd, qdd])
    norm = np.linalg.norm(qa, axis=-1)
    if np.any(np.abs(norm - 1.0) > 1e-6):
        raise ValueError("q must be unit quaternions (|q| = 1 within 1e-6)")
    R = _rotation_from_quaternion(qa)
    c2 = np.hypot(R[..., 0, 0], R[..., 0, 1])
    if np.any(c2 < GIMBAL_LOCK_TOLERANCE):
        raise ValueError(
            "gimbal lock of the XYZ sequence: |cos t2| < "
            f"{GIMBAL_LOCK_TOLERANCE:g} at {int(np.sum(c2 < GIMBAL_LOCK_TOLERANCE))} sample(s)"
        )
    t2 = np.arctan2(R[..., 0, 2], c2)
    t1 = np.arctan2(-R[..., 1, 2], R[..., 2, 2])
    t3 = np.arctan2(-R[..., 0, 1], R[..., 0, 0])
    angles = np.stack([t1, t2, t3], axis=-1)
    qc = _qconj(qa)
    omega = 2.0 * _qmul(qd, qc)[..., 1:]
    alpha = 2.0 * _qmul(qdd, qc)[..., 1:]
    j_ics, _ = _rate_matrices(angles)
    angles_dot = np.asarray(np.linalg.solve(j_ics, omega[..., None])[..., 0], dtype=np.float64)  # no copy
    jd_ics, _ = _rate_matrices_dot(angles, angles_dot)
    rhs: Array = alpha - _matvec(jd_ics, angles_dot)
    angles_ddot = np.asarray(np.linalg.solve(j_ics, rhs[..., None])[..., 0], dtype=np.float64)
    return angles, angles_dot, angles_ddot


def quaternion_from_xyz(
    angles: ArrayLike, angles_dot: ArrayLike, angles_ddot: ArrayLike
) -> tuple[Array, Array, Array]:
    """Quaternion of the Cardan XYZ sequence and its exact first and second derivatives.

    ``q = qx(t1) ⊗ qy(t2) ⊗ qz(t3)`` with ``qk(t) = [cos(t/2), sin(t/2) e_k]``, so that
    ``R(q) = Rx(t1) Ry(t2) Rz(t3)``. Derivatives by the product rule::

        qk'  = (tdot/2) [-sin(t/2), cos(t/2) e_k]
        qk'' = (tddot/2) [-sin(t/2), cos(t/2) e_k] - (tdot^2/4) [cos(t/2), sin(t/2) e_k]
        qdot  = x'y z + x y'z + x y z'
        qddot = x''y z + x y''z + x y z'' + 2 (x'y'z + x'y z' + x y'z')

    Parameters
    ----------
    angles, angles_dot, angles_ddot : (..., 3)

    Returns
    -------
    q, qdot, qddot : (..., 4)
        Unit quaternion (scalar first, SCS -> ICS) and its time derivatives.
    """
    a = _as_float("angles", angles)
    ad = _as_float("angles_dot", angles_dot)
    add = _as_float("angles_ddot", angles_ddot)
    _check_last("angles", a, 3)
    _check_same_shape(["angles", "angles_dot", "angles_ddot"], [a, ad, add])
    fac = []
    for k in range(3):
        h = 0.5 * a[..., k]
        c, s = np.cos(h), np.sin(h)
        base = np.zeros(a.shape[:-1] + (4,))
        perp = np.zeros(a.shape[:-1] + (4,))
        base[..., 0], base[..., k + 1] = c, s  # q_k
        perp[..., 0], perp[..., k + 1] = -s, c  # d q_k / d(t/2)
        w = ad[..., k][..., None]
        wd = add[..., k][..., None]
        fac.append((base, 0.5 * w * perp, 0.5 * wd * perp - 0.25 * w**2 * base))
    (X, Xd, Xdd), (Y, Yd, Ydd), (Z, Zd, Zdd) = fac

    def m3(u: Array, v: Array, w: Array) -> Array:
        return _qmul(_qmul(u, v), w)

    q = m3(X, Y, Z)
    qd = m3(Xd, Y, Z) + m3(X, Yd, Z) + m3(X, Y, Zd)
    qdd = (
        m3(Xdd, Y, Z)
        + m3(X, Ydd, Z)
        + m3(X, Y, Zdd)
        + 2.0 * (m3(Xd, Yd, Z) + m3(Xd, Y, Zd) + m3(X, Yd, Zd))
    )
    return q, qd, qdd


# --------------------------------------------------------------------------------------
# the three-step method
# --------------------------------------------------------------------------------------


def _topological_order(parent: Sequence[int]) -> list[int]:
    """Segment indices ordered children before parents (deepest first). Validates ``parent``."""
    n = len(parent)
    depth = [-1] * n
    for i in range(n):
        path: list[int] = []
        j = i
        while j != -1 and depth[j] < 0:
            if j in path:
                raise ValueError(f"parent contains a cycle through segment {j}")
            path.append(j)
            j = parent[j]
        base = -1 if j == -1 else depth[j]
        for k in reversed(path):
            base += 1
            depth[k] = base
    return sorted(range(n), key=lambda k: (-depth[k], k))


def inverse_dynamics_conventional(
    mass: ArrayLike,
    com: ArrayLike,
    inertia: ArrayLike,
    parent: Sequence[int] | ArrayLike,
    p: ArrayLike,
    pddot: ArrayLike,
    angles: ArrayLike,
    angles_dot: ArrayLike,
    angles_ddot: ArrayLike,
    loads: Mapping[str, tuple[int, ArrayLike, ArrayLike, ArrayLike]] | None,
    gravity: ArrayLike,
    inertia_formula: Literal["full", "principal"] = "full",
) -> tuple[Array, Array]:
    """Joint wrenches by the conventional three-step method (Dumas et al. 2004, Eqs. 1-10).

    For each segment ``i``, children before parents:

    1. ``F_ip = m_i a_i - m_i g - F_id`` (ICS), with ``a_i = pddot_i + Rddot_i c_i^s`` from
       the Cardan angles by the chain rule, and ``F_id`` the sum of the forces exerted ON ``i``
       at its distal points: ``-F_jp`` for every child ``j`` (at ``P_j``) and ``grf`` for every
       load on ``i`` (at its ``cop``);
    2. in the SCS of ``i`` (all vectors rotated by ``R_i^T``)::

           M^s_ip = Hdot^s - M^s_id - k^s x F^s_ip - sum_j l_j^s x F^s_jd

       with ``k^s = -c^s`` (CoM -> P_i), ``l_j^s = R_i^T (D_j - p_i) - c^s`` (CoM -> distal
       point ``D_j``), ``M^s_id`` the sum of the distal couples (``-M_jp`` of the children,
       ``grm`` of the loads), and ``Hdot^s = I^s alpha^s + omega^s x I^s omega^s``
       (``"full"``) or the paper's Eq. 3 (``"principal"``: Euler's equations with the
       diagonal ``Ixx, Iyy, Izz`` only, products of inertia ignored);
    3. ``-[F_ip; M_ip]`` is a distal wrench of the parent, its moment rotated into the
       parent's SCS as ``-R_parent^T R_i M^s_ip`` (Eqs. 6-7).

    Parameters
    ----------
    mass : (n,)
        Segment masses (kg).
    com : (n, 3)
        Centre of mass from the proximal point ``P_i`` (SCS origin), SCS components (m).
    inertia : (n, 3, 3)
        Symmetric inertia tensors at the centre of mass, SCS components (kg m^2).
    parent : (n,) int
        Parent index of each segment, ``-1`` for a root (any order; several children
        allowed; several roots allowed, each loaded by the world).
    p, pddot : (T, n, 3)
        Position and acceleration of ``P_i``, ICS (m, m/s^2).
    angles, angles_dot, angles_ddot : (T, n, 3)
        Cardan XYZ angles of each SCS (``R_i = Rx Ry Rz``, SCS -> ICS) and their derivatives.
    loads : mapping name -> (segment, cop (T, 3), grf (T, 3), grm (T, 3)), or None
        External wrenches exerted ON ``segment`` BY the environment (e.g. the measured ground
        reaction on the foot): force ``grf`` applied at ``cop`` and moment ``grm`` about
        ``cop``, ICS. Several loads on one segment are summed. (The paper's ground wrench is
        ``F0 = -grf``, ``M0 = -grm``.) Pass zeros, not NaN, for a frame without contact.
    gravity : (3,)
        Gravitational acceleration, ICS (m/s^2), e.g. ``[0, -9.81, 0]``.
    inertia_formula : {"full", "principal"}
        How ``Hdot^s`` is formed, see step 2.

    Returns
    -------
    F, M : (T, n, 3)
        Force and moment exerted ON segment ``i`` AT ``P_i`` BY its parent (by the world for a
        root), ICS components (N, N m). ``M`` is computed in the SCS and rotated back by
        ``R_i``.
    """
    if inertia_formula not in ("full", "principal"):
        raise ValueError(
            f"inertia_formula must be 'full' or 'principal'; got {inertia_formula!r}"
        )
    m = _as_float("mass", mass)
    if m.ndim != 1:
        raise ValueError(f"mass must have shape (n,); got {m.shape}")
    n = m.shape[0]
    if n == 0:
        raise ValueError("at least one segment is required")
    c = _as_float("com", com)
    if c.shape != (n, 3):
        raise ValueError(f"com must have shape (n, 3) = ({n}, 3); got {c.shape}")
    inert = _as_float("inertia", inertia)
    if inert.shape != (n, 3, 3):
        raise ValueError(f"inertia must have shape (n, 3, 3) = ({n}, 3, 3); got {inert.shape}")
    scale = max(1.0, float(np.max(np.abs(inert))))
    if not np.allclose(inert, np.swapaxes(inert, -1, -2), rtol=0.0, atol=1e-12 * scale):
        raise ValueError("inertia tensors must be symmetric")
    par_arr = np.asarray(parent)
    if par_arr.shape != (n,) or not np.issubdtype(par_arr.dtype, np.integer):
        raise ValueError(f"parent must be an integer sequence of length n = {n}; got {parent!r}")
    par = [int(x) for x in par_arr]
    for i, j in enumerate(par):
        if j < -1 or j >= n:
            raise ValueError(f"parent[{i}] = {j} is not -1 or a segment index in [0, {n})")
        if j == i:
            raise ValueError(f"segment {i} is its own parent")
    order = _topological_order(par)

    kin_names = ["p", "pddot", "angles", "angles_dot", "angles_ddot"]
    kin = [_as_float(nm, x) for nm, x in zip(kin_names, (p, pddot, angles, angles_dot,
                                                          angles_ddot))]
    if kin[0].ndim != 3 or kin[0].shape[1:] != (n, 3):
        raise ValueError(f"p must have shape (T, n, 3) with n = {n}; got {kin[0].shape}")
    _check_same_shape(kin_names, kin)
    pa, pdd, ang, angd, angdd = kin
    T = pa.shape[0]
    g = _as_float("gravity", gravity)
    if g.shape != (3,):
        raise ValueError(f"gravity must have shape (3,); got {g.shape}")

    # loads, grouped by segment
    seg_loads: list[list[tuple[Array, Array, Array]]] = [[] for _ in range(n)]
    for name, value in (loads or {}).items():
        try:
            seg, cop, grf, grm = value
        except (TypeError, ValueError) as exc:
            raise ValueError(
                f"load {name!r} must be a tuple (segment, cop, grf, grm)"
            ) from exc
        if isinstance(seg, bool) or not isinstance(seg, (int, np.integer)) or not 0 <= seg < n:
            raise ValueError(f"load {name!r}: segment must be an index in [0, {n}); got {seg!r}")
        arrs = []
        for part, x in (("cop", cop), ("grf", grf), ("grm", grm)):
            arr = _as_float(f"load {name!r} {part}", x)
            if arr.shape != (T, 3):
                raise ValueError(
                    f"load {name!r}: {part} must have shape (T, 3) = ({T}, 3); got {arr.shape}"
                )
            arrs.append(arr)
        seg_loads[int(seg)].append((arrs[0], arrs[1], arrs[2]))

    children: list[list[int]] = [[] for _ in range(n)]
    for i, j in enumerate(par):
        if j >= 0:
            children[j].append(i)

    # kinematics, the conventional way
    R, _, Rdd = rotation_xyz_derivatives(ang, angd, angdd)  # (T, n, 3, 3)
    Rt = np.swapaxes(R, -1, -2)
    _, omega_s = angular_velocity_xyz(ang, angd)  # (T, n, 3)
    _, alpha_s = angular_acceleration_xyz(ang, angd, angdd)
    a_com = pdd + np.einsum("tnij,nj->tni", Rdd, c)

    # rate of change of angular momentum about the CoM, SCS
    if inertia_formula == "full":
        i_alpha = np.einsum("nij,tnj->tni", inert, alpha_s)
        i_omega = np.einsum("nij,tnj->tni", inert, omega_s)
        hdot_s = i_alpha + np.cross(omega_s, i_omega)
    else:
        ixx, iyy, izz = inert[:, 0, 0], inert[:, 1, 1], inert[:, 2, 2]
        wx, wy, wz = omega_s[..., 0], omega_s[..., 1], omega_s[..., 2]
        ax, ay, az = alpha_s[..., 0], alpha_s[..., 1], alpha_s[..., 2]
        hdot_s = np.stack(
            [
                ixx * ax + (izz - iyy) * wy * wz,
                iyy * ay + (ixx - izz) * wz * wx,
                izz * az + (iyy - ixx) * wx * wy,
            ],
            axis=-1,
        )

    F = np.zeros((T, n, 3))
    M_s = np.zeros((T, n, 3))  # proximal moment of each segment, in its own SCS
    for i in order:
        Rti = Rt[:, i]
        k_s = -c[i]
        f_d = np.zeros((T, 3))  # distal force sum, ICS
        m_d_s = np.zeros((T, 3))  # distal couples, SCS of i
        lever_s = np.zeros((T, 3))  # sum of l^s x F^s_d
        # step 3 of the children: action/reaction at P_j
        for j in children[i]:
            f_j = -F[:, j]
            m_j_s = -_matvec(Rti, _matvec(R[:, j], M_s[:, j]))
            l_s = _matvec(Rti, pa[:, j] - pa[:, i]) - c[i]
            f_d += f_j
            m_d_s += m_j_s
            lever_s += np.cross(l_s, _matvec(Rti, f_j))
        for cop, grf, grm in seg_loads[i]:
            l_s = _matvec(Rti, cop - pa[:, i]) - c[i]
            f_d += grf
            m_d_s += _matvec(Rti, grm)
            lever_s += np.cross(l_s, _matvec(Rti, grf))
        # step 1
        f_p = m[i] * (a_com[:, i] - g) - f_d
        # step 2
        f_p_s = _matvec(Rti, f_p)
        M_s[:, i] = hdot_s[:, i] - m_d_s - np.cross(k_s, f_p_s) - lever_s
        F[:, i] = f_p

    M = np.einsum("tnij,tnj->tni", R, M_s)
    return F, M
