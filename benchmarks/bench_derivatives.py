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

``--reduced``: the reduced kernels of :mod:`gidsym.derivatives.reduced` instead (issue 12
item 4, target ≤ 2× a plain evaluation per frame), per ``wrt`` group: ``jvp`` (J v),
``jvp+W`` (``value=True``), ``vjp`` (Jᵀ r), ``vjp+W``, ``vgrad`` (value_and_gradient's
kernel: ½‖W − W_meas‖² and Jᵀ (W − W_meas)), each as the compiled batch loop against the
solver's plain kernel (as above, seeds preallocated per frame; the solver's default SIMD lanes
of 2 frames a vector with SSE2, and the scalar whole-chain kernel, ``simd=False``, whose code
generation the reduced kernels share), both for the reduced kernels' default build (SIMD lanes,
:mod:`gidsym.codegen.function_lanes`) and their scalar build (``simd=False``), with gcc's time
of each build, and as the CasADi virtual
machine against ``gidsym.backends.casadi_batch.evaluate`` (both from a validated batch, the
VM's own chunked map; ``--vm-frames`` frames), each compiled ratio the median over rounds of the
ratio of the two timed back to back in that round (:func:`paired_ratio`; ns: the best of each;
the plain row gives the first group's rounds), the VM's from the best of each.
``--march native``: every build of ``--reduced`` with that ``-march`` (wider lanes: 4 frames a
vector with AVX, 8 with AVX-512); ``--vm-frames 0`` skips the VM timing.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Callable, Dict, List, Optional, Sequence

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


REDUCED = (("jvp", "jvp", False), ("jvp+W", "jvp", True), ("vjp", "vjp", False), ("vjp+W", "vjp", True),
           ("vgrad", "value_and_gradient", False))


def interleaved(fns: Sequence[Callable[[], object]], rounds: int, min_seconds: float) -> List[List[float]]:
    """The times of each of ``fns``, run one after the other in rounds (at least ``rounds``
    rounds and ``min_seconds`` of running): on a loaded machine all see the same load."""
    for fn in fns:
        fn()  # warm-up: first touch of the outputs, the code
    times: List[List[float]] = [[] for _ in fns]
    while len(times[0]) < rounds or sum(map(sum, times)) < min_seconds:
        for fn, acc in zip(fns, times):
            t0 = time.perf_counter()
            fn()
            acc.append(time.perf_counter() - t0)
    return times


def best_interleaved(fns: Sequence[Callable[[], object]], rounds: int, min_seconds: float) -> List[float]:
    """Best time of each of ``fns`` (:func:`interleaved`)."""
    return [min(t) for t in interleaved(fns, rounds, min_seconds)]


def paired_ratio(a: Sequence[float], b: Sequence[float]) -> float:
    """The median over rounds of ``a[i] / b[i]``, two functions timed back to back in each round
    of :func:`interleaved`: a burst of load from outside slows both of a pair, where the best
    time of each may come from different rounds (on this shared machine the best-of ratios of
    the same kernels moved by ±20 % from run to run, the paired medians by a few %)."""
    return float(np.median(np.asarray(a) / np.asarray(b)))


def run_reduced(n: int, T: int, T_vm: int, repeat: int, cache: str, march: Optional[str] = None
                ) -> List[Dict[str, object]]:
    """Per group and kernel: compiled ns/frame, over SIMD lanes (the default build,
    :mod:`gidsym.codegen.function_lanes`) and scalar (``simd=False``), each with its ratios to
    the solver's plain kernel (SIMD lanes, the default) and to the scalar plain kernel
    (``simd=False``), all four timed alternately; gcc's time of both builds; VM ns/frame with
    its ratio to the plain VM (``T_vm = 0``: not timed). ``march``: every build's ``-march``."""
    from gidsym.backends import casadi_batch
    from gidsym.derivatives import reduced as rd

    chain = chain_for(n)
    batch = tiled_batch(chain, T)
    vm_batch = tiled_batch(chain, T_vm) if T_vm else None
    plain_runs = []
    solver_lanes = gidsym.compile(chain, cache_dir=cache, march=march).lanes
    for simd in (True, False):
        solver = gidsym.compile(chain, cache_dir=cache, simd=simd, march=march)
        names = [p.name for p in solver.library.ports(chain.name)[0]]
        plain_runs.append(kernel_runner(solver.library, chain.name, names, batch, T))

    def plain_vm_run() -> object:
        return casadi_batch.evaluate(vm_batch)

    rows: List[Dict[str, object]] = []
    rng = np.random.default_rng(12)
    for group in GROUPS:
        k = len(dv.columns(chain, group))
        for label, kind, value in REDUCED:
            f = rd.reduced_function(chain, group, kind, value=value)
            desc = rd.reduced_description(chain, dv.columns(chain, group), kind, "quaternion", "lean")
            comps = [c_derivatives.compiled(f, chain, desc, cache_dir=cache, simd=simd, march=march)
                     for simd in (True, False)]
            width = k if kind == "jvp" else 6 * n
            seed = np.ascontiguousarray(rng.normal(size=(T, width)))
            names = list(f.name_in())[:-1]
            ins = [np.ascontiguousarray(a[:T]) for a in slot_arrays(names, batch)] + [seed]
            runs = []
            for comp in comps:
                outs = [np.empty((T, p.nnz)) for p in comp.library.ports(comp.name)[1]]
                runs.append(lambda comp=comp, outs=outs: comp.library.call_arrays(comp.name, T, ins, outs, 1))
            ts = interleaved(plain_runs + runs, repeat, 0.6)
            ps, pn, ks, kn = (min(t) for t in ts)
            pv = kv = float("nan")
            if vm_batch is not None:
                vm_seed = np.ascontiguousarray(rng.normal(size=(T_vm, width)))
                pv, kv = best_interleaved([plain_vm_run, lambda: rd._run(f, vm_batch, vm_seed, "casadi", 1, (), "lean")],
                                          max(2, repeat // 2), 0.6)
            if not rows:
                rows.append({"n": n, "group": "-", "kernel": f"plain (SIMD {solver_lanes}; scalar)",
                             "ops": gidsym.build(chain).operation_count(), "build": (float("nan"), float("nan")),
                             "simd": (ps / T * 1e9, 1.0, paired_ratio(ts[0], ts[1])),
                             "c": (pn / T * 1e9, paired_ratio(ts[1], ts[0]), 1.0),
                             "vm": (pv / T_vm * 1e9 if T_vm else pv, 1.0)})
            rows.append({"n": n, "group": group, "kernel": label, "ops": comps[0].operations,
                         "build": (comps[0].library.built.manifest.get("build_seconds", float("nan")),
                                   comps[1].library.built.manifest.get("build_seconds", float("nan"))),
                         "simd": (ks / T * 1e9, paired_ratio(ts[2], ts[0]), paired_ratio(ts[2], ts[1])),
                         "c": (kn / T * 1e9, paired_ratio(ts[3], ts[0]), paired_ratio(ts[3], ts[1])),
                         "vm": (kv / T_vm * 1e9 if T_vm else kv, kv / pv)})
    return rows


def main_reduced(args: argparse.Namespace) -> None:
    import platform

    T = args.frames[0]
    print(f"# gidsym reduced kernels benchmark: CasADi {gidsym.CASADI_VERSION}, gcc, {platform.machine()}, "
          f"{os.cpu_count()} cores, 1 thread; ns per frame (× plain, same run); compiled T = {T}, "
          f"VM T = {args.vm_frames}, march {args.march}; load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print("| n | wrt | kernel | operations | compiled SIMD ns (× SIMD plain, × scalar plain) | "
          "compiled scalar ns (× SIMD plain, × scalar plain) | gcc s (SIMD, scalar) | CasADi VM ns (× plain) |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory(prefix="gidsym-bench-") as cache:
        for n in args.segments:
            for r in run_reduced(n, T, args.vm_frames, args.repeat, cache, args.march):
                s, c, b, vm = r["simd"], r["c"], r["build"], r["vm"]
                print(f"| {r['n']} | {r['group']} | {r['kernel']} | {r['ops']} | "  # type: ignore[index]
                      f"{s[0]:.0f} ({s[1]:.2f}×, {s[2]:.2f}×) | {c[0]:.0f} ({c[1]:.2f}×, {c[2]:.2f}×) | "  # type: ignore[index]
                      f"{b[0]:.1f}, {b[1]:.1f} | {vm[0]:.0f} ({vm[1]:.2f}×) |", flush=True)  # type: ignore[index]
    print(f"# load average at the end {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


def main(argv: Optional[List[str]] = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--segments", type=int, nargs="+", default=[3, 7, 15])
    ap.add_argument("--frames", type=int, nargs="+", default=[2000, 100_000])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--max-output-mb", type=float, default=400.0)
    ap.add_argument("--reduced", action="store_true", help="the reduced kernels (jvp, vjp, value_and_gradient)")
    ap.add_argument("--vm-frames", type=int, default=2000, help="--reduced: frames of the CasADi VM timing (0: none)")
    ap.add_argument("--march", default=None, help="--reduced: gcc -march of every build (e.g. native)")
    args = ap.parse_args(argv)
    if args.reduced:
        return main_reduced(args)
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
