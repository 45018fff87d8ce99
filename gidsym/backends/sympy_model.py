"""The same model on sympy symbols: exact expressions for checks and LaTeX printing.

SymPy is for checking and printing, not speed (docs/codegen.md): no ``simplify`` or
``expand`` is applied; expressions are exactly what :mod:`gidsym.core.dynamics` writes.
"""

from __future__ import annotations

from typing import Dict, List, Tuple

import sympy

from ..core.dynamics import tree_wrenches
from ..core.spatial import SYM6_ORDER, Vec3
from ..model.chain import Chain
from ..core.signature import Accessor, Signature, segment_inputs

_COMPONENTS = {3: "xyz", 4: "sxyz", 6: SYM6_ORDER, 1: ("",)}
#: ``table[slot][col][row]``: one sympy symbol per slot entry.
SymbolTable = Dict[str, List[List[sympy.Symbol]]]

_TEX = {"pddot": r"\ddot{p}", "qdot": r"\dot{q}", "qddot": r"\ddot{q}", "mass": "m", "com": "c",
        "inertia": "I", "gravity": "g", "omega": r"\omega", "alpha": r"\alpha", "acom": "a"}


def symbols(chain: Chain, entry: str = "quaternion") -> SymbolTable:
    """``sym[slot][col][row]``: one real symbol per slot entry, named like ``p_{2,x}``."""
    sig = Signature(chain, entry=entry)
    out: SymbolTable = {}
    for s in sig.inputs:
        tex = _TEX.get(s.name, s.name.replace("_", r"\_"))
        comps = _COMPONENTS[s.rows]
        cols = []
        for c in range(s.cols(chain.n)):
            owner = str(c + 1) if s.per_segment else ""
            cols.append([
                sympy.Symbol(f"{tex}_{{{','.join(x for x in (owner, comps[r]) if x)}}}", real=True)
                for r in range(s.rows)
            ])
        out[s.name] = cols
    return out


def wrenches(chain: Chain, entry: str = "quaternion", form: str = "lean") -> Tuple[SymbolTable, List[Tuple[Vec3, Vec3]]]:
    """The symbols and ``[(F_i, M_i)]`` per segment as sympy expressions (ICS)."""
    sym = symbols(chain, entry)
    get = {name: _accessor(columns) for name, columns in sym.items()}
    segs, loads, gravity = segment_inputs(Signature(chain, entry=entry), get)
    return sym, tree_wrenches(chain.topology, segs, loads, gravity, form)


def _accessor(columns: List[List[sympy.Symbol]]) -> Accessor:
    """``(row, col)`` → ``columns[col][row]``."""
    return lambda r, c: columns[c][r]


def latex(chain: Chain, segment: str, form: str = "lean") -> str:
    """LaTeX of one segment's proximal wrench ``F_i``, ``M_i`` (segments numbered from 1 in
    chain order, as in the paper)."""
    i = chain.index(segment)
    _, w = wrenches(chain, form=form)
    F, M = w[i]
    rows = []
    for name, vec in (("F", F), ("M", M)):
        for axis, e in zip("xyz", vec):
            rows.append(f"{name}_{{{i + 1},{axis}}} &= {sympy.latex(e)}")
    return "\\begin{aligned}\n" + " \\\\\n".join(rows) + "\n\\end{aligned}"
