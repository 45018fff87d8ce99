"""From lab data to joint moments: trials (C3D, Dumas toolbox .mat), segment frames,
quaternions and derivatives, force plates, and :func:`process`."""

from .c3d import read_c3d
from .notes import Note
from .toolbox import read_dumas_mat
from .process import Result, process
from .trial import Load, Trial

__all__ = ["Load", "Note", "Result", "Trial", "process", "read_c3d", "read_dumas_mat"]
