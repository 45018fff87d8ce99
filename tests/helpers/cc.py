"""Whether this machine has the C compiler the compiled backend needs, as a pytest mark."""

import pytest

from gidsym import CompilerError
from gidsym.compiled.toolchain import find_compiler

try:
    find_compiler()
    HAVE_CC = True
except CompilerError:  # pragma: no cover - CI has gcc
    HAVE_CC = False

#: skip a test (or a module: ``pytestmark = [NEEDS_CC, ...]``) on a machine without gcc or $CC
NEEDS_CC = pytest.mark.skipif(not HAVE_CC, reason="no C compiler (gcc or $CC) on this machine")
