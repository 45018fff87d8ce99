"""Generated C, compiled and called from Python: :mod:`~gidsym.compiled.toolchain` (the compiler
and its flags), :mod:`~gidsym.compiled.cache` (the build cache), :mod:`~gidsym.compiled.library`
(the loaded library, its calls), :mod:`~gidsym.compiled.functions` (any CasADi functions),
:mod:`~gidsym.compiled.blocked` (the blocked layout), :mod:`~gidsym.compiled.solver` (the
Solver, :func:`gidsym.compile`) and :mod:`~gidsym.compiled.derivatives` (compiled Jacobians)."""
