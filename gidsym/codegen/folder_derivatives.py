"""The exact derivatives of a chain in its standalone folder: ``NAME_jacobian_<group>`` and
``NAME_regressor`` as C, with the conventions of ``NAME`` (slot enums, batch drivers).

:func:`derivative_specs` names the functions ``gidsym generate --jacobians ... --regressor``
adds and what they hold (slots, rows, columns) without building anything (``gidsym info``);
:func:`derivative_functions` builds them (CasADi ``SX``: the functions of
:mod:`gidsym.derivatives.jacobians` and :mod:`gidsym.derivatives.regressor`, renamed after the
folder's C prefix) and :func:`derivative_sources` renders ``NAME_derivatives.h``,
``NAME_derivatives.c`` (CasADi's code) and ``NAME_derivatives_batch.c`` (the batch drivers).

Layout of each per-frame output (``layout``):

* ``"dense"`` (default): the full ``rows × cols`` block, column-major (the C array
  ``[cols][rows]``): a Jacobian is ``6n × k``, rows and columns in the order of
  :func:`gidsym.jacobian`'s ``rows`` and ``columns``; the regressor's ``Y`` is ``6n × 10n``
  (columns of :func:`gidsym.regressor`) and ``W_loads`` ``6n × 1``. CasADi's function writes its
  structural non-zeros into the work array and the driver scatters them (structural zeros are
  written as exact zeros), so the code is the same size as for the sparse layout.
* ``"sparse"``: CasADi's compressed-column non-zeros (column by column, rows increasing), ``nnz``
  values per frame; the pattern is in the header (``<fn>_<out>_colind[cols + 1]``,
  ``<fn>_<out>_row[nnz]``, 0-based), the same as :func:`gidsym.jacobian` ``layout="sparse"``.

Either way every output's pattern is in the header, and the row and column names are listed
in it. Text only: nothing is written or compiled here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import casadi as ca

from ..core.signature import GROUPS, Signature, Slot
from ..derivatives.jacobians import columns as jacobian_columns
from ..derivatives.jacobians import jacobian_function, row_names
from ..derivatives.regressor import PI_NAMES, regressor_function
from ..errors import InputError
from ..model.chain import Chain
from .casadi_c import casadi_code
from .library import CFunction, Port, _function_context, c_function, chain_context, chain_origin, check_c_name
from .templates import render

#: The Jacobian groups ``--jacobians`` takes (:data:`gidsym.core.signature.GROUPS`).
JACOBIAN_GROUPS = GROUPS
#: The output layouts of ``--jacobian-layout``.
LAYOUTS = ("dense", "sparse")

_OUTPUT_DOCS = {
    "J": ("ICS", "mixed", "dW/dx: rows and columns listed below"),
    "Y": ("ICS", "mixed", "regressor dW/dpi: rows and columns listed below"),
    "W_loads": ("ICS", "N, N*m", "external loads carried to each proximal point (rows as Y)"),
}


@dataclass(frozen=True)
class DerivativeSpec:
    """One derivative function of the folder, before it is built: its C name, kind
    (``"jacobian"`` or ``"regressor"``), group (``"bsp"`` ... or ``"regressor"``), input slots,
    outputs ``(name, rows, cols)``, and the names of the rows and columns of its matrix."""

    name: str
    kind: str
    group: str
    inputs: Tuple[Slot, ...]
    outputs: Tuple[Tuple[str, int, int], ...]
    rows: Tuple[str, ...]
    columns: Tuple[str, ...]


def parse_jacobians(text: Optional[str]) -> List[str]:
    """``"bsp,kinematics,loads"`` → the groups, checked (order kept, no repeats); ``None`` (the
    option not given) → ``[]``, an empty text is an error."""
    if text is None:
        return []
    groups = [g.strip() for g in text.split(",") if g.strip()]
    bad = [g for g in groups if g not in JACOBIAN_GROUPS]
    if bad or not groups:
        what = f"unknown group(s) {', '.join(map(repr, bad))}: " if bad else ""
        raise InputError(f"--jacobians {text!r}: {what}expected a comma-separated list of {', '.join(JACOBIAN_GROUPS)}")
    if len(set(groups)) != len(groups):
        raise InputError(f"--jacobians {text!r}: a group is named twice")
    return groups


def check_layout(layout: str) -> str:
    if layout not in LAYOUTS:
        raise InputError(f"--jacobian-layout {layout!r}: expected one of {', '.join(LAYOUTS)}")
    return layout


def derivative_specs(chain: Chain, entry: str = "quaternion", name: Optional[str] = None,
                     jacobians: Sequence[str] = (), regressor: bool = False) -> List[DerivativeSpec]:
    """The derivative functions of the folder (module docstring), in emission order: the
    Jacobians in the order of ``jacobians``, then the regressor. The regressor needs the
    quaternion entry (with ``"motion"`` the wrench is not linear in the inertial parameters)."""
    name = check_c_name(chain, name)
    sig = Signature(chain, entry=entry, bsp="input")
    rows = tuple(row_names(chain))
    n = chain.n
    out = []
    for group in jacobians:
        if group not in JACOBIAN_GROUPS:
            raise InputError(f"jacobian group {group!r}: expected one of {', '.join(JACOBIAN_GROUPS)}")
        cols = tuple(c.name for c in jacobian_columns(chain, group, entry))
        out.append(DerivativeSpec(f"{name}_jacobian_{group}", "jacobian", group, tuple(sig.inputs),
                                  (("J", 6 * n, len(cols)),), rows, cols))
    if regressor:
        if entry != "quaternion":
            raise InputError(f"the regressor needs entry 'quaternion' (got {entry!r}): with the motion entry the "
                             "wrench is not linear in the inertial parameters")
        cols = tuple(f"{seg}.{p}" for seg in chain.names for p in PI_NAMES)
        out.append(DerivativeSpec(f"{name}_regressor", "regressor", "regressor",
                                  tuple(s for s in sig.inputs if s.group != "bsp"),
                                  (("Y", 6 * n, 10 * n), ("W_loads", 6 * n, 1)), rows, cols))
    return out


@dataclass(frozen=True)
class Derivative:
    """A built derivative function: its spec, its C description (ports in the folder's layout)
    and the pattern of each output."""

    spec: DerivativeSpec
    c: CFunction
    patterns: Dict[str, ca.Sparsity]


def renamed(f: ca.Function, name: str) -> ca.Function:
    """``f`` (an SX function) under another name: the same algorithm replayed on its symbols."""
    ins = f.sx_in()
    return ca.Function(name, ins, f.call(ins), f.name_in(), f.name_out(), {"cse": True})


def derivative_functions(chain: Chain, entry: str = "quaternion", form: str = "lean", name: Optional[str] = None,
                         jacobians: Sequence[str] = (), regressor: bool = False,
                         layout: str = "dense") -> List[Derivative]:
    """Build the functions of :func:`derivative_specs`; ports sized for ``layout``."""
    check_layout(layout)
    out = []
    for spec in derivative_specs(chain, entry, name, jacobians, regressor):
        if not spec.columns:  # only loads can have none; C has no zero-size arrays
            raise InputError(f"--jacobians {spec.group}: chain {chain.name!r} has no load, so this Jacobian has no "
                             "column; leave the group out")
        base = jacobian_function(chain, spec.group, entry, form) if spec.kind == "jacobian" \
            else regressor_function(chain, form)
        f = renamed(base, spec.name)
        slots: Dict[str, Slot] = {s.name: s for s in spec.inputs}
        for oname, r, _ in spec.outputs:
            frame, unit, desc = _OUTPUT_DOCS[oname]
            slots[oname] = Slot(oname, r, False, True, "out", frame, unit, desc)
        doc = ("exact Jacobian of the proximal wrenches with respect to the "
               f"{spec.group} inputs ({len(spec.columns)} columns)" if spec.kind == "jacobian" else
               "inertial-parameter regressor: W = Y pi + W_loads")
        described = c_function(f, [s.name for s in spec.inputs if s.per_frame], slots, doc)
        patterns = {o: f.sparsity_out(o) for o, _, _ in spec.outputs}
        if layout == "dense":
            described = CFunction(described.function, described.inputs,
                                  tuple(Port(p.slot, p.rows, p.cols, p.rows * p.cols) for p in described.outputs),
                                  described.doc)
        out.append(Derivative(spec, described, patterns))
    return out


def wrap_names(prefix: str, names: Sequence[str], width: int = 92) -> List[str]:
    """``names`` as comment lines of at most ``width`` characters, numbered by their index."""
    lines: List[str] = []
    line = prefix
    for i, nm in enumerate(names):
        item = f"{i}:{nm}"
        if len(line) + len(item) + 1 > width:
            lines.append(line)
            line = " " * len(prefix)
        line += " " + item
    lines.append(line)
    return lines


def _int_rows(values: Sequence[int], per_row: int = 16) -> List[str]:
    items = [str(int(v)) for v in values]
    rows = [", ".join(items[i:i + per_row]) for i in range(0, len(items), per_row)]
    return [r + ("," if i < len(rows) - 1 else "") for i, r in enumerate(rows)]


def _layout_lines(d: Derivative, layout: str) -> List[str]:
    spec = d.spec
    lines = []
    for oname, r, c in spec.outputs:
        sp = d.patterns[oname]
        store = (f"dense column-major {r} x {c} ({r * c} values: entry (row, col) at col*{r} + row)"
                 if layout == "dense" else f"{sp.nnz()} compressed-column nonzeros ({oname} pattern below)")
        lines.append(f"{oname} per frame: {store}; {sp.nnz()} structural nonzeros of {r * c}.")
    lines += wrap_names("Rows:", spec.rows)
    if spec.kind == "jacobian":
        lines += wrap_names("Columns:", spec.columns)
        lines += ["inertia.xy etc.: the independent tensor elements (a change of I_xy moves I[0][1] and",
                  "I[1][0]); q.s etc.: the quaternion as a free 4-vector, qdot and qddot likewise. A",
                  "physical perturbation (dq, dqdot, dqddot) keeps |q| = 1, q.qdot = 0 and",
                  "q.qddot + |qdot|^2 = 0: q.dq = 0, dq.qdot + q.dqdot = 0 and",
                  "dq.qddot + q.dqddot + 2 qdot.dqdot = 0 (projecting dq alone is not enough: off those",
                  "directions the lean and paper forms, equal on the manifold, differ)."]
    else:
        lines += wrap_names("Columns of Y (pi_i per segment):", spec.columns)
        lines += ["pi_i = (m, m c, I_P): I_P the inertia about P_i in the SCS, tensor elements; exact for",
                  "unit quaternions. W_loads: the wrench of the massless chain (rows as Y)."]
    return lines


def _description(chain: Chain, entry: str, form: str, layout: str) -> List[str]:
    return [
        f"Exact derivatives (CasADi automatic differentiation) of the proximal wrenches of chain {chain.name!r}",
        f"(entry {entry!r}, form {form!r}), one frame per call, in the batch layout of the model's header.",
        "Rows of every matrix: segment by segment in chain order, force x y z then moment x y z of the",
        "wrench ON segment i AT P_i BY its proximal neighbour, ICS: row 6i+a is F_i[a], 6i+3+a is M_i[a].",
        f"Output layout: {layout} (see each function). The pattern of every output is given below as",
        "<function>_<output>_colind (cols + 1) and _row (nnz): CasADi's compressed-column sparsity.",
    ]


def derivative_sources(chain: Chain, derivatives: Sequence[Derivative], entry: str = "quaternion",
                       form: str = "lean", name: Optional[str] = None, layout: str = "dense") -> Dict[str, str]:
    """``{NAME_derivatives.h, NAME_derivatives.c, NAME_derivatives_batch.c}`` of ``derivatives``."""
    name = check_c_name(chain, name)
    lib = f"{name}_derivatives"
    origin = chain_origin(chain, entry, form)
    fns = [d.c for d in derivatives]
    code, header, sizes = casadi_code([fn.function for fn in fns], f"{lib}_", lib)
    chain_ctx = chain_context(chain)
    contexts = []
    for d in derivatives:
        ctx = _function_context(d.c, sizes[d.c.name], chain_ctx)
        patterns = []
        scatter = {}
        offset = sizes[d.c.name]["W"]
        for j, (oname, r, c) in enumerate(d.spec.outputs):
            sp = d.patterns[oname]
            patterns.append({"out": oname, "rows": r, "cols": c, "nnz": sp.nnz(),
                             "colind": _int_rows(sp.colind()), "row": _int_rows(sp.row())})
            if layout == "dense":
                scatter[oname] = {"index": j, "offset": offset, "nnz": sp.nnz(), "rows": r, "cols": c}
                offset += sp.nnz()
        ctx.update(sz_w=offset, patterns=patterns, scatter=scatter, layout_lines=_layout_lines(d, layout))
        contexts.append(ctx)
    files = {
        f"{lib}.c": render("functions.c.j2", origin=origin, function_names=[fn.name for fn in fns],
                           casadi_code=code, header=f"{lib}.h"),
        f"{lib}.h": render("header.h.j2", origin=origin, name=lib, functions=contexts, chain=None,
                           guard=f"GIDSYM_{lib.upper()}_H",
                           title=f"{lib}: exact derivatives of chain {chain.name!r} over batches of frames",
                           description=_description(chain, entry, form, layout),
                           casadi_header=header.rstrip()),
        f"{lib}_batch.c": render("batch.c.j2", origin=origin, name=lib, functions=contexts, chain=None),
    }
    return files
