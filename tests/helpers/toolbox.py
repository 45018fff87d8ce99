"""An independent re-implementation of R. Dumas's MATLAB toolbox processing (the 3D Kinematics and
Inverse Dynamics toolbox, ``Segment_Kinematics_WQ`` / ``Dynamics_WQ``), straight from its
``Segment.mat`` / ``Joint.mat`` files, for testing :func:`gidsym.process` against.

Nothing here imports gidsym: the files are read with ``scipy.io``, the attitudes converted by
``scipy.spatial.transform.Rotation``, and the kinematics and the Newton–Euler recursion written
out again in quaternion algebra (Dumas et al. 2004, Eqs. 20–23), not through gidsym's
``dynamics``/``spatial``. The steps, as the toolbox does them:

1. natural coordinates ``Q = (u, rP, rD, w)`` (12, 1, T) per segment → ``R = [X Y Z]`` (SCS →
   ICS): ``X = u/|u|``, ``v = (rP − rD)/|rP − rD|``, ``Z = X × v / |X × v|``, ``Y = Z × X``;
2. ``R`` → unit quaternion ``q`` (scalar first) by scipy, made sign-continuous
   (``q_k · q_{k−1} < 0`` → flip);
3. derivatives by MATLAB ``gradient`` (central inside, one-sided at the ends:
   ``numpy.gradient``, edge_order 1): ``q̇``, ``q̈``, ``r̈P`` (twice), all unfiltered;
4. ω = vector part of ``2 q̇ q*`` (ICS), α = vector part of ``2 (q̈ q* + q̇ q̇*)``, the
   centre-of-mass acceleration ``a = r̈P + d²/dt²(q c q*)`` with ``c = (0, rCs)``:
   ``q̈ c q* + 2 q̇ c q̇* + q c q̈*``;
5. only ω, α and ``a`` filtered: ``butter(4, 6 / (f/2))`` forward and backward (``filtfilt``),
   odd reflection of 12 samples at each end (MATLAB's ``3 (max(len(a), len(b)) − 1)``);
6. Newton–Euler at the proximal point rP, from the ground (or handrim) load ``Joint(1)`` on:
   ``F_i = m (a − g) + F_{i−1}``,
   ``M_i = I α + ω × I ω + C × m (a − g) + M_{i−1} + (rP_{i−1} − rP_i) × F_{i−1}``, with
   ``I = R Is Rᵀ``, ``C = R rCs``, ``g = (0, −9.81, 0)`` (Y up, as the toolbox hard-codes it).

File layout: ``Segment(1)`` is the force plate / handrim (its ``rP`` the point of application),
``Segment(2 … n−1)`` the chain (foot, shank, thigh / hand, forearm, arm), ``Segment(n)`` the
segment above (pelvis / thorax, kinematics only, not part of the recursion). ``Joint(1).F``,
``Joint(1).M`` (3, 1, T) the wrench on the first segment by the plate, at ``Segment(1).rP``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Tuple

import numpy as np
from scipy import io, signal
from scipy.spatial.transform import Rotation

#: Gravity of the toolbox (m/s², ICS, Y up).
GRAVITY = np.array([0.0, -9.81, 0.0])
#: The toolbox's samples are recorded at 100 Hz (their Readme.txt).
RATE = 100.0


def qmul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product of quaternions (T, 4), scalar first."""
    s1, v1, s2, v2 = a[:, 0], a[:, 1:], b[:, 0], b[:, 1:]
    return np.concatenate([(s1 * s2 - np.sum(v1 * v2, axis=1))[:, None],
                           s1[:, None] * v2 + s2[:, None] * v1 + np.cross(v1, v2)], axis=1)


def qconj(q: np.ndarray) -> np.ndarray:
    """Conjugate of quaternions (T, 4), scalar first."""
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def pure(v: np.ndarray) -> np.ndarray:
    """The pure quaternions (T, 4) of vectors (T, 3)."""
    return np.concatenate([np.zeros((len(v), 1)), v], axis=1)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def natural_frame(Q: np.ndarray) -> np.ndarray:
    """Natural coordinates (T, 12) ``(u, rP, rD, w)`` → rotation matrices (T, 3, 3), columns
    X, Y, Z of the SCS in the ICS (step 1 of the module docstring)."""
    X = _unit(Q[:, 0:3])
    v = _unit(Q[:, 3:6] - Q[:, 6:9])
    Z = _unit(np.cross(X, v))
    return np.stack([X, np.cross(Z, X), Z], axis=-1)


def continuous_quaternions(R: np.ndarray) -> np.ndarray:
    """Rotation matrices (T, 3, 3) → unit quaternions (T, 4), scalar first, sign-continuous."""
    q = Rotation.from_matrix(R).as_quat()[:, [3, 0, 1, 2]]
    for k in range(1, len(q)):
        if q[k] @ q[k - 1] < 0:
            q[k] = -q[k]
    return q


def toolbox_wrenches(folder: Path | str, cutoff_hz: float = 6.0, order: int = 4,
                     padlen: int | None = None) -> Tuple[np.ndarray, np.ndarray]:
    """Joint forces and moments (N, N·m), each (T, n, 3) ICS, of the toolbox sample in
    ``folder``: the wrench ON chain segment i AT its proximal point BY its proximal neighbour,
    chain segments in file order (``Segment(2)`` first). ``padlen``: the filter's odd
    reflection at each end (default ``3 · order``, MATLAB's; scipy's own default would be
    ``3 · (order + 1)``)."""
    folder = Path(folder)
    S = io.loadmat(folder / "Segment.mat", squeeze_me=False, struct_as_record=False)["Segment"].ravel()
    J = io.loadmat(folder / "Joint.mat", squeeze_me=False, struct_as_record=False)["Joint"].ravel()
    dt = 1.0 / RATE
    b, a = signal.butter(order, cutoff_hz / (RATE / 2))
    pad = 3 * (max(len(a), len(b)) - 1) if padlen is None else padlen

    def filt(x: np.ndarray) -> np.ndarray:
        return signal.filtfilt(b, a, x, axis=0, padtype="odd", padlen=pad)

    def grad(x: np.ndarray) -> np.ndarray:
        return np.gradient(x, dt, axis=0)

    F_prev, M_prev = J[0].F[:, 0, :].T, J[0].M[:, 0, :].T
    r_prev = S[0].Q[3:6, 0, :].T  # the point of application
    Fs, Ms = [], []
    for seg in S[1:-1]:
        Q = seg.Q[:, 0, :].T
        rP = Q[:, 3:6]
        R = natural_frame(Q)
        q = continuous_quaternions(R)
        qd = grad(q)
        qdd = grad(qd)
        qc, qcd, qcdd = qconj(q), grad(qconj(q)), grad(grad(qconj(q)))
        omega = filt(2 * qmul(qd, qc)[:, 1:])
        alpha = filt(2 * (qmul(qdd, qc) + qmul(qd, qcd))[:, 1:])
        rCs = seg.rCs.ravel()
        c = pure(np.tile(rCs, (len(q), 1)))
        acc = (grad(grad(pure(rP))) + qmul(qdd, qmul(c, qc)) + 2 * qmul(qd, qmul(c, qcd))
               + qmul(q, qmul(c, qcdd)))
        acc = filt(acc[:, 1:])
        m = float(seg.m[0, 0])
        I = np.einsum("tij,jk,tlk->til", R, seg.Is, R)
        C = np.einsum("tij,j->ti", R, rCs)
        ma = m * (acc - GRAVITY)
        F = ma + F_prev
        M = (np.einsum("tij,tj->ti", I, alpha) + np.cross(C, ma) + np.cross(omega, np.einsum("tij,tj->ti", I, omega))
             + M_prev + np.cross(r_prev - rP, F_prev))
        Fs.append(F)
        Ms.append(M)
        F_prev, M_prev, r_prev = F, M, rP
    return np.stack(Fs, axis=1), np.stack(Ms, axis=1)
