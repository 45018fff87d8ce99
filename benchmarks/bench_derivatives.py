"""Benchmark: compiled Jacobians and the regressor against the plain compiled evaluation, and
the compile time of every generated function, all measured in the same run.

    python benchmarks/bench_derivatives.py                    # n = 3, 7, 15
    python benchmarks/bench_derivatives.py --segments 3 --repeat 3

Chains (as benchmarks/bench_solver.py): n = 3 the lower-limb preset, n = 7 a random serial
chain, n = 15 the full-body preset (a tree). Inputs: a smooth motion (tests/cases.py) tiled to
T frames, C-contiguous float64. Two frame counts (--frames): 2000, a trial, whose arrays stay in
the caches, and 100 000, a stream from memory, where writing the Jacobian's non-zeros (2-33 kB
a frame, write-allocate) weighs most; T is lowered for a function whose output would exceed
--max-output-mb, and the plain time is then measured on the same T.

Timed (ns per frame, best of at least --repeat runs and 0.3 s, one thread): the compiled batch loop alone, with
validated inputs and preallocated outputs (``CompiledLibrary.call_arrays``), for

* ``plain``: the solver's model (``gidsym.compile(chain)``: F, M), the reference of the ratios;
* ``J bsp``, ``J kinematics``, ``J loads``, ``J gravity``: ``gidsym.jacobian(..., backend="c")``'s
  kernels, each frame's structural non-zeros written;
* ``regressor``: Y and W_loads of ``gidsym.regressor(..., backend="c")``.

Ratios are derivative time / plain time, same run, same frames. Compile time: generation
(CasADi codegen + templates) and gcc, into a fresh cache folder, at the ``-O`` level that
:func:`gidsym.compiled.derivatives.opt_level_for` picks from the operation count (printed).
Targets of the issue (lower limb): J bsp ≤ 5×, regressor ≤ 3×, J kinematics ≤ 15×.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Callable, Dict, List, Optional

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

import gidsym  # noqa: E402
from common import best, chain_for, tiled  # noqa: E402
from gidsym.reference.cases import batch_inputs, smooth_motion  # noqa: E402
from gidsym.derivatives import jacobians as dv  # noqa: E402
from gidsym.derivatives import regressor as rg  # noqa: E402
from gidsym.compiled import derivatives as c_derivatives  # noqa: E402
from gidsym.backends.batch import Batch, prepare  # noqa: E402

GROUPS = ("bsp", "kinematics", "loads", "gravity")


def tiled_batch(chain: gidsym.Chain, T: int) -> Batch:
    base = batch_inputs(smooth_motion(chain, min(T, 2000), np.random.default_rng(2004)))
    return prepare(chain, tiled(base, T))


def slot_arrays(names: List[str], batch: Batch) -> List[np.ndarray]:
    return [np.ascontiguousarray(batch.slot(name), dtype=np.float64) for name in names]


def kernel_runner(lib, fname: str, names: List[str], batch: Batch, T: int) -> Callable[[], None]:
    """The batch loop alone: inputs laid out, outputs preallocated (first T frames)."""
    ins = [a[:T] if name in batch.frames else a for name, a in zip(names, slot_arrays(names, batch))]
    ins = [np.ascontiguousarray(a) for a in ins]
    _, outs_ports = lib.ports(fname)
    outs = [np.empty((T, p.nnz)) for p in outs_ports]
    return lambda: lib.call_arrays(fname, T, ins, outs, 1)


def run(n: int, frames: List[int], repeat: int, max_output_mb: float, cache: str) -> List[Dict[str, object]]:
    chain = chain_for(n)
    batch = tiled_batch(chain, max(frames))
    t0 = time.perf_counter()
    solver = gidsym.compile(chain, cache_dir=cache)
    plain_build = time.perf_counter() - t0
    plain_names = [p.name for p in solver.library.ports(chain.name)[0]]

    def plain_ns(T: int) -> float:
        run = kernel_runner(solver.library, chain.name, plain_names, batch, T)
        return best(run, repeat, min_seconds=0.3, warmup=True) / T * 1e9

    rows: List[Dict[str, object]] = []
    plain = {T: plain_ns(T) for T in frames}
    rows.append({"n": n, "function": "plain", "ops": gidsym.build(chain).operation_count(), "O": 3,
                 "build_s": plain_build, "nnz": 6 * n, "times": {T: (plain[T], 1.0) for T in frames}})
    specs = [(f"J {g}", dv.jacobian_function(chain, g),
              dv.jacobian_description(chain, dv.columns(chain, g), "quaternion", "lean")) for g in GROUPS]
    specs.append(("regressor", rg.regressor_function(chain), rg.regressor_description(chain, "lean")))
    for label, f, desc in specs:
        t0 = time.perf_counter()
        comp = c_derivatives.compiled(f, chain, desc, cache_dir=cache)
        build = time.perf_counter() - t0
        nnz = sum(f.nnz_out(i) for i in range(f.n_out()))
        times = {}
        for T in frames:
            Tf = int(max(1000, min(T, max_output_mb * 1e6 // (8 * nnz))))
            run = kernel_runner(comp.library, comp.name, list(f.name_in()), batch, Tf)
            ns = best(run, repeat, min_seconds=0.3, warmup=True) / Tf * 1e9
            ref = plain[T] if Tf == T else plain_ns(Tf)
            times[T] = (ns, ns / ref)
        rows.append({"n": n, "function": label, "ops": comp.operations, "O": comp.opt_level, "build_s": build,
                     "nnz": nnz, "times": times})
    return rows


def main(argv: Optional[List[str]] = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--segments", type=int, nargs="+", default=[3, 7, 15])
    ap.add_argument("--frames", type=int, nargs="+", default=[2000, 100_000])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--max-output-mb", type=float, default=400.0)
    args = ap.parse_args(argv)
    import platform

    print(f"# gidsym derivatives benchmark: CasADi {gidsym.CASADI_VERSION}, gcc, {platform.machine()}, "
          f"{os.cpu_count()} cores, 1 thread, best of {args.repeat}; ns per frame (× plain, same frames)")
    head = " | ".join(f"T = {T}" for T in args.frames)
    print(f"| n | function | operations | gcc -O | build (s) | output nnz/frame | {head} |")
    print("|---|---|---|---|---|---|" + "---|" * len(args.frames))
    with tempfile.TemporaryDirectory(prefix="gidsym-bench-") as cache:
        for n in args.segments:
            for r in run(n, args.frames, args.repeat, args.max_output_mb, cache):
                cells = " | ".join(f"{ns:.0f} ({ratio:.2f}×)" for ns, ratio in r["times"].values())
                print(f"| {r['n']} | {r['function']} | {r['ops']} | {r['O']} | {r['build_s']:.1f} | {r['nnz']} | {cells} |",
                      flush=True)


if __name__ == "__main__":
    main()
