"""Peak memory of the casadi backend over many frames, chunked and not (issue 11 item 4).

    python benchmarks/casadi_memory.py                  # 1e6 frames of the lower limb, chunks 16384 then unchunked

Each measurement runs in a fresh process (the peak resident set size, ``ru_maxrss``, only grows):
the peak before and after ``gidsym.evaluate(chain, "casadi", **arrays)``, less the outputs' size,
is the extra memory of the evaluation.
"""

from __future__ import annotations

import argparse
import resource
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def measure(chunk: int, N: int) -> str:
    """One fresh-process measurement (its printed line)."""
    sys.path.insert(0, str(ROOT))
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import gidsym
    from common import chain_for, tiled
    from gidsym.backends import casadi_batch
    from gidsym.reference.cases import batch_inputs, smooth_motion

    casadi_batch.CHUNK_FRAMES = chunk
    chain = chain_for(3)
    arrays = tiled(batch_inputs(smooth_motion(chain, 2000, np.random.default_rng(1))), N)
    gidsym.evaluate(chain, "casadi", **{k: v if k == "gravity" else v[:10] for k, v in arrays.items()})  # build first
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    out = gidsym.evaluate(chain, "casadi", **arrays)
    after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    outs = sum(v.nbytes for v in out.values()) / 2**20
    ins = sum(np.asarray(v).nbytes for v in arrays.values()) / 2**20
    return (f"chunks of {chunk} frames: inputs {ins:.0f} MB, outputs {outs:.0f} MB, peak RSS {before:.0f} -> "
            f"{after:.0f} MB: {after - before - outs:.0f} MB beyond the outputs")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--frames", type=float, default=1e6)
    ap.add_argument("--chunks", type=int, nargs="+", default=[16384, 10**12])
    ap.add_argument("--one", type=int, help=argparse.SUPPRESS)  # the child process: one measurement
    args = ap.parse_args()
    if args.one is not None:
        print(measure(args.one, int(args.frames)))
        return 0
    for c in args.chunks:
        res = subprocess.run([sys.executable, __file__, "--frames", str(args.frames), "--one", str(c)],
                             capture_output=True, text=True, check=True)
        print(res.stdout.strip())
    return 0


if __name__ == "__main__":
    sys.exit(main())
