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
from typing import Callable, Dict, List, Mapping, Tuple

from .dynamics import SegmentInputs
from ..model.chain import Chain
from .spatial import SYM6_ORDER, Vec3

ENTRIES = ("quaternion", "motion")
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


def _seg(name: str, rows: int, group: str, frame: str, unit: str, desc: str) -> Slot:
    return Slot(name, rows, True, True, group, frame, unit, desc)


KINEMATIC_SLOTS: Dict[str, Tuple[Slot, ...]] = {
    "quaternion": (
        _seg("p", 3, "kinematics", "ICS", "m", "proximal point P_i"),
        _seg("pddot", 3, "kinematics", "ICS", "m/s^2", "acceleration of P_i"),
        _seg("q", 4, "kinematics", "SCS->ICS", "1", "unit quaternion, scalar first"),
        _seg("qdot", 4, "kinematics", "-", "1/s", "first time derivative of q"),
        _seg("qddot", 4, "kinematics", "-", "1/s^2", "second time derivative of q"),
    ),
    "motion": (
        _seg("p", 3, "kinematics", "ICS", "m", "proximal point P_i"),
        _seg("q", 4, "kinematics", "SCS->ICS", "1", "unit quaternion, scalar first"),
        _seg("omega", 3, "kinematics", "ICS", "rad/s", "angular velocity"),
        _seg("alpha", 3, "kinematics", "ICS", "rad/s^2", "angular acceleration"),
        _seg("acom", 3, "kinematics", "ICS", "m/s^2", "centre-of-mass acceleration"),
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


Accessor = Callable[[int, int], object]


def segment_inputs(
    sig: Signature, get: Mapping[str, Accessor]
) -> Tuple[List[SegmentInputs], Dict[str, Tuple[Vec3, Vec3, Vec3]], Vec3]:
    """Turn slot accessors into the per-segment inputs of :func:`gidsym.core.dynamics.tree_wrenches`.

    ``get[slot](row, col)`` returns one scalar (a numpy (T,) array, an SX, a sympy symbol...).
    In ``bsp="constant"`` mode the chain's numeric values are used, free ones from ``get``.
    """
    chain = sig.chain
    v3 = lambda a, c: (a(0, c), a(1, c), a(2, c))  # noqa: E731
    v4 = lambda a, c: (a(0, c), a(1, c), a(2, c), a(3, c))  # noqa: E731
    segs = []
    for i, s in enumerate(chain.segments):
        def bsp(field: str, rows: int):  # type: ignore[no-untyped-def]
            if sig.bsp == "constant" and not s.is_free(field):
                if field == "mass":
                    return s.mass
                if field == "com":
                    return tuple(s.com)
                I = s.inertia
                return (I[0][0], I[1][1], I[2][2], I[0][1], I[0][2], I[1][2])
            a = get[field]
            return a(0, i) if rows == 1 else tuple(a(r, i) for r in range(rows))

        kin = {
            slot.name: (v4 if slot.rows == 4 else v3)(get[slot.name], i)
            for slot in KINEMATIC_SLOTS[sig.entry]
        }
        segs.append(SegmentInputs(mass=bsp("mass", 1), com=bsp("com", 3), inertia=bsp("inertia", 6), **kin))
    loads = {
        ld: (v3(get[f"cop_{ld}"], 0), v3(get[f"grf_{ld}"], 0), v3(get[f"grm_{ld}"], 0))
        for ld in chain.loads
    }
    return segs, loads, v3(get["gravity"], 0)
