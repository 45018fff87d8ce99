"""SIMD over frames in the standalone folder (``gidsym generate --simd``): ``NAME_simd.h`` and
``NAME_simd.c``.

``NAME_simd.c`` holds, behind the macro ``GIDSYM_SIMD``, the lanes kernels of the compiled
library (:func:`gidsym.codegen.simd.lanes_source` with the plain call's whole-chain driver of
:func:`gidsym.codegen.function_lanes.whole_chain_walk`, unchanged: GNU C vector extensions,
bitwise equal to the whole-chain functions); without the macro (the default, plain C99) the same four
functions call the scalar drivers, so a program links and gives the same numbers either way.
Built with ``make CFLAGS="... -DGIDSYM_SIMD"`` (and ``-march=...`` for wider vectors). Text only.
"""

from __future__ import annotations

from typing import Dict, Optional

from ..model.chain import Chain
from .casadi_c import CASADI_INT, CASADI_REAL
from .function_lanes import whole_chain_walk
from .library import CFunction
from .simd import lanes_source
from .templates import render


def simd_sources(chain: Chain, entry: str, form: str, name: str, origin: str,
                 model: Optional[CFunction] = None) -> Dict[str, str]:
    """``{NAME_simd.h, NAME_simd.c}`` (module docstring). ``model``: the folder's model function
    ``NAME`` (:func:`gidsym.codegen.library.model_functions`; built again when None), whose
    whole-chain kernel the plain driver prints."""
    ctx = dict(origin=origin, name=name, casadi_real=CASADI_REAL, casadi_int=CASADI_INT)
    return {
        f"{name}_simd.h": render("simd.h.j2", guard=f"GIDSYM_{name.upper()}_SIMD_H", **ctx),
        f"{name}_simd.c": render("simd.c.j2", lanes=lanes_source(chain, entry, form, name, origin,
                                                                whole=whole_chain_walk(chain, entry, form, name, model)).rstrip(),
                                 **ctx),
    }
