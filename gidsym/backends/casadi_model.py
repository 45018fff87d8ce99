"""The symbolic model as CasADi ``SX`` and its export as a named ``casadi.Function``.

:class:`SymbolicModel` runs :func:`gidsym.core.dynamics.tree_wrenches` on SX symbols laid out as
the slots of :class:`gidsym.core.signature.Signature`, so the CasADi function's inputs and outputs
are exactly the documented slots (names, shapes, order).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Dict, List, Tuple, Union

import casadi as ca

from ..core.dynamics import FORMS, to_scs, tree_wrenches
from ..model.chain import Chain
from ..core.signature import Signature, matrix_accessor, segment_inputs

#: The CasADi version that generated output (operation counts, C code) is pinned to.
CASADI_VERSION = "3.8.2"


class SymbolicModel:
    """The Dumas model of one chain as CasADi SX expressions.

    ``form``: ``"lean"`` (default) or ``"paper"`` (see :mod:`gidsym.core.dynamics`); ``entry``:
    ``"quaternion"`` (p, pddot, q, qdot, qddot) or ``"motion"`` (p, q, omega, alpha, acom).
    """

    def __init__(self, chain: Chain, form: str = "lean", entry: str = "quaternion") -> None:
        if form not in FORMS:
            raise ValueError(f"form {form!r}: expected one of {FORMS}")
        self.chain = chain
        self.form = form
        self.entry = entry
        self._functions: Dict[Tuple[str, str, str, bool, str | None, bool], ca.Function] = {}

    def signature(self, bsp: str = "input", scs: bool = False) -> Signature:
        return Signature(self.chain, entry=self.entry, bsp=bsp, scs=scs)

    def expressions(self, bsp: str = "input", scs: bool = False) -> Tuple[List[ca.SX], List[ca.SX], Signature]:
        """Input symbols and output expressions, one SX matrix per slot (rows × cols)."""
        sig = self.signature(bsp, scs)
        n = self.chain.n
        syms: Dict[str, ca.SX] = {}
        for s in Signature(self.chain, entry=self.entry, bsp="input").inputs:
            syms[s.name] = ca.SX.sym(s.name, s.rows, s.cols(n))
        segs, loads, gravity = segment_inputs(sig, {name: matrix_accessor(m) for name, m in syms.items()})
        wrenches = tree_wrenches(self.chain.topology, segs, loads, gravity, self.form)
        outs: Dict[str, ca.SX] = {
            "F": _matrix([F for F, _ in wrenches]),
            "M": _matrix([M for _, M in wrenches]),
        }
        if scs:
            outs["F_scs"] = _matrix([to_scs(s.q, F) for s, (F, _) in zip(segs, wrenches)])
            outs["M_scs"] = _matrix([to_scs(s.q, M) for s, (_, M) in zip(segs, wrenches)])
        return [syms[s.name] for s in sig.inputs], [outs[s.name] for s in sig.outputs], sig

    def function(self, bsp: str = "input", scs: bool = False, name: str | None = None, cse: bool = True) -> ca.Function:
        """A ``casadi.Function`` with named inputs and outputs (see :mod:`gidsym.core.signature`).

        ``bsp="input"`` (default): mass, com, inertia are runtime inputs; ``"constant"``: the
        chain's numeric values are folded in (inputs remain only for groups with a free field;
        their entries for non-free segments are then unused). ``scs``: also output
        ``F_scs``, ``M_scs``. ``cse``: CasADi's common subexpression elimination.
        """
        key = (self.form, self.entry, bsp, scs, name, cse)
        if key not in self._functions:  # built once per model and options (a deep chain takes a while)
            ins, outs, sig = self.expressions(bsp, scs)
            self._functions[key] = ca.Function(
                name or self.chain.name,
                ins,
                outs,
                [s.name for s in sig.inputs],
                [s.name for s in sig.outputs],
                {"cse": cse},
            )
        return self._functions[key]

    def operation_count(self, bsp: str = "input", scs: bool = False) -> int:
        """Arithmetic operations of the function after CSE (inputs, outputs, constants excluded)."""
        return count_operations(self.function(bsp, scs))


def count_operations(f: ca.Function) -> int:
    """Number of arithmetic instructions of an SX function."""
    skip = {ca.OP_INPUT, ca.OP_OUTPUT, ca.OP_CONST, ca.OP_PARAMETER}
    return sum(1 for k in range(f.n_instructions()) if f.instruction_id(k) not in skip)


def _matrix(vectors: List[Tuple]) -> ca.SX:
    """Columns of 3-tuples → SX (3, n). Python floats (structural zeros) become SX constants."""
    return ca.horzcat(*[ca.vertcat(*[ca.SX(x) if not isinstance(x, ca.SX) else x for x in v]) for v in vectors])


@lru_cache(maxsize=64)
def cached_function(chain: Chain, form: str, entry: str, bsp: str, scs: bool) -> ca.Function:
    """Build once per (chain, options); chains are immutable and hash by value."""
    return SymbolicModel(chain, form, entry).function(bsp=bsp, scs=scs)


def save_function(f: ca.Function, path: Union[str, Path]) -> None:
    """Save a CasADi function as ``.casadi`` (CasADi's own serialisation)."""
    f.save(str(path))


def load_function(path: Union[str, Path]) -> ca.Function:
    """Load a function saved by :func:`save_function`."""
    return ca.Function.load(str(path))
