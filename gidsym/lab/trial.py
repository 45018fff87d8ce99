"""A motion-capture trial as gidsym reads it: segment poses, external loads, subject data.

Every array has the frame axis first, at the kinematic rate; segments are in chain order,
terminal segment first (``("foot", "shank", "thigh")``). Frames of a segment whose pose is
missing (marker gaps) are NaN in ``p`` and ``R``: they stay NaN through processing and are
reported, they never stop a trial (docs/method.md §6).

Conventions (docs/method.md §1, §2, §6): SI units, ICS = the laboratory frame of the file (its vertical
is given by ``gravity``); ``R`` rotates SCS vectors into the ICS (its columns are the SCS axes
X anterior, Y proximal, Z to the right, in the ICS); ``p`` is the SCS origin, the proximal joint
centre. Loads are the measured action ON the segment BY the environment (the ground reaction on
the foot), the moment about the point of application ``cop``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, List, Sequence, Tuple

import numpy as np

from ..errors import DataError
from ..model.chain import Chain
from .frames import check_rotations, orthonormalise, orthonormality_error
from .notes import Note, info

#: JCS sequences of docs/method.md §7: ``"zyx"`` at the ankle and the wrist, ``"zxy"`` elsewhere.
SEQUENCES = ("zyx", "zxy")


#: The body masses (kg) a person has, bounds included: outside, a body mass is a mistake (grams,
#: pounds × 1000, a file's placeholder such as 1e6) that would scale every segment's BSPs and
#: every normalised output silently, so it is refused (a new-born is ~3 kg, the heaviest
#: people recorded ~600 kg are not walked over force plates; 1–500 kg leaves room for both
#: ends of a clinic and a unit mistake of 1000 is always outside).
BODY_MASS_KG = (1.0, 500.0)
#: ... and heights (m), bounds included (a height above 3 in a C3D file is read as mm first).
HEIGHT_M = (0.3, 3.0)


#: ``Note.topic`` of the warning on a body mass / height read from a file outside
#: :data:`BODY_MASS_KG` / :data:`HEIGHT_M`, ignored (:func:`gidsym.lab.c3d.subject_data`).
IGNORED_SUBJECT = {"body_mass": "ignored-body-mass", "height": "ignored-height"}


def ignored_value(notes: Sequence[Note], field_name: str) -> str:
    """``" (TEXT)"`` with the warning of ``notes`` on a file's ``field_name`` (``"body_mass"``,
    ``"height"``) ignored as out of range, else ``""``: for the error where the value is needed."""
    got = [n.text for n in notes if isinstance(n, Note) and n.topic == IGNORED_SUBJECT[field_name]]
    return f" ({'; '.join(got)})" if got else ""


def real_number(where: str, name: str, value: object, unit: str, bounds: Tuple[float, float] | None = None) -> float:
    """``value`` as a float: a real number (Python or numpy; not a bool, a string, a sequence
    or a complex number), finite and > 0, within ``bounds`` (inclusive) when given; else one
    :class:`DataError` naming ``where``, the field ``name``, the value and what was expected."""
    rng = f" within {bounds[0]:g}–{bounds[1]:g} {unit}" if bounds is not None else f" ({unit})"
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise DataError(f"{where}: {name} {value!r}: expected a positive real number{rng}, got "
                        f"{type(value).__name__}")
    x = float(value)
    if not (np.isfinite(x) and x > 0):
        raise DataError(f"{where}: {name} {value!r}: expected a positive real number{rng}")
    if bounds is not None and not bounds[0] <= x <= bounds[1]:
        raise DataError(f"{where}: {name} {x:g} {unit}: expected{rng} (a person's); check the unit and the value")
    return x


def default_sequence(joint: str) -> str:
    """``"zyx"`` for a joint whose name contains "ankle" or "wrist", ``"zxy"`` otherwise."""
    j = joint.lower()
    return "zyx" if ("ankle" in j or "wrist" in j) else "zxy"


def default_joint_names(segments: Sequence[str]) -> Tuple[str, ...]:
    """``"<segment>_<parent>"`` for each segment of a serial chain listed terminal segment
    first (the parent of segment i is i + 1; the top one's is ``"above"``)."""
    segs = tuple(segments)
    return tuple(f"{s}_{segs[i + 1] if i + 1 < len(segs) else 'above'}" for i, s in enumerate(segs))

#: Gravity in a Y-up laboratory (ISB), m/s².
GRAVITY_Y_UP = np.array([0.0, -9.81, 0.0])


@dataclass(kw_only=True)
class Load:
    """One measured external load, at the kinematic rate.

    ``cop`` (T, 3) point of application (m, ICS); ``grf`` (T, 3) force ON the segment BY the
    environment (N, ICS); ``grm`` (T, 3) moment of that action about ``cop`` (N·m, ICS), e.g.
    the free moment of a force plate; ``segment``: the segment it acts on. Frames where the
    load is unknown are NaN; frames without contact are zero force and moment.
    """

    cop: np.ndarray
    grf: np.ndarray
    grm: np.ndarray
    segment: str


@dataclass(kw_only=True)
class Trial:
    """Poses, loads and subject data of one trial (see the module docstring).

    ``p`` (T, n, 3) proximal points (m, ICS); ``R`` (T, n, 3, 3) SCS → ICS; ``R_above``
    (T, 3, 3) and ``p_above`` (T, 3): the segment above the top of the chain (the pelvis for a
    leg, the thorax for an arm), which gives the JCS proximal frame of the top joint; ``w``
    (T, n + 1, 3): natural-coordinate ``w`` vectors of the segments and of the segment above
    (data given as natural coordinates; the JCS ``e1`` of a joint is its proximal segment's
    ``w``), else ``None``; ``loads``: name → :class:`Load`; ``gravity`` (3,) m/s², ICS;
    ``body_mass`` kg, ``height`` m; ``chain``: body segment parameters stored with the trial
    (else ``None``: :func:`gidsym.process` scales a preset); ``events``: label → times (s, on
    the clock of ``time``, e.g. ``"Right Foot Strike"``); ``joint_names`` (n,), the joint at the
    proximal end of each segment; ``joint_sequences`` (n,): ``"zyx"`` (ankle, wrist) or
    ``"zxy"`` (knee, hip, elbow, shoulder), docs/method.md §7; left empty, they default to
    :func:`default_joint_names` and :func:`default_sequence` of each joint.

    Optional: ``t0`` time of the first frame (s); ``side`` (``"right"``/``"left"``, mirrors the
    preset BSPs); ``lengths``: segment lengths measured in the trial (m, by preset kind, used
    to scale the preset BSPs); ``notes``: what the reader found and did (gaps, plates ignored,
    ambiguous contacts...): :class:`gidsym.lab.notes.Note` items (a plain string is taken as an
    ``"info"`` note).
    """

    name: str
    rate: float
    segments: Tuple[str, ...]
    p: np.ndarray
    R: np.ndarray
    R_above: np.ndarray | None = None
    p_above: np.ndarray | None = None
    w: np.ndarray | None = None
    loads: Dict[str, Load] = field(default_factory=dict)
    gravity: np.ndarray
    body_mass: float | None = None
    height: float | None = None
    chain: Chain | None = None
    events: Dict[str, List[float]] = field(default_factory=dict)
    joint_names: Tuple[str, ...] = ()
    joint_sequences: Tuple[str, ...] = ()
    t0: float = 0.0
    side: str | None = None
    lengths: Dict[str, float] | None = None
    notes: List[Note] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.segments = tuple(self.segments)
        self.joint_names = tuple(self.joint_names) or default_joint_names(self.segments)
        self.joint_sequences = tuple(self.joint_sequences) or tuple(default_sequence(j) for j in self.joint_names)
        self.validate()

    # -- derived ------------------------------------------------------------------------------
    @property
    def T(self) -> int:
        """Number of frames."""
        return int(self.p.shape[0])

    @property
    def n(self) -> int:
        """Number of segments."""
        return len(self.segments)

    @property
    def time(self) -> np.ndarray:
        """(T,) time of each frame (s): ``t0 + k / rate``."""
        return self.t0 + np.arange(self.T) / self.rate

    def missing(self) -> Dict[str, np.ndarray]:
        """Segment name → indices of the frames where its pose (``p`` or ``R``) is missing."""
        bad = ~(np.all(np.isfinite(self.p), axis=2) & np.all(np.isfinite(self.R), axis=(2, 3)))
        return {s: np.flatnonzero(bad[:, i]) for i, s in enumerate(self.segments) if bad[:, i].any()}

    # -- validation ---------------------------------------------------------------------------
    def validate(self) -> None:
        """Raise one :class:`DataError` naming the field, segment and frame that is wrong."""
        where = f"trial {self.name!r}"
        if not (isinstance(self.rate, (int, float)) and np.isfinite(self.rate) and self.rate > 0):
            raise DataError(f"{where}: rate {self.rate!r}: expected a positive number of frames per second")
        n = len(self.segments)
        if n == 0:
            raise DataError(f"{where}: no segments")
        if len(set(self.segments)) != n:
            raise DataError(f"{where}: duplicate segment names in {self.segments}")
        p = _array(where, "p", self.p)
        if p.ndim != 3 or p.shape[1:] != (n, 3):
            raise DataError(f"{where}: field 'p': expected shape (T, {n}, 3) (frames, segments "
                            f"{', '.join(self.segments)}, xyz in m), got {p.shape}")
        T = p.shape[0]
        if T == 0:
            raise DataError(f"{where}: no frames")
        R = _array(where, "R", self.R)
        if R.shape != (T, n, 3, 3):
            raise DataError(f"{where}: field 'R': expected shape ({T}, {n}, 3, 3), got {R.shape}")
        err = orthonormality_error(R)
        check_rotations(R, where, "R", self.segments, err=err)
        R, fixed = orthonormalise(R, "field 'R'", tuple(self.segments), err=err)
        self.p, self.R = p, R
        if self.R_above is not None:
            Ra = _array(where, "R_above", self.R_above)
            if Ra.shape != (T, 3, 3):
                raise DataError(f"{where}: field 'R_above': expected shape ({T}, 3, 3), got {Ra.shape}")
            err = orthonormality_error(Ra[:, None])
            check_rotations(Ra[:, None], where, "R_above", ("above",), err=err)
            Ra4, more = orthonormalise(Ra[:, None], "field 'R_above'", err=err)
            self.R_above, fixed = Ra4[:, 0], fixed + more
        if self.p_above is not None:
            pa = _array(where, "p_above", self.p_above)
            if pa.shape != (T, 3):
                raise DataError(f"{where}: field 'p_above': expected shape ({T}, 3), got {pa.shape}")
            self.p_above = pa
        if self.w is not None:
            w = _array(where, "w", self.w)
            if w.shape != (T, n + 1, 3):
                raise DataError(f"{where}: field 'w': expected shape ({T}, {n + 1}, 3) (the segments "
                                f"and the segment above), got {w.shape}")
            self.w = w
        g = _array(where, "gravity", self.gravity)
        if g.shape != (3,) or not np.all(np.isfinite(g)) or not np.linalg.norm(g) > 0:
            raise DataError(f"{where}: field 'gravity': expected 3 finite numbers (m/s², ICS), got {g.tolist()}")
        self.gravity = g
        for name, ld in self.loads.items():
            if not isinstance(ld, Load):
                raise DataError(f"{where}: load {name!r}: expected a gidsym Load, got {type(ld).__name__}")
            if ld.segment not in self.segments:
                raise DataError(f"{where}: load {name!r} acts on {ld.segment!r}, not a segment of the "
                                f"trial ({', '.join(self.segments)})")
            for k in ("cop", "grf", "grm"):
                a = _array(where, f"load {name!r} {k}", getattr(ld, k))
                if a.ndim != 2 or a.shape[1] != 3:
                    raise DataError(f"{where}: load {name!r} field {k!r}: expected shape ({T}, 3), got {a.shape}")
                if a.shape[0] != T:
                    raise DataError(
                        f"{where}: load {name!r} field {k!r} has {a.shape[0]} frames, the kinematics "
                        f"{T} at {self.rate:g} Hz: resample the load to the kinematic rate first "
                        "(gidsym.lab.forceplate.resample)"
                    )
                setattr(ld, k, a)
        if self.body_mass is not None:
            self.body_mass = real_number(where, "field 'body_mass'", self.body_mass, "kg", BODY_MASS_KG)
        if self.height is not None:
            self.height = real_number(where, "field 'height'", self.height, "m", HEIGHT_M)
        if len(self.joint_names) != n:
            raise DataError(f"{where}: field 'joint_names': expected {n} names (one per segment), "
                            f"got {self.joint_names}")
        if len(self.joint_sequences) != n or any(s not in SEQUENCES for s in self.joint_sequences):
            raise DataError(f"{where}: field 'joint_sequences': expected {n} of {SEQUENCES}, "
                            f"got {self.joint_sequences}")
        if self.side not in (None, "right", "left"):
            raise DataError(f"{where}: field 'side': expected 'right', 'left' or None, got {self.side!r}")
        if self.chain is not None and tuple(self.chain.names) != self.segments:
            raise DataError(f"{where}: its chain has segments {self.chain.names}, the trial "
                            f"{self.segments}: they must match in order")
        notes = [n if isinstance(n, Note) else info(str(n)) for n in self.notes]
        self.notes = notes + fixed  # once: the matrices are rotations now


def _array(where: str, name: str, value: object) -> np.ndarray:
    arr = np.asarray(value)
    if arr.dtype.kind not in "iuf":
        raise DataError(f"{where}: field {name!r}: expected a float array, got dtype {arr.dtype}")
    return arr.astype(np.float64, copy=False)
