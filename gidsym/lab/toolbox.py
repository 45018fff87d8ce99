"""R. Dumas's "3D Kinematics and Inverse Dynamics" toolbox structures → :class:`Trial`.

``Segment.mat`` holds ``Segment(1..5)`` (docs/method.md §9): index 1 the force plate (or
handrim), whose ``Q(4:6)`` (``rP``) is the centre of pressure; 2 foot (hand), 3 shank
(forearm), 4 thigh (arm), 5 pelvis (thorax), each with natural coordinates
``Q = [u; rP; rD; w]`` (12 × 1 × T, ICS, Y up) and, for 2–5, body segment parameters ``m``
(kg), ``rCs`` (3 × 1, m, SCS from ``rP``), ``Is`` (3 × 3, kg·m², SCS at the centre of mass).
``Joint.mat`` holds ``Joint(1).F``, ``Joint(1).M`` (3 × 1 × T): the action of the foot (hand)
ON the plate (handrim) at the CoP, i.e. the method's ``F_0, M_0``; the trial stores the
measured convention, the action ON the foot: ``grf = −F``, ``grm = −M``.

SCS from natural coordinates as the toolbox's ``Q2Tuv``: ``X = u``, ``Y`` along ``rP − rD``
made orthogonal to ``X``, ``Z = X × Y``, origin ``rP`` (:func:`frame_from_natural`). The files
store neither the sampling rate nor the subject: the rate is an argument (100 Hz, the
toolbox's demos and the samples' Readme); body mass and height are taken from the folder's
``Readme.txt`` ("… 1.85 m, 90 kg …") when present, else ``None``. Each sample is one cycle
(Readme), so the events are derived: the cycle's strike (contact) at the first and last frames,
the foot off (release) at the first frame after the last one where the measured force exceeds
``contact_n`` (10 N).
"""

from __future__ import annotations

import re
from pathlib import Path
from dataclasses import dataclass
from typing import Any, Tuple, Union

import numpy as np

from ..errors import ChainError, DataError
from ..model.chain import Chain, Segment
from .frames import frame_from_natural
from .notes import info
from .trial import GRAVITY_Y_UP, Load, Trial

@dataclass(frozen=True)
class Limb:
    """What a toolbox folder of one limb holds: its ``segments`` (terminal first), the segment
    ``above`` them, the name of its ``load``, its ``joints`` and their JCS ``sequences``, and the
    labels of its contact and release ``events``."""

    segments: Tuple[str, str, str]
    above: str
    load: str
    joints: Tuple[str, str, str]
    sequences: Tuple[str, str, str]
    events: Tuple[str, str]


LIMBS = {
    "lower": Limb(segments=("foot", "shank", "thigh"), above="pelvis", load="plate",
                  joints=("ankle", "knee", "hip"), sequences=("zyx", "zxy", "zxy"),
                  events=("Right Foot Strike", "Right Foot Off")),
    "upper": Limb(segments=("hand", "forearm", "arm"), above="thorax", load="handrim",
                  joints=("wrist", "elbow", "shoulder"), sequences=("zyx", "zxy", "zxy"),
                  events=("Right Hand Contact", "Right Hand Release")),
}


def _loadmat(path: Path, key: str) -> Any:
    from scipy import io

    if not path.is_file():
        raise DataError(f"{path}: no such file (a Dumas toolbox folder holds Segment.mat and Joint.mat)")
    try:
        m = io.loadmat(str(path), squeeze_me=False, struct_as_record=False)
    except Exception as e:  # scipy raises ValueError, OSError, TypeError... on damaged files
        raise DataError(f"{path}: cannot read as a MATLAB file ({type(e).__name__}: {e}); "
                        "the file is damaged or truncated") from None
    if key not in m:
        raise DataError(f"{path}: no variable {key!r} (found {sorted(k for k in m if not k.startswith('__'))})")
    return m[key]


def _field(path: Path, struct: Any, index: int, name: str, shape_tail: Tuple[int, ...] | None = None) -> np.ndarray:
    where = f"{path}: {path.stem}({index + 1})"
    if name not in getattr(struct, "_fieldnames", ()):
        raise DataError(f"{where}: no field {name!r}")
    arr = np.asarray(getattr(struct, name), dtype=float)
    if shape_tail is not None and arr.shape[: len(shape_tail)] != shape_tail:
        raise DataError(f"{where}.{name}: expected shape {shape_tail + ('…',)}, got {arr.shape}")
    return arr


def _subject(folder: Path) -> Tuple[float | None, float | None]:
    readme = folder / "Readme.txt"
    if not readme.is_file():
        return None, None
    text = readme.read_bytes().decode("utf-8", errors="replace")
    mass = re.search(r"(\d+(?:\.\d+)?)\s*kg\b", text)
    height = re.search(r"(\d(?:\.\d+)?)\s*m\b", text)
    return (float(mass.group(1)) if mass else None, float(height.group(1)) if height else None)


def _limb(folder: Path) -> str:
    text = folder.name.lower()
    readme = folder / "Readme.txt"
    if readme.is_file():
        text += " " + readme.read_bytes().decode("utf-8", errors="replace").lower()
    upper = any(w in text for w in ("upper", "wheelchair", "handrim", "propulsion"))
    return "upper" if upper else "lower"


def read_dumas_mat(folder: Union[str, Path], rate: float = 100.0, limb: str | None = None,
                   body_mass: float | None = None, height: float | None = None,
                   contact_n: float = 10.0) -> Trial:
    """Read a Dumas toolbox folder (``Segment.mat``, ``Joint.mat``) as a :class:`Trial`.

    ``limb``: ``"lower"`` (foot, shank, thigh; pelvis above; load ``plate``) or ``"upper"``
    (hand, forearm, arm; thorax above; load ``handrim``); ``None`` guesses from the folder name
    and Readme. ``rate`` (Hz): the files do not store it. The chain carries the file's BSPs.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise DataError(f"{folder}: not a folder (expected a Dumas toolbox folder with Segment.mat and Joint.mat)")
    limb = limb or _limb(folder)
    if limb not in LIMBS:
        raise DataError(f"limb {limb!r}: expected one of {sorted(LIMBS)}")
    spec = LIMBS[limb]
    seg_path, joint_path = folder / "Segment.mat", folder / "Joint.mat"
    S = np.atleast_1d(_loadmat(seg_path, "Segment")).ravel()
    J = np.atleast_1d(_loadmat(joint_path, "Joint")).ravel()
    if S.size < 5:
        raise DataError(f"{seg_path}: Segment has {S.size} elements; expected 5 (plate, 3 segments, the one above)")
    Q = [_field(seg_path, S[k], k, "Q", (12, 1)) for k in range(5)]
    T = Q[1].shape[2] if Q[1].ndim == 3 else 0
    for k in range(5):
        if Q[k].ndim != 3 or Q[k].shape[2] != T:
            raise DataError(f"{seg_path}: Segment({k + 1}).Q: expected shape (12, 1, {T}), got {Q[k].shape}")
    if T == 0:
        raise DataError(f"{seg_path}: no frames")
    q = [Qk[:, 0, :].T for Qk in Q]  # (T, 12)
    F0 = _field(joint_path, J[0], 0, "F", (3, 1))
    M0 = _field(joint_path, J[0], 0, "M", (3, 1))
    for name, a in (("F", F0), ("M", M0)):
        if a.ndim != 3 or a.shape[2] != T:
            raise DataError(f"{joint_path}: Joint(1).{name}: expected shape (3, 1, {T}) (the frames of "
                            f"Segment.Q), got {a.shape}")
    names = spec.segments
    p = np.stack([q[k][:, 3:6] for k in (1, 2, 3)], axis=1)
    R = np.stack([frame_from_natural(q[k][:, 0:3], q[k][:, 3:6], q[k][:, 6:9]) for k in (1, 2, 3)], axis=1)
    R_above = frame_from_natural(q[4][:, 0:3], q[4][:, 3:6], q[4][:, 6:9])
    w = np.stack([q[k][:, 9:12] for k in (1, 2, 3, 4)], axis=1)
    segments = []
    for j, k in enumerate((1, 2, 3)):
        m = _field(seg_path, S[k], k, "m").ravel()
        c = _field(seg_path, S[k], k, "rCs").ravel()
        I = _field(seg_path, S[k], k, "Is")
        if m.size != 1 or c.size != 3 or I.shape != (3, 3):
            raise DataError(f"{seg_path}: Segment({k + 1}): expected m (1), rCs (3 × 1), Is (3 × 3), got "
                            f"{m.shape}, {c.shape}, {I.shape}")
        segments.append(Segment(names[j], mass=float(m[0]), com=tuple(c), inertia=tuple(map(tuple, I)),  # type: ignore[arg-type]
                                loads=(spec.load,) if j == 0 else ()))
    try:
        chain = Chain(segments, name=f"dumas_{limb}_limb")
    except ChainError as e:  # the BSPs are the file's: name it and the struct's index
        bad = [j for j, nm in enumerate(names) if f"segment {nm!r}" in str(e)]
        where = f"Segment({bad[0] + 2}) ({names[bad[0]]})" if bad else "Segment"
        raise ChainError(f"{seg_path}: {where}: {e}") from None
    load = Load(cop=q[0][:, 3:6].copy(), grf=-F0[:, 0, :].T, grm=-M0[:, 0, :].T, segment=names[0])
    on = np.flatnonzero(np.linalg.norm(load.grf, axis=1) > contact_n)
    strike, off = spec.events
    events = {strike: [0.0, (T - 1) / rate]}
    if on.size and on[-1] + 1 < T:
        events[off] = [float(on[-1] + 1) / rate]
    readme_mass, readme_height = _subject(folder)
    notes = [info(f"{folder.name}: {T} frames at {rate:g} Hz (rate given, not stored in the files); BSPs from "
                  "Segment.mat; SCS from natural coordinates (X = u, Y ⟂ rP − rD, Z = X × Y)")]
    return Trial(
        name=folder.name, rate=float(rate), segments=names, p=p, R=R, R_above=R_above,
        p_above=q[4][:, 3:6].copy(), w=w, loads={spec.load: load}, gravity=GRAVITY_Y_UP.copy(),
        body_mass=body_mass if body_mass is not None else readme_mass,
        height=height if height is not None else readme_height, chain=chain, events=events,
        joint_names=spec.joints, joint_sequences=spec.sequences, side="right", notes=notes,
    )
