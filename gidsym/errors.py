"""Exceptions of gidsym: each names what was wrong and what was expected."""

from __future__ import annotations


class GidsymError(Exception):
    """Base class of every error gidsym raises on purpose."""


class ChainError(GidsymError, ValueError):
    """A chain description is invalid (names, topology, body segment parameters)."""


class InputError(GidsymError, ValueError):
    """Batch input arrays are invalid (missing, unknown, wrong shape or dtype, non-unit q)."""


class CompilerError(GidsymError, RuntimeError):
    """The C compiler is missing or failed; the message says what to install or shows its log."""


class CacheError(CompilerError):
    """The compiled-library cache cannot be used (not a folder, not writable, no home folder
    for it): the compiler may work; the message names the cache path and says how to choose
    another (``GIDSYM_CACHE_DIR``)."""


class DataError(GidsymError, ValueError):
    """A trial file or trial data cannot be used (unreadable, truncated, missing field, no
    force plates, mismatched rates...); the message names the file, field and frames."""
