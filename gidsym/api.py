"""The public entry points: :func:`build` and :func:`evaluate`."""

from __future__ import annotations

from typing import Any, Dict

import numpy as np

from .backends.casadi_model import SymbolicModel
from .backends.batch import check_threads, prepare
from .core.dynamics import FORMS
from .model.chain import Chain

BACKENDS = ("numpy", "casadi", "c")


def build(chain: Chain, form: str = "lean", entry: str = "quaternion") -> SymbolicModel:
    """The symbolic model of ``chain``; ``.function()`` gives the named ``casadi.Function``."""
    return SymbolicModel(chain, form=form, entry=entry)


def evaluate(
    chain: Chain,
    backend: str = "numpy",
    *,
    entry: str = "quaternion",
    form: str = "lean",
    scs: bool = False,
    threads: int = 1,
    **arrays: object,
) -> Dict[str, np.ndarray]:
    """Proximal wrenches of every segment over T frames (the batch interface).

    ``arrays``: ``p``, ``pddot`` (T, n, 3); ``q``, ``qdot``, ``qddot`` (T, n, 4); per load ``L``
    ``cop_L``, ``grf_L``, ``grm_L`` (T, 3) (``cop``, ``grf``, ``grm`` for ``ground``), measured
    as the action ON the segment; ``gravity`` (3,); optional ``mass`` (n,), ``com`` (n, 3),
    ``inertia`` (n, 3, 3). Returns ``F``, ``M`` (T, n, 3): the wrench ON each segment AT its
    proximal point BY its proximal neighbour, ICS (``F_scs``, ``M_scs`` too when ``scs``).
    ``backend``: ``"numpy"`` (the reference), ``"casadi"`` (the virtual machine) or ``"c"``
    (the compiled solver). ``threads``: the C backend's threads over frames, an integer >= 1,
    checked on every backend (:func:`gidsym.backends.batch.check_threads`: an
    :class:`~gidsym.errors.InputError` otherwise); the numpy and CasADi backends run on one.
    NaN inputs give NaN in their frames only.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend {backend!r}: expected one of {BACKENDS}")
    if form not in FORMS:
        raise ValueError(f"form {form!r}: expected one of {FORMS}")
    check_threads(threads)
    if backend == "c":
        from .compiled.solver import compile as compile_solver

        named: Dict[str, Any] = dict(arrays)  # validated by the solver, whatever their type
        return compile_solver(chain, entry=entry, form=form)(scs=scs, threads=threads, **named)
    batch = prepare(chain, arrays, entry=entry)
    if backend == "numpy":
        from .backends import numpy_ref

        return numpy_ref.evaluate(batch, form=form, scs=scs)
    from .backends import casadi_batch

    return casadi_batch.evaluate(batch, form=form, scs=scs)
