"""A trial's own reference moments: the lab's Plug-in Gait joint moments stored in a C3D file,
and their comparison with gidsym's (correlation, RMS difference, slope).

The lab (Plug-in Gait / pyCGM2) stores joint moments as points ``{R,L}{Ankle,Knee,Hip}Moment``
(N·mm/kg by default; the unit is POINT:MOMENT_UNITS, read by :mod:`gidsym.lab.stored_moments`),
columns (sagittal, frontal, transverse), in the distal segment's frame, with its
own sign convention: the EXTERNAL moment signed as the joint angles (flexion, adduction,
internal rotation, ankle dorsiflexion positive, the same on both sides). gidsym's: the internal
moment ON the distal segment about its ISB axes (X forward, Y up, Z to the right on both legs).
Hip flexion and ankle dorsiflexion are rotations about +Z, knee flexion about −Z; adduction is
about +X on the right, −X on the left; internal rotation about +Y on the right, −Y on the left.
So lab = −(our component about the angle's positive axis): :func:`lab_sign`, fixed from those
conventions, not fitted (:func:`lab_moments` gives the lab's curves in gidsym's axes).
:func:`compare_with_lab` compares in the lab's own convention instead: gidsym's moments in the
``plug-in-gait`` convention (:mod:`gidsym.lab.conventions`, the same sign map) against the stored
values. Frames compared: those where the lab applied a plate (it stores its ground reaction
``{R,L}GroundReactionForce`` there), i.e. the stance frames on a plate.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Dict, Tuple, Union

import numpy as np

from ..errors import DataError

if TYPE_CHECKING:
    from ..lab.process import Result

#: Joints of the lower-limb chain (foot, shank, thigh) as the lab names them.
LAB_JOINTS = ("Ankle", "Knee", "Hip")
#: Components as the lab stores them (its columns) and our axis of each in the distal frame.
COMPONENTS = ("sagittal", "frontal", "transverse")
OUR_AXIS = {"sagittal": 2, "frontal": 0, "transverse": 1}  # Z, X, Y of the distal segment


def lab_sign(component: str, side: str, joint: str) -> float:
    """Factor taking the lab's stored component to ours (module docstring): the ``plug-in-gait``
    convention's sign (:func:`gidsym.lab.conventions.moment_factor`, derived from the joint angles'
    definitions; ±1, its own inverse)."""
    from ..lab.conventions import convention, moment_factor

    return float(moment_factor(convention("plug-in-gait"), joint.lower(), component, side))


def lab_moments(path: Union[str, Path], side: str = "right") -> Tuple[np.ndarray, np.ndarray]:
    """``(M, on_plate)``: the lab's joint moments of ``side`` in ``path`` in gidsym's convention,
    (T, 3 joints ankle/knee/hip, 3 axes X/Y/Z of the distal segment) N·m/kg, and the (T,)
    frames where the lab applied a plate. :class:`DataError` when the file stores no moments."""
    per_kg, on_plate = _stored(path, side)
    M = np.full(per_kg["ankle"].shape[:1] + (3, 3), np.nan)
    for i, j in enumerate(LAB_JOINTS):
        for c, comp in enumerate(COMPONENTS):
            M[:, i, OUR_AXIS[comp]] = lab_sign(comp, side, j) * per_kg[j.lower()][:, c]
    return M, on_plate


def _stored(path: Union[str, Path], side: str) -> Tuple[Dict[str, np.ndarray], np.ndarray]:
    """The lab's moments of ``side`` as it stores them (Plug-in Gait's convention, N·m/kg,
    :func:`gidsym.lab.stored_moments.stored_moments`) and the (T,) frames where it applied a
    plate (its ``{S}GroundReactionForce`` point is finite there)."""
    from ..lab.c3d import C3DFile
    from ..lab.stored_moments import stored_moments

    f = C3DFile(path)
    s = {"right": "R", "left": "L"}[side]
    need = [f"{s}{j}Moment" for j in LAB_JOINTS] + [f"{s}GroundReactionForce"]
    missing = [n for n in need if n not in f.points]
    if missing:
        raise DataError(f"{f.path}: no stored lab moments (points {', '.join(missing)} missing)")
    per_kg, _ = stored_moments(f, side)  # N·m/kg, from POINT:MOMENT_UNITS
    return per_kg, np.all(np.isfinite(f.points[f"{s}GroundReactionForce"]), axis=1)


@dataclass(frozen=True)
class Agreement:
    """Ours against the lab's over ``frames`` frames: Pearson ``r``, ``rms`` difference
    (N·m/kg) and the least-squares ``slope`` of ours on the lab's (1: the same amplitude)."""

    frames: int
    r: float
    rms: float
    slope: float


def agreement(ours: np.ndarray, lab: np.ndarray) -> Agreement:
    """:class:`Agreement` of two (T,) curves over the frames where both are finite."""
    ok = np.isfinite(ours) & np.isfinite(lab)
    a, b = ours[ok], lab[ok]
    if len(a) < 3:
        return Agreement(int(len(a)), float("nan"), float("nan"), float("nan"))
    bc = b - b.mean()
    slope = float(np.dot(a - a.mean(), bc) / np.dot(bc, bc)) if np.dot(bc, bc) > 0 else float("nan")
    return Agreement(int(len(a)), float(np.corrcoef(a, b)[0, 1]), float(np.sqrt(np.mean((a - b) ** 2))), slope)


def compare_with_lab(result: Result, path: Union[str, Path], side: str = "right") -> Dict[Tuple[str, str], Agreement]:
    """``(joint, component) → Agreement`` of ``result``'s joint moments in the ``plug-in-gait``
    convention (:meth:`gidsym.lab.process.Result.joint_moments`: the distal segment's frame, per
    kg, the lab's signs) with the lab's stored in ``path``, over the frames where the lab applied
    a plate; ``joint`` as gidsym names it (ankle, knee, hip)."""
    lab, on_plate = _stored(path, side)
    if not result.trial.body_mass:
        raise DataError(f"trial {result.trial.name!r}: no body mass, the lab's moments are per kg")
    if result.M.shape[0] != on_plate.shape[0]:
        raise DataError(f"{path}: {on_plate.shape[0]} frames, the result {result.M.shape[0]}")
    ours = result.joint_moments(convention="plug-in-gait")  # columns sagittal, frontal, transverse
    out: Dict[Tuple[str, str], Agreement] = {}
    for i, joint in enumerate(ours.joints):
        for c, comp in enumerate(ours.components):
            out[(joint, comp)] = agreement(np.where(on_plate, ours.M[:, i, c], np.nan), lab[joint][:, c])
    return out
