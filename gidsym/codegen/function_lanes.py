"""Any per-frame SX function printed over vectors of frames (*lane code*), with a generic
frame-major driver: ``NAME_lanes.c`` of a function library (:mod:`gidsym.compiled.functions`;
the compiled reduced derivative kernels of :mod:`gidsym.compiled.derivatives` use it). A
model library's plain call runs its whole-chain function through the same driver
(:func:`whole_chain_walk`, :data:`WHOLE_CHAIN_MAX_OPERATIONS`; :mod:`gidsym.codegen.simd`).

For each function ``F`` of the library, ``F_batch_lanes(t0, t1, in, out, iw, w)`` has the
arguments, layout and results of the scalar ``F_batch`` of ``NAME_batch.c`` (frame-major
arrays: per-frame input ``i`` of ``S_i`` values per frame at ``in[i] + t * S_i``, constants at
``in[i]``, output ``j`` at ``out[j] + t * S_j``, a NULL output skipped). The frames ``t`` of
``[t0, t1)`` that make whole vectors starting at multiples of ``W`` (``GIDSYM_LANES``: 2 with
SSE2 or NEON, 4 with AVX, 8 with AVX-512, see :mod:`gidsym.codegen.simd`) go through
``F``'s algorithm printed over vectors (:func:`gidsym.codegen.simd.lane_code`); the others
(before the first multiple of ``W``, the last ``T mod W``) and every call with a NULL input
(zeros, as CasADi reads it) through ``F_batch``. The threaded runner
(:func:`gidsym.codegen.library.threads_source` with ``lanes``) splits frames at multiples of
``NAME_lanes()``, so every frame is evaluated by the same code whatever the thread count.

One vector of ``W`` frames at a time (a tile of one vector, in a buffer of one block of the
blocked layout that stays in L1): each per-frame input the kernel reads is transposed into
lanes (``W × W`` register transposes, ``gidsym_to_lanes`` of ``_lanes_prelude.j2``; an input
of which the kernel reads at most :data:`PICK_FRACTION` of the values: those values copied
lane by lane) beside the constants it reads, splatted once per call (a kernel of the loads
reads a few of the model's inputs, and of ``p`` the loaded segments' only: the rest is not
copied); the inputs and outputs of the next vector of frames are prefetched by the kernel
itself, one cache line every few dozen of its operations (:func:`gidsym.codegen.simd.prefetch_slots`:
the transposes read and write in bursts, and the same prefetches issued in one burst before the
kernel left them waiting on the cache's miss buffers: the full body's kinematics ``vjp`` + W
measured 15 % faster spread); the swing-phase rule of ``F_batch`` is applied lane by lane (a
load's cop with a NaN and grf = grm = 0 exactly is the loaded segment's proximal point); the
kernel reads that block and writes one block of outputs, transposed back into the frame-major
arrays. Lanes are independent: a NaN in one frame reaches only that frame's outputs, and the
arithmetic is the scalar code's (same operations on the same operands, no FMA contraction
under ``-std=c99``), so the results are bitwise those of ``F_batch``.

A function :func:`~gidsym.codegen.simd.lane_code` cannot print (not an SX function, or an
operation other than ``+ − × ÷``, negation, square, twice, constants) keeps the scalar
driver: its ``F_batch_lanes`` calls ``F_batch`` (:func:`lane_kernels` tells which).

Exported names end with ``isa_suffix`` (default ``""``; every other function is ``static``),
so that the same text can be rendered again for another instruction set under another name.
Text only: nothing here writes files or compiles.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, FrozenSet, List, Mapping, Optional, Sequence, Set, Tuple

from ..backends.casadi_model import count_operations
from ..model.chain import Chain
from .casadi_c import CASADI_INT, CASADI_REAL
from .library import CFunction, _unloaded, chain_context, model_functions
from .simd import ISA_VARIANTS, lane_code, transpose_code, values_read
from .templates import render


@dataclass(frozen=True)
class LaneKernel:
    """One function's kernel over lanes: its C (``static void gidsym_kernel_k(a, r, pf)``) and
    what the driver reads for it (it transposes only those inputs, and splats only those)."""

    code: str
    #: per input the driver reads, the indices of the values (nonzeros) it reads, sorted: those
    #: the kernel's algorithm reads and those the swing-phase rule reads
    values_read: Mapping[int, Tuple[int, ...]]
    #: the loads whose swing-phase rule the driver applies (:func:`gidsym.codegen.library._unloaded`)
    unloaded: Tuple[Mapping[str, object], ...]

    @property
    def inputs_read(self) -> FrozenSet[int]:
        return frozenset(self.values_read)


def lane_kernels(functions: Sequence[CFunction], chain: Optional[Mapping[str, object]] = None,
                 schedules: Optional[Mapping[str, Sequence[Sequence[int]]]] = None
                 ) -> Dict[str, Optional[LaneKernel]]:
    """``{function name: its kernel over lanes, or None}`` (None: :func:`lane_code` raised
    ``NotImplementedError``, the function keeps its scalar driver). Kernel ``k`` of the list is
    ``static void gidsym_kernel_k(a, r, pf)``, over ``gidsym_va`` (vectors that may alias the
    ``double`` buffers the driver transposes into); ``pf``: per stream, the first value of the
    next vector's frames (the per-frame inputs the driver reads, in input order, then every
    output), which the kernel prefetches, spread through its code
    (:func:`gidsym.codegen.simd.prefetch_slots`). ``chain``: as :func:`function_lanes_source`.
    ``schedules``: per function name, the output groups its kernel is printed in, cut into
    chunks of :data:`CHUNK_OPERATIONS` (:func:`gidsym.codegen.simd.lane_code`'s ``schedule``;
    CasADi's order in one function for the others)."""
    out: Dict[str, Optional[LaneKernel]] = {}
    for k, fn in enumerate(functions):
        f = fn.function
        if not f.is_a("SXFunction"):
            out[fn.name] = None
            continue
        needed = values_read(f)
        # the swing-phase rule of a load whose cop the kernel reads reads its grf, grm and p
        unloaded = tuple(u for u in _unloaded(fn, chain) if u["cop"] in needed)
        for u in unloaded:
            for key in ("cop", "grf", "grm"):
                needed.setdefault(int(u[key]), set()).update(range(3))  # type: ignore[call-overload]
            needed.setdefault(int(u["p"]), set()).update(3 * int(u["segment"]) + e for e in range(3))  # type: ignore[call-overload]
        streams = [(p.nnz, 0) for i, p in enumerate(fn.inputs) if p.per_frame and i in needed]
        streams += [(p.nnz, 1) for p in fn.outputs]
        try:
            # not inlined into the driver's loop: the lower limb's kinematics jvp + W measured
            # 17 % faster (inlined, gcc spills more of the kernel's values)
            schedule = (schedules or {}).get(fn.name)
            code = lane_code(f, f"gidsym_kernel_{k}", "gidsym_va", streams, noinline=True, reload=RELOAD,
                             schedule=schedule, chunk_operations=CHUNK_OPERATIONS if schedule else 0)
        except NotImplementedError:
            out[fn.name] = None
            continue
        out[fn.name] = LaneKernel(code, {j: tuple(sorted(v)) for j, v in needed.items()}, unloaded)
    return out


#: the kernels read their inputs again at each use, gcc told every this many statements that
#: the buffer may have changed (:func:`gidsym.codegen.simd.lane_code`'s ``reload``: fewer spills)
RELOAD = 64

#: a scheduled kernel (the plain call's whole-chain one, :func:`whole_chain_walk`) is cut into
#: functions of at least this many operations, at the end of a segment: the full body (237
#: operations a segment) in five chunks of three segments, the lower limb (708) in one.
#: The full body's plain call measured 10 % faster in cache, 4 % at 1e6 frames, in chunks of
#: three segments than in one function in CasADi's order (in one function printed segment by
#: segment, 3 %; chunks of 200, 1200, 1800 operations no better; benchmarks/RESULTS.md,
#: 2026-12-24 08:40-09:30)
CHUNK_OPERATIONS = 600

#: a per-frame input of which the kernel reads at most this fraction of the values has those
#: values copied lane by lane (the others left unset); a larger fraction: the whole input
#: transposed (W x W register transposes)
PICK_FRACTION = 0.5


def _pick(values: Optional[Set[int]], size: int) -> Optional[Tuple[int, ...]]:
    """The ``values`` of an input of ``size`` values per frame that the driver copies one by
    one (sorted), or None: the whole input transposed (more than :data:`PICK_FRACTION` of its
    values read), or nothing (none read)."""
    if not values or len(values) > PICK_FRACTION * size:
        return None
    return tuple(sorted(values))


def _offsets(sizes: Sequence[int]) -> List[int]:
    return [sum(sizes[:i]) for i in range(len(sizes))]


def function_lanes_source(
    functions: Sequence[CFunction],
    name: str,
    origin: str,
    chain: Optional[Mapping[str, object]] = None,
    isa_suffix: str = "",
    dispatch: bool = False,
) -> str:
    """``NAME_lanes.c`` of library ``name`` (module docstring): ``NAME_lanes{isa_suffix}()``
    (frames per vector of the build, 0 without GNU vector extensions) and, per function ``F``,
    ``F_batch_lanes{isa_suffix}``. ``chain``: the library's chain context
    (:func:`gidsym.codegen.library.chain_context`; its loads give the swing-phase rule, as in
    ``F_batch``), None for generic functions. ``dispatch``, ``isa_suffix``: the runtime dispatch
    of :func:`function_lanes_sources`."""
    return _render(functions_context(functions, chain), name, origin, isa_suffix, dispatch)


def function_lanes_sources(
    functions: Sequence[CFunction],
    name: str,
    origin: str,
    chain: Optional[Mapping[str, object]] = None,
    dispatch: bool = False,
    schedules: Optional[Mapping[str, Sequence[Sequence[int]]]] = None,
) -> Dict[str, str]:
    """The lanes translation units of library ``name``: ``{file name: C}``, ``NAME_lanes.c``
    and, with ``dispatch`` (the default build, no ``-march``), ``NAME_lanes_avx2.c``, the same
    kernels compiled for AVX2, which ``NAME_lanes.c``'s exported functions call on a CPU that
    supports it (as the model's lanes: :func:`gidsym.codegen.simd.lanes_sources`). The kernels
    are printed once for both. ``schedules``: as :func:`lane_kernels`."""
    ctx = functions_context(functions, chain, schedules)
    files = {f"{name}_lanes.c": _render(ctx, name, origin, "", dispatch)}
    if dispatch:
        for suffix, _ in ISA_VARIANTS:
            files[f"{name}_lanes{suffix}.c"] = _render(ctx, name, origin, suffix, True)
    return files


def _render(fns: List[Dict[str, object]], name: str, origin: str, isa_suffix: str, dispatch: bool) -> str:
    return render(
        "function_lanes.c.j2",
        origin=origin,
        name=name,
        functions=fns,
        isa_suffix=isa_suffix,
        dispatch=dispatch,
        transposes={w: transpose_code(w) for w in (2, 4, 8)},
        casadi_real=CASADI_REAL,
        casadi_int=CASADI_INT,
    )


def functions_context(functions: Sequence[CFunction], chain: Optional[Mapping[str, object]],
                      schedules: Optional[Mapping[str, Sequence[Sequence[int]]]] = None) -> List[Dict[str, object]]:
    """The template context of every function (its lane kernel printed once): what
    ``vector_walk`` of ``_lanes_prelude.j2`` renders (also for the model library's plain call,
    :func:`whole_chain_walk`). ``schedules``: as :func:`lane_kernels`."""
    kernels = lane_kernels(functions, chain, schedules)
    fns: List[Dict[str, object]] = []
    for k, fn in enumerate(functions):
        in_sizes = [p.nnz for p in fn.inputs]
        out_sizes = [p.nnz for p in fn.outputs]
        kernel = kernels[fn.name]
        needed = {i: set(v) for i, v in kernel.values_read.items()} if kernel else {}
        read = set(needed)
        fns.append({
            "name": fn.name,
            "kernel": kernel.code if kernel else None,
            "index": k,
            "n_in": len(fn.inputs),
            "n_out": len(fn.outputs),
            # one block of the blocked layout: every input's values, then (r) every output's,
            # value e of input i in lane l at buf[(off_in[i] + e) * W + l]
            "inputs": [{"index": i, "name": p.name, "size": p.nnz, "offset": o, "per_frame": p.per_frame,
                        "read": i in read, "pick": _pick(needed.get(i), p.nnz)}
                       for i, (p, o) in enumerate(zip(fn.inputs, _offsets(in_sizes)))],
            "outputs": [{"index": j, "name": p.name, "size": p.nnz, "offset": o}
                        for j, (p, o) in enumerate(zip(fn.outputs, _offsets(out_sizes)))],
            "in_size": max(1, sum(in_sizes)),
            "out_size": max(1, sum(out_sizes)),
            "unloaded": list(kernel.unloaded) if kernel else [],
        })
    return fns


#: the plain call's frame-major driver (``NAME_batch_lanes``, not the SCS or streaming ones) runs
#: the whole-chain function printed over lanes (:func:`whole_chain_walk`) for a model of at most
#: this many operations (the lower limb has 708, the full body 3561 in the lean form; 1212 and
#: 6081 in the paper form), the step walker for a
#: larger one (whose straight-line kernel, and its compile time, grow with the chain)
WHOLE_CHAIN_MAX_OPERATIONS = 4000


def whole_chain_walk(chain: Chain, entry: str, form: str, name: str,
                     model: Optional[CFunction] = None) -> Optional[Dict[str, object]]:
    """The template context of the plain call's whole-chain driver of a model library
    (``vector_walk`` of ``_lanes_prelude.j2`` in ``NAME_lanes.c``, rendered by
    :func:`gidsym.codegen.simd.lanes_source`) for the model function ``name`` (``model``: its
    :class:`~gidsym.codegen.library.CFunction`, built here when None), or None: a model of more
    than :data:`WHOLE_CHAIN_MAX_OPERATIONS` operations, or one :func:`lane_code` cannot print
    (the step walker then runs the plain call too).

    The kernel is printed segment by segment in the recursion's order (distal first: a
    segment's F, then its M, after the values they need), cut into chunks of
    :data:`CHUNK_OPERATIONS` (:func:`recursion_schedule`)."""
    fn = model if model is not None else model_functions(chain, entry, form, name)[0]
    if count_operations(fn.function) > WHOLE_CHAIN_MAX_OPERATIONS:
        return None
    ctx = functions_context([fn], chain_context(chain), {fn.name: recursion_schedule(chain)})[0]
    return ctx if ctx["kernel"] else None


def recursion_schedule(chain: Chain) -> List[List[int]]:
    """The output groups of the whole-chain function's kernel (outputs ``F``, then ``M``, each
    3 × n, segment ``i`` at nonzeros ``3 i .. 3 i + 2``): one group per segment, ``F_i`` then
    ``M_i``, segments in the recursion's order (``chain.topology.order``, children first)."""
    n3 = 3 * chain.n
    return [[3 * i + c for c in range(3)] + [n3 + 3 * i + c for c in range(3)] for i in chain.topology.order]


def row_schedule(chain: Chain, n_outputs: int) -> List[List[int]]:
    """The output groups of a kernel whose ``n_outputs`` outputs are each the 6n wrench rows
    (segment by segment, F x y z then M x y z: ``W`` and ``Jv`` of a forward-mode reduced
    kernel, :mod:`gidsym.derivatives.reduced`): one group per segment, in the recursion's
    order, its six rows of every output."""
    n6 = 6 * chain.n
    return [[j * n6 + 6 * i + c for j in range(n_outputs) for c in range(6)] for i in chain.topology.order]
