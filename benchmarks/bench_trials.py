"""Benchmark: whole trials through ``gidsym.process`` (issue 11, item 3), warm and first call,
with peers measured in the same run.

    python benchmarks/bench_trials.py                 # both rows, 30 warm runs each
    python benchmarks/bench_trials.py --repeat 50 --json

Rows (the data of ../shared/data; a row whose files are absent is skipped, saying so):

* ``toolbox``: ``gidsym.process(trial, backend="c")`` of the Dumas toolbox gait sample
  (``read_dumas_mat``, 131 frames, read once);
* ``walk``: ``read_c3d`` + ``process(backend="c")`` of ``walk.c3d`` (221 frames), the file
  read every time; ``walk cold``: the same with the kept C3D parse forgotten before each read
  (:func:`gidsym.lab.c3d.clear_cache`: ezc3d parses the file every time).

Warm: the median of ``--repeat`` runs after one untimed call. First call: a fresh Python
process (``python -c``) timing ``import gidsym``, then the row's first call (scipy.signal's
import, the solver's cache lookup, or its compile on an empty ``GIDSYM_CACHE_DIR``), reported
separately; the solver cache is the one the environment points to, as a user's would be.

Peers, same run, same frames: ``dynamics``: the ``gidsym.evaluate(chain, "c", ...)`` call
inside the row alone (its inputs prepared); ``filtfilt``: one ``scipy.signal.filtfilt`` of
the channels the row filters (27 per segment and the one above, T frames, MATLAB padding);
``ezc3d``: ``ezc3d.c3d(path)``, the parse alone. Ratios are row / peer. Absolute times move
±20 % from run to run on a shared machine: compare the ratios. Timings only, no checks: the
tests assert results, never times.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Callable, Dict, List

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

DATA = ROOT.parent / "shared" / "data"
LOWER = DATA / "dumas_sample" / "Lower_Limb_Gait"
WALK = DATA / "walk.c3d"

FIRST_CALL = {
    "toolbox": "t = gidsym.read_dumas_mat({path!r}); gidsym.process(t, backend='c')",
    "walk": "gidsym.process(gidsym.read_c3d({path!r}), backend='c')",
}


def median_ms(fn: Callable[[], object], repeat: int) -> float:
    """Median wall time (ms) of ``repeat`` calls of ``fn`` after one untimed call."""
    fn()
    times: List[float] = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1e3 * statistics.median(times)


def first_call(row: str, path: Path) -> Dict[str, float]:
    """``import gidsym`` and the row's first call (ms) in a fresh interpreter."""
    code = ("import time; t0 = time.perf_counter(); import gidsym; t1 = time.perf_counter(); "
            f"{FIRST_CALL[row].format(path=str(path))}; t2 = time.perf_counter(); "
            "print((t1 - t0) * 1e3, (t2 - t1) * 1e3)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         cwd=str(ROOT), env=dict(os.environ, PYTHONPATH=str(ROOT)))
    imp, call = map(float, out.stdout.split()[-2:])
    return {"import_ms": imp, "first_call_ms": call}


def filtfilt_peer(T: int, channels: int, repeat: int) -> float:
    """One filtfilt of ``channels`` columns of ``T`` frames (6 Hz at 100 Hz, order 4, MATLAB padding), ms."""
    import numpy as np
    from scipy import signal

    b, a = signal.butter(4, 6.0 / 50.0)
    x = np.cumsum(np.random.default_rng(0).normal(size=(T, channels)), axis=0)
    return median_ms(lambda: signal.filtfilt(b, a, x, axis=0, padtype="odd", padlen=12), repeat)


def measure(repeat: int = 30) -> Dict[str, Dict[str, float]]:
    """Every row's figures (ms and ratios), the peers measured here, in this process."""
    import gidsym
    from gidsym.lab import c3d

    rows: Dict[str, Dict[str, float]] = {}
    if LOWER.is_dir():
        trial = gidsym.read_dumas_mat(LOWER)
        res = gidsym.process(trial, backend="c")
        warm = median_ms(lambda: gidsym.process(trial, backend="c"), repeat)
        dyn = median_ms(lambda: gidsym.evaluate(res.chain, "c", entry=res.entry, **res.inputs), repeat)
        ff = filtfilt_peer(trial.T, 27 * (trial.n + 1), repeat)
        rows["toolbox"] = dict(frames=trial.T, warm_ms=warm, dynamics_ms=dyn, filtfilt_ms=ff,
                               warm_over_dynamics=warm / dyn, warm_over_filtfilt=warm / ff, **first_call("toolbox", LOWER))
    else:
        print(f"toolbox row skipped: {LOWER} is absent", file=sys.stderr)
    if WALK.is_file():
        import ezc3d

        trial = gidsym.read_c3d(WALK)
        res = gidsym.process(trial, backend="c")
        warm = median_ms(lambda: gidsym.process(gidsym.read_c3d(WALK), backend="c"), repeat)

        forget = getattr(c3d, "clear_cache", lambda: None)  # a tree without the kept parse reads cold anyway

        def cold() -> None:
            forget()
            gidsym.process(gidsym.read_c3d(WALK), backend="c")

        cold_ms = median_ms(cold, max(5, repeat // 3))
        parse = median_ms(lambda: ezc3d.c3d(str(WALK)), max(5, repeat // 3))
        dyn = median_ms(lambda: gidsym.evaluate(res.chain, "c", entry=res.entry, **res.inputs), repeat)
        ff = filtfilt_peer(trial.T, 27 * (trial.n + 1), repeat)
        rows["walk"] = dict(frames=trial.T, warm_ms=warm, dynamics_ms=dyn, filtfilt_ms=ff, ezc3d_ms=parse,
                            warm_over_dynamics=warm / dyn, warm_over_filtfilt=warm / ff, **first_call("walk", WALK))
        rows["walk cold"] = dict(frames=trial.T, warm_ms=cold_ms, ezc3d_ms=parse, warm_over_ezc3d=cold_ms / parse)
    else:
        print(f"walk row skipped: {WALK} is absent", file=sys.stderr)
    return rows


def main(argv: List[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=30, help="warm runs per row (median; default 30)")
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = ap.parse_args(argv)
    rows = measure(args.repeat)
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    print(f"{'row':10s} {'T':>4s} {'warm ms':>8s} {'first ms':>9s} {'import ms':>9s}   peers (ms) and row / peer")
    for name, r in rows.items():
        first = f"{r['first_call_ms']:9.1f} {r['import_ms']:9.1f}" if "first_call_ms" in r else f"{'–':>9s} {'–':>9s}"
        peers = []
        for peer in ("dynamics", "filtfilt", "ezc3d"):
            if f"{peer}_ms" in r:
                ratio = r.get(f"warm_over_{peer}")
                peers.append(f"{peer} {r[f'{peer}_ms']:.3f}" + (f" ({ratio:.1f}×)" if ratio else ""))
        print(f"{name:10s} {int(r['frames']):4d} {r['warm_ms']:8.2f} {first}   {', '.join(peers)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
