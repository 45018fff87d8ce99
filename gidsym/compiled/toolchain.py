"""The C toolchain: finding the compiler, its flags, the CPU it builds for, running it.

* :func:`find_compiler` → :class:`Compiler`: ``cc``, else ``$CC``, else ``gcc`` (it may carry
  arguments, ``"ccache gcc"``), with its ``--version`` text (asked again when the executable
  changes);
* :class:`BuildOptions`: ``-O`` level and ``-march``, the compile and link flags they give;
* :func:`cpu_identity`: what ``-march=native`` depends on (CPU model and feature flags);
* :func:`run_compiler`: one compiler command; a failure raises
  :class:`~gidsym.errors.CompilerError` with the compiler's own message and :data:`INSTALL_HINT`
  (what to install).

Nothing here knows about the cache (:mod:`gidsym.compiled.cache`) or generated code.
"""

from __future__ import annotations

import os
import platform
import shlex
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, Optional, Tuple

from ..errors import CompilerError

DEFAULT_OPT_LEVEL = 3

INSTALL_HINT = (
    "gidsym compiles generated C with gcc: install it (Debian/Ubuntu: sudo apt-get install gcc; "
    "Fedora/RHEL: sudo dnf install gcc; Alpine: apk add build-base; macOS: xcode-select --install) "
    "or point the CC environment variable at a C99 compiler"
)


@dataclass(frozen=True)
class Compiler:
    """A C compiler: its executable, its ``--version`` text, the arguments given with it."""

    path: str
    version: str
    args: Tuple[str, ...] = ()  # arguments given with it (CC="gcc -m64")

    @property
    def command(self) -> List[str]:
        """The compiler's command line before the build's own arguments."""
        return [self.path, *self.args]


_COMPILERS: Dict[Tuple[str, Tuple[str, ...], float], Compiler] = {}


def find_compiler(cc: Optional[str] = None) -> Compiler:
    """The C compiler ``cc`` (default ``$CC``, else ``gcc``) and its version text; raises
    :class:`CompilerError` with installation advice when it cannot be run. Like ``make``,
    ``cc``/``$CC`` may carry arguments (``"ccache gcc"``, ``"gcc -m64"``: split as a shell would)."""
    name = cc or os.environ.get("CC") or "gcc"
    try:
        words = shlex.split(name)
    except ValueError as e:
        raise CompilerError(f"C compiler {name!r}: cannot split it into words ({e}). {INSTALL_HINT}") from None
    if not words:
        raise CompilerError(f"C compiler {name!r}: empty. {INSTALL_HINT}")
    path = shutil.which(words[0])
    if path is None:
        raise CompilerError(f"C compiler {words[0]!r} not found (CC={os.environ.get('CC', '<unset>')}). {INSTALL_HINT}")
    args = tuple(words[1:])
    try:
        mtime = os.stat(path).st_mtime
    except OSError:
        mtime = 0.0
    key = (path, args, mtime)
    if key not in _COMPILERS:
        try:
            res = subprocess.run([path, *args, "--version"], capture_output=True, text=True, timeout=60)
        except OSError as e:
            raise CompilerError(f"C compiler {path!r} cannot be run ({e}). {INSTALL_HINT}") from None
        if res.returncode != 0:
            raise CompilerError(
                f"C compiler {' '.join([path, *args])!r} failed on --version (exit {res.returncode}): "
                f"{(res.stderr or res.stdout).strip()[-2000:]}. {INSTALL_HINT}"
            )
        _COMPILERS[key] = Compiler(path, res.stdout.strip(), args)
    return _COMPILERS[key]


def cpu_identity() -> str:
    """What ``-march=native`` depends on: the CPU model and its feature flags."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        import platform

        return platform.machine() + " " + platform.processor()
    keep: List[str] = []
    for line in text.splitlines():
        k = line.split(":", 1)[0].strip()
        if k in ("model name", "flags", "Features", "CPU part") and line not in keep:
            keep.append(line)
    return "\n".join(keep)


@dataclass(frozen=True)
class BuildOptions:
    """gcc options: ``opt_level`` 0-3 (``-O``), ``march`` (``-march=``, e.g. ``"native"``)."""

    opt_level: int = DEFAULT_OPT_LEVEL
    march: Optional[str] = None

    def __post_init__(self) -> None:
        if self.opt_level not in (0, 1, 2, 3):
            raise ValueError(f"opt_level {self.opt_level!r}: expected 0, 1, 2 or 3")
        if self.march is not None and not (isinstance(self.march, str)
                                           and self.march.replace("-", "").replace("_", "").isalnum()):
            raise ValueError(f"march {self.march!r}: expected a gcc -march value such as 'native'")

    def cflags(self) -> List[str]:
        """Flags of every ``gcc -c``."""
        # -std=c99 also keeps gcc from contracting a*b+c into FMAs (ISO mode): the compiled
        # code rounds like CasADi's virtual machine. -fno-math-errno only lets sqrt inline.
        flags = ["-std=c99", f"-O{self.opt_level}", "-fPIC", "-pthread", "-fno-math-errno"]
        if self.march:
            # -fno-tree-slp-vectorize: with -march, gcc 12's SLP vectoriser pairs operations of
            # the scalar whole-chain code into fmaddsub-like instructions that round differently
            # (1 ulp in F_scs); without it every build and every path rounds alike (bitwise).
            flags += [f"-march={self.march}", "-fno-tree-slp-vectorize"]
            if platform.machine().lower() in ("x86_64", "amd64"):
                # -mtune=generic: -march picks the instruction set (the vector width); the
                # tuning stays the default build's (its AVX2 variant is tuned generic): gcc
                # 12's znver3 tuning of -march=native made the plain call 5-7 % slower on this
                # machine (lower limb at 1e6 frames 1.25x -> 1.17x the floor,
                # benchmarks/RESULTS.md). x86-64 only: not every target's gcc knows "generic".
                flags.append("-mtune=generic")
        return flags

    def ldflags(self) -> List[str]:
        """Flags of the link into a shared library."""
        # -Bsymbolic: calls inside the library bind to its own functions, even if another
        # loaded library exports the same names (two chains both named "leg").
        return ["-shared", "-pthread", "-Wl,-Bsymbolic"]


#: The default options (``-O3``, no ``-march``).
DEFAULT_OPTIONS = BuildOptions()


def run_compiler(cmd: List[str], cwd: Path, what: str) -> None:
    """Run one compiler command in ``cwd``; :class:`CompilerError` with its output (the first
    and last 3000 characters) when it fails, ``what`` naming what was being built."""
    try:
        res = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    except OSError as e:
        raise CompilerError(f"C compiler {cmd[0]!r} cannot be run ({e}). {INSTALL_HINT}") from None
    if res.returncode != 0:
        log = (res.stderr + res.stdout).strip()
        if len(log) > 6000:
            log = log[:3000] + "\n[...]\n" + log[-3000:]
        raise CompilerError(
            f"compiling {what} failed (exit {res.returncode}):\n  {' '.join(cmd)}\n(in {cwd})\n"
            f"compiler output:\n{log}\nIf the compiler itself is broken: {INSTALL_HINT}"
        )
