"""Benchmark: two or more builds of a chain's solver library, A/B in one process.

    python benchmarks/bench_ab.py --segments 3 --frames 1000000 OLD_FOLDER NEW_FOLDER

Each FOLDER is a library folder of the gidsym cache (``GIDSYM_CACHE_DIR/lib/<key>/``: the
``.so`` and its ``manifest.json``; the ``.so`` itself is taken as its folder), e.g. one built
from another checkout of the templates (``python -c "import gidsym;
print(gidsym.compile(gidsym.full_body()).library.path)"`` in each checkout, with its own
``GIDSYM_CACHE_DIR``, prints the ``.so``). Every library is loaded into the same process and
called as users call it, ``solver(**arrays)`` on frame-major arrays with fresh outputs (the
``gidsym bench`` plain-call row), in rounds alternating with numpy's memory floor
(:func:`bench_goals.memory_floor`): on a shared machine all see the same load, so compare the
ratios. The outputs of every library are checked bitwise equal to the first one's.

Why: template changes to the C drivers (tiles, prefetching) move figures by 5-30 %, less than a
shared machine moves from one run to the next; two runs of ``gidsym bench`` cannot tell them
apart, alternating calls in one process can.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Callable, Dict

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_goals import memory_floor  # noqa: E402
from common import best, chain_for, tiled  # noqa: E402
from gidsym.compiled.cache import BuiltLibrary  # noqa: E402
from gidsym.compiled.library import CompiledLibrary  # noqa: E402
from gidsym.compiled.solver import Solver  # noqa: E402
from gidsym.reference.cases import batch_inputs, smooth_motion  # noqa: E402


def load_solver(folder: Path, n: int) -> Solver:
    """The solver of the library in ``folder`` (a cache folder of :func:`gidsym.compile`'s
    default entry and form, or the ``.so`` in it) for the chain :func:`common.chain_for` gives
    for ``n``."""
    chain = chain_for(n)
    if folder.is_file():  # the library itself (what ``solver.library.path`` prints)
        folder = folder.parent
    manifest = json.loads((folder / "manifest.json").read_text())
    so = folder / f"lib{chain.name}.so"
    if not so.is_file():
        raise SystemExit(f"{folder}: no lib{chain.name}.so (a library folder of chain {chain.name!r} expected)")
    return Solver(chain, "quaternion", "lean", chain.name, CompiledLibrary(BuiltLibrary(folder, so, manifest)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folders", nargs="+", type=Path, help="library folders of the gidsym cache (first: the reference)")
    ap.add_argument("--segments", type=int, default=3, help="3: lower limb, 15: full body (common.chain_for)")
    ap.add_argument("--frames", type=float, default=1e6)
    ap.add_argument("--rounds", type=int, default=3, help="alternating rounds (best of 3 calls each)")
    ap.add_argument("--parts", action="store_true",
                    help="also the floor's parts (reads; fresh writes; writes into reused arrays) and each "
                         "library's call with out= (reused outputs: no fresh pages)")
    args = ap.parse_args()
    n, N = args.segments, int(args.frames)
    chain = chain_for(n)
    arrays = tiled(batch_inputs(smooth_motion(chain, min(N, 20000), np.random.default_rng(100 + n))), N)
    fns: Dict[str, Callable[[], object]] = {"numpy floor": memory_floor(arrays, n)}
    reused = {k: np.zeros((N, n, 3)) for k in ("F", "M")}
    if args.parts:
        fns["floor: the reads"] = lambda: [a.sum() for k, a in arrays.items() if k != "gravity"]
        fns["floor: the fresh writes"] = lambda: [np.empty((N, n, 3)).fill(1.0) for _ in range(2)]
        fns["floor: the writes, reused arrays"] = lambda: [a.fill(1.0) for a in reused.values()]
    ref = None
    for folder in args.folders:
        solver = load_solver(folder, n)
        out = solver(**arrays)
        if ref is None:
            ref = out
        elif not all(np.array_equal(ref[k], out[k], equal_nan=True) for k in ("F", "M")):
            raise SystemExit(f"{folder}: results differ from {args.folders[0]}'s")
        fns[str(folder)] = lambda s=solver: s(**arrays)
        if args.parts:
            fns[f"{folder}, out="] = lambda s=solver: s(out=reused, **arrays)
    times: Dict[str, float] = {}
    for _ in range(args.rounds):
        for k, fn in fns.items():
            times[k] = min(times.get(k, np.inf), best(fn, 3, warmup=True))
    unit = 1e9 / (N * n)
    print(f"# {chain.name}, {N} frames, solver(**arrays), fresh outputs (out=: reused), one thread; "
          f"best of {args.rounds} rounds")
    for k, t in times.items():
        print(f"{t * unit:7.1f} ns/seg/frame  {t / times['numpy floor']:5.2f}x the floor  {k}")


if __name__ == "__main__":
    main()
