"""The Jinja2 templates of the emitted C, headers and build files, and their environment.

The templates live inside the package (``gidsym/codegen/templates/``), so a wheel and a source
checkout find them the same way. Rendering is strict (``StrictUndefined``): a template that names
a value the emitter did not pass fails loudly.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Any

import jinja2

#: The folder of the ``*.j2`` templates, inside the package.
TEMPLATES_DIR = Path(__file__).resolve().parent / "templates"

#: How the banners name a template: its path inside the source tree.
TEMPLATES_PREFIX = "gidsym/codegen/templates"


def templates_dir() -> Path:
    """The folder holding the ``*.j2`` templates; an error if the installation lost them."""
    if not (TEMPLATES_DIR / "header.h.j2").is_file():
        raise FileNotFoundError(
            f"gidsym templates not found in {TEMPLATES_DIR}: the installation is incomplete (reinstall gidsym)"
        )
    return TEMPLATES_DIR


@lru_cache(maxsize=1)
def environment() -> jinja2.Environment:
    """The templates' environment; its global ``quat_tol`` is gidsym's quaternion norm tolerance
    (:data:`gidsym.backends.batch.QUAT_NORM_TOL`, as C text), the one the emitted checks use."""
    from ..backends.batch import QUAT_NORM_TOL

    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(templates_dir())),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        autoescape=False,
    )
    env.globals["quat_tol"] = repr(QUAT_NORM_TOL)
    return env


def render(template: str, **context: Any) -> str:
    """Render ``template`` of the templates folder; its path is passed along for the banner."""
    return environment().get_template(template).render(template_name=f"{TEMPLATES_PREFIX}/{template}", **context)
