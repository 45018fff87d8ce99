"""Plug-in Gait (CGM1.0) geometry: the subject measurements, the hip joint centre regressions
and the chord function (docs/method.md §10).

Every function works frame by frame on arrays with the frame axis first; points (T, 3) in m,
ICS; measurements in mm as Vicon's ``PROCESSING`` group stores them, angles in radians (as
Vicon Nexus and pyCGM2 store ``ThighRotation``, ``ShankRotation``, ``TibialTorsion``,
``StaticPlantFlex``, ``StaticRotOff``). Frames are ISB (X anterior, Y proximal, Z right).

* Davis et al. (1991), *A gait analysis data collection and reduction technique*, Hum. Mov.
  Sci. 10:575-587, as Vicon's Plug-in Gait reference guide writes it: in the pelvis frame from
  mid-ASIS, ``C = 0.115 L̄ − 15.3`` (L̄ the mean leg length), ``θ = 0.5``, ``β = 0.314`` rad,
  ``aa = InterAsisDistance / 2``, ``mm = MarkerDiameter / 2``:
  anterior ``C cos θ sin β − (ATD + mm) cos β``, up ``−C cos θ cos β − (ATD + mm) sin β``,
  lateral ``aa − C sin θ``. ``ATD`` (AsisTrocanterDistance) absent: ``0.1288 L − 48.56``
  (the guide's regression); InterAsisDistance absent: the median ASIS distance of the trial.
* Bell, Pedersen & Brand (1990), J. Biomech. 23:617-621: from mid-ASIS, with the inter-ASIS
  distance PW: posterior 19 %, inferior 30 %, lateral 36 % of PW.
* Harrington et al. (2007), J. Biomech. 40:595-602 (:func:`gidsym.lab.frames.harrington_offsets`).
* The chord function (Vicon Clinical Manager; Kadaba et al. 1990, J. Orthop. Res. 8:383-392):
  the joint centre ``K`` of a joint marker ``M`` at the distance ``δ = (width + MarkerDiameter)
  / 2``, with ``M − K`` perpendicular to the line from ``K`` to the proximal joint centre
  ``J``, and the wand (or other) marker ``W`` at the angle ``β`` (the segment's
  ``ThighRotation``, ``ShankRotation``) from ``M`` about that line: :func:`chord`.
"""

from __future__ import annotations

import numpy as np

from .arrays import unit

#: Davis et al. (1991) angles (rad) of the hip centre's direction in the pelvis frame.
DAVIS_THETA = 0.5
DAVIS_BETA = 0.314


def davis_offsets(leg_length_mean: float, inter_asis: float, asis_trochanter: float, marker_diameter: float,
                  side: str) -> np.ndarray:
    """(3,) m: the hip joint centre of ``side`` in the ISB pelvis frame, from mid-ASIS, by
    Davis et al. (1991) (module docstring); arguments in mm."""
    C = 0.115 * leg_length_mean - 15.3
    mm = marker_diameter / 2
    x = C * np.cos(DAVIS_THETA) * np.sin(DAVIS_BETA) - (asis_trochanter + mm) * np.cos(DAVIS_BETA)
    y = -C * np.cos(DAVIS_THETA) * np.cos(DAVIS_BETA) - (asis_trochanter + mm) * np.sin(DAVIS_BETA)
    z = inter_asis / 2 - C * np.sin(DAVIS_THETA)
    return np.array([x, y, z if side == "right" else -z]) / 1000


def asis_trochanter_regression(leg_length: float) -> float:
    """AsisTrocanterDistance (mm) from the leg length (mm) when not measured (Plug-in Gait)."""
    return 0.1288 * leg_length - 48.56


def bell_offsets(inter_asis: float, side: str) -> np.ndarray:
    """(3,) m: the hip joint centre in the ISB pelvis frame from mid-ASIS by Bell et al. (1990);
    ``inter_asis`` in mm."""
    z = 0.36 * inter_asis
    return np.array([-0.19 * inter_asis, -0.30 * inter_asis, z if side == "right" else -z]) / 1000


def signed_angle(axis: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(T,) rad: the angle from ``a`` to ``b`` about ``axis`` (right-handed), both projected on
    the plane normal to ``axis``; all (T, 3)."""
    n = unit(axis)
    pa = a - np.sum(a * n, -1, keepdims=True) * n
    pb = b - np.sum(b * n, -1, keepdims=True) * n
    return np.arctan2(np.sum(np.cross(pa, pb) * n, -1), np.sum(pa * pb, -1))


def chord(joint: np.ndarray, marker: np.ndarray, wand: np.ndarray, delta: float, beta: float) -> np.ndarray:
    """(T, 3): the chord function's joint centre ``K`` (module docstring).

    ``joint`` the proximal joint centre ``J``, ``marker`` the joint marker ``M``, ``wand`` the
    marker ``W`` that sets the plane, (T, 3) m; ``delta`` (m) = ``|M − K|``; ``beta`` (rad) the
    angle from ``W − K`` to ``M − K`` about ``J − K`` (the right side's sign; the caller flips
    it for the left). The points with ``|M − K| = δ`` and ``(M − K) ⟂ (J − K)`` form a circle
    about the line ``M J``; ``K`` is the point of it where that angle is ``beta``, found by
    Newton's method from the point in the plane ``J M W`` away from ``W`` (``beta = 0``), to
    1e-12 rad. NaN where a point is missing, ``δ ≥ |J − M|`` or the iteration fails."""
    X = joint - marker
    d2 = np.sum(X * X, -1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        k = delta ** 2 / d2
        centre = marker + k * X
        r = delta * np.sqrt(np.where(k < 1, 1 - k, np.nan))
    e1 = unit(np.cross(X, np.cross(X, wand - marker)))
    e2 = np.cross(unit(X), e1)

    def point(phi: np.ndarray) -> np.ndarray:
        return centre + r * (np.cos(phi)[:, None] * e1 + np.sin(phi)[:, None] * e2)

    def g(phi: np.ndarray) -> np.ndarray:
        K = point(phi)
        return np.angle(np.exp(1j * (signed_angle(joint - K, wand - K, marker - K) - beta)))

    T = len(X)
    phi = np.zeros(T)
    if beta != 0.0:  # start from the best of 72 points of the circle
        grid = np.linspace(-np.pi, np.pi, 72, endpoint=False)
        with np.errstate(invalid="ignore"):
            vals = np.stack([np.abs(g(np.full(T, a))) for a in grid], axis=1)
        phi = grid[np.argmin(np.nan_to_num(vals, nan=np.inf), axis=1)]
        with np.errstate(invalid="ignore", divide="ignore"):
            for _ in range(30):
                h = 1e-7
                gp = (g(phi + h) - g(phi - h)) / (2 * h)
                step = np.where(np.abs(gp) > 1e-12, g(phi) / gp, np.nan)
                phi = phi - step
                if np.all(~np.isfinite(step) | (np.abs(step) < 1e-13)):
                    break
            bad = ~(np.abs(g(phi)) < 1e-9)
        phi[bad] = np.nan
    return point(phi)


def rotation(axis: str, angle: float) -> np.ndarray:
    """(3, 3): the rotation by ``angle`` (rad) about the SCS axis ``"X"``, ``"Y"`` or ``"Z"``
    (right-handed); ``R @ rotation(a, θ)`` turns a frame ``R`` about its own axis."""
    c, s = np.cos(angle), np.sin(angle)
    i = "XYZ".index(axis)
    j, k = (i + 1) % 3, (i + 2) % 3
    M = np.eye(3)
    M[j, j] = M[k, k] = c
    M[k, j], M[j, k] = s, -s
    return M
