"""gidsym: the generic inverse dynamic method of Dumas et al. (2004), compiled.

Describe a segment chain or tree (:class:`Segment`, :class:`Chain`, presets), build its symbolic
model (:func:`build`) and export it as CasADi functions, or evaluate it over frames
(:func:`evaluate`) with the numpy reference, CasADi or compiled C.
"""

from .api import build, evaluate
from .compiled.solver import Solver, compile
from .backends.casadi_model import CASADI_VERSION, SymbolicModel, count_operations, load_function, save_function
from .derivatives.jacobians import jacobian, jacobian_function
from .derivatives.regressor import bsp_to_pi, pi_to_bsp, regressor, regressor_function
from .derivatives.reduced import jvp, value_and_gradient, vjp
from .model.bsp import full_body, lower_limb, preset, upper_limb
from .derivatives.uncertainty import propagate
from .errors import ChainError, CompilerError, DataError, GidsymError, InputError
from .model.chain import FREE, Chain, Segment
from .lab import Load, Result, Trial, read_c3d, read_dumas_mat
from .lab import process
from .lab.plots import plot_band, plot_bands
from . import datasets as datasets  # the shipped trials: gidsym.datasets.walk() (re-exported)
from .lab.cohort import read_cohort, run_cohort

__version__ = "0.1.0"

__all__ = [
    "CASADI_VERSION", "FREE", "Chain", "ChainError", "CompilerError", "GidsymError", "InputError",
    "Segment", "Solver", "SymbolicModel", "build", "compile", "count_operations", "evaluate", "full_body", "load_function",
    "lower_limb", "preset", "save_function", "upper_limb",
    "bsp_to_pi", "jacobian", "jacobian_function", "pi_to_bsp", "regressor", "regressor_function",
    "plot_band", "plot_bands", "propagate",
    "jvp", "value_and_gradient", "vjp",
    "DataError", "Load", "Result", "Trial", "process", "read_c3d", "read_dumas_mat",
    "read_cohort", "run_cohort",
]
