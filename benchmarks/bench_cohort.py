"""Trials per minute of ``gidsym run --jobs 1`` and ``--jobs 2`` (a local Dask cluster of one and
of two worker processes) on the same folder of trials (issue 14).

The folder: ``--trials N`` copies of a trial (default the toolbox's Lower_Limb_Gait sample from
the developers' data beside the checkout, ``--trial PATH`` another), processed as ``gidsym run``
does by default (CSV, .sto, notes, both PNG plots, the leg's part of the cohort table), backend
``--backend`` (default numpy), into a new output folder for each run. Each cluster is started
and its workers warmed (gidsym's lab modules, scipy, matplotlib imported) before the clock
starts: the figure is the processing rate of a running cluster; the start-up time is printed
beside it. The speed-up is printed beside what two processes give over one on the machine at that time
(:func:`ceiling`, a CPU loop): on a machine shared with other jobs the two cores are not all
this benchmark's. ``--repeat R`` runs of each, interleaved (1, 2, 1, 2...) so that a change of the machine's
load falls on both, and the best of each is kept.

    python benchmarks/bench_cohort.py --trials 16
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
import time
from contextlib import ExitStack
from pathlib import Path
from typing import Dict, List, Tuple

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from gidsym.lab import cohort, runner

DEFAULT_TRIAL = ROOT.parent / "shared" / "data" / "dumas_sample" / "Lower_Limb_Gait"


def _warm() -> None:
    import matplotlib.backends.backend_agg  # noqa: F401
    import scipy.interpolate  # noqa: F401
    import scipy.io  # noqa: F401
    import scipy.signal  # noqa: F401

    import gidsym.lab.cohort  # noqa: F401
    import gidsym.lab.files  # noqa: F401


def _spin(n: int) -> float:
    t = time.perf_counter()
    x = 0
    for i in range(n):
        x += i
    return time.perf_counter() - t


def ceiling(n: int = 4_000_000, repeat: int = 3) -> float:
    """What 2 processes give over 1 on this machine now: the throughput ratio of a pure-Python
    loop run in 1 then in 2 processes at once (best of ``repeat``; 2.0 on two idle cores, less
    when other jobs take the cores)."""
    import multiprocessing

    with multiprocessing.get_context("spawn").Pool(2) as pool:
        one = min(pool.apply(_spin, (n,)) for _ in range(repeat))
        two = min(max(pool.map(_spin, [n, n])) for _ in range(repeat))
    return 2 * one / two


def measure(paths, backend: str, repeat: int, work: Path) -> Tuple[Dict[int, float], Dict[int, List[float]]]:
    """(start-up s, every run's s) per number of workers, 1 and 2: both clusters started first,
    then their runs interleaved (1, 2, 1, 2...) so that a change of the machine's load falls on both."""
    import dask
    from dask.distributed import Client, LocalCluster

    startup: Dict[int, float] = {}
    runs: Dict[int, List[float]] = {1: [], 2: []}
    with ExitStack() as stack:
        clients = {}
        for jobs in (1, 2):
            t0 = time.perf_counter()
            stack.enter_context(dask.config.set(cohort.LOCAL_SCHEDULER))  # as gidsym run --jobs
            cluster = stack.enter_context(LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True,
                                                       host="127.0.0.1", dashboard_address="127.0.0.1:0", silence_logs=40))
            clients[jobs] = stack.enter_context(Client(cluster))
            clients[jobs].run(_warm)
            startup[jobs] = time.perf_counter() - t0
        for k in range(repeat):
            for jobs in (1, 2):
                out = work / f"out-{jobs}-{k}"
                t1 = time.perf_counter()
                done = cohort.run(paths, runner.RunOptions(out=str(out), backend=backend), client=clients[jobs])
                runs[jobs].append(time.perf_counter() - t1)
                bad = [r for r in done.reports if r.error]
                if bad:
                    raise SystemExit(f"{bad[0].path}: {bad[0].error}")
                print(f"    run {k + 1}, {jobs} worker(s): {runs[jobs][-1]:.2f} s", flush=True)
    return startup, runs


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--trials", type=int, default=16)
    ap.add_argument("--trial", type=Path, default=DEFAULT_TRIAL, help="the trial copied (a .c3d file or a toolbox folder)")
    ap.add_argument("--backend", default="numpy", choices=("numpy", "casadi", "c"))
    ap.add_argument("--repeat", type=int, default=2)
    a = ap.parse_args(argv)
    if not a.trial.exists():
        raise SystemExit(f"no trial {a.trial}: give --trial PATH")
    with tempfile.TemporaryDirectory(prefix="gidsym-bench-cohort-") as tmp:
        work = Path(tmp)
        folder = work / "trials"
        folder.mkdir()
        for i in range(a.trials):
            dst = folder / (f"t{i:03d}{a.trial.suffix}" if a.trial.is_file() else f"t{i:03d}")
            (shutil.copy if a.trial.is_file() else shutil.copytree)(a.trial, dst)
        paths = runner.find_trials(folder)
        print(f"{len(paths)} trials ({a.trial.name}), backend {a.backend}, plots on, best of {a.repeat}")
        startup, runs = measure(paths, a.backend, a.repeat, work)
        best = {j: min(t) for j, t in runs.items()}
        rates = {j: 60.0 * len(paths) / best[j] for j in best}
        for j in (1, 2):
            print(f"  --jobs {j}: {best[j]:7.2f} s, {rates[j]:7.1f} trials/min  (cluster start-up and warm-up "
                  f"{startup[j]:.1f} s, not counted)")
        print("  speed-up of each interleaved pair: " + ", ".join(f"{x / y:.2f}x" for x, y in zip(runs[1], runs[2])))
        print(f"  speed-up with 2 workers (best of each): {rates[2] / rates[1]:.2f}x; the machine's ceiling now (a CPU loop in 2 "
              f"processes vs 1): {ceiling():.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
