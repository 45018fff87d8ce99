"""Compiled derivatives: the Jacobian and regressor functions as C, through the solver's path.

The per-frame CasADi functions of :mod:`gidsym.derivatives.jacobians` are emitted and built exactly like
the model (:mod:`gidsym.codegen.library` templates, :func:`gidsym.compiled.functions.build_functions`:
the gcc build and content-hash cache, the POSIX-thread batch runner). Kinematics and loads are per-frame
inputs, BSPs and gravity constants of the batch, and so is any input that is not a model slot
(the seeds ``v``, ``r``, ``W_meas`` of the reduced kernels, :mod:`gidsym.derivatives.reduced`,
passed to :meth:`CompiledFunction.run` as ``extra``); every output is written as its structural
non-zeros per frame (CasADi's compressed-column order), the layout the generated header
describes with the slot tables and the column names.

SIMD (``simd=True``, the default): the library also holds ``NAME_lanes.c``
(:mod:`gidsym.codegen.function_lanes`), the function printed over vectors of frames (2 with
SSE2, 4 with AVX or 8 with AVX-512 under ``march="native"``), which the threaded runner calls;
bitwise the scalar code (``simd=False``), and a function it cannot print keeps the scalar code.
The lanes unit is built at the same ``-O`` level (its gcc time is about the scalar unit's, and
the two compile in parallel: benchmarks/bench_derivatives.py ``--reduced`` prints both).

Optimisation level by function size (:func:`opt_level_for`): gcc's time on one straight-line
function grows faster than linearly with its length, while ``-O1`` code runs nearly as fast as
``-O3`` code (docs/codegen.md). Hence ``-O3`` up to 15,000 operations, ``-O2`` up to 30,000,
``-O1`` beyond, which keeps every preset's Jacobian build short; the measured build times by
level are in benchmarks/RESULTS.md ("Derivatives" and "Figures formerly in docstrings").
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, Mapping, Optional, Sequence, Tuple, Union

import casadi as ca
import numpy as np

from ..backends.batch import Batch
from ..backends.casadi_model import count_operations
from ..codegen import casadi_c
from ..codegen.function_lanes import row_schedule
from ..codegen.library import chain_context, chain_origin, c_function
from ..codegen.names import MAX_NAME_LENGTH, MAX_SUFFIX_LENGTH, check_identifier
from ..core.signature import Signature, Slot
from ..model.chain import Chain
from .cache import cache_root
from .functions import build_functions
from .library import CompiledLibrary
from .toolchain import BuildOptions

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
    "Jv": ("ICS", "mixed", "J v: the tangent of the wrench rows (rows as W)"),
    "JTr": ("-", "mixed", "J^T r: one value per column (layout at the top)"),
    "value": ("-", "N^2 + (N*m)^2", "0.5 |W - W_meas|^2"),
    "gradient": ("-", "mixed", "J^T (W - W_meas): one value per column (layout at the top)"),
}

#: Inputs of the reduced kernels (:mod:`gidsym.derivatives.reduced`) beside the model's slots
#: (every such input is given once per frame).
_EXTRA_INPUT_DOCS = {
    "v": ("-", "mixed", "tangent: one value per column (layout at the top)"),
    "r": ("ICS", "mixed", "cotangent: one value per wrench row (rows as W)"),
    "W_meas": ("ICS", "N, N*m", "target wrench rows (rows as W)"),
}


@dataclass
class CompiledFunction:
    """One derivative function compiled into its own batch library."""

    function: ca.Function
    library: CompiledLibrary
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

    def run(self, batch: Batch, threads: int = 1, extra: Optional[Mapping[str, np.ndarray]] = None
            ) -> Dict[str, np.ndarray]:
        """Every output over the frames of ``batch``: ``{name: (T, nnz)}``. ``extra``: the
        per-frame inputs that are not model slots (a reduced kernel's ``v``, ``r``,
        ``W_meas``), ``(T, nnz)`` each."""
        slots = batch.slot_arrays()  # per-frame slots (T, cols, rows): T blocks, column-major
        inputs = {name: slots[name] for name in self.function.name_in() if name in slots}
        inputs.update(extra or {})
        return self.library.call(self.name, batch.T, inputs, threads=threads)


_CACHE: Dict[Tuple[object, ...], CompiledFunction] = {}
_LOCK = threading.Lock()
#: id(f) -> (f, its source hash): serialising a large function is slow, and
#: gidsym.derivatives.jacobians hands out the same Function object for the same (chain, wrt, options)
#: (its lru_cache); holding f keeps its id from being reused.
_HASHES: Dict[int, Tuple[ca.Function, str]] = {}


def _hash(f: ca.Function) -> str:
    with _LOCK:
        hit = _HASHES.get(id(f))
        if hit is not None and hit[0] is f:
            return hit[1]
    h = casadi_c.source_hash([f])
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
    simd: bool = True,
) -> CompiledFunction:
    """``f`` (a per-frame function on the chain's model slots) compiled, built once per
    process and options (the disk cache of :mod:`gidsym.compiled.cache` spans processes).
    ``simd``: evaluate vectors of frames where the compiler and CPU allow
    (:mod:`gidsym.codegen.function_lanes`: bitwise the scalar code; a function it cannot print
    keeps the scalar code); False: the scalar code only, one frame per call."""
    key = (_hash(f), chain, tuple(description), form, opt_level, march, str(cache_root(cache_dir)), simd)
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
    for name in f.name_in():
        if name not in slots:  # not a model slot: a seed, given per frame
            frame, unit, desc = _EXTRA_INPUT_DOCS.get(name, ("-", "-", ""))
            slots[name] = Slot(name, f.size1_in(name), False, True, "in", frame, unit, desc)
    per_frame = [nm for nm in f.name_in() if nm in slots and slots[nm].per_frame]
    name = str(f.name())
    doc = f"outputs {', '.join(f.name_out())} per frame (layout at the top of this header)"
    described = c_function(f, per_frame, slots, doc)
    lib_name = check_identifier("library name", f"{name}_c", max_length=MAX_NAME_LENGTH + MAX_SUFFIX_LENGTH)
    origin = f"{chain_origin(chain, sig.entry, form)}, function {name}"
    # a forward-mode kernel (outputs Jv and W, each the 6n wrench rows) printed segment by
    # segment in chunks, as the plain call's (the full body's jvp + W of its kinematics 7 % faster)
    rows = set(f.name_out()) <= {"Jv", "W"} and all(f.nnz_out(j) == 6 * chain.n for j in range(f.n_out()))
    schedules = {name: row_schedule(chain, f.n_out())} if rows else None
    library = build_functions([described], lib_name, origin, BuildOptions(level, march), cache_dir,
                              chain=chain_context(chain), title=f"{lib_name}: {name} over batches of frames",
                              description=list(description), simd=simd, schedules=schedules)
    out = CompiledFunction(f, library, level, ops)
    with _LOCK:
        _CACHE[key] = out
    return out


def _entry_of(f: ca.Function) -> str:
    return "motion" if "omega" in f.name_in() else "quaternion"
