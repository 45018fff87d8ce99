"""Benchmark: the rows of the goals table (benchmarks/RESULTS.md), each with its floor or peer measured in the same run.

    python -m gidsym bench                 # the table below (a few minutes, ~5 GB for n = 15)
    python -m gidsym bench --quick         # a smoke test: small N, one repeat (figures meaningless)
    python -m gidsym bench --data DIR      # where Lower_Limb_Gait/ and walk.c3d are

Rows (one thread; ratios are gidsym / floor or peer of the same run; best of ``--repeat``):

* ``plain call, N frames, n = 3 | 15``: ``solver(**arrays)`` on frame-major C-contiguous
  float64 arrays (a smooth motion tiled to N = 1e6 frames), fresh outputs, the default build
  (2 frames per vector with SSE2, 4 with the AVX2 variant it picks at run time) and
  ``march="native"``; *floor*: numpy reading every input once
  (``a.sum()`` of each) and writing the two outputs (``np.empty`` + ``fill``: fresh memory too).
  Goal: <= 1.25x the floor.
* ``same, default build, out=``: the same call writing into outputs allocated once (``out=``),
  for reference: what the fresh pages cost (the operating system zeroes each new page at its
  first touch, on the calling thread: it cannot overlap the compute). The floor keeps fresh
  outputs.
* ``same, default build, M frames in cache, bound``: ``solver.bind`` on the first M frames
  (inputs and outputs within 384 KB: they stay in L2), called again and again, less the same
  bound call on the first 8 frames (the call's fixed cost, about 1.5 us: 4-5 % of the M-frame
  call, which the row would otherwise count as compute), per frame of the M - 8 others; for
  reference: the compute's own time per segment and frame; when it is near the floor, no
  overlap of compute and memory reaches 1.25x the floor.
* ``same, default build, threads=k``: the default build on every core (``os.cpu_count()``),
  for reference only (the goal is one thread against numpy's one thread).
* ``T = 1 plain call``: ``solver(**arrays)`` on one frame (arrays ready: float64, C-contiguous);
  *peer*: Pinocchio's ``pin.rnea(model, data, q, v, a, fext)`` from Python on the same chain
  (states and external forces precomputed). Goal: <= 10 us.
* ``T = 1 plain call, out=``: the same writing into two (1, n, 3) arrays allocated once
  (``solver(out={"F": F, "M": M}, **arrays)``: the Python fast path, :mod:`gidsym.compiled.calls`).
  Goal: <= 10 us.
* ``bound call``: ``call = solver.bind(**arrays)``, then ``call()`` (gidsym.compiled.calls);
  the same peer. Goal: <= 2x ``pin.rnea``.
* ``gidsym.process`` of the toolbox gait sample (``DATA/dumas_sample/Lower_Limb_Gait``, read once by
  ``gidsym.read_dumas_mat``), ``backend="c"``: the first call (imports, solver cache lookup)
  and warm calls; *peer*: the compiled call alone on as many frames. Goal: warm <= 5 ms.
* ``read_c3d + process`` of ``DATA/walk.c3d``: ``gidsym.process(gidsym.read_c3d(path),
  backend="c")``, first and warm. Goal: warm <= 50 ms.

``DATA`` is ``--data`` or ``../shared/data`` beside the repository (the project's data folder);
rows whose data, or Pinocchio, is absent are printed as skipped, saying why. Timings on a shared
machine move +-20 % from run to run: compare the ratios.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from typing import Callable, Dict, List, Optional, Tuple

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

import gidsym  # noqa: E402
from common import best, chain_for, tiled  # noqa: E402
from gidsym.reference.cases import batch_inputs, bsp, loads_dict, smooth_motion  # noqa: E402

Row = Tuple[str, str, str, str, str]  # what, gidsym, floor / peer, ratio, goal


def default_data() -> Optional[Path]:
    """``../shared/data`` beside the repository, when it exists."""
    d = ROOT.parent / "shared" / "data"
    return d if d.is_dir() else None


def memory_floor(arrays: Dict[str, np.ndarray], n: int) -> Callable[[], None]:
    """numpy reading every input once and writing two fresh (T, n, 3) outputs."""
    T = len(arrays["p"])

    def run() -> None:
        for k, a in arrays.items():
            if k != "gravity":
                a.sum()
        for _ in range(2):
            np.empty((T, n, 3)).fill(1.0)

    return run


def plain_rows(n: int, N: int, repeat: int, threads: int = 1) -> List[Row]:
    chain = chain_for(n)
    arrays = tiled(batch_inputs(smooth_motion(chain, min(N, 20000), np.random.default_rng(100 + n))), N)
    solvers = {"default build": gidsym.compile(chain), "march=native": gidsym.compile(chain, march="native")}
    floor_fn = memory_floor(arrays, n)
    # frames of the in-cache reference row: inputs and outputs within 384 KB (L2), whole tiles
    per_frame = sum(v[0].size for k, v in arrays.items() if k != "gravity") + 6 * n
    M = min(N, max(64, 384 * 1024 // (8 * per_frame) // 64 * 64))
    F0 = 8 if M > 8 else 0  # frames of the fixed-cost call (its time subtracted from the M-frame call's)
    cached, fixed = (solvers["default build"].bind(**{k: v if k == "gravity" else v[:m] for k, v in arrays.items()})
                     if m else None for m in (M, F0))
    reused = {k: np.empty((N, n, 3)) for k in ("F", "M")}  # the out= row's outputs, written again and again
    times: Dict[str, float] = {}
    for _ in range(2):  # interleaved: the floor and the calls see the same machine
        times["floor"] = min(times.get("floor", np.inf), best(floor_fn, repeat, warmup=True))
        for k, s in solvers.items():
            times[k] = min(times.get(k, np.inf), best(lambda: s(**arrays), repeat, warmup=True))
        if threads > 1:
            s = solvers["default build"]
            times["threads"] = min(times.get("threads", np.inf),
                                   best(lambda: s(threads=threads, **arrays), repeat, warmup=True))
        s = solvers["default build"]
        times["out"] = min(times.get("out", np.inf), best(lambda: s(out=reused, **arrays), repeat, warmup=True))
        t_fixed = best(fixed, repeat, min_seconds=0.1, warmup=True) if fixed is not None else 0.0
        times["cache"] = min(times.get("cache", np.inf),
                             (best(cached, repeat, min_seconds=0.2, warmup=True) - t_fixed) * N / (M - F0))
    unit = 1e9 / (N * n)
    rows = []
    for k, s in solvers.items():
        rows.append((f"plain call, {N:.0e} frames, n = {n}, {k} ({s.lanes} frames/vector)",
                     f"{times[k] * unit:.1f} ns/seg/frame", f"numpy floor {times['floor'] * unit:.1f}",
                     f"{times[k] / times['floor']:.2f}x", "<= 1.25x"))
    # for reference: outputs reused (no fresh pages for the kernel to zero), then the compute alone,
    # on frames that stay in cache (what memory adds is the rest)
    rows.append(("  same, default build, out= (outputs reused: no fresh pages; reference)",
                 f"{times['out'] * unit:.1f} ns/seg/frame", f"numpy floor {times['floor'] * unit:.1f}",
                 f"{times['out'] / times['floor']:.2f}x", "-"))
    rows.append((f"  same, default build, {M} frames in cache, bound, less its fixed cost (reference: the compute alone)",
                 f"{times['cache'] * unit:.1f} ns/seg/frame", f"numpy floor {times['floor'] * unit:.1f}",
                 f"{times['cache'] / times['floor']:.2f}x", "-"))
    if threads > 1:  # for reference: the goal is one thread (the floor is numpy's one thread)
        rows.append((f"  same, default build, threads={threads} (reference, not the goal's condition)",
                     f"{times['threads'] * unit:.1f} ns/seg/frame", f"numpy floor {times['floor'] * unit:.1f}",
                     f"{times['threads'] / times['floor']:.2f}x", "-"))
    return rows


def pinocchio_single(chain: gidsym.Chain, case: Dict[str, object]) -> Optional[Callable[[], None]]:
    """One ``pin.rnea`` call on the chain's first frame (None without Pinocchio)."""
    try:
        import pinocchio as pin
        from gidsym.reference import pinocchio as pr
    except ImportError:
        return None
    mass, com, inertia, parent = bsp(chain)
    model = pr.build_model(mass, com, inertia, parent)
    sl = {k: np.asarray(v)[:1] for k, v in case.items() if k != "gravity"}
    qpin, vpin, apin = pr.relative_state(model, parent, sl["p"], sl["pdot"], sl["pddot"], sl["q"], sl["qdot"], sl["qddot"])
    pr._set_gravity(model, case["gravity"])
    data = model.createData()
    loads = {k: (i, c[:1], g[:1], m[:1]) for k, (i, c, g, m) in loads_dict(chain, case).items()}
    pin.forwardKinematics(model, data, qpin[0])
    fext = pr._fext_frame(model, data, pr.joint_ids(model, chain.n), loads, 0)
    q, v, a = qpin[0].copy(), vpin[0].copy(), apin[0].copy()
    return lambda: pin.rnea(model, data, q, v, a, fext)


def per_call(fn: Callable[[], object], repeat: int, calls: int) -> float:
    """Seconds per call of ``fn``: the best of ``repeat`` loops of ``calls`` calls."""
    def loop() -> None:
        for _ in range(calls):
            fn()
    return best(loop, repeat, warmup=True) / calls


def single_rows(repeat: int, calls: int) -> List[Row]:
    chain = chain_for(3)
    case = smooth_motion(chain, 4, np.random.default_rng(7))
    arrays = {k: v if k == "gravity" else np.ascontiguousarray(np.asarray(v)[:1], dtype=np.float64)
              for k, v in batch_inputs(case).items()}
    solver = gidsym.compile(chain)
    call = solver.bind(**arrays)
    out = {k: np.empty((1, chain.n, 3)) for k in ("F", "M")}
    rnea = pinocchio_single(chain, case)
    t: Dict[str, float] = {}
    for _ in range(2):
        t["plain"] = min(t.get("plain", np.inf), per_call(lambda: solver(**arrays), repeat, calls))
        t["out"] = min(t.get("out", np.inf), per_call(lambda: solver(out=out, **arrays), repeat, calls))
        t["bound"] = min(t.get("bound", np.inf), per_call(call, repeat, calls))
        if rnea is not None:
            t["pin"] = min(t.get("pin", np.inf), per_call(rnea, repeat, calls))
    peer = f"pin.rnea {t['pin'] * 1e6:.2f} us" if rnea is not None else "pin.rnea: skipped (pinocchio not installed)"
    ratio = (lambda k: f"{t[k] / t['pin']:.2f}x") if rnea is not None else (lambda k: "-")
    return [(f"T = 1 plain call, n = {chain.n}", f"{t['plain'] * 1e6:.2f} us", peer, ratio("plain"), "<= 10 us"),
            (f"T = 1 plain call, out=, n = {chain.n}", f"{t['out'] * 1e6:.2f} us", peer, ratio("out"), "<= 10 us"),
            (f"bound call (solver.bind), n = {chain.n}", f"{t['bound'] * 1e6:.2f} us", peer, ratio("bound"),
             "<= 2x pin.rnea")]


def _first_and_warm(fn: Callable[[], object], repeat: int) -> Tuple[float, float]:
    """The first call and the best warm one: of at least 20 (or ``repeat``) calls and 1 s (a
    few milliseconds each: the best of 3 moved by 30 % between runs on the shared machine, the
    best of 0.2 s between 3.4 and 6.2 ms for the toolbox sample in one hour of 2026-12-24)."""
    t0 = time.perf_counter()
    fn()
    first = time.perf_counter() - t0
    return first, best(fn, max(repeat, 20), min_seconds=1.0)


def trial_rows(data: Optional[Path], repeat: int) -> List[Row]:
    rows: List[Row] = []
    folder = data / "dumas_sample" / "Lower_Limb_Gait" if data else None
    if folder is None or not folder.is_dir():
        rows.append(("gidsym.process, toolbox gait sample", f"skipped: no {folder or 'data folder'} (--data DIR)",
                     "", "", "<= 5 ms"))
    else:
        trial = gidsym.read_dumas_mat(folder)
        first, warm = _first_and_warm(lambda: gidsym.process(trial, backend="c"), repeat)
        rows.append((f"gidsym.process, toolbox gait sample ({trial.T} frames, c)",
                     f"{warm * 1e3:.1f} ms (first {first * 1e3:.0f} ms)", _dynamics_peer(trial.T, repeat),
                     "", "<= 5 ms"))
    c3d = data / "walk.c3d" if data else None
    if c3d is None or not c3d.is_file():
        rows.append(("read_c3d + process, walk.c3d", f"skipped: no {c3d or 'data folder'} (--data DIR)", "", "",
                     "<= 50 ms"))
    else:
        first, warm = _first_and_warm(lambda: gidsym.process(gidsym.read_c3d(c3d), backend="c"), repeat)
        T = gidsym.read_c3d(c3d).T
        rows.append((f"read_c3d + process, walk.c3d ({T} frames, c)", f"{warm * 1e3:.1f} ms (first {first * 1e3:.0f} ms)",
                     _dynamics_peer(T, repeat), "", "<= 50 ms"))
    return rows


def _dynamics_peer(T: int, repeat: int) -> str:
    """The compiled lower-limb call alone on T frames (what the dynamics inside a trial cost)."""
    chain = chain_for(3)
    arrays = {k: v if k == "gravity" else np.ascontiguousarray(v, dtype=np.float64)
              for k, v in batch_inputs(smooth_motion(chain, T, np.random.default_rng(9))).items()}
    solver = gidsym.compile(chain)
    return f"the compiled call alone: {per_call(lambda: solver(**arrays), repeat, 20) * 1e3:.3f} ms"


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="gidsym bench", description=__doc__.split("\n\n")[0],
                                 epilog="gidsym bench --grid [--help]: ns per frame vs CasADi, numpy, Pinocchio "
                                        "(benchmarks/bench_solver.py); figures and goals: benchmarks/RESULTS.md")
    ap.add_argument("--quick", action="store_true", help="smoke test: 2e4 frames, one repeat (figures meaningless)")
    ap.add_argument("--data", type=Path, default=None, help="folder holding dumas_sample/ and walk.c3d "
                                                             "(default: ../shared/data beside the repository)")
    ap.add_argument("--frames", type=float, default=1e6, help="frames of the plain-call rows (default 1e6)")
    ap.add_argument("--segments", type=int, nargs="+", default=[3, 15], choices=(3, 15),
                    help="chains of the plain-call rows (3: lower limb, 15: full body)")
    ap.add_argument("--repeat", type=int, default=3, help="best of this many runs")
    args = ap.parse_args(argv)
    N, repeat, calls = (20000, 1, 200) if args.quick else (int(args.frames), args.repeat, 20000)
    data = args.data if args.data is not None else default_data()
    try:
        load = "load average " + " ".join(f"{x:.1f}" for x in os.getloadavg())
    except OSError:  # pragma: no cover
        load = "load unknown"
    print(f"gidsym bench: CasADi {gidsym.CASADI_VERSION}, numpy {np.__version__}, {os.cpu_count()} cores, {load}, "
          f"1 thread (and one reference row on every core){' (QUICK: figures meaningless)' if args.quick else ''}")
    rows: List[Row] = []
    for n in args.segments:
        rows += plain_rows(n, N, repeat, threads=os.cpu_count() or 1)
        print(f"  measured the plain call, n = {n}", file=sys.stderr)
    rows += single_rows(repeat, calls)
    rows += trial_rows(data, repeat)
    head: Row = ("what", "gidsym", "floor / peer (same run)", "ratio", "goal")
    widths = [max(len(r[i]) for r in rows + [head]) for i in range(5)]
    for r in [head, tuple("-" * w for w in widths)] + rows:
        print("| " + " | ".join(c.ljust(w) for c, w in zip(r, widths)) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
