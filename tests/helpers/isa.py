"""Running a script under the SSE2 baseline of the default build's runtime dispatch, a lanes
source forced to a vector width the CPU may not have, and the C that checks its prefetches.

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


def has_avx2() -> bool:
    """Whether this CPU reports AVX2 (``/proc/cpuinfo``; False where that file is absent)."""
    try:
        flags = re.findall(r"^flags\s*:(.*)$", Path("/proc/cpuinfo").read_text(), re.M)
    except OSError:
        return False
    return bool(flags) and "avx2" in flags[0].split()


def prefilter_flags(fn, lo: float, hi: float) -> "tuple[np.ndarray, np.ndarray]":
    """What ``fn`` (a ctypes ``NAME_q_candidates``: values, their number, lo, hi) returns on
    0..21 unit quaternions (groups of four, then a tail of up to 3) with, at every position in
    turn, one quaternion whose |q|^2 is just outside [lo, hi] (flagged), just inside (not), or
    has a NaN (not), and on none; and what it should return. Deterministic (a fixed seed)."""
    import ctypes

    fn.argtypes = [ctypes.c_void_p, ctypes.c_longlong, ctypes.c_double, ctypes.c_double]
    fn.restype = ctypes.c_int
    rng = np.random.default_rng(5)
    got, want = [], []
    for nq in range(0, 22):
        Q = rng.normal(size=(nq, 4))
        Q /= np.linalg.norm(Q, axis=1, keepdims=True)
        cases = [(Q, 0)]
        for j in range(nq):
            for s2, flagged in ((hi * (1 + 1e-9), 1), (lo * (1 - 1e-9), 1), (hi * (1 - 1e-9), 0), (lo * (1 + 1e-9), 0)):
                A = Q.copy()
                A[j] *= np.sqrt(s2)
                cases.append((A, flagged))
            A = Q.copy()
            A[j, j % 4] = np.nan
            cases.append((A, 0))
        for A, flagged in cases:
            A = np.ascontiguousarray(A)
            got.append(fn(A.ctypes.data, A.size, lo, hi))
            want.append(flagged)
    return np.array(got), np.array(want)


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


#: C for a harness of a lanes driver: ``PF_RANGES`` address ranges ``[pf_lo[i], pf_hi[i])`` (the
#: frames of the calling range of every array the driver may prefetch; NULL: none), every
#: ``__builtin_prefetch`` of the driver counted and checked to fall inside one of them (abort
#: otherwise), and ``uniform()``, deterministic numbers in [-1, 1). Define ``PF_RANGES`` first.
PREFETCH_CHECK_C = r"""
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
static const char* pf_lo[PF_RANGES];
static const char* pf_hi[PF_RANGES];
static long pf_count;
static unsigned long long rng_state = 7;
static double uniform(void) { /* in [-1, 1) */
  rng_state = rng_state * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(rng_state >> 11) / 4503599627370496.0 - 1.0;
}
static void pf_check(const void* p) {
  const char* c = (const char*)p;
  int i;
  ++pf_count;
  for (i = 0; i < PF_RANGES; ++i)
    if (pf_lo[i] && c >= pf_lo[i] && c < pf_hi[i]) return;
  fprintf(stderr, "prefetch outside the frames of the range: %p\n", p);
  abort();
}
#define __builtin_prefetch(p, rw, l) pf_check((const void*)(p))
"""
