"""Any per-frame CasADi functions compiled into one batch library (the generic entry point).

.. code-block:: python

    lib = compile_functions([f, g], {"f": {"x"}, "g": {"x", "v"}}, name="mylib")
    out = lib.call("f", T, {"x": X, "p": P}, threads=2)      # {"y": (T, nnz_y) array, ...}

``compile_functions(functions, per_frame_inputs, name, opt_level=None, march=None,
cache_dir=None, cc=None) -> CompiledLibrary``

* ``functions``: ``casadi.Function`` objects evaluating ONE frame (SX functions are the ones
  tested; MX ones work if CasADi can generate them without external calls). Names must be C
  identifiers, distinct; their inputs and outputs are named (``f.name_in()``).
* ``per_frame_inputs[fname]``: the names of the inputs of ``fname`` given once per frame; every
  other input is a constant of the whole batch (a function missing from the mapping has only
  constant inputs).
* ``name``: the library name (a C identifier; prefixes its symbols and files).
* ``opt_level`` (default 3) and ``march`` (e.g. ``"native"``; default none) pick the gcc flags
  (:class:`~gidsym.compiled.toolchain.BuildOptions`); ``cc`` the compiler (default ``$CC`` or
  ``gcc``; it may carry arguments, ``"ccache gcc"``); ``cache_dir`` the cache
  (:mod:`gidsym.compiled.cache`).

The calls are those of :class:`~gidsym.compiled.library.CompiledLibrary`. Sources come from
:mod:`gidsym.codegen.library` (one ``NAME_<function>.c`` per function, so that they compile in
parallel); :func:`build_functions` is the same path for :class:`~gidsym.codegen.library.CFunction`
descriptions already made (the compiled derivatives use it).
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Optional, Sequence, Set, Union

import casadi as ca

from ..codegen.casadi_c import source_hash
from ..codegen.function_lanes import function_lanes_sources
from ..codegen.library import CFunction, c_function, library_sources, library_units
from ..codegen.names import check_identifier
from .cache import build_library
from .library import CompiledLibrary, functions_manifest, load_or_rebuild
from .toolchain import DEFAULT_OPT_LEVEL, DEFAULT_OPTIONS, BuildOptions


def build_functions(
    functions: Sequence[CFunction],
    name: str,
    origin: str,
    options: BuildOptions = DEFAULT_OPTIONS,
    cache_dir: Union[str, Path, None] = None,
    cc: Optional[str] = None,
    chain: Optional[Mapping[str, object]] = None,
    title: str = "",
    description: Sequence[str] = (),
    simd: bool = False,
    schedules: Optional[Mapping[str, Sequence[Sequence[int]]]] = None,
) -> CompiledLibrary:
    """Emit ``functions`` as library ``name`` (``origin``, ``chain``, ``title``,
    ``description``: see :func:`gidsym.codegen.library.library_sources`), build it in the
    cache and load it (a cached library that does not load is rebuilt once). ``simd``: also
    ``NAME_lanes.c`` (:mod:`gidsym.codegen.function_lanes`: each function over vectors of
    frames where it can be printed so, bitwise the scalar drivers), which the threaded runner
    then calls. ``schedules``: per function, the output groups its lanes kernel is printed in
    (:func:`gidsym.codegen.function_lanes.lane_kernels`)."""
    files = library_sources(functions, name, origin, chain=chain, title=title, description=description, split=True)
    if simd:  # the default build (no -march) dispatches at run time to AVX2 lanes where the CPU has them
        files.update(function_lanes_sources(functions, name, origin, chain=chain, dispatch=options.march is None,
                                            schedules=schedules))
    files, units = library_units(functions, name, origin, files, lanes=simd, model=False)
    manifest = functions_manifest(functions, lanes=simd)
    return load_or_rebuild(lambda force: build_library(files, name, units, manifest, options, cache_dir, cc, force=force))


def compile_functions(
    functions: Sequence[ca.Function],
    per_frame_inputs: Mapping[str, Set[str]],
    name: str,
    opt_level: Optional[int] = None,
    march: Optional[str] = None,
    cache_dir: Union[str, Path, None] = None,
    cc: Optional[str] = None,
) -> CompiledLibrary:
    """Compile per-frame CasADi functions into one batch library (see the module docstring)."""
    functions = list(functions)
    fnames = [str(f.name()) for f in functions]
    extra = sorted(set(per_frame_inputs) - set(fnames))
    if extra:
        raise ValueError(f"per_frame_inputs names unknown function(s) {extra} (functions: {fnames})")
    described = [c_function(f, per_frame_inputs.get(f.name(), set())) for f in functions]
    check_identifier("library name", name)
    origin = f"CasADi functions {', '.join(fnames)} (code sha256 {source_hash(functions)})"
    options = BuildOptions(DEFAULT_OPT_LEVEL if opt_level is None else opt_level, march)
    return build_functions(described, name, origin, options, cache_dir, cc)
