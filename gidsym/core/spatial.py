"""Spatial algebra on component tuples, written once for every scalar type.

Every kernel here works on *tuples of scalars*: a vector is ``(x, y, z)``, a quaternion is
``(s, x, y, z)`` (scalar first), a 3×3 matrix is a tuple of three row tuples, and a symmetric
tensor is ``(xx, yy, zz, xy, xz, yz)``. The scalars may be numpy arrays of shape (T,) (one
value per frame: the numpy reference is vectorised over frames), CasADi ``SX`` scalars (the
symbolic model) or sympy expressions (printing, checks). The kernels use nothing but ``+``,
``-`` and ``*`` on those scalars, so the very same lines build all three; this is the
``f(lib, ...)`` idea of scikit-hep/vector with the library reduced to arithmetic.

Quaternions follow docs/method.md §1: ``q = [qs, qx, qy, qz]``, unit norm, rotating SCS
vectors into the ICS: ``[0; v_ics] = q ⊗ [0; v_scs] ⊗ q*``.
"""

from __future__ import annotations

from typing import Any, Tuple

import numpy as np

Scalar = Any
Vec3 = Tuple[Scalar, Scalar, Scalar]
Quat = Tuple[Scalar, Scalar, Scalar, Scalar]
Mat3 = Tuple[Vec3, Vec3, Vec3]
Sym6 = Tuple[Scalar, Scalar, Scalar, Scalar, Scalar, Scalar]

#: Order of the six independent elements of a symmetric tensor (tensor elements, xy = I[0, 1]).
SYM6_ORDER = ("xx", "yy", "zz", "xy", "xz", "yz")

#: The (row, column) of each element of :data:`SYM6_ORDER` in the 3×3 tensor.
SYM6_INDEX = ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))


def add(a: Vec3, b: Vec3) -> Vec3:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a: Vec3, b: Vec3) -> Vec3:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def scale(k: Scalar, a: Vec3) -> Vec3:
    return (k * a[0], k * a[1], k * a[2])


def neg(a: Vec3) -> Vec3:
    return (-a[0], -a[1], -a[2])


def dot(a: Vec3, b: Vec3) -> Scalar:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a: Vec3, b: Vec3) -> Vec3:
    """``a × b`` (the skew matrix of Eq. A3 applied: ``ã b``)."""
    return (
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    )


def quat_mul(a: Quat, b: Quat) -> Quat:
    """Quaternion product (Eq. A1): ``[s1 s2 − v1·v2 ; s1 v2 + s2 v1 + v1 × v2]``."""
    s1, v1 = a[0], (a[1], a[2], a[3])
    s2, v2 = b[0], (b[1], b[2], b[3])
    c = cross(v1, v2)
    return (
        s1 * s2 - dot(v1, v2),
        s1 * v2[0] + s2 * v1[0] + c[0],
        s1 * v2[1] + s2 * v1[1] + c[1],
        s1 * v2[2] + s2 * v1[2] + c[2],
    )


def quat_conj(q: Quat) -> Quat:
    """Conjugate (Eq. A2): ``[s; −v]``."""
    return (q[0], -q[1], -q[2], -q[3])


def quat_vec(q: Quat) -> Vec3:
    """Vector part ``vec(q)``."""
    return (q[1], q[2], q[3])


def pure(v: Vec3) -> Quat:
    """The pure quaternion ``[0; v]``."""
    return (0.0, v[0], v[1], v[2])


def quat_vec_of_conj_mul(a: Quat, b: Quat) -> Vec3:
    """``vec(a* ⊗ b)`` without forming the scalar part: ``a_s b_v − b_s a_v − a_v × b_v``."""
    av = (a[1], a[2], a[3])
    bv = (b[1], b[2], b[3])
    c = cross(av, bv)
    return (
        a[0] * bv[0] - b[0] * av[0] - c[0],
        a[0] * bv[1] - b[0] * av[1] - c[1],
        a[0] * bv[2] - b[0] * av[2] - c[2],
    )


def attitude_matrix(q: Quat) -> Mat3:
    """Attitude matrix SCS → ICS (Eq. 24): ``R = (qs² − qv·qv) E + 2 qv qvᵀ + 2 qs q̃v``.

    The minus sign is the one that makes ``R`` orthogonal for a unit quaternion (docs/method.md §1).
    """
    s, x, y, z = q
    d = s * s - (x * x + y * y + z * z)
    xx, yy, zz = 2 * x * x, 2 * y * y, 2 * z * z
    xy, xz, yz = 2 * x * y, 2 * x * z, 2 * y * z
    sx, sy, sz = 2 * s * x, 2 * s * y, 2 * s * z
    return (
        (d + xx, xy - sz, xz + sy),
        (xy + sz, d + yy, yz - sx),
        (xz - sy, yz + sx, d + zz),
    )


def mat_vec(R: Mat3, v: Vec3) -> Vec3:
    """``R v``."""
    return (dot(R[0], v), dot(R[1], v), dot(R[2], v))


def mat_t_vec(R: Mat3, v: Vec3) -> Vec3:
    """``Rᵀ v``."""
    return (
        R[0][0] * v[0] + R[1][0] * v[1] + R[2][0] * v[2],
        R[0][1] * v[0] + R[1][1] * v[1] + R[2][1] * v[2],
        R[0][2] * v[0] + R[1][2] * v[1] + R[2][2] * v[2],
    )


def sym_mat_vec(I: Sym6, v: Vec3) -> Vec3:
    """``I v`` for a symmetric tensor given as ``(xx, yy, zz, xy, xz, yz)``."""
    xx, yy, zz, xy, xz, yz = I
    return (
        xx * v[0] + xy * v[1] + xz * v[2],
        xy * v[0] + yy * v[1] + yz * v[2],
        xz * v[0] + yz * v[1] + zz * v[2],
    )


def sym_to_mat(I: Sym6) -> Mat3:
    xx, yy, zz, xy, xz, yz = I
    return ((xx, xy, xz), (xy, yy, yz), (xz, yz, zz))


def mat_mul(A: Mat3, B: Mat3) -> Mat3:
    cols = tuple((B[0][k], B[1][k], B[2][k]) for k in range(3))
    return tuple(tuple(dot(A[r], cols[k]) for k in range(3)) for r in range(3))  # type: ignore[return-value]


def transpose(A: Mat3) -> Mat3:
    return ((A[0][0], A[1][0], A[2][0]), (A[0][1], A[1][1], A[2][1]), (A[0][2], A[1][2], A[2][2]))


def transport_moment(M_a: Vec3, F: Vec3, point_a: Vec3, point_b: Vec3) -> Vec3:
    """Move a moment from point A to point B: ``M_B = M_A + (A − B) × F``."""
    return add(M_a, cross(sub(point_a, point_b), F))


def parallel_axis(I: Sym6, k: Scalar, v: Vec3) -> Sym6:
    """``I + k (|v|² E − v vᵀ)`` on ``(xx, yy, zz, xy, xz, yz)`` tuples (any scalar type).

    With ``(I, m, c)`` it moves a central inertia to the point ``−c`` from the centre of mass
    (the proximal point ``P``: ``I_P``); with ``(I_P, −1/m, m c)`` it moves it back.
    """
    x, y, z = v
    return (
        I[0] + k * (y * y + z * z),
        I[1] + k * (x * x + z * z),
        I[2] + k * (x * x + y * y),
        I[3] - k * (x * y),
        I[4] - k * (x * z),
        I[5] - k * (y * z),
    )


# -- 3×3 ↔ six-element tensors, on numpy arrays ---------------------------------------------------
def sym6_from_matrix(I: np.ndarray) -> np.ndarray:
    """``(..., 3, 3)`` → ``(..., 6)`` in :data:`SYM6_ORDER` (the upper triangle; symmetry is the
    caller's check)."""
    I = np.asarray(I)
    return np.stack([I[..., r, c] for r, c in SYM6_INDEX], axis=-1)


def matrix_from_sym6(I6: np.ndarray) -> np.ndarray:
    """``(..., 6)`` in :data:`SYM6_ORDER` → the symmetric ``(..., 3, 3)``."""
    I6 = np.asarray(I6)
    out = np.empty(I6.shape[:-1] + (3, 3), dtype=I6.dtype)
    for a, (r, c) in enumerate(SYM6_INDEX):
        out[..., r, c] = out[..., c, r] = I6[..., a]
    return out
