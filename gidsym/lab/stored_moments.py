"""The joint moments a lab stored in a C3D file as Plug-in Gait points (``RKneeMoment``...), in
N·m/kg, to compare with ``gidsym run --convention plug-in-gait`` (:mod:`gidsym.lab.conventions`).

Plug-in Gait (and pyCGM2) store per side ``{R,L}{Ankle,Knee,Hip}Moment`` points: three
components (sagittal, frontal, transverse) of the external moment in the distal segment's
frame, signed as the joint angles on both sides, normalised by body mass. The unit is
``POINT:MOMENT_UNITS`` (``Nmm`` by default, the Plug-in Gait one: the values are N·mm/kg);
the stored numbers are the file's raw point values (a C3D reader scales every point by the
length unit; :class:`gidsym.lab.c3d.C3DFile` does, so the scale is undone here). A file whose
moments are not per kg (a peak sagittal moment above :data:`PER_KG_LIMIT` N·m/kg) is divided
by the body mass given, and says so.
"""

from __future__ import annotations

from pathlib import Path
from typing import Dict, List, Optional, Tuple, Union

import numpy as np

from ..errors import DataError
from .c3d import C3DFile

#: ``POINT:MOMENT_UNITS`` → N·m.
MOMENT_UNITS = {"nmm": 1e-3, "n.mm": 1e-3, "n·mm": 1e-3, "nm": 1.0, "n.m": 1.0, "n·m": 1.0, "ncm": 1e-2}
#: A per-kg joint moment of walking, running or jumping stays well below this (N·m/kg).
PER_KG_LIMIT = 10.0
JOINTS = {"ankle": "Ankle", "knee": "Knee", "hip": "Hip"}


def stored_moments(source: Union[str, Path, C3DFile], side: str, body_mass: Optional[float] = None
                   ) -> Tuple[Dict[str, np.ndarray], List[str]]:
    """``({joint: (T, 3) N·m/kg}, notes)`` of the Plug-in Gait moments stored for ``side``
    (``"right"``/``"left"``; joints ``ankle``, ``knee``, ``hip`` that the file has; components
    sagittal, frontal, transverse; NaN where the lab wrote none). Raises :class:`DataError`
    when the file stores none or an unknown unit."""
    f = source if isinstance(source, C3DFile) else C3DFile(source)
    s = {"right": "R", "left": "L"}[side]
    raw_unit = f.param("POINT", "MOMENT_UNITS", ["Nmm"])
    unit = str(raw_unit[0] if isinstance(raw_unit, (list, tuple)) and raw_unit else raw_unit or "Nmm").strip()
    if unit.lower() not in MOMENT_UNITS:
        raise DataError(f"{f.path}: POINT:MOMENT_UNITS {unit!r}: expected one of Nmm, Nm, Ncm")
    factor = MOMENT_UNITS[unit.lower()] / f.scale
    out: Dict[str, np.ndarray] = {}
    notes: List[str] = []
    for j, name in JOINTS.items():
        label = f"{s}{name}Moment"
        if label in f.points:
            out[j] = np.asarray(f.points[label], float) * factor
    if not out:
        raise DataError(f"{f.path}: no stored {side} joint moments ({s}AnkleMoment, {s}KneeMoment, {s}HipMoment)")
    peak = max(float(np.nanmax(np.abs(m[:, 0]))) if np.isfinite(m[:, 0]).any() else 0.0 for m in out.values())
    if peak > PER_KG_LIMIT:
        m = body_mass if body_mass is not None else f.body_mass
        if m is None:
            raise DataError(f"{f.path}: stored moments peak at {peak:.3g} {unit} → N·m: not per kg, and no body mass")
        out = {j: v / m for j, v in out.items()}
        notes.append(f"stored moments peak at {peak:.3g} N·m: taken as not normalised, divided by {m:g} kg")
    return out, notes
