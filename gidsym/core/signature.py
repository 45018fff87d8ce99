"""The ABI of a chain's model: named input and output slots, their shapes, frames and units.

One :class:`Signature` drives every backend: the CasADi function's named inputs and outputs,
the generated C header tables, the batch interface of :func:`gidsym.evaluate` and the Jacobian
column names. A *slot* holds, per frame, a ``rows × cols`` block stored column-major
(CasADi's layout), where ``cols`` is the number of segments for per-segment slots and 1
otherwise. A per-segment batch array of shape ``(T, n, rows)`` in C order is therefore exactly
``T`` consecutive slots: no copy between numpy and CasADi or C.

Inputs (entry ``"quaternion"``, the default):

=========  ==========  =========  ======  =========================================================
slot       slot shape  batch      frame   meaning
=========  ==========  =========  ======  =========================================================
p          3 × n       (T, n, 3)  ICS     proximal point P_i of each segment (m)
pddot      3 × n       (T, n, 3)  ICS     its acceleration (m/s²)
q          4 × n       (T, n, 4)  SCS→ICS unit quaternion, scalar first
qdot       4 × n       (T, n, 4)  —       dq/dt (1/s)
qddot      4 × n       (T, n, 4)  —       d²q/dt² (1/s²)
gravity    3 × 1       (3,)       ICS     gravity (m/s²), e.g. (0, 0, −9.81)
mass       1 × n       (n,)       —       segment masses (kg)
com        3 × n       (n, 3)     SCS     centre of mass from P_i (m)
inertia    6 × n       (n, 3, 3)  SCS     inertia at the CoM (kg·m²), slot order xx yy zz xy xz yz
cop_L      3 × 1       (T, 3)     ICS     point of application of load L (m)
grf_L      3 × 1       (T, 3)     ICS     force exerted ON the segment BY the environment (N)
grm_L      3 × 1       (T, 3)     ICS     moment of that action about cop_L (N·m)
=========  ==========  =========  ======  =========================================================

Entry ``"motion"`` replaces ``pddot, qdot, qddot`` by ``omega``, ``alpha`` (3 × n, ICS, rad/s
and rad/s²) and ``acom`` (3 × n, ICS, centre-of-mass acceleration, m/s²).

Outputs: ``F``, ``M`` (3 × n, ICS): the wrench exerted ON each segment AT its proximal point BY
its proximal neighbour, N and N·m; optionally ``F_scs``, ``M_scs``: the same in the segment's
own SCS.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Callable, Dict, List, Mapping, Tuple

from .dynamics import SEGMENT_INPUTS, LoadInputs, MotionInputs, QuaternionInputs, SegmentInputs
from .spatial import SYM6_INDEX, SYM6_ORDER, Quat, Scalar, Sym6, Vec3

if TYPE_CHECKING:  # the model package builds on core: no import at run time
    from ..model.chain import Chain, Segment

#: The entry points: which kinematic inputs a model takes (one input type each,
#: :data:`gidsym.core.dynamics.SEGMENT_INPUTS`).
ENTRIES = tuple(SEGMENT_INPUTS)
BSP_MODES = ("input", "constant")
GROUPS = ("kinematics", "bsp", "loads", "gravity")


@dataclass(frozen=True)
class Slot:
    """One named input or output. ``per_segment``: ``cols = n``; ``per_frame``: one block per
    frame in a batch (else one block for the whole batch)."""

    name: str
    rows: int
    per_segment: bool
    per_frame: bool
    group: str
    frame: str
    unit: str
    description: str
    load: str | None = None

    def cols(self, n: int) -> int:
        return n if self.per_segment else 1

    def size(self, n: int) -> int:
        return self.rows * self.cols(n)

    def batch_shape(self) -> str:
        if self.name == "inertia":
            return "(n, 3, 3)"
        if self.name == "mass":
            return "(n,)"
        inner = f"n, {self.rows}" if self.per_segment else f"{self.rows}"
        return f"(T, {inner})" if self.per_frame else f"({inner}{'' if self.per_segment else ','})"

    def component_names(self, chain: Chain) -> List[str]:
        """Names of the slot's entries in storage order (column-major: segment by segment),
        ``owner.slot.component``: ``foot.mass``, ``foot.com.x``, ``thigh.inertia.xy`` (the tensor
        element I[0, 1]), ``foot.q.s``, ``ground.cop.x``, ``plate_r.grf.z``, ``gravity.z``."""
        comps = _COMPONENTS.get(self.name, ("x", "y", "z"))
        if self.per_segment:
            owners = chain.names
            return [f"{o}.{self.name}" + (f".{c}" if self.rows > 1 else "") for o in owners for c in comps]
        if self.load:  # cop_plate_r -> plate_r.cop.x (the load name may contain "_")
            stem = self.name[: -len(self.load) - 1]
            return [f"{self.load}.{stem}.{c}" for c in comps]
        return [f"{self.name}.{c}" for c in comps]


_COMPONENTS: Dict[str, Tuple[str, ...]] = {
    "q": ("s", "x", "y", "z"),
    "qdot": ("s", "x", "y", "z"),
    "qddot": ("s", "x", "y", "z"),
    "inertia": SYM6_ORDER,
    "mass": ("",),
}


def _kinematic_slot(name: str, rows: int, frame: str, unit: str, description: str) -> Slot:
    """A per-segment, per-frame slot of the group ``kinematics``."""
    return Slot(name, rows, True, True, "kinematics", frame, unit, description)


KINEMATIC_SLOTS: Dict[str, Tuple[Slot, ...]] = {
    "quaternion": (
        _kinematic_slot("p", 3, "ICS", "m", "proximal point P_i"),
        _kinematic_slot("pddot", 3, "ICS", "m/s^2", "acceleration of P_i"),
        _kinematic_slot("q", 4, "SCS->ICS", "1", "unit quaternion, scalar first"),
        _kinematic_slot("qdot", 4, "-", "1/s", "first time derivative of q"),
        _kinematic_slot("qddot", 4, "-", "1/s^2", "second time derivative of q"),
    ),
    "motion": (
        _kinematic_slot("p", 3, "ICS", "m", "proximal point P_i"),
        _kinematic_slot("q", 4, "SCS->ICS", "1", "unit quaternion, scalar first"),
        _kinematic_slot("omega", 3, "ICS", "rad/s", "angular velocity"),
        _kinematic_slot("alpha", 3, "ICS", "rad/s^2", "angular acceleration"),
        _kinematic_slot("acom", 3, "ICS", "m/s^2", "centre-of-mass acceleration"),
    ),
}
GRAVITY_SLOT = Slot("gravity", 3, False, False, "gravity", "ICS", "m/s^2", "gravity")
BSP_SLOTS = (
    Slot("mass", 1, True, False, "bsp", "-", "kg", "segment mass"),
    Slot("com", 3, True, False, "bsp", "SCS", "m", "centre of mass from P_i"),
    Slot("inertia", 6, True, False, "bsp", "SCS", "kg*m^2", "inertia at the CoM: xx yy zz xy xz yz"),
)


def load_slots(load: str) -> Tuple[Slot, ...]:
    return (
        Slot(f"cop_{load}", 3, False, True, "loads", "ICS", "m", f"point of application of load {load}", load),
        Slot(f"grf_{load}", 3, False, True, "loads", "ICS", "N", f"force ON the segment BY load {load}", load),
        Slot(f"grm_{load}", 3, False, True, "loads", "ICS", "N*m", f"moment of load {load} about its cop", load),
    )


def output_slots(scs: bool) -> Tuple[Slot, ...]:
    outs = [
        Slot("F", 3, True, True, "out", "ICS", "N", "force ON segment i AT P_i BY its proximal neighbour"),
        Slot("M", 3, True, True, "out", "ICS", "N*m", "moment ON segment i AT P_i BY its proximal neighbour"),
    ]
    if scs:
        outs += [
            Slot("F_scs", 3, True, True, "out", "SCS", "N", "F in the segment's own SCS"),
            Slot("M_scs", 3, True, True, "out", "SCS", "N*m", "M in the segment's own SCS"),
        ]
    return tuple(outs)


@dataclass(frozen=True)
class Signature:
    """The inputs and outputs of one model function for one chain."""

    chain: Chain
    entry: str = "quaternion"
    bsp: str = "input"
    scs: bool = False

    def __post_init__(self) -> None:
        if self.entry not in ENTRIES:
            raise ValueError(f"entry {self.entry!r}: expected one of {ENTRIES}")
        if self.bsp not in BSP_MODES:
            raise ValueError(f"bsp {self.bsp!r}: expected one of {BSP_MODES}")

    @property
    def inputs(self) -> Tuple[Slot, ...]:
        slots: List[Slot] = list(KINEMATIC_SLOTS[self.entry]) + [GRAVITY_SLOT]
        free = {f for _, f in self.chain.free_fields()}
        slots += [s for s in BSP_SLOTS if self.bsp == "input" or s.name in free]
        for load in self.chain.loads:
            slots += load_slots(load)
        return tuple(slots)

    @property
    def outputs(self) -> Tuple[Slot, ...]:
        return output_slots(self.scs)

    def input(self, name: str) -> Slot:
        for s in self.inputs:
            if s.name == name:
                return s
        raise KeyError(name)


#: ``get[slot](row, col)``: one scalar of a slot (a numpy (T,) array or float, an SX, a sympy symbol).
Accessor = Callable[[int, int], Scalar]


def matrix_accessor(m: Any) -> Accessor:
    """The accessor of a matrix indexed ``m[row, col]`` (a CasADi ``SX``, a numpy array)."""
    return lambda r, c: m[r, c]


def _vec3(get: Accessor, col: int) -> Vec3:
    """Column ``col`` of a 3-row slot."""
    return (get(0, col), get(1, col), get(2, col))


def _quat(get: Accessor, col: int) -> Quat:
    """Column ``col`` of a 4-row slot (a quaternion or its derivative, scalar first)."""
    return (get(0, col), get(1, col), get(2, col), get(3, col))


def _body_parameters(sig: Signature, segment: "Segment", i: int, get: Mapping[str, Accessor]) -> Tuple[Scalar, Vec3, Sym6]:
    """``(mass, com, inertia)`` of segment ``i``: the slots' entries, or in ``bsp="constant"``
    mode the chain's numbers for the fields not declared free (inertia as :data:`SYM6_ORDER`)."""
    def constant(field: str) -> bool:
        return sig.bsp == "constant" and not segment.is_free(field)

    mass = segment.mass if constant("mass") else get["mass"](0, i)
    com = tuple(segment.com) if constant("com") else _vec3(get["com"], i)
    if constant("inertia"):
        I = segment.inertia
        inertia = tuple(I[r][c] for r, c in SYM6_INDEX)
    else:
        inertia = tuple(get["inertia"](r, i) for r in range(6))
    return mass, com, inertia  # type: ignore[return-value]  # tuples of 3 and 6 by construction


def segment_inputs(
    sig: Signature, get: Mapping[str, Accessor]
) -> Tuple[List[SegmentInputs], Dict[str, LoadInputs], Vec3]:
    """Turn slot accessors into the inputs of :func:`gidsym.core.dynamics.tree_wrenches`: one
    :class:`~gidsym.core.dynamics.QuaternionInputs` or :class:`~gidsym.core.dynamics.MotionInputs`
    per segment (by ``sig.entry``), the loads ``{name: (cop, grf, grm)}`` and gravity (ICS).

    ``get[slot](row, col)`` returns one scalar (a numpy (T,) array, an SX, a sympy symbol...).
    In ``bsp="constant"`` mode the chain's numeric values are used, free ones from ``get``.
    """
    chain = sig.chain
    segments: List[SegmentInputs] = []
    for i, segment in enumerate(chain.segments):
        mass, com, inertia = _body_parameters(sig, segment, i, get)
        p, q = _vec3(get["p"], i), _quat(get["q"], i)
        if sig.entry == "quaternion":
            segments.append(QuaternionInputs(
                p=p, pddot=_vec3(get["pddot"], i), q=q, qdot=_quat(get["qdot"], i), qddot=_quat(get["qddot"], i),
                mass=mass, com=com, inertia=inertia,
            ))
        else:
            segments.append(MotionInputs(
                p=p, q=q, omega=_vec3(get["omega"], i), alpha=_vec3(get["alpha"], i), acom=_vec3(get["acom"], i),
                mass=mass, com=com, inertia=inertia,
            ))
    loads = {ld: (_vec3(get[f"cop_{ld}"], 0), _vec3(get[f"grf_{ld}"], 0), _vec3(get[f"grm_{ld}"], 0)) for ld in chain.loads}
    return segments, loads, _vec3(get["gravity"], 0)
