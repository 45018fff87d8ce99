"""Technical marker clusters: their pose by least squares, landmarks calibrated in a static
trial, functional joint centres (docs/method.md §10).

* Pose: the rotation ``R`` and translation ``t`` that best map a cluster's reference shape
  ``r_i`` (its markers in its technical frame) onto the markers ``x_i`` of a frame,
  ``min Σ |R r_i + t − x_i|²``, by the singular value decomposition of the cross-covariance
  (Söderkvist & Wedin 1993, J. Biomech. 26:1473-1477), ``det R = +1`` enforced; a frame with
  fewer than three visible markers is NaN. The residual RMS ``sqrt(Σ |R r_i + t − x_i|² / n)``
  is the cluster's deformation (soft tissue, a marker swap) at that frame.
* Technical frame of a cluster: origin at the centroid of its markers, X from the first marker
  towards the second, Y in the plane of the third, Z = X × Y; its reference shape is the median of its markers expressed in that
  frame over the calibration frames (the static trial; without one, the trial itself).
* Landmarks (anatomical points measured in the static trial): the median of their coordinates
  in the cluster's technical frame over the static frames, rebuilt at every frame of the trial
  from the cluster's pose.
* SCoRE (Ehrig et al. 2006, J. Biomech. 39:2798-2809): the centre of a ball joint between two
  clusters as the point fixed in both, ``min Σ_t |R_p c_p + t_p − R_d c_d − t_d|²`` over
  ``c_p``, ``c_d`` (linear least squares over the frames both clusters are seen); at each frame
  the joint centre is the mean of its two images ``(R_p c_p + t_p + R_d c_d + t_d) / 2``.
"""

from __future__ import annotations

from typing import List, Tuple

import numpy as np

from .arrays import frame_ranges
from .frames import frame_from_xy


def technical_frame(x: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """(T, 3, 3), (T, 3): the technical frame of the markers ``x`` (T, n, 3) (module docstring)."""
    return frame_from_xy(x[:, 1] - x[:, 0], x[:, 2] - x[:, 0]), x.mean(axis=1)


def reference_shape(x: np.ndarray) -> np.ndarray:
    """(n, 3): the median over the frames with all markers of ``x`` (T, n, 3) of the markers
    in the technical frame; NaN when no frame has them all."""
    R, o = technical_frame(x)
    local = np.einsum("tji,tnj->tni", R, x - o[:, None])
    ok = np.isfinite(local).all(axis=(1, 2))
    return np.median(local[ok], axis=0) if ok.any() else np.full(x.shape[1:], np.nan)


def fit_pose(ref: np.ndarray, x: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Least-squares pose (Söderkvist & Wedin 1993) of the reference shape ``ref`` (n, 3) onto
    the markers ``x`` (T, n, 3), using the visible markers of each frame (at least three):
    ``R`` (T, 3, 3), ``t`` (T, 3), residual RMS (T,) in the units of ``x``; NaN where fewer
    than three markers are visible."""
    T, n, _ = x.shape
    R = np.full((T, 3, 3), np.nan)
    t = np.full((T, 3), np.nan)
    rms = np.full(T, np.nan)
    vis = np.isfinite(x).all(axis=2) & np.isfinite(ref).all(axis=1)
    for pattern in np.unique(vis, axis=0):
        if pattern.sum() < 3:
            continue
        rows = np.flatnonzero((vis == pattern).all(axis=1))
        a, b = ref[pattern], x[rows][:, pattern]
        ca, cb = a.mean(axis=0), b.mean(axis=1)
        H = np.einsum("ni,tnj->tij", a - ca, b - cb[:, None])
        U, _, Vt = np.linalg.svd(H)
        d = np.sign(np.linalg.det(np.einsum("tji,tkj->tik", Vt, U)))
        D = np.zeros((len(rows), 3, 3))
        D[:, 0, 0] = D[:, 1, 1] = 1.0
        D[:, 2, 2] = d
        Rk = np.einsum("tji,tjk,tlk->til", Vt, D, U)  # V D Uᵀ
        tk = cb - np.einsum("tij,j->ti", Rk, ca)
        res = np.einsum("tij,nj->tni", Rk, a) + tk[:, None] - b
        R[rows], t[rows] = Rk, tk
        rms[rows] = np.sqrt(np.mean(np.sum(res ** 2, axis=2), axis=1))
    return R, t, rms


def score(Rp: np.ndarray, tp: np.ndarray, Rd: np.ndarray, td: np.ndarray
          ) -> Tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """SCoRE (module docstring): ``c_p``, ``c_d`` (3,) the centre in the proximal and distal
    technical frames, the per-frame centre (T, 3) (NaN where either pose is), and the ratio of
    the smallest to the largest singular value of the system (near 0: the motion does not fix
    the centre, e.g. a hinge, whose centre slides along its axis; the least-norm solution is
    returned then: the point of the axis nearest both clusters' centroids, the technical
  origins)."""
    ok = np.isfinite(Rp).all(axis=(1, 2)) & np.isfinite(Rd).all(axis=(1, 2)) & np.isfinite(tp).all(1) & np.isfinite(td).all(1)
    A = np.concatenate([Rp[ok], -Rd[ok]], axis=2).reshape(-1, 6)
    b = (td[ok] - tp[ok]).reshape(-1)
    if A.shape[0] < 6:
        return np.full(3, np.nan), np.full(3, np.nan), np.full(tp.shape, np.nan), 0.0
    sol, _, _, sv = np.linalg.lstsq(A, b, rcond=None)
    cp, cd = sol[:3], sol[3:]
    centre = (np.einsum("tij,j->ti", Rp, cp) + tp + np.einsum("tij,j->ti", Rd, cd) + td) / 2
    return cp, cd, centre, float(sv[-1] / sv[0])


def reject(rms: np.ndarray, limit: float) -> Tuple[np.ndarray, List[int]]:
    """(T,) True where the residual RMS exceeds ``limit``, and those frames (for the notes)."""
    with np.errstate(invalid="ignore"):
        bad = rms > limit
    return bad, np.flatnonzero(bad).tolist()


def describe(name: str, rms_mm: np.ndarray, bad: List[int], limit_mm: float) -> str:
    """One line on a cluster's residuals: median, max, frames over the limit."""
    fin = rms_mm[np.isfinite(rms_mm)]
    if not fin.size:
        return f"cluster {name!r}: never seen (fewer than three markers at every frame)"
    txt = (f"cluster {name!r}: residual RMS median {np.median(fin):.2f} mm, max {np.max(fin):.2f} mm over "
           f"{fin.size} frame(s)")
    if bad:
        txt += f"; {len(bad)} frame(s) above {limit_mm:g} mm ({frame_ranges(np.array(bad))}): NaN there"
    return txt
