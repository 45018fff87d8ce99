"""Named sign conventions of joint moments and forces: the sign of each component derived once
from the segment frames' definitions, for both sides (docs/method.md §11).

gidsym computes the net *internal* joint wrench ON the distal segment (:mod:`gidsym.lab.outputs`)
and gives its components about the axes of a frame. Every segment frame is ISB (X anterior,
Y proximal, Z to the right, docs/method.md §6) on both sides, so the JCS and SCS axes of a joint
are, in the neutral pose, ``+Z`` (the flexion axis: the **sagittal** plane's rotations), ``+X``
(**frontal**) and ``+Y`` (**transverse**): JCS ``(e1, e2, e3)`` is ``(Z, X, Y)`` for ``zxy``
joints (knee, hip, elbow, shoulder) and ``(Z, Y, X)`` for ``zyx`` ones (ankle, wrist); an SCS's
``(x, y, z)`` is ``(X, Y, Z)``. :data:`PLANE_AXIS` and :func:`plane_order` say which component is
which plane.

**Which sign is which motion.** A joint's named motion (its angle's positive sense) is defined
once per joint, for no particular side, by what it does to the distal segment
(:data:`MOTIONS`): knee flexion turns the shank's distal direction (−Y) towards posterior (−X);
adduction turns the distal direction towards medial; internal rotation turns the anterior
direction (+X) towards medial; ankle dorsiflexion turns the foot's anterior direction towards
proximal. A rotation turning unit vector ``a`` towards ``b`` is about ``a × b``; with
anterior ``+X``, proximal ``+Y`` and lateral ``+Z`` on the right but ``−Z`` on the left (Z
points to the subject's right on both legs: the left leg's frame is the mirror image of the
right's with Z reversed), ``a × b`` is ``±`` the plane's axis, and that sign,
:func:`angle_sign`, is the whole sign map: knee flexion is about −Z on both sides, adduction
about +X on the right and −X on the left, internal rotation about +Y on the right and −Y on the
left, hip flexion and ankle dorsiflexion about +Z on both sides. Nothing is tabulated per side.

**The conventions** (:data:`CONVENTIONS`): component = ``factor × (M · plane axis)``, with
``factor`` = ``(−1 if the convention reports the external moment) × (+1 if its positive sense
is the angle's, −1 if the opposite) × angle_sign``:

* ``axes`` (the default): the components as the axes give (``factor = 1``), internal moment, in
  the frame asked (``jcs`` by default): today's numbers; what ``+`` means then depends on the
  side, and the header says it per column.
* ``plug-in-gait``: Vicon Plug-in Gait's outputs: the *external* moment, in the distal
  segment's frame, positive in the sense of the joint angles (flexion, adduction, internal
  rotation, dorsiflexion) on both sides, per kg of body mass (N·m/kg; the lab stores N·mm/kg
  as points). An external flexion moment is an internal extensor one: the numbers are those of
  ``isb-internal`` in the distal frame.
* ``isb-internal``: the internal moment in the JCS (Grood & Suntay; Wu et al. 2002), positive
  when extensor, abductor, external rotator and plantarflexor (evertor at the ankle's frontal
  axis) on both sides; N·m.

Forces (``F_<plane>``: the component along the axis of that plane's moment) are the internal
force ON the distal segment in every convention; named conventions mirror them so that ``+`` is
lateral (``F_sagittal``, along the flexion axis), anterior (``F_frontal``) and proximal
(``F_transverse``, along the long axis: ``+`` pulls the distal segment proximally, distraction)
on both sides. Plug-in Gait's own stored forces follow no single rule (its ankle force has the
opposite sign of its knee and hip forces on ``walk.c3d``): they are not claimed to match.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Dict, List, Optional, Sequence, Tuple

import numpy as np

from ..errors import InputError
from .outputs import FRAMES, body_mass, joint_names, joint_sequences, joint_wrench

if TYPE_CHECKING:
    from .process import Result

Array = np.ndarray

PLANES = ("sagittal", "frontal", "transverse")
#: The ISB axis (0 X, 1 Y, 2 Z) whose rotations each plane holds.
PLANE_AXIS = {"sagittal": 2, "frontal": 0, "transverse": 1}


def direction(name: str, side: str) -> Array:
    """An anatomical direction (``anterior``, ``posterior``, ``proximal``, ``distal``,
    ``lateral``, ``medial``) in a segment's ISB frame (3,) on ``side``: lateral is ``+Z`` on the
    right, ``−Z`` on the left (Z points to the subject's right on both sides)."""
    if side not in ("right", "left"):
        raise InputError(f"side {side!r}: expected 'right' or 'left' (the sign of a frontal or transverse "
                         "motion depends on it)")
    right = 1.0 if side == "right" else -1.0
    axes = {"anterior": (0, 1.0), "posterior": (0, -1.0), "proximal": (1, 1.0), "distal": (1, -1.0),
            "lateral": (2, right), "medial": (2, -right)}
    if name not in axes:
        raise InputError(f"direction {name!r}: expected one of {sorted(axes)}")
    k, s = axes[name]
    v = np.zeros(3)
    v[k] = s
    return v


@dataclass(frozen=True)
class Motion:
    """A joint's named motion (its angle's positive sense): the rotation of the distal segment
    turning its ``moving`` direction towards ``toward`` (anatomical directions,
    :func:`direction`); ``opposite``: the motion of the other sense."""

    name: str
    moving: str
    toward: str
    opposite: str

    def axis(self, side: str) -> Array:
        """The rotation axis (3,), ISB frame of ``side``: ``moving × toward``."""
        return np.cross(direction(self.moving, side), direction(self.toward, side))


_FLEX_FWD = Motion("flexion", "distal", "anterior", "extension")  # hip, shoulder, elbow, wrist (palmar)
_ADD = Motion("adduction", "distal", "medial", "abduction")
_INT = Motion("internal rotation", "anterior", "medial", "external rotation")
#: The forearm's and hand's own names for the same rotations (anatomical position, palms forward):
#: pronation turns the palm (anterior) medially, ulnar deviation the hand's distal end medially.
_PRONATION = Motion("pronation", "anterior", "medial", "supination")
_ULNAR = Motion("ulnar deviation", "distal", "medial", "radial deviation")
#: The positive sense of each joint's angles, per plane (Plug-in Gait's and the clinical angles':
#: flexion, adduction, internal rotation, dorsiflexion, inversion), by joint kind (:func:`joint_kind`).
MOTIONS: Dict[str, Dict[str, Motion]] = {
    "hip": {"sagittal": _FLEX_FWD, "frontal": _ADD, "transverse": _INT},
    "knee": {"sagittal": Motion("flexion", "distal", "posterior", "extension"), "frontal": _ADD, "transverse": _INT},
    "ankle": {"sagittal": Motion("dorsiflexion", "anterior", "proximal", "plantarflexion"),
              "frontal": Motion("inversion", "distal", "medial", "eversion"), "transverse": _INT},
    "shoulder": {"sagittal": _FLEX_FWD, "frontal": _ADD, "transverse": _INT},
    "elbow": {"sagittal": _FLEX_FWD, "frontal": _ADD, "transverse": _PRONATION},
    "wrist": {"sagittal": _FLEX_FWD, "frontal": _ULNAR, "transverse": _PRONATION},
}
#: The moment that tends to produce a motion.
AGENT = {"flexion": "flexor", "extension": "extensor", "adduction": "adductor", "abduction": "abductor",
         "internal rotation": "internal rotator", "external rotation": "external rotator",
         "dorsiflexion": "dorsiflexor", "plantarflexion": "plantarflexor", "inversion": "invertor",
         "eversion": "evertor", "pronation": "pronator", "supination": "supinator",
         "ulnar deviation": "ulnar deviator", "radial deviation": "radial deviator"}


def joint_kind(joint: str) -> Optional[str]:
    """The kind of :data:`MOTIONS` a joint's name contains (``"left_knee"`` → ``"knee"``), else None."""
    j = joint.lower()
    return next((k for k in MOTIONS if k in j), None)


def angle_sign(kind: str, plane: str, side: str) -> int:
    """+1 or −1: the axis of the positive motion of ``kind``'s ``plane`` is this times the plane's
    ISB axis (:data:`PLANE_AXIS`) on ``side`` (module docstring)."""
    axis = MOTIONS[kind][plane].axis(side)
    k = PLANE_AXIS[plane]
    if abs(abs(axis[k]) - 1.0) > 1e-12 or np.count_nonzero(axis) != 1:  # a definition error, not data
        raise AssertionError(f"{kind} {plane}: motion axis {axis} is not along ISB axis {'XYZ'[k]}")
    return int(np.sign(axis[k]))


@dataclass(frozen=True)
class Convention:
    """A named moment convention (module docstring): ``external`` (report ``−M``),
    ``positive`` (``"angle"``: the joint angle's positive sense is ``+``; ``"opposite"``: the
    other sense; ``"axes"``: the axes' own signs), ``frame`` and ``projection`` it is given in
    (``None``: the caller's), ``per_kg`` (divided by body mass), and a one-line description."""

    name: str
    external: bool
    positive: str
    frame: Optional[str]
    projection: Optional[str]
    per_kg: bool
    description: str


CONVENTIONS: Dict[str, Convention] = {c.name: c for c in (
    Convention("axes", False, "axes", None, None, False,
               "internal moment ON the distal segment BY the proximal one, components about the frame's axes "
               "(right-hand rule; the meaning of + depends on the side)"),
    Convention("plug-in-gait", True, "angle", "distal", None, True,
               "Plug-in Gait: external moment in the distal segment's frame, + in the sense of the joint angles "
               "(flexion, adduction, internal rotation, dorsiflexion) on both sides, per kg of body mass"),
    Convention("isb-internal", False, "opposite", "jcs", None, False,
               "internal moment in the JCS (ISB, Grood & Suntay), + when extensor, abductor, external rotator, "
               "plantarflexor on both sides (supinator, radial deviator at the elbow and wrist)"),
)}
DEFAULT = "axes"


def convention(name: str) -> Convention:
    """The :class:`Convention` named ``name`` (:data:`CONVENTIONS`); an unknown name raises
    :class:`InputError` listing them."""
    if name not in CONVENTIONS:
        raise InputError(f"convention {name!r}: expected one of {', '.join(CONVENTIONS)}")
    return CONVENTIONS[name]


def plane_order(frame: str, sequence: str) -> Tuple[int, int, int]:
    """Indices of the sagittal, frontal and transverse components among a frame's three
    (module docstring): JCS ``zxy`` (0, 1, 2), ``zyx`` (0, 2, 1); an SCS (2, 0, 1)."""
    if frame == "jcs":
        return (0, 1, 2) if sequence == "zxy" else (0, 2, 1)
    if frame in ("distal", "proximal"):
        return (PLANE_AXIS["sagittal"], PLANE_AXIS["frontal"], PLANE_AXIS["transverse"])
    raise InputError(f"frame {frame!r} has no anatomical planes (the laboratory axes): expected one of "
                     "'jcs', 'distal', 'proximal'")


def resolve(conv: Convention, frame: Optional[str], projection: Optional[str]) -> Tuple[str, str]:
    """The ``(frame, projection)`` a convention is written in: its own, the caller's when it
    has none (default ``jcs``, ``non-orthogonal``); a caller's frame that contradicts the
    convention's raises :class:`InputError`."""
    if conv.frame is not None and frame is not None and frame != conv.frame:
        raise InputError(f"convention {conv.name!r} gives its moments in the {conv.frame!r} frame; frame {frame!r} "
                         "contradicts it: leave the frame out, or use the convention 'axes' with that frame")
    f = conv.frame or frame or "jcs"
    if f not in FRAMES:
        raise InputError(f"frame {f!r}: expected one of {FRAMES}")
    return f, projection or conv.projection or "non-orthogonal"


def moment_factor(conv: Convention, joint: str, plane: str, side: Optional[str]) -> int:
    """The factor (±1) taking the internal moment's component about ``plane``'s axis to the
    convention's (module docstring); ``axes``: 1."""
    if conv.positive == "axes":
        return 1
    kind = joint_kind(joint)
    if kind is None:
        raise InputError(f"convention {conv.name!r}: joint {joint!r} is none of {', '.join(MOTIONS)}, whose "
                         "motions it names: use the convention 'axes'")
    if side not in ("right", "left"):
        raise InputError(f"convention {conv.name!r}: joint {joint!r}: the trial's side is {side!r}; the signs "
                         "of frontal and transverse motions need 'right' or 'left' (set trial.side)")
    s = angle_sign(kind, plane, side)
    return (-1 if conv.external else 1) * (1 if conv.positive == "angle" else -1) * s


def force_factor(conv: Convention, plane: str, side: Optional[str]) -> int:
    """The factor (±1) of the internal force's component along ``plane``'s axis: 1 for
    ``axes``, else mirrored so that + is lateral, anterior, proximal on both sides."""
    if conv.positive == "axes":
        return 1
    if side not in ("right", "left"):
        raise InputError(f"convention {conv.name!r}: the trial's side is {side!r}: expected 'right' or 'left'")
    return 1 if plane != "sagittal" or side == "right" else -1


_FORCE_MEANING = {"sagittal": ("lateral", "medial"), "frontal": ("anterior", "posterior"),
                  "transverse": ("proximal (distraction)", "distal (compression)")}


def meaning(conv: Convention, joint: str, plane: str, side: Optional[str], quantity: str = "M",
            axis: str = "") -> Tuple[str, str]:
    """What a positive and a negative value mean: ``("extensor", "flexor")`` (the internal
    moment named by the motion it tends to produce, also for the external conventions, whose
    ``+`` is then the opposite external moment, :func:`external_name`),
    ``("about +e1", "about −e1")`` where no anatomy is known; forces by direction."""
    kind = joint_kind(joint)
    if quantity == "F":
        if conv.positive == "axes":
            if kind is None or side not in ("right", "left"):
                return f"along +{axis}", f"along −{axis}"
            if plane == "sagittal":
                lat = side == "right"
                return ("lateral", "medial") if lat else ("medial", "lateral")
            return _FORCE_MEANING[plane]
        return _FORCE_MEANING[plane]
    if kind is None or side not in ("right", "left"):
        return f"about +{axis}", f"about −{axis}"
    m = MOTIONS[kind][plane]
    # the column is f × (internal moment about the plane's axis) = f × s × (internal moment towards the angle's motion)
    toward_angle = moment_factor(conv, joint, plane, side) * angle_sign(kind, plane, side)
    pos, neg = (m.name, m.opposite) if toward_angle > 0 else (m.opposite, m.name)
    return AGENT[pos], AGENT[neg]


def external_name(agent: str) -> str:
    """The external moment that an internal ``agent`` moment balances: ``"extensor"`` →
    ``"external flexion moment"``."""
    for motion, who in AGENT.items():
        if who == agent:
            for m in (m for planes in MOTIONS.values() for m in planes.values()):
                if motion in (m.name, m.opposite):
                    return f"external {m.opposite if motion == m.name else m.name} moment"
    return f"external moment opposite to the {agent}"


@dataclass
class JointMoments:
    """Joint moments and forces of a result in a named convention (:func:`joint_moments`).

    ``M``, ``F`` (T, n, 3): components per joint in the order :attr:`components` (the planes
    sagittal, frontal, transverse; ``X Y Z`` for the ICS frame of ``axes``); ``unit_M``,
    ``unit_F`` (``"N·m"`` or ``"N·m/kg"``...); ``positive_M``, ``positive_F`` (n × 3): the
    meaning of ``+`` per joint and component; ``order`` (n, 3) the frame component each
    column takes, ``signs_M``, ``signs_F`` (n, 3) its factor and ``scale`` (1 or 1 / body
    mass): column = ``scale × sign × frame component`` (:meth:`apply`)."""

    convention: Convention
    frame: str
    projection: str
    side: Optional[str]
    joints: Tuple[str, ...]
    components: Tuple[str, ...]
    axes: Tuple[Tuple[str, ...], ...]
    order: Array
    signs_M: Array
    signs_F: Array
    scale: float
    M: Array
    F: Array
    unit_M: str
    unit_F: str
    unit_power: str
    positive_M: Tuple[Tuple[Tuple[str, str], ...], ...]
    positive_F: Tuple[Tuple[Tuple[str, str], ...], ...]

    def __getitem__(self, quantity: str) -> Array:
        """``jm["M"]``, ``jm["F"]``: as :meth:`gidsym.lab.process.Result.joint_wrench`'s dict."""
        if quantity not in ("M", "F"):
            raise KeyError(f"{quantity!r}: expected 'M' or 'F'")
        return self.M if quantity == "M" else self.F

    def apply(self, x: Array, quantity: str = "M", std: bool = False) -> Array:
        """An array (T, n, 3) of components in the frame's axis order as the columns:
        reordered, signed (not for ``std``: a standard deviation keeps its sign) and scaled."""
        x = np.asarray(x, dtype=float)
        idx = np.broadcast_to(self.order[None], x.shape).astype(int)
        out = np.take_along_axis(x, idx, axis=2)
        signs = self.signs_M if quantity == "M" else self.signs_F
        return out * (1.0 if std else signs[None]) * self.scale

    def header(self) -> List[Tuple[str, str]]:
        """``(key, text)`` pairs saying the convention, the frame, the units and what ``+``
        means per joint and component: the CSV (``# key: text``), .sto (``key=text``) and notes
        headers. Keys: ``convention``, ``frame``, ``units``, then ``{joint}_M`` and ``{joint}_F``."""
        c = self.convention
        proj = f", {self.projection} projection" if self.frame == "jcs" else ""
        out = [("convention", f"{c.name}: {c.description}"),
               ("frame", f"{self.frame}{proj}; side {self.side or 'not given'}"),
               ("units", f"force {self.unit_F}, moment {self.unit_M}, power {self.unit_power} (> 0: generation)")]
        for i, j in enumerate(self.joints):
            for q, pos in (("M", self.positive_M[i]), ("F", self.positive_F[i])):
                out.append((f"{j}_{q}", "; ".join(f"{comp} ({ax}) + = {self._said(q, p[0])}, − = {self._said(q, p[1])}"
                                                  for comp, ax, p in zip(self.components, self.axes[i], pos))))
        return out


    def _said(self, quantity: str, what: str) -> str:
        """``what`` a sign means, with the external moment it is for an external convention."""
        if quantity == "M" and self.convention.external and what in AGENT.values():
            return f"{what} (internal; {external_name(what)})"
        return what


def _frame_axes(frame: str) -> Tuple[str, str, str]:
    return {"jcs": ("e1", "e2", "e3"), "ics": ("X", "Y", "Z")}.get(frame, ("x", "y", "z"))


def joint_moments(result: Result, convention: str = DEFAULT, frame: Optional[str] = None,
                  projection: Optional[str] = None, wrench: Optional[Dict[str, Array]] = None) -> JointMoments:
    """The joint moments and forces of ``result`` in the convention named ``convention``
    (:data:`CONVENTIONS`, module docstring), columns by plane; ``frame``, ``projection``: for
    ``axes`` (default ``jcs``, ``non-orthogonal``), else the convention's own (a contradicting
    frame raises :class:`InputError`). ``wrench``: the :func:`gidsym.lab.outputs.joint_wrench`
    of that frame when already computed."""
    conv = globals()["convention"](convention)
    frame, projection = resolve(conv, frame, projection)
    joints = joint_names(result)
    seqs = joint_sequences(result)
    side = result.trial.side
    n = len(joints)
    if frame == "ics":
        if conv.positive != "axes":  # unreachable: named conventions have anatomical frames
            raise InputError(f"convention {conv.name!r}: the ICS has no anatomical planes")
        order = np.tile(np.arange(3), (n, 1))
        components: Tuple[str, ...] = ("X", "Y", "Z")
    else:
        order = np.array([plane_order(frame, s) for s in seqs])
        components = PLANES
    fa = _frame_axes(frame)
    axes = tuple(tuple(fa[k] for k in order[i]) for i in range(n))
    if frame == "ics":
        sM = np.ones((n, 3))
        sF = np.ones((n, 3))
        pos_M = tuple(tuple((f"about +{a}", f"about −{a}") for a in fa) for _ in joints)
        pos_F = tuple(tuple((f"along +{a}", f"along −{a}") for a in fa) for _ in joints)
    else:
        sM = np.array([[moment_factor(conv, j, p, side) for p in PLANES] for j in joints], dtype=float)
        sF = np.array([[force_factor(conv, p, side) for p in PLANES] for j in joints], dtype=float)
        pos_M = tuple(tuple(meaning(conv, j, p, side, "M", axes[i][k]) for k, p in enumerate(PLANES))
                      for i, j in enumerate(joints))
        pos_F = tuple(tuple(meaning(conv, j, p, side, "F", axes[i][k]) for k, p in enumerate(PLANES))
                      for i, j in enumerate(joints))
    scale, per = 1.0, ""
    if conv.per_kg:
        m = body_mass(result)
        if m is None:
            raise InputError(f"convention {conv.name!r} is per kg of body mass, and trial {result.trial.name!r} has "
                             "none: give it (gidsym run --body-mass KG, or trial.body_mass)")
        scale, per = 1.0 / m, "/kg"
    w = wrench if wrench is not None else joint_wrench(result, frame, projection)
    jm = JointMoments(conv, frame, projection, side, joints, components, axes, order, sM, sF, scale,
                      np.empty(0), np.empty(0), f"N·m{per}", f"N{per}", f"W{per}", pos_M, pos_F)
    jm.M, jm.F = jm.apply(w["M"], "M"), jm.apply(w["F"], "F")
    return jm


def column_names(jm: JointMoments, quantity: str, suffix: str = "") -> Sequence[Sequence[str]]:
    """``{joint}_{quantity}_{component}{suffix}`` per joint (n × 3)."""
    return [[f"{j}_{quantity}_{c}{suffix}" for c in jm.components] for j in jm.joints]
