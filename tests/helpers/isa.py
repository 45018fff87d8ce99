"""Running a script under the SSE2 baseline of the default build's runtime dispatch, and a
lanes source forced to a vector width the CPU may not have.

The default build picks its AVX2 variant at run time on a CPU that has it; a process started
with ``GIDSYM_LANES_ISA=baseline`` keeps the SSE2 one (the choice is made once per process, at
the first call). The dispatch tests compare the two variants' results in one test: the AVX2
ones in the test's process, the baseline ones from :func:`run_baseline`.
"""

import os
import re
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


def forced_width(src: str, W: int) -> str:
    """A lanes source (``NAME_lanes.c`` of the model or of a function library) compiled for
    ``W`` frames per vector on any target (GNU C vectors, no intrinsics; the streaming stores
    as plain stores, which AddressSanitizer checks)."""
    src, k = re.subn(r"#if defined\(__GNUC__\) && defined\(__AVX512F__\)\n#define GIDSYM_LANES 8\n.*?#endif\n",
                     f"#define GIDSYM_LANES {W}\n", src, count=1, flags=re.S)
    assert k == 1
    for w in (8, 4, 2):
        old = f"defined(__x86_64__) && GIDSYM_LANES == {w}\n#include"
        assert src.count(old) == 1, old
        src = src.replace(old, "0\n#include")
    return src
