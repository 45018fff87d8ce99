"""Any per-frame SX function printed over vectors of frames (*lane code*), with a generic
frame-major driver: ``NAME_lanes.c`` of a function library (:mod:`gidsym.compiled.functions`;
the compiled reduced derivative kernels of :mod:`gidsym.compiled.derivatives` use it).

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
blocked layout that stays in L1): each per-frame input is transposed into lanes (``W × W``
register transposes, ``gidsym_to_lanes`` of ``_lanes_prelude.j2``) beside the constants,
splatted once per call; the swing-phase rule of ``F_batch`` is applied lane by lane (a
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

from typing import Dict, List, Mapping, Optional, Sequence

from .casadi_c import CASADI_INT, CASADI_REAL
from .library import CFunction, _unloaded
from .simd import lane_code, transpose_code
from .templates import render


def lane_kernels(functions: Sequence[CFunction]) -> Dict[str, Optional[str]]:
    """``{function name: C of its kernel over lanes, or None}`` (None: :func:`lane_code`
    raised ``NotImplementedError``, the function keeps its scalar driver). Kernel ``k`` of the
    list is ``static void gidsym_kernel_k(a, r)``, over ``gidsym_va`` (vectors that may alias the
    ``double`` buffers the driver transposes into)."""
    out: Dict[str, Optional[str]] = {}
    for k, fn in enumerate(functions):
        try:
            out[fn.name] = lane_code(fn.function, f"gidsym_kernel_{k}", "gidsym_va")
        except NotImplementedError:
            out[fn.name] = None
    return out


def _offsets(sizes: Sequence[int]) -> List[int]:
    return [sum(sizes[:i]) for i in range(len(sizes))]


def function_lanes_source(
    functions: Sequence[CFunction],
    name: str,
    origin: str,
    chain: Optional[Mapping[str, object]] = None,
    isa_suffix: str = "",
) -> str:
    """``NAME_lanes.c`` of library ``name`` (module docstring): ``NAME_lanes{isa_suffix}()``
    (frames per vector of the build, 0 without GNU vector extensions) and, per function ``F``,
    ``F_batch_lanes{isa_suffix}``. ``chain``: the library's chain context
    (:func:`gidsym.codegen.library.chain_context`; its loads give the swing-phase rule, as in
    ``F_batch``), None for generic functions."""
    kernels = lane_kernels(functions)
    fns: List[Dict[str, object]] = []
    for k, fn in enumerate(functions):
        in_sizes = [p.nnz for p in fn.inputs]
        out_sizes = [p.nnz for p in fn.outputs]
        fns.append({
            "name": fn.name,
            "kernel": kernels[fn.name],
            "index": k,
            "n_in": len(fn.inputs),
            "n_out": len(fn.outputs),
            # one block of the blocked layout: every input's values, then (r) every output's,
            # value e of input i in lane l at buf[(off_in[i] + e) * W + l]
            "inputs": [{"index": i, "name": p.name, "size": p.nnz, "offset": o, "per_frame": p.per_frame}
                       for i, (p, o) in enumerate(zip(fn.inputs, _offsets(in_sizes)))],
            "outputs": [{"index": j, "name": p.name, "size": p.nnz, "offset": o}
                        for j, (p, o) in enumerate(zip(fn.outputs, _offsets(out_sizes)))],
            "in_size": max(1, sum(in_sizes)),
            "out_size": max(1, sum(out_sizes)),
            "unloaded": _unloaded(fn, chain),
        })
    return render(
        "function_lanes.c.j2",
        origin=origin,
        name=name,
        functions=fns,
        isa_suffix=isa_suffix,
        transposes={w: transpose_code(w) for w in (2, 4, 8)},
        casadi_real=CASADI_REAL,
        casadi_int=CASADI_INT,
    )
