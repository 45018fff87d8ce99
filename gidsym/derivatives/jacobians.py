"""Exact derivatives of the joint wrenches: Jacobians, the inertial-parameter regressor, π ↔ BSPs.

Everything here is automatic differentiation of the one symbolic model
(:meth:`gidsym.SymbolicModel.expressions`, CasADi ``SX``), never finite differences.

Layout of a Jacobian, per frame (``J`` of shape ``(T, 6n, k)``):

* **rows**: segment by segment in chain order, force ``x y z`` then moment ``x y z`` of the wrench
  ON segment ``i`` AT its proximal point BY its proximal neighbour, ICS (N, N·m); row names
  ``foot.F.x`` ... ``foot.M.z``. Row ``6 i + a`` is ``F_i[a]``, row ``6 i + 3 + a`` is ``M_i[a]``.
* **columns**: one block per entry of ``wrt``, in the order given. A block lists its per-segment
  input slots segment by segment (for ``"bsp"``: ``foot.mass``, ``foot.com.x`` .. ``foot.com.z``,
  ``foot.inertia.xx`` .. ``foot.inertia.yz``, then ``shank.mass`` ...; for ``"kinematics"``:
  ``p``, ``pddot``, ``q``, ``qdot``, ``qddot`` of each segment), then its per-load slots load by
  load (``ground.cop.x`` .. ``ground.grm.z``), then ``gravity.x`` .. ``gravity.z``. Component
  names come from :meth:`gidsym.core.signature.Slot.component_names`.
* **inertia columns** are derivatives with respect to the six *independent* tensor elements
  ``xx yy zz xy xz yz`` (SCS, at the centre of mass): a change ``dI_xy`` changes both
  ``I[0, 1]`` and ``I[1, 0]``, so the ``.inertia.xy`` column is the sum of the two partial
  derivatives with respect to the matrix entries.
* **quaternion columns** are derivatives with respect to the four components of ``q`` taken as a
  free 4-vector (the model is polynomial in them); a physical perturbation stays on the unit
  sphere, i.e. uses the projection of these columns on the tangent space.

Structure: segment ``i``'s wrench depends only on the inputs of the segments of its subtree
(itself and the segments distal to it) and on the loads they carry. In a serial chain listed
terminal first and with ``bsp`` columns segment by segment, ``J`` is block lower triangular; in
a tree it is sparser (the right leg's rows do not depend on the left leg). The per-frame
structural non-zero pattern is fixed (``pattern``, CasADi's sparsity of the Jacobian
expression); structural zeros are exact zeros. ``layout="dense"`` (default) returns ``J``;
``layout="sparse"`` returns only the structural non-zeros per frame, ``values`` ``(T, nnz)`` in
column-major (CasADi CCS) order with their ``row`` and ``col`` indices ``(nnz,)``: the layout
the compiled kernels write (pattern density: 47 % for the lower limb's BSP Jacobian, 15 % for
the full body's; dense is simpler, sparse saves memory on trees and long chains).

The regressor (docs/method.md §7): with ``π_i = (m, m c^s, I_P^s)``,
``I_P^s = I^s + m (|c^s|² E − c^s c^sᵀ)`` the inertia about the proximal point in the SCS, the
wrench is affine in ``π``: ``W = Y π + W_loads``. ``Y`` is derived from the model itself: the
BSP inputs are replaced by ``m = π_m``, ``c = (m c)/m``, ``I = I_P − (|m c|² E − (m c)(m c)ᵀ)/m``
and CasADi differentiates with respect to ``π``; the derivative is taken at ``π⁰ = (1, 0, 0)``
per segment, where that substitution is regular and exact (the terms quadratic in ``m c`` vanish
with their derivatives), and the constants are folded, so ``Y`` has no BSP input at all.
``W_loads`` is the model with ``m = 0``, ``c = 0``, ``I = 0`` in its own parameters: the external
loads carried to each proximal point. Neither evaluates the singular map at ``m = 0``, so ``Y`` and
``W_loads`` are exact for any ``π``, massless segments (``π_i = 0``) included. The identity
needs unit quaternions: for ``|q| = 1 + ε`` (batch validation accepts ``ε ≤ 1e-6``) the model's
terms quadratic in ``c`` differ from ``Y π`` by a relative ``O(ε)``. It needs the quaternion entry
too: with ``entry="motion"`` the centre-of-mass acceleration is an input, and the wrench is not
linear in ``π``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from typing import Dict, List, Mapping, Sequence, Tuple, Union

import casadi as ca
import numpy as np

from ..backends.casadi_model import SymbolicModel
from ..backends.batch import BSP_NAMES, Batch, prepare
from ..errors import InputError
from ..model.chain import Chain
from ..core.signature import GROUPS, Signature, Slot
from ..core.spatial import Scalar, Sym6, Vec3

JAC_BACKENDS = ("casadi", "c")
LAYOUTS = ("dense", "sparse")
#: Names of the ten inertial parameters of one segment, in the regressor's column order.
PI_NAMES = ("mass", "mcom.x", "mcom.y", "mcom.z",
            "inertia_P.xx", "inertia_P.yy", "inertia_P.zz", "inertia_P.xy", "inertia_P.xz", "inertia_P.yz")


# -- columns -----------------------------------------------------------------------------------
@dataclass(frozen=True)
class Column:
    """One Jacobian column: entry ``(row, col)`` of input slot ``slot``, named ``name``."""

    slot: str
    row: int
    col: int
    name: str


def all_columns(chain: Chain, entry: str = "quaternion") -> Dict[str, Column]:
    """Every input entry of the model by name (``foot.com.x``, ``ground.cop.z``, ``gravity.y``)."""
    sig = Signature(chain, entry=entry, bsp="input")
    out: Dict[str, Column] = {}
    for s in sig.inputs:
        names = s.component_names(chain)
        for c in range(s.cols(chain.n)):
            for r in range(s.rows):
                nm = names[c * s.rows + r]
                out[nm] = Column(s.name, r, c, nm)
    return out


def parameter_aliases(chain: Chain, entry: str = "quaternion") -> Dict[str, List[Column]]:
    """Every accepted name of input entries → the columns it names, in :func:`all_columns`
    order: the full name (``foot.mass``, ``foot.com.x``, ``ground.cop.z``, ``gravity.z``), an
    owner's slot (``foot.com``, ``ground.cop``), a slot (and component) for every owner
    (``mass``, ``com.y``, ``grf.z``), a group (``bsp``, ``kinematics``, ``loads``, ``gravity``).
    Shared by :func:`columns` (``wrt``) and :func:`gidsym.propagate` (``std``)."""
    sig = Signature(chain, entry=entry, bsp="input")
    groups = {s.name: s.group for s in sig.inputs}
    out: Dict[str, List[Column]] = {}
    for name, c in all_columns(chain, entry).items():
        parts = name.split(".")
        names = {name, groups[c.slot]}
        if c.slot == "gravity":
            names.add("gravity")
        else:
            owner, stem, comp = parts[0], parts[1], (parts[2] if len(parts) > 2 else None)
            names |= {f"{owner}.{stem}", stem}
            if comp is not None:
                names.add(f"{stem}.{comp}")
        for a in names:
            out.setdefault(a, []).append(c)
    return out


def row_names(chain: Chain) -> List[str]:
    """``foot.F.x`` ... ``foot.M.z``, segment by segment: the rows of every Jacobian."""
    return [f"{seg}.{w}.{a}" for seg in chain.names for w in ("F", "M") for a in "xyz"]


def _resolve(chain: Chain, sig: Signature, item: str) -> List[Slot]:
    slots = list(sig.inputs)
    if item in GROUPS:
        return [s for s in slots if s.group == item]
    if item in chain.loads:
        return [s for s in slots if s.load == item]
    if item in ("cop", "grf", "grm") and "ground" in chain.loads:
        item = f"{item}_ground"
    for s in slots:
        if s.name == item:
            return [s]
    raise InputError(
        f"wrt {item!r}: not an input of chain {chain.name!r} (entry {sig.entry!r}); expected a group "
        f"({', '.join(GROUPS)}), an input slot ({', '.join(s.name for s in slots)}),"
        f" a load name ({', '.join(chain.loads) or 'none'}) or an input entry's name as in "
        f"gidsym.propagate ({chain.names[0]}.mass, {chain.names[0]}.com, com.y)"
    )


def _wrt_items(wrt: object) -> List[str]:
    """``wrt`` as a list of names; anything else than a name or a list of names raises."""
    if isinstance(wrt, str):
        return [wrt]
    if isinstance(wrt, (list, tuple)):
        return list(wrt)
    raise InputError(f"wrt {wrt!r}: expected a name (e.g. 'bsp', 'mass', 'foot.mass') or a list of names")


def columns(chain: Chain, wrt: Union[str, Sequence[str]], entry: str = "quaternion") -> List[Column]:
    """The Jacobian columns for ``wrt`` (a group, an input slot, a load name, or a list of them),
    in the order of the module docstring. Unknown names or a column named twice raise
    :class:`gidsym.InputError`."""
    items = _wrt_items(wrt)
    if not items:
        raise InputError(f"wrt is empty; expected one or more of {', '.join(GROUPS)} or input slot names")
    sig = Signature(chain, entry=entry, bsp="input")
    table = all_columns(chain, entry)
    aliases: Dict[str, List[Column]] = {}
    by_slot: Dict[str, List[Column]] = {}
    for c in table.values():
        by_slot.setdefault(c.slot, []).append(c)
    out: List[Column] = []
    owner: Dict[str, str] = {}
    for item in items:
        if not isinstance(item, str):
            raise InputError(f"wrt: expected names (str), got {item!r}")
        block: List[Column] = []
        try:
            slots = _resolve(chain, sig, item)
        except InputError:  # an entry's name (foot.mass, foot.com, com.y): propagate's names
            aliases = aliases or parameter_aliases(chain, entry)
            if item not in aliases:
                raise
            slots = []
            block = list(aliases[item])
        per_seg = [s for s in slots if s.per_segment]
        for i in range(chain.n):
            for s in per_seg:
                block += [c for c in by_slot[s.name] if c.col == i]
        for s in slots:
            if not s.per_segment:
                block += by_slot[s.name]
        for c in block:
            if c.name in owner:
                raise InputError(f"wrt: column {c.name!r} is named twice (by {owner[c.name]!r} and {item!r})")
            owner[c.name] = item
        out += block
    return out


def _tag(text: str) -> str:
    return re.sub(r"\W+", "_", text).strip("_")


# -- symbolic functions ----------------------------------------------------------------------------
def _wrench_rows(F: ca.SX, M: ca.SX) -> ca.SX:
    """``(3, n)`` F, M → ``(6n, 1)``: segment by segment, F x y z then M x y z."""
    return ca.vertcat(*[ca.vertcat(F[:, i], M[:, i]) for i in range(F.shape[1])])


@lru_cache(maxsize=64)
def _jacobian_function(
    chain: Chain, entry: str, form: str, cols: Tuple[Tuple[str, int, int], ...], name: str, with_value: bool = False
) -> ca.Function:
    """Outputs ``J`` (6n × k), preceded by ``W`` (6n × 1, the wrench rows) when ``with_value``."""
    ins, outs, sig = SymbolicModel(chain, form, entry).expressions(bsp="input")
    syms = dict(zip([s.name for s in sig.inputs], ins))
    x = ca.vertcat(*[syms[s][r, c] for s, r, c in cols])
    W = _wrench_rows(outs[0], outs[1])
    chosen = set(cols)
    rest = [syms[s.name][r, c] for s in sig.inputs for c in range(s.cols(chain.n)) for r in range(s.rows)
            if (s.name, r, c) not in chosen]
    J = forward_jacobian(W, x, rest)
    res, names = ([W, J], ["W", "J"]) if with_value else ([J], ["J"])
    return ca.Function(name, ins, res, [s.name for s in sig.inputs], names, {"cse": True})


def jacobian_function(
    chain: Chain, wrt: Union[str, Sequence[str]], entry: str = "quaternion", form: str = "lean"
) -> ca.Function:
    """The per-frame Jacobian as a named ``casadi.Function``.

    Inputs: the model's slots (:mod:`gidsym.core.signature`, BSPs as inputs); output ``J``:
    ``6n × k`` sparse (rows and columns as in the module docstring, ``columns(chain, wrt)``).
    """
    cols = columns(chain, wrt, entry)
    items = _wrt_items(wrt)
    name = _tag(f"{chain.name}_jac_{'_'.join(items)}")
    return _jacobian_function(chain, entry, form, tuple((c.slot, c.row, c.col) for c in cols), name)


def forward_jacobian(y: ca.SX, x: ca.SX, rest: Sequence[ca.SX]) -> ca.SX:
    """``∂y/∂x`` by CasADi's forward mode (``ad_weight = 0``); ``rest``: every other symbol
    ``y`` may depend on (scalars). ``casadi.jacobian`` picks reverse mode for these shapes; forward
    mode gives 20-40 % fewer operations and 2-3× faster compiled kernels here (the kinematics
    Jacobian of the lower limb: 5,061 operations against 6,429, 712 against 1,915 ns per frame),
    as each column follows one input through the recursion distal to proximal."""
    others = ca.vertcat(*rest) if rest else ca.SX(0, 1)
    helper = ca.Function("jac_helper", [x, others], [y], {"ad_weight": 0, "ad_weight_sp": 0})
    return helper.jacobian()(x, others, y)[0]


def _parallel_axis(I: Sym6, k: Scalar, v: Vec3) -> Sym6:
    """``I + k (|v|² E − v vᵀ)`` on ``(xx, yy, zz, xy, xz, yz)`` tuples (any scalar type).

    With ``(I, m, c)`` it moves a central inertia to the proximal point (``I_P``); with
    ``(I_P, −1/m, m c)`` it moves it back.
    """
    x, y, z = v
    return (
        I[0] + k * (y * y + z * z),
        I[1] + k * (x * x + z * z),
        I[2] + k * (x * x + y * y),
        I[3] - k * (x * y),
        I[4] - k * (x * z),
        I[5] - k * (y * z),
    )


def _bsp_of_pi(pi: ca.SX, i: int) -> Tuple[ca.SX, ca.SX, ca.SX]:
    """Segment ``i``'s (mass, com (3), inertia (6)) as expressions of its ``π`` column."""
    m = pi[0, i]
    h = (pi[1, i], pi[2, i], pi[3, i])
    K = tuple(pi[4 + r, i] for r in range(6))
    com = [hk / m for hk in h]
    inertia = _parallel_axis(K, -1 / m, h)  # type: ignore[arg-type]
    return m, ca.vertcat(*com), ca.vertcat(*inertia)


@lru_cache(maxsize=16)
def _regressor_function(chain: Chain, form: str, at: Tuple[float, ...]) -> ca.Function:
    ins, outs, sig = SymbolicModel(chain, form, "quaternion").expressions(bsp="input")
    syms = dict(zip([s.name for s in sig.inputs], ins))
    W = _wrench_rows(outs[0], outs[1])
    n = chain.n
    pi = ca.SX.sym("pi", 10, n)
    parts = [_bsp_of_pi(pi, i) for i in range(n)]
    bsp_syms = [syms["mass"], syms["com"], syms["inertia"]]
    bsp_of_pi = [ca.horzcat(*[p[0] for p in parts]), ca.horzcat(*[p[1] for p in parts]),
                 ca.horzcat(*[p[2] for p in parts])]
    W_pi = ca.substitute([W], bsp_syms, bsp_of_pi)[0]
    rest = [syms[s.name][r, c] for s in sig.inputs if s.group != "bsp"
            for c in range(s.cols(n)) for r in range(s.rows)]
    Y = forward_jacobian(W_pi, ca.vec(pi), rest)  # columns: π of segment 0 (10), then segment 1 ...
    Y = ca.sparsify(ca.substitute(Y, ca.vec(pi), ca.DM(at)))  # fold π = π⁰: no BSP input left
    zeros = [ca.DM.zeros(*s.shape) for s in bsp_syms]
    W_loads = ca.substitute([W], bsp_syms, zeros)[0]
    keep = [s for s in sig.inputs if s.group != "bsp"]
    return ca.Function(
        _tag(f"{chain.name}_regressor"),
        [syms[s.name] for s in keep],
        [Y, W_loads],
        [s.name for s in keep],
        ["Y", "W_loads"],
        {"cse": True},
    )


def regressor_function(chain: Chain, form: str = "lean", at: np.ndarray | None = None) -> ca.Function:
    """The per-frame regressor as a named ``casadi.Function``.

    Inputs: the kinematic slots, ``gravity`` and the load slots (no BSPs); outputs ``Y``
    (``6n × 10n``; rows as the Jacobians, columns per segment ``π_i`` in :data:`PI_NAMES` order)
    and ``W_loads`` (``6n × 1``). ``at``: the point ``π⁰`` (``(n, 10)``) where the derivative is
    taken; the default ``m = 1, m c = 0, I_P = 0`` is exact. Any other regular point gives the
    same ``Y`` up to rounding (a test of the linearity).
    """
    n = chain.n
    if at is None:
        at_arr = np.zeros((n, 10))
        at_arr[:, 0] = 1.0
    else:
        at_arr = np.asarray(at, dtype=float).reshape(n, 10)
        if np.any(at_arr[:, 0] == 0):
            raise ValueError("regressor_function: π⁰ needs non-zero masses (c = m c / m)")
    return _regressor_function(chain, form, tuple(at_arr.ravel()))  # vec order: segment 0 first


# -- evaluation over frames --------------------------------------------------------------------
def _map_args(f: ca.Function, batch: Batch) -> Dict[str, np.ndarray]:
    from ..backends.casadi_batch import slot_args

    args = slot_args(batch)
    return {k: v for k, v in args.items() if k in f.name_in()}


def _run(
    f: ca.Function, batch: Batch, backend: str, threads: int = 1, description: Sequence[str] = (), form: str = "lean"
) -> Dict[str, np.ndarray]:
    """Evaluate ``f`` over the frames of ``batch``: every output's structural non-zeros per
    frame, ``(T, nnz)`` in CasADi's compressed-column order (``f.sparsity_out``)."""
    if backend == "c":
        from ..compiled import derivatives as c_derivatives

        return c_derivatives.compiled(f, batch.signature.chain, description, form).run(batch, threads)
    res = f.map(batch.T)(**_map_args(f, batch))
    return {
        name: np.asarray(res[name].nonzeros(), dtype=float).reshape(batch.T, f.sparsity_out(name).nnz())
        for name in f.name_out()
    }


def _scatter(values: np.ndarray, sp: ca.Sparsity) -> np.ndarray:
    rows, cols = (np.asarray(a, dtype=np.intp) for a in sp.get_triplet())
    dense = np.zeros((values.shape[0], sp.size1(), sp.size2()))
    dense[:, rows, cols] = values
    return dense


def _pattern(sp: ca.Sparsity) -> np.ndarray:
    rows, cols = sp.get_triplet()
    mask = np.zeros((sp.size1(), sp.size2()), dtype=bool)
    mask[rows, cols] = True
    return mask


def _package(values: np.ndarray, sp: ca.Sparsity, layout: str) -> Dict[str, object]:
    if layout == "dense":
        return {"J": _scatter(values, sp)}
    rows, cols = (np.asarray(a, dtype=np.intp) for a in sp.get_triplet())
    return {"values": values, "row": rows, "col": cols}


def _check_options(backend: str, layout: str) -> None:
    if backend not in JAC_BACKENDS:
        raise ValueError(f"backend {backend!r}: expected one of {JAC_BACKENDS} (derivatives are exact AD)")
    if layout not in LAYOUTS:
        raise ValueError(f"layout {layout!r}: expected one of {LAYOUTS}")


def jacobian(
    chain: Chain,
    wrt: Union[str, Sequence[str]] = "bsp",
    backend: str = "casadi",
    *,
    entry: str = "quaternion",
    form: str = "lean",
    layout: str = "dense",
    threads: int = 1,
    **arrays: object,
) -> Dict[str, object]:
    """Exact Jacobian of every proximal wrench with respect to the inputs named by ``wrt``.

    ``wrt``: ``"bsp"`` (mass, com, inertia of each segment), ``"kinematics"`` (p, pddot, q, qdot,
    qddot), ``"loads"`` (cop, grf, grm of each load), ``"gravity"``, an input slot name
    (``"mass"``, ``"q"``, ``"cop_ground"`` or ``"cop"``), a load name, an input entry's name as
    in :func:`gidsym.propagate` (``"foot.mass"``, ``"foot.com"``, ``"com.y"``), or a list of them.
    ``arrays``: the batch inputs of :func:`gidsym.evaluate`. ``backend``: ``"casadi"`` (the
    virtual machine) or ``"c"`` (compiled, ``threads`` threads).

    Returns ``J`` ``(T, 6n, k)`` (``layout="dense"``; ``values`` ``(T, nnz)``, ``row``, ``col``
    for ``"sparse"``), ``columns`` (k names), ``rows`` (6n names) and ``pattern`` ``(6n, k)``
    (structural non-zeros); layout in the module docstring. NaN inputs give NaN in their frames.
    """
    _check_options(backend, layout)
    cols = columns(chain, wrt, entry)
    f = jacobian_function(chain, wrt, entry, form)
    batch = prepare(chain, arrays, entry=entry)
    sp = f.sparsity_out("J")
    values = _run(f, batch, backend, threads, jacobian_description(chain, cols, entry, form), form)["J"]
    out = _package(values, sp, layout)
    out.update(columns=[c.name for c in cols], rows=row_names(chain), pattern=_pattern(sp))
    return out


def jacobian_description(chain: Chain, cols: Sequence[Column], entry: str, form: str) -> List[str]:
    """The layout of a Jacobian function's output, as lines (the C header's description)."""
    lines = [
        "Exact Jacobian J = dW/dx (CasADi automatic differentiation) of the proximal wrenches of",
        f"chain {chain.name!r} (entry {entry!r}, form {form!r}), one frame per call.",
        f"Rows (6n = {6 * chain.n}): segment by segment in chain order ({', '.join(chain.names)}),",
        "force x y z then moment x y z of the wrench ON segment i AT P_i BY its proximal",
        "neighbour, ICS (N, N*m): row 6i+a is F_i[a], row 6i+3+a is M_i[a].",
        f"Columns (k = {len(cols)}), in this order:",
    ]
    names = [c.name for c in cols]
    line = " "
    for nm in names:
        if len(line) + len(nm) + 1 > 92:
            lines.append(line)
            line = " "
        line += " " + nm
    lines.append(line)
    lines += [
        "inertia.xy etc.: the independent tensor elements xx yy zz xy xz yz (SCS, at the CoM): a",
        "change of I_xy moves both I[0][1] and I[1][0]. q.s etc.: the quaternion as a free 4-vector.",
        "J is sparse with a fixed per-frame pattern (segment i depends only on its subtree): each",
        "frame stores its structural nonzeros in CasADi's compressed-column order (column by",
        "column, rows increasing); <function>_sparsity_out gives the pattern.",
    ]
    return lines


def _columns_jacobian(
    chain: Chain, cols: Sequence[Column], batch: Batch, form: str, backend: str, threads: int
) -> Tuple[np.ndarray, np.ndarray]:
    """The wrench rows ``(T, 6n)`` and the dense Jacobian ``(T, 6n, k)`` for an explicit list
    of columns, from one function (used by the propagation)."""
    key = tuple((c.slot, c.row, c.col) for c in cols)
    entry = batch.signature.entry
    f = _jacobian_function(chain, entry, form, key, _tag(f"{chain.name}_value_jac_{len(cols)}"), True)
    desc = jacobian_description(chain, cols, entry, form) + ["W: the wrench rows (6n x 1), in the row order of J."]
    out = _run(f, batch, backend, threads, desc, form)
    return out["W"], _scatter(out["J"], f.sparsity_out("J"))


def _prepare_regressor(chain: Chain, arrays: Mapping[str, object]) -> Tuple[Batch, np.ndarray]:
    """Validate the inputs; BSPs are optional (the regressor does not use them). Returns the
    batch and ``π`` ``(n, 10)`` of the BSPs known (chain values or overrides), NaN elsewhere."""
    arrays = dict(arrays)
    unknown = np.zeros(chain.n, dtype=bool)
    placeholders = {"mass": lambda: np.ones(chain.n), "com": lambda: np.zeros((chain.n, 3)),
                    "inertia": lambda: np.tile(np.eye(3), (chain.n, 1, 1))}
    free = {f for _, f in chain.free_fields()}
    for f in BSP_NAMES:
        if f in free and f not in arrays:
            arrays[f] = placeholders[f]()
            unknown |= np.array([s.is_free(f) for s in chain.segments])
    batch = prepare(chain, arrays)
    inertia = np.empty((chain.n, 3, 3))
    I6 = batch.inertia6
    for a, (r, c) in enumerate(((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))):
        inertia[:, r, c] = inertia[:, c, r] = I6[:, a]
    pi = bsp_to_pi(batch.mass, batch.com, inertia)
    pi[unknown] = np.nan
    return batch, pi


def regressor(
    chain: Chain,
    backend: str = "casadi",
    *,
    form: str = "lean",
    threads: int = 1,
    **arrays: object,
) -> Dict[str, object]:
    """The inertial-parameter regressor over T frames: ``W = Y π + W_loads``.

    ``arrays``: the batch inputs of :func:`gidsym.evaluate` (entry ``"quaternion"``); BSPs are
    optional (free BSPs need no value: identification). Returns ``Y`` ``(T, 6n, 10n)`` (rows as
    :func:`jacobian`, columns segment by segment in :data:`PI_NAMES` order: m, m c_x, m c_y,
    m c_z, I_xx, I_yy, I_zz, I_xy, I_xz, I_yz of ``I_P`` in the SCS, tensor elements),
    ``W_loads`` ``(T, 6n)`` (the external loads carried to each proximal point, ICS),
    ``columns`` (``foot.mass``, ``foot.mcom.x``, ``foot.inertia_P.xy``...), ``rows``, and
    ``pi`` ``(10n,)``: π of the chain's BSPs (or the ``mass``/``com``/``inertia`` given), NaN
    for free ones not given, so that ``Y @ pi + W_loads`` is the wrench.
    """
    _check_options(backend, "dense")
    f = regressor_function(chain, form)
    batch, pi = _prepare_regressor(chain, arrays)
    out = _run(f, batch, backend, threads, regressor_description(chain, form), form)
    return {
        "Y": _scatter(out["Y"], f.sparsity_out("Y")),
        "W_loads": _scatter(out["W_loads"], f.sparsity_out("W_loads"))[:, :, 0],
        "columns": [f"{seg}.{p}" for seg in chain.names for p in PI_NAMES],
        "rows": row_names(chain),
        "pi": pi.ravel(),
    }


def regressor_description(chain: Chain, form: str) -> List[str]:
    """The layout of the regressor function's outputs, as lines (the C header's description)."""
    return [
        f"The inertial-parameter regressor of chain {chain.name!r} (form {form!r}): W = Y pi + W_loads",
        "(exact for unit quaternions). Rows (6n) of Y and W_loads: segment by segment in chain",
        f"order ({', '.join(chain.names)}), F x y z then M x y z, ICS. Columns of Y (10n): per",
        "segment pi_i = (m, m c_x, m c_y, m c_z, I_xx, I_yy, I_zz, I_xy, I_xz, I_yz), with",
        "I = I_P = I_c + m (|c|^2 E - c c^T) about the proximal point, SCS, tensor elements.",
        "W_loads: the external loads carried to each proximal point (the massless chain).",
        "Y is sparse with a fixed pattern: each frame stores its structural nonzeros in CasADi's",
        "compressed-column order; <function>_sparsity_out gives the pattern.",
    ]


# -- π ↔ BSPs ------------------------------------------------------------------------------------
def _sym6(inertia: np.ndarray) -> Tuple[np.ndarray, ...]:
    I = np.asarray(inertia, dtype=float)
    if I.shape[-2:] != (3, 3):
        raise ValueError(f"inertia: expected shape (..., 3, 3), got {I.shape}")
    asym = np.max(np.abs(I - np.swapaxes(I, -1, -2)), initial=0.0)
    if asym > 1e-9 * max(np.max(np.abs(I), initial=0.0), 1e-300):
        raise ValueError(f"inertia: not symmetric (max |I − Iᵀ| = {asym:.3g} kg·m²)")
    return tuple(I[..., r, c] for r, c in ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)))


def bsp_to_pi(mass: object, com: object, inertia: object) -> np.ndarray:
    """π from the BSPs: ``mass`` (...,) kg, ``com`` (..., 3) m (SCS, from P), ``inertia``
    (..., 3, 3) kg·m² (at the centre of mass, SCS) → ``(..., 10)``: ``m, m c, I_P`` with
    ``I_P = I + m (|c|² E − c cᵀ)`` as ``xx yy zz xy xz yz`` (tensor elements)."""
    m = np.asarray(mass, dtype=float)
    c = np.asarray(com, dtype=float)
    if c.shape[-1:] != (3,) or c.shape[:-1] != m.shape:
        raise ValueError(f"com: expected shape {m.shape + (3,)} for mass of shape {m.shape}, got {c.shape}")
    I6 = _sym6(inertia)
    if I6[0].shape != m.shape:
        raise ValueError(f"inertia: expected shape {m.shape + (3, 3)}, got {np.shape(inertia)}")
    IP = _parallel_axis(I6, m, (c[..., 0], c[..., 1], c[..., 2]))  # type: ignore[arg-type]
    return np.stack([m, m * c[..., 0], m * c[..., 1], m * c[..., 2], *IP], axis=-1)


def pi_to_bsp(pi: object) -> Dict[str, np.ndarray]:
    """The BSPs of π ``(..., 10)``: ``mass`` (...,), ``com`` (..., 3), ``inertia`` (..., 3, 3) at
    the centre of mass. No physical check (an identified π may be non-physical: build a
    :class:`gidsym.Chain` to validate). ``m = 0``: the centre of mass is undefined; ``com`` is
    set to 0 and ``inertia`` to ``I_P`` when ``m c = 0``, and a ``ValueError`` is raised when
    ``m c ≠ 0`` (a massless body has no first moment)."""
    p = np.asarray(pi, dtype=float)
    if p.shape[-1:] != (10,):
        raise ValueError(f"pi: expected shape (..., 10) (m, m c, I_P per segment), got {p.shape}")
    m = p[..., 0]
    h = p[..., 1:4]
    zero = m == 0
    if np.any(zero & np.any(h != 0, axis=-1)):
        idx = np.argwhere(zero & np.any(h != 0, axis=-1))[0]
        raise ValueError(f"pi{list(idx)}: m = 0 with m c = {h[tuple(idx)].tolist()} ≠ 0 has no centre of mass")
    safe = np.where(zero, 1.0, m)
    com = np.where(zero[..., None], 0.0, h / safe[..., None])
    K = tuple(p[..., 4 + r] for r in range(6))
    inv = np.where(zero, 0.0, -1.0 / safe)
    I6 = _parallel_axis(K, inv, (h[..., 0], h[..., 1], h[..., 2]))  # type: ignore[arg-type]
    inertia = np.empty(m.shape + (3, 3))
    for a, (r, c) in enumerate(((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))):
        inertia[..., r, c] = inertia[..., c, r] = I6[a]
    return {"mass": m.copy(), "com": com, "inertia": inertia}
