"""Exact Jacobians of the joint wrenches with respect to named inputs, and the machinery that
evaluates a derivative function over the frames of a batch (shared with :mod:`.regressor`).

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
  free 4-vector (the model is polynomial in them), and likewise those of ``qdot`` and ``qddot``.
  A physically consistent perturbation ``(dq, dqdot, dqddot)`` of a segment keeps the whole
  state on the unit-norm manifold: the derivatives of ``|q|² = 1``, ``q·qdot = 0`` and
  ``q·qddot + |qdot|² = 0`` vanish along it,

  - ``q·dq = 0`` (``dq`` in the tangent space of the unit sphere),
  - ``dq·qdot + q·dqdot = 0``,
  - ``dq·qddot + q·dqddot + 2 qdot·dqdot = 0``.

  Projecting the ``q`` columns alone on the sphere's tangent space is not enough. The lean and
  paper forms (``form=``) are equal on the manifold, so their ``J v`` agree to rounding along a
  consistent direction (seen: 1e-15 relative on the lower limb), but they are different
  functions off it: along ``dq`` tangent with ``dqdot = dqddot = 0`` (``qdot ≠ 0``) they differ by
  40-50 % of ``|J v|`` there, and neither is then the derivative along a motion.

Structure: segment ``i``'s wrench depends only on the inputs of the segments of its subtree
(itself and the segments distal to it) and on the loads they carry. In a serial chain listed
terminal first and with ``bsp`` columns segment by segment, ``J`` is block lower triangular; in
a tree it is sparser (the right leg's rows do not depend on the left leg). The per-frame
structural non-zero pattern is fixed (``pattern``, CasADi's sparsity of the Jacobian
expression); structural zeros are exact zeros. ``layout="dense"`` (default) returns ``J``;
``layout="sparse"`` returns only the structural non-zeros per frame, ``values`` ``(T, nnz)`` in
column-major (CasADi CCS) order with their ``row`` and ``col`` indices ``(nnz,)``: the layout
the compiled kernels write (the pattern is far from dense for trees and long chains: figures
in benchmarks/RESULTS.md; dense is simpler, sparse saves memory there).

The inertial-parameter regressor and π ↔ BSPs are in :mod:`gidsym.derivatives.regressor`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from typing import Dict, List, Sequence, Tuple, Union

import casadi as ca
import numpy as np

from ..backends.batch import Batch, check_threads, prepare
from ..backends.casadi_batch import slot_args
from ..backends.casadi_model import SymbolicModel
from ..core.signature import GROUPS, Signature, Slot
from ..errors import InputError
from ..model.chain import Chain

JAC_BACKENDS = ("casadi", "c")
LAYOUTS = ("dense", "sparse")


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


def function_name(text: str) -> str:
    """``text`` as a CasADi function name and C identifier: runs of non-word characters become
    one ``_`` (``"leg_jac_foot.mass"`` → ``"leg_jac_foot_mass"``)."""
    return re.sub(r"\W+", "_", text).strip("_")


# -- symbolic functions ----------------------------------------------------------------------------
def wrench_rows(F: ca.SX, M: ca.SX) -> ca.SX:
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
    W = wrench_rows(outs[0], outs[1])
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
    name = function_name(f"{chain.name}_jac_{'_'.join(items)}")
    return _jacobian_function(chain, entry, form, tuple((c.slot, c.row, c.col) for c in cols), name)


def forward_jacobian(y: ca.SX, x: ca.SX, rest: Sequence[ca.SX]) -> ca.SX:
    """``∂y/∂x`` by CasADi's forward mode (``ad_weight = 0``); ``rest``: every other symbol
    ``y`` may depend on (scalars). ``casadi.jacobian`` picks reverse mode for these shapes; forward
    mode gives fewer operations and faster compiled kernels (figures in benchmarks/RESULTS.md),
    as each column follows one input through the recursion distal to proximal."""
    others = ca.vertcat(*rest) if rest else ca.SX(0, 1)
    helper = ca.Function("jac_helper", [x, others], [y], {"ad_weight": 0, "ad_weight_sp": 0})
    return helper.jacobian()(x, others, y)[0]


# -- evaluation over frames --------------------------------------------------------------------
def run_over_frames(
    f: ca.Function, batch: Batch, backend: str, threads: int = 1, description: Sequence[str] = (), form: str = "lean"
) -> Dict[str, np.ndarray]:
    """Evaluate ``f`` over the frames of ``batch``: every output's structural non-zeros per
    frame, ``(T, nnz)`` in CasADi's compressed-column order (``f.sparsity_out``). ``backend``
    ``"c"`` compiles ``f`` (``description``: its header's layout lines), ``"casadi"`` maps it."""
    if backend == "c":
        from ..compiled import derivatives as c_derivatives

        return c_derivatives.compiled(f, batch.signature.chain, description, form).run(batch, threads)
    names_in = set(f.name_in())  # a regressor takes no BSP
    res = f.map(batch.T)(**{k: v for k, v in slot_args(batch).items() if k in names_in})
    return {
        name: np.asarray(res[name].nonzeros(), dtype=float).reshape(batch.T, f.sparsity_out(name).nnz())
        for name in f.name_out()
    }


def scatter(values: np.ndarray, sparsity: ca.Sparsity) -> np.ndarray:
    """Per-frame non-zeros ``(T, nnz)`` in the order of ``sparsity`` → dense ``(T, rows, cols)``."""
    rows, cols = (np.asarray(a, dtype=np.intp) for a in sparsity.get_triplet())
    dense = np.zeros((values.shape[0], sparsity.size1(), sparsity.size2()))
    dense[:, rows, cols] = values
    return dense


def _pattern(sparsity: ca.Sparsity) -> np.ndarray:
    rows, cols = sparsity.get_triplet()
    mask = np.zeros((sparsity.size1(), sparsity.size2()), dtype=bool)
    mask[rows, cols] = True
    return mask


def _package(values: np.ndarray, sparsity: ca.Sparsity, layout: str) -> Dict[str, object]:
    if layout == "dense":
        return {"J": scatter(values, sparsity)}
    rows, cols = (np.asarray(a, dtype=np.intp) for a in sparsity.get_triplet())
    return {"values": values, "row": rows, "col": cols}


def check_options(backend: str, layout: str) -> None:
    """Raise ``ValueError`` for an unknown ``backend`` or ``layout``."""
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
    virtual machine) or ``"c"`` (compiled, ``threads`` threads). ``threads``: an integer >= 1,
    checked on every backend (:func:`gidsym.backends.batch.check_threads`: an
    :class:`~gidsym.errors.InputError` otherwise); the CasADi backend runs on one.

    Returns ``J`` ``(T, 6n, k)`` (``layout="dense"``; ``values`` ``(T, nnz)``, ``row``, ``col``
    for ``"sparse"``), ``columns`` (k names), ``rows`` (6n names) and ``pattern`` ``(6n, k)``
    (structural non-zeros); layout in the module docstring. NaN inputs give NaN in their frames.
    """
    check_options(backend, layout)
    check_threads(threads)
    cols = columns(chain, wrt, entry)
    f = jacobian_function(chain, wrt, entry, form)
    batch = prepare(chain, arrays, entry=entry)
    sparsity = f.sparsity_out("J")
    values = run_over_frames(f, batch, backend, threads, jacobian_description(chain, cols, entry, form), form)["J"]
    out = _package(values, sparsity, layout)
    out.update(columns=[c.name for c in cols], rows=row_names(chain), pattern=_pattern(sparsity))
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
        "change of I_xy moves both I[0][1] and I[1][0]. q.s etc.: the quaternion as a free 4-vector",
        "(a physical perturbation keeps |q| = 1, q.qdot = 0 and q.qddot + |qdot|^2 = 0: their",
        "derivatives vanish along it; off those directions the lean and paper forms differ).",
        "J is sparse with a fixed per-frame pattern (segment i depends only on its subtree): each",
        "frame stores its structural nonzeros in CasADi's compressed-column order (column by",
        "column, rows increasing); <function>_sparsity_out gives the pattern.",
    ]
    return lines


def wrench_and_jacobian(
    chain: Chain, cols: Sequence[Column], batch: Batch, form: str, backend: str, threads: int
) -> Tuple[np.ndarray, np.ndarray]:
    """The wrench rows ``(T, 6n)`` and the dense Jacobian ``(T, 6n, k)`` for an explicit list
    of columns, from one function (used by :func:`gidsym.propagate`)."""
    key = tuple((c.slot, c.row, c.col) for c in cols)
    entry = batch.signature.entry
    f = _jacobian_function(chain, entry, form, key, function_name(f"{chain.name}_value_jac_{len(cols)}"), True)
    desc = jacobian_description(chain, cols, entry, form) + ["W: the wrench rows (6n x 1), in the row order of J."]
    out = run_over_frames(f, batch, backend, threads, desc, form)
    return out["W"], scatter(out["J"], f.sparsity_out("J"))
