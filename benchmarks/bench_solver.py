"""Benchmark: the compiled solver against CasADi's virtual machine, the numpy reference and
Pinocchio's rnea called per frame from Python, all measured in the same run.

    python -m gidsym bench                                  # issue 11's table (benchmarks/bench_goals.py)
    python -m gidsym bench --grid                           # this grid: N = 1e3 .. 1e6, n = 3, 7, 15
    python -m gidsym bench --grid --frames 1000 10000 --segments 3 --repeat 1   # quicker

Chains: n = 3 the lower-limb preset, n = 7 a random serial chain, n = 15 the full-body preset
(a tree). Inputs: a smooth motion (tests/cases.py) of up to 20 000 frames tiled to N frames,
C-contiguous float64, so N = 1e6 streams from memory. Columns (ns per frame, best of
--repeat runs):

* ``C 1t``, ``C 2t``: ``solver(**arrays, threads=k)``, the whole call a user makes (validation
  by gidsym.backends.batch.prepare, the quaternion check in C, output allocation);
* ``C 1t native``, ``C 2t native``: the same built with ``march="native"``: with AVX the
  per-segment kernels over vectors of 8 (AVX-512) or 4 frames (gidsym/codegen/simd.py);
* ``kernel``: the compiled batch loop alone (preallocated outputs, no validation, 1 thread);
* ``C blocked``, ``C blocked native``: ``solver.run_blocked(blocked, out=previous)`` on data
  already packed by ``solver.pack`` (the optional blocked layout of
  gidsym/compiled/blocked.py, vectors of frames read and written contiguously; packing, done
  once, and unpacking are NOT timed; 1 thread), the default and the ``march="native"`` build;
* ``CasADi VM``: ``f.map(N)`` (constants not repeated) evaluated through ``Function.buffer()``
  on the same memory (zero-copy; building the map is not timed);
* ``numpy``: ``gidsym.evaluate(chain, "numpy", **arrays)``, the vectorised reference;
* ``Pinocchio``: ``pin.rnea(model, data, q, v, a, fext)`` in a Python loop over the frames of a
  subsample (``--pinocchio-frames``, default 2000) with the states and external forces
  precomputed (not timed) and its local-frame result not rotated to the ICS: extrapolated
  per frame from the subsample, and favourable to Pinocchio.

Ratios are peer time / ``C 1t`` time in the same run. Compile times are measured too: cold
(a fresh cache folder, generate + gcc) and cached (a fresh Python process, code already built).
"""

from __future__ import annotations

import argparse
import os
import subprocess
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
from gidsym.reference.cases import batch_inputs, bsp, loads_dict, smooth_motion  # noqa: E402
from gidsym.backends.casadi_model import cached_function  # noqa: E402


def vm_runner(chain: gidsym.Chain, N: int, arrays: Dict[str, np.ndarray]) -> Callable[[], None]:
    f = cached_function(chain, "lean", "quaternion", "input", False)
    sig = gidsym.build(chain).signature()
    batch = gidsym.backends.batch.prepare(chain, arrays)
    const = [i for i, s in enumerate(sig.inputs) if not s.per_frame]
    fm = f.map("fm", "serial", N, const, [])
    buf, trigger = fm.buffer()
    keep = []
    for i, s in enumerate(sig.inputs):
        a = np.ascontiguousarray(batch.slot(s.name))
        keep.append(a)
        buf.set_arg(i, memoryview(a))
    outs = [np.empty((N, chain.n, 3)) for _ in range(2)]
    for j, o in enumerate(outs):
        buf.set_res(j, memoryview(o))
    keep += outs + [fm, buf, f]

    def run() -> None:
        trigger()
        _ = keep

    run.outputs = outs  # type: ignore[attr-defined]
    return run


def pinocchio_runner(chain: gidsym.Chain, case: Dict[str, object], frames: int):
    """(timed loop, reference check) for Pinocchio on the first `frames` frames of `case`."""
    import pinocchio as pin
    from gidsym.reference import pinocchio as pr

    mass, com, inertia, parent = bsp(chain)
    model = pr.build_model(mass, com, inertia, parent)
    sl = {k: np.asarray(v)[:frames] for k, v in case.items() if k != "gravity"}
    qpin, vpin, apin = pr.relative_state(model, parent, sl["p"], sl["pdot"], sl["pddot"], sl["q"], sl["qdot"], sl["qddot"])
    pr._set_gravity(model, case["gravity"])
    data = model.createData()
    jids = pr.joint_ids(model, chain.n)
    loads = {k: (i, c[:frames], g[:frames], m[:frames]) for k, (i, c, g, m) in loads_dict(chain, case).items()}
    fext = []
    for t in range(frames):
        pin.forwardKinematics(model, data, qpin[t])
        fext.append(pr._fext_frame(model, data, jids, loads, t))
    rows = [(qpin[t].copy(), vpin[t].copy(), apin[t].copy(), fext[t]) for t in range(frames)]

    def run() -> None:
        for q, v, a, fe in rows:
            pin.rnea(model, data, q, v, a, fe)

    def check() -> float:
        F, M = pr.wrenches_from_relative(model, parent, qpin[:50], vpin[:50], apin[:50],
                                         {k: (i, c[:50], g[:50], m[:50]) for k, (i, c, g, m) in loads.items()},
                                         case["gravity"])
        ours = gidsym.evaluate(chain, "numpy", **{k: np.asarray(v)[:50] if k != "gravity" else v
                                                 for k, v in batch_inputs(case).items()})
        return float(np.max(np.abs(M - ours["M"])) / np.max(np.abs(ours["M"])))

    return run, check


def compile_times(chain: gidsym.Chain) -> Dict[str, float]:
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        gidsym.compile(chain, cache_dir=tmp)
        cold = time.perf_counter() - t0
        code = ("import time, gidsym; c = gidsym.preset(%r); t = time.perf_counter(); "
                "gidsym.compile(c, cache_dir=%r); print(time.perf_counter() - t)") % (chain.name, tmp)
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                             env=dict(os.environ, PYTHONPATH=str(ROOT)), check=True)
        return {"cold": cold, "cached": float(out.stdout.strip())}


def blocked_seconds(sv: gidsym.Solver, arrays: Dict[str, np.ndarray], M: np.ndarray, rep: int) -> float:
    """Seconds of ``sv.run_blocked`` on ``arrays`` packed (into reused outputs); its M checked
    against the default call's ``M``. The packed arrays are freed on return."""
    packed = sv.pack(**arrays)
    res = sv.run_blocked(packed)
    seconds = best(lambda: sv.run_blocked(packed, out=res), rep)
    assert np.array_equal(sv.unpack(res)["M"], M)
    return seconds


def measure(chain: gidsym.Chain, arrays: Dict[str, np.ndarray], solver: gidsym.Solver, native: gidsym.Solver,
            rep: int, pin_ns: Optional[float]) -> Dict[str, float]:
    """Seconds per frame of every column on the batch ``arrays`` (N frames); the peers (CasADi's
    virtual machine, numpy, Pinocchio's ``pin_ns`` ns per frame) unless ``pin_ns`` is None.
    The arrays of one N are freed on return, before the next N's."""
    n, N = chain.n, len(arrays["p"])
    r: Dict[str, float] = {}
    out = solver(**arrays)
    r["C 1t"] = best(lambda: solver(**arrays), rep) / N
    r["C 2t"] = best(lambda: solver(threads=2, **arrays), rep) / N
    r["C 1t native"] = best(lambda: native(**arrays), rep) / N
    r["C 2t native"] = best(lambda: native(threads=2, **arrays), rep) / N
    batch = gidsym.backends.batch.prepare(chain, arrays)
    ins = [np.ascontiguousarray(a) for a in batch.slot_arrays().values()]
    outs = [np.empty((N, n, 3)), np.empty((N, n, 3))]
    r["kernel"] = best(lambda: solver.library.call_arrays(solver.name, N, ins, outs, 1), rep) / N
    assert np.array_equal(outs[1], out["M"])
    for col, sv in (("C blocked", solver), ("C blocked native", native)):
        r[col] = blocked_seconds(sv, arrays, out["M"], rep) / N
    if pin_ns is not None:
        vm = vm_runner(chain, N, arrays)
        t1 = best(vm, 1)
        r["CasADi VM"] = (t1 if t1 > 2 else min(t1, best(vm, rep))) / N
        assert np.allclose(vm.outputs[1], out["M"], rtol=1e-12, atol=1e-9)
        t1 = best(lambda: gidsym.evaluate(chain, "numpy", **arrays), 1)
        r["numpy"] = (t1 if t1 > 2 else min(t1, best(lambda: gidsym.evaluate(chain, "numpy", **arrays), rep))) / N
        r["Pinocchio"] = pin_ns / 1e9
    return r


COLUMNS = ["C 1t", "C 2t", "C 1t native", "C 2t native", "kernel", "C blocked", "C blocked native", "CasADi VM", "numpy",
           "Pinocchio"]


def main(argv: List[str] | None = None) -> int:
    """``gidsym bench``: without ``--grid`` the table of benchmarks/bench_goals.py, else this grid."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if "--grid" not in argv:
        import bench_goals

        return bench_goals.main(argv)
    argv.remove("--grid")
    ap = argparse.ArgumentParser(prog="gidsym bench --grid", description=__doc__.split("\n\n")[0])
    ap.add_argument("--frames", type=float, nargs="+", default=[1e3, 1e4, 1e5, 1e6])
    ap.add_argument("--segments", type=int, nargs="+", default=[3, 7, 15])
    ap.add_argument("--repeat", type=int, default=3, help="best of this many runs (peers slower than 2 s: 1 run)")
    ap.add_argument("--pinocchio-frames", type=int, default=2000)
    ap.add_argument("--no-peers", action="store_true", help="only the compiled solver")
    args = ap.parse_args(argv)
    frames = [int(x) for x in args.frames]
    print(f"gidsym bench: CasADi {gidsym.CASADI_VERSION}, {os.cpu_count()} cores, numpy {np.__version__}")
    ll = chain_for(3)
    ct = compile_times(ll)
    print(f"lower limb generate + compile: cold {ct['cold']:.2f} s, cached (fresh process) {ct['cached'] * 1e3:.1f} ms\n")
    results: Dict[tuple, Dict[str, float]] = {}
    for n in args.segments:
        chain = chain_for(n)
        base_T = min(max(frames), 20000)
        case = smooth_motion(chain, base_T, np.random.default_rng(100 + n))
        base = batch_inputs(case)
        solver = gidsym.compile(chain)
        native = gidsym.compile(chain, march="native")
        pin_ns = None
        if not args.no_peers:
            run_pin, check = pinocchio_runner(chain, case, min(args.pinocchio_frames, base_T))
            pin_ns = best(run_pin, 1) / min(args.pinocchio_frames, base_T) * 1e9
            print(f"n = {n:2d} ({chain.name}): Pinocchio vs gidsym M, relative difference {check():.1e} "
                  f"(Pinocchio timed on {min(args.pinocchio_frames, base_T)} frames, extrapolated)")
        for N in frames:
            results[(n, N)] = measure(chain, tiled(base, N), solver, native, args.repeat,
                                      None if args.no_peers else pin_ns)
            print(f"  measured n = {n:2d}, N = {N:.0e}", file=sys.stderr)
    cols = [c for c in COLUMNS if any(c in r for r in results.values())]
    for title, scale in (("ns per frame", lambda n: 1.0), ("ns per segment per frame", lambda n: 1.0 / n)):
        print(f"\n{title} (ratio to C 1t in brackets)")
        print(f"{'n':>3} {'N':>7} " + " ".join(f"{c:>17}" for c in cols))
        for (n, N), r in results.items():
            cells = []
            for c in cols:
                v = r[c] * 1e9 * scale(n)
                cells.append(f"{v:9.1f} ({r[c] / r['C 1t']:5.2f}x)" if c != "C 1t" else f"{v:17.1f}")
            print(f"{n:3d} {N:7.0e} " + " ".join(f"{x:>17}" for x in cells))
    return 0


if __name__ == "__main__":
    sys.exit(main())
