"""Running a script under the SSE2 baseline of the default build's runtime dispatch.

The default build picks its AVX2 variant at run time on a CPU that has it; a process started
with ``GIDSYM_LANES_ISA=baseline`` keeps the SSE2 one (the choice is made once per process, at
the first call). The dispatch tests compare the two variants' results in one test: the AVX2
ones in the test's process, the baseline ones from :func:`run_baseline`.
"""

import os
import subprocess
import sys
from pathlib import Path
from typing import Dict

import numpy as np


def run_baseline(script: str, folder: Path) -> Dict[str, np.ndarray]:
    """Run ``script`` (Python source that saves its results with ``np.savez(sys.argv[1], ...)``)
    in a new interpreter with ``GIDSYM_LANES_ISA=baseline`` (and this process's environment:
    the same gidsym cache), and return the arrays it saved (``folder / "baseline.npz"``)."""
    path = folder / "baseline.npz"
    env = dict(os.environ, GIDSYM_LANES_ISA="baseline")
    subprocess.run([sys.executable, "-c", script, str(path)], env=env, check=True)
    with np.load(path) as saved:
        return {k: saved[k] for k in saved.files}
