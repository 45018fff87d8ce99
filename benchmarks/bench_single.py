"""Benchmark: the single-frame calls of the compiled solver, each path timed alternately in one process.

    python benchmarks/bench_single.py [--repeat 15] [--calls 5000]

Rows (lower limb, T = 1, arrays ready: C-contiguous float64; microseconds per call, best of
``--repeat`` rounds of ``--calls`` calls, every path once per round):

* ``plain call``: ``solver(**arrays)`` as it runs (the C object path, gidsym.compiled.calls.CallSpec.call);
* ``plain call, Python fast path``: the same call with the C object path switched off (what the
  plain call did before it), the arrays checked in Python (``CallSpec.ready``);
* ``validating path``: ``solver(**arrays)`` with a list among the inputs (the batch interface's checks);
* ``bound call``: ``call = solver.bind(**arrays)``, then ``call()``;
* ``empty call``: a Python function taking the same ``**arrays`` and doing nothing (the floor
  of any keyword call);
* ``pin.rnea``: Pinocchio's ``rnea`` from Python on the same chain (benchmarks/bench_goals.py), when installed.
"""

from __future__ import annotations

import argparse
import sys
import timeit
from pathlib import Path
from typing import Callable, Dict, List, Optional

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

import gidsym  # noqa: E402
from bench_goals import pinocchio_single  # noqa: E402
from common import chain_for  # noqa: E402
from gidsym.reference.cases import batch_inputs, smooth_motion  # noqa: E402


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=15)
    ap.add_argument("--calls", type=int, default=5000)
    args = ap.parse_args(argv)
    chain = chain_for(3)
    case = smooth_motion(chain, 4, np.random.default_rng(7))
    arrays = {k: v if k == "gravity" else np.ascontiguousarray(np.asarray(v)[:1], dtype=np.float64)
              for k, v in batch_inputs(case).items()}
    solver = gidsym.compile(chain)
    solver(**arrays)
    spec = solver._calls()
    c_path = spec._run_objects

    def python_fast() -> None:  # the C object path switched off for this one call
        spec._run_objects = None
        try:
            solver(**arrays)
        finally:
            spec._run_objects = c_path

    listed = dict(arrays, p=arrays["p"].tolist())
    call = solver.bind(**arrays)
    paths: Dict[str, Callable[[], object]] = {
        "plain call": lambda: solver(**arrays),
        "plain call, Python fast path": python_fast,
        "validating path": lambda: solver(**listed),
        "bound call": call,
        "empty call": lambda: (lambda **k: None)(**arrays),
    }
    rnea = pinocchio_single(chain, case)
    if rnea is not None:
        paths["pin.rnea"] = rnea
    best = {k: np.inf for k in paths}
    for _ in range(args.repeat):
        for k, f in paths.items():
            n = args.calls if k != "validating path" else max(1, args.calls // 20)
            best[k] = min(best[k], timeit.timeit(f, number=n) / n)
    print(f"# gidsym single-frame calls: lower limb, T = 1, us per call, best of {args.repeat} rounds "
          f"(C object path {'on' if c_path is not None else 'unavailable'})")
    for k, t in best.items():
        ratio = f" ({t / best['pin.rnea']:.2f}x pin.rnea)" if "pin.rnea" in best and k != "pin.rnea" else ""
        print(f"{k:32s} {t * 1e6:8.2f}{ratio}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
