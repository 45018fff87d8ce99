"""Segment coordinate systems (SCS) from data: natural coordinates, axis points, markers,
rotation matrices.

ISB convention throughout (docs/method.md §6): X anterior, Y proximal, Z to the right
(``Z = X × Y``), origin at the proximal joint centre. Every function works frame by frame on
arrays with the frame axis first and returns ``R`` (T, 3, 3) whose columns are the X, Y, Z
axes in the ICS (so ``R`` maps SCS vectors into the ICS). A frame with a missing input point
is NaN.
"""

from __future__ import annotations

from typing import Dict, List, Tuple

import numpy as np

from ..errors import DataError
from .arrays import unit as _unit
from .notes import Note, info

#: Inputs closer to degenerate than this (|a × b| / (|a| |b|), or a vector norm in m) are NaN.
DEGENERATE = 1e-9
#: Largest accepted |RᵀR − E| or |det R − 1| of a finite rotation matrix of a trial.
ROTATION_TOL = 1e-6


def unit(v: np.ndarray) -> np.ndarray:
    """``v / |v|`` (:func:`gidsym.lab.arrays.unit`), NaN where ``|v| ≤`` :data:`DEGENERATE`."""
    return _unit(v, DEGENERATE)


def frame_from_xy(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """``X = unit(x)``, ``Y = unit(y − (y·X) X)``, ``Z = X × Y``: (T, 3, 3) columns X, Y, Z.
    ``x``, ``y`` (T, 3) directions in the ICS (need not be unit nor orthogonal)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    X = unit(x)
    Y = unit(y - np.sum(y * X, axis=-1, keepdims=True) * X)
    with np.errstate(invalid="ignore"):
        par = np.linalg.norm(np.cross(X, unit(y)), axis=-1) < DEGENERATE
    Y[par] = np.nan
    return np.stack([X, Y, np.cross(X, Y)], axis=-1)


def frame_from_natural(u: np.ndarray, rP: np.ndarray, rD: np.ndarray) -> np.ndarray:
    """Natural coordinates (Dumas & Chèze 2007) → SCS: ``X = u``, ``Y`` along ``rP − rD`` made
    orthogonal to ``X``, ``Z = X × Y``; origin ``rP``. ``w`` is not needed for the axes (for
    data whose ``w`` is not orthogonal to ``u``, ``Z`` differs from ``w``: the JCS takes ``w``
    itself as its ``e1``)."""
    return frame_from_xy(u, np.asarray(rP, float) - np.asarray(rD, float))


def orthonormality_error(R: np.ndarray) -> np.ndarray:
    """(T, k) ``max |RᵀR − E|`` of ``R`` (T, k, 3, 3); NaN where ``R`` is."""
    with np.errstate(invalid="ignore", over="ignore"):
        return np.max(np.abs(np.einsum("tkji,tkjl->tkil", R, R) - np.eye(3)), axis=(2, 3))


def det3(R: np.ndarray) -> np.ndarray:
    """(...) determinants of ``R`` (..., 3, 3), by cofactors along the first row, NaN where
    ``R`` has a NaN. Seventeen array operations for all frames at once: ``np.linalg.det``
    (an LU factorisation per matrix, NaN replaced first) took 0.15 ms for the 500 matrices
    of a 131-frame trial, 5 % of its ``gidsym.process``."""
    a, b, c = R[..., 0, 0], R[..., 0, 1], R[..., 0, 2]
    d, e, f = R[..., 1, 0], R[..., 1, 1], R[..., 1, 2]
    g, h, i = R[..., 2, 0], R[..., 2, 1], R[..., 2, 2]
    with np.errstate(invalid="ignore", over="ignore"):
        return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)


def check_rotations(R: np.ndarray, where: str, name: str = "R", segments: Tuple[str, ...] = ("",),
                    tol: float = ROTATION_TOL, err: np.ndarray | None = None) -> None:
    """Frames of ``R`` (T, k, 3, 3) must be rotations: ``|RᵀR − E| ≤ tol`` and
    ``|det R − 1| ≤ tol`` (an infinite or huge entry fails); frames with a NaN (missing poses)
    pass. Raises one :class:`DataError` naming ``where``, the field ``name``, the segment
    (``segments[k]``) and the first bad frame. ``err``: :func:`orthonormality_error` of ``R``
    when the caller has it."""
    err = orthonormality_error(R) if err is None else err
    det = det3(R)
    # a frame with a NaN is a missing pose; any other must be a rotation (an infinite or huge
    # entry makes err inf or NaN: not one)
    bad = ~np.isnan(R).any(axis=(-2, -1)) & ~((err <= tol) & (np.abs(det - 1) <= tol))
    if np.any(bad):
        t, i = np.argwhere(bad)[0]
        seg = f", segment {segments[i]!r}" if segments[i] else ""
        raise DataError(
            f"{where}: field {name!r}{seg}, frame {t}: not a rotation matrix "
            f"(|RᵀR − E| = {err[t, i]:.3g}, det = {det[t, i]:.6g}); expected orthonormal axes "
            f"(tolerance {tol:g}) forming a right-handed frame; {int(bad.sum())} such frames"
        )


#: Frames whose |RᵀR − E| exceeds this (but not :data:`ROTATION_TOL`) are replaced by the
#: nearest rotation: the quaternion extraction checks its residual to 1e-9
#: (:data:`gidsym.lab.kinematics.RESIDUAL_TOL`), which float32 data (~1e-7) would fail.
ORTHONORMAL_TOL = 1e-12


def orthonormalise(R: np.ndarray, what: str, segments: Tuple[str, ...] = ("",),
                   tol: float = ORTHONORMAL_TOL, err: np.ndarray | None = None) -> Tuple[np.ndarray, List[Note]]:
    """``R`` (T, k, 3, 3) with every finite frame whose ``|RᵀR − E| > tol`` replaced by the
    nearest rotation (polar factor ``U Vᵀ`` of its SVD; the frames passed
    :func:`check_rotations`, so ``det > 0``), and the notes saying so (one per segment).
    ``err``: :func:`orthonormality_error` of ``R`` when the caller has it."""
    err = orthonormality_error(R) if err is None else err
    fix = np.isfinite(err) & (err > tol)
    if not fix.any():
        return R, []
    R = np.array(R, dtype=float, copy=True)
    U, _, Vt = np.linalg.svd(R[fix])
    R[fix] = U @ Vt
    notes: List[Note] = []
    for i in np.flatnonzero(fix.any(axis=0)):
        seg = f" segment {segments[i]!r}" if segments[i] else ""
        notes.append(info(f"{what}{seg}: {int(fix[:, i].sum())} frame(s) with |RᵀR − E| up to "
                          f"{np.max(err[fix[:, i], i]):.2g} (accepted ≤ {ROTATION_TOL:g}) replaced by the nearest "
                          "rotation (SVD)"))
    return R, notes


# Axis points: per segment, an origin O and one point along each of three axes. Which axis
# point gives the ISB X (anterior) and Y (proximal) depends on the model that wrote them.
#: Vicon Plug-in Gait / pyCGM2 ("PELO, PELA, PELL, PELP"): X_pig anterior (A), Y_pig to the
#: LEFT on both sides (L), Z_pig proximal (P), except the foot, whose Z_pig runs along the foot
#: from the toe towards the ankle and X_pig points up (dorsal). ISB: X = A, Y = P (Z = −L), and
#: for the foot X = −P, Y = A (Z = −L again).
AXIS_POINT_CONVENTIONS: Dict[str, Dict[str, tuple]] = {
    "plug-in-gait": {
        "default": (("A", +1), ("P", +1)),
        "foot": (("P", -1), ("A", +1)),
    },
}


def frame_from_axis_points(points: Dict[str, np.ndarray], kind: str = "default",
                           convention: str = "plug-in-gait") -> np.ndarray:
    """ISB SCS from stored axis points ``points = {"O", "A", "L", "P"}`` (T, 3) each (ICS):
    the axes are the directions from ``O`` to the axis points, mapped to ISB by
    :data:`AXIS_POINT_CONVENTIONS` (``kind``: ``"foot"`` or ``"default"``), then
    orthonormalised as :func:`frame_from_xy`."""
    if convention not in AXIS_POINT_CONVENTIONS:
        raise DataError(f"axis-point convention {convention!r}: expected one of {sorted(AXIS_POINT_CONVENTIONS)}")
    conv = AXIS_POINT_CONVENTIONS[convention]
    (xk, xs), (yk, ys) = conv.get(kind, conv["default"])
    O = np.asarray(points["O"], float)
    return frame_from_xy(xs * (np.asarray(points[xk], float) - O), ys * (np.asarray(points[yk], float) - O))


# -- markers ------------------------------------------------------------------------------------------
def harrington_hip_centres(rasi: np.ndarray, lasi: np.ndarray, rpsi: np.ndarray, lpsi: np.ndarray,
                           ) -> Dict[str, np.ndarray]:
    """Hip joint centres by the regression of Harrington et al. (J Biomech 2007;40:595-602),
    without leg length: in the ISB pelvis frame (origin mid-ASIS, X anterior, Y up, Z right),
    with pelvis width PW = |RASI − LASI| and depth PD = |mid-ASIS − mid-PSIS| (mm):
    ``x = −0.24 PD − 9.9``, ``y = −0.30 PW − 10.9``, ``z = ±(0.33 PW + 7.3)`` (+ right).
    Markers (T, 3) in m; returns ``{"pelvis_R", "pelvis_origin", "right", "left"}`` (ICS, m)."""
    mid_asis = (rasi + lasi) / 2
    mid_psis = (rpsi + lpsi) / 2
    Z = rasi - lasi
    R = frame_from_xy(mid_asis - mid_psis, np.cross(Z, mid_asis - mid_psis))  # Y = Z × X: up
    PW = np.linalg.norm(rasi - lasi, axis=1) * 1000
    PD = np.linalg.norm(mid_asis - mid_psis, axis=1) * 1000
    out = {"pelvis_R": R, "pelvis_origin": mid_asis}
    for side in ("right", "left"):
        out[side] = mid_asis + np.einsum("tij,tj->ti", R, harrington_offsets(PW, PD, side))
    return out


def harrington_offsets(PW: np.ndarray, PD: np.ndarray, side: str) -> np.ndarray:
    """(T, 3) m: the Harrington et al. (2007) hip joint centre of ``side`` in the ISB pelvis frame
    from mid-ASIS, for pelvis widths and depths ``PW``, ``PD`` (T,) in mm
    (:func:`harrington_hip_centres`)."""
    s = 1.0 if side == "right" else -1.0
    return np.stack([-0.24 * PD - 9.9, -0.30 * PW - 10.9, s * (0.33 * PW + 7.3)], axis=1) / 1000


def lower_limb_from_markers(m: Dict[str, np.ndarray], side: str, kjc: np.ndarray, ajc: np.ndarray
                            ) -> Dict[str, np.ndarray]:
    """SCS of pelvis, thigh, shank and foot of one side from a lower-limb marker set (ISB axes).

    Markers (T, 3) m, ICS, Plug-in Gait names without the side letter: ``ASI``, ``PSI`` (both
    sides), ``KNE`` (lateral epicondyle), ``ANK`` (lateral malleolus), ``HEE``, ``TOE``; knee and
    ankle joint centres ``kjc``, ``ajc`` given as points (e.g. the modelled ``RKJC``, ``RAJC``);
    the hip joint centre by :func:`harrington_hip_centres`. Axes:

    * pelvis: X = mid-ASIS − mid-PSIS, Z towards RASI, Y = Z × X;
    * thigh: Y = HJC − KJC, Z lateral (KJC → KNE, right side; KNE → KJC on the left) made
      orthogonal, X = Y × Z;
    * shank: Y = KJC − AJC, Z from the malleolus the same way, X = Y × Z;
    * foot: X = HEE → TOE, Y the vertical of the shank made orthogonal, Z = X × Y.

    Returns ``R_pelvis``, ``R_thigh``, ``R_shank``, ``R_foot`` (T, 3, 3) and ``hjc`` (T, 3).
    """
    s = "R" if side == "right" else "L"
    sign = 1.0 if side == "right" else -1.0
    hips = harrington_hip_centres(m["RASI"], m["LASI"], m["RPSI"], m["LPSI"])
    hjc = hips[side]

    def long_axis_frame(y: np.ndarray, lateral: np.ndarray) -> np.ndarray:
        z = sign * lateral
        x = np.cross(y, z)
        return frame_from_xy(x, y)

    R_thigh = long_axis_frame(hjc - kjc, m[f"{s}KNE"] - kjc)
    R_shank = long_axis_frame(kjc - ajc, m[f"{s}ANK"] - ajc)
    R_foot = frame_from_xy(m[f"{s}TOE"] - m[f"{s}HEE"], R_shank[:, :, 1])
    return {"R_pelvis": hips["pelvis_R"], "R_thigh": R_thigh, "R_shank": R_shank, "R_foot": R_foot,
            "hjc": hjc}
