"""Compiled C from Python: the toolchain, the build cache, the loaded library, the Solver and
the compiled derivatives."""
