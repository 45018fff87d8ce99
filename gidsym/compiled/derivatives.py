"""Compiled derivatives: the Jacobian and regressor functions as C, through the solver's path.

The per-frame CasADi functions of :mod:`gidsym.derivatives.jacobians` are emitted and built exactly like
the model (:mod:`gidsym.codegen.emit` templates, :mod:`gidsym.compiled.build` gcc build
and content-hash cache, its POSIX-thread batch driver). Kinematics and loads are per-frame
inputs, BSPs and gravity constants of the batch; every output is written as its structural
non-zeros per frame (CasADi's compressed-column order), the layout the generated header
describes with the slot tables and the column names.

Optimisation level by function size (:func:`opt_level_for`): gcc's time on one straight-line
function grows faster than linearly with its length, while ``-O1`` runs within 20 % of ``-O3``
(docs/codegen.md). Measured here (2 cores, gcc 12, no ``-march``; forward-mode Jacobians,
benchmarks/RESULTS.md "Derivatives"): the full body's kinematics Jacobian (28,083 operations)
builds in 9.7 s at ``-O3``, 6.5 s at ``-O2``, 2.7 s at ``-O1``; its BSP Jacobian (7,461) in
2.0 s at ``-O3``. Hence ``-O3`` up to 15,000 operations, ``-O2`` up to 30,000, ``-O1`` beyond,
which keeps every preset's Jacobian under 10 s.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, Optional, Sequence, Tuple, Union

import casadi as ca
import numpy as np

from ..backends.batch import Batch
from ..model.chain import Chain
from ..core.signature import Signature, Slot
from . import build as c_build
from ..codegen import emit as c_emit
from ..backends.casadi_model import count_operations

#: (largest operation count, gcc -O level), first match wins; beyond the last: -O1.
OPT_LEVELS: Tuple[Tuple[int, int], ...] = ((15_000, 3), (30_000, 2))


def opt_level_for(operations: int) -> int:
    """The gcc optimisation level of a function of ``operations`` operations (module docstring)."""
    for limit, level in OPT_LEVELS:
        if operations <= limit:
            return level
    return 1


_OUTPUT_DOCS = {
    "J": ("ICS", "mixed", "dW/dx: d(F, M of each segment)/d(columns), nonzeros (layout at the top)"),
    "W": ("ICS", "N, N*m", "the wrench rows: segment by segment, F x y z then M x y z"),
    "Y": ("ICS", "mixed", "regressor dW/dpi, nonzeros (layout at the top)"),
    "W_loads": ("ICS", "N, N*m", "external loads carried to each proximal point (rows as Y)"),
}


@dataclass
class CompiledFunction:
    """One derivative function compiled into its own batch library."""

    function: ca.Function
    library: c_build.CompiledLibrary
    opt_level: int
    operations: int

    @property
    def name(self) -> str:
        return str(self.function.name())

    @property
    def folder(self) -> Path:
        """The library's cache folder (it holds the generated sources and the header)."""
        return self.library.built.folder

    @property
    def build_seconds(self) -> float:
        """gcc's time for this library in this process (0 when it came from the cache)."""
        return float(self.library.built.seconds)

    def run(self, batch: Batch, threads: int = 1) -> Dict[str, np.ndarray]:
        """Every output over the frames of ``batch``: ``{name: (T, nnz)}``."""
        inputs: Dict[str, np.ndarray] = {}
        for name in self.function.name_in():
            if name in batch.frames:
                inputs[name] = batch.frames[name]  # (T, cols, rows): T blocks, column-major
            elif name == "mass":
                inputs[name] = batch.mass
            elif name == "com":
                inputs[name] = batch.com
            elif name == "inertia":
                inputs[name] = batch.inertia6
            elif name == "gravity":
                inputs[name] = batch.gravity
        return self.library.call(self.name, batch.T, inputs, threads=threads)


_CACHE: Dict[Tuple[object, ...], CompiledFunction] = {}
_LOCK = threading.Lock()
#: id(f) -> (f, its source hash): serialising a large function costs tens of ms, and
#: gidsym.derivatives.jacobians hands out the same Function object for the same (chain, wrt, options)
#: (its lru_cache); holding f keeps its id from being reused.
_HASHES: Dict[int, Tuple[ca.Function, str]] = {}


def _hash(f: ca.Function) -> str:
    with _LOCK:
        hit = _HASHES.get(id(f))
        if hit is not None and hit[0] is f:
            return hit[1]
    h = c_emit.source_hash([f])
    with _LOCK:
        _HASHES[id(f)] = (f, h)
    return h


def compiled(
    f: ca.Function,
    chain: Chain,
    description: Sequence[str] = (),
    form: str = "lean",
    opt_level: Optional[int] = None,
    march: Optional[str] = None,
    cache_dir: Union[str, Path, None] = None,
) -> CompiledFunction:
    """``f`` (a per-frame function on the chain's model slots) compiled, built once per
    process and options (the disk cache of :mod:`c_build` spans processes)."""
    key = (_hash(f), chain, tuple(description), form, opt_level, march, str(c_build.cache_root(cache_dir)))
    with _LOCK:
        if key in _CACHE:
            return _CACHE[key]
    ops = count_operations(f)
    level = opt_level_for(ops) if opt_level is None else opt_level
    sig = Signature(chain, entry=_entry_of(f), bsp="input")
    slots: Dict[str, Slot] = {s.name: s for s in sig.inputs}
    for name in f.name_out():
        frame, unit, desc = _OUTPUT_DOCS.get(name, ("-", "-", ""))
        slots[name] = Slot(name, f.size1_out(name), False, True, "out", frame, unit, desc)
    per_frame = [s.name for s in sig.inputs if s.per_frame and s.name in f.name_in()]
    name = str(f.name())
    doc = f"outputs {', '.join(f.name_out())} per frame (layout at the top of this header)"
    kernel = c_emit.make_kernel(f, per_frame, slots, doc)
    lib_name = c_emit.check_identifier("library name", f"{name}_c")
    origin = f"{c_emit.chain_origin(chain, sig.entry, form)}, function {name}"
    files = c_emit.library_sources(
        [kernel], lib_name, origin, chain=c_emit.chain_context(chain),
        title=f"{lib_name}: {name} over batches of frames", description=list(description), split=True,
    )
    files, units = c_build.library_units([kernel], lib_name, origin, files)
    library = c_build.build_and_load(files, lib_name, units, c_build.kernels_manifest([kernel]),
                                     c_build.BuildOptions(level, march), cache_dir)
    out = CompiledFunction(f, library, level, ops)
    with _LOCK:
        _CACHE[key] = out
    return out


def _entry_of(f: ca.Function) -> str:
    return "motion" if "omega" in f.name_in() else "quaternion"
