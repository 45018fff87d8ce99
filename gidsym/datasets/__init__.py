"""Gait trials shipped inside the package, readable offline.

- :func:`walk`: a processed gait trial (Kinetics Toolkit sample ``walk.c3d``, Apache-2.0), cut
  to what gidsym reads (``data/LICENSE-walk_crop.txt`` says what was cut): markers and
  Plug-in Gait axis points at 100 Hz, 4 force plates at 2000 Hz, body mass 73.4 kg, events, and
  the lab's own joint moments and powers, the reference :mod:`gidsym.datasets.reference`
  compares with. :func:`walk_path` is the file itself.

Why this one: of the permissively licensed trials at hand it is the one that carries reference
moments (the lab's Plug-in Gait moments; R. Dumas's toolbox sample carries only the plate's
wrench), and cut to 0.66 MB it reads exactly as the full file does.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import DataError

if TYPE_CHECKING:
    from ..lab.trial import Trial

#: The shipped files, in ``gidsym/datasets/data/``: each data file and its licence notice.
FILES = {"walk": ("walk_crop.c3d", "LICENSE-walk_crop.txt")}


def _path(name: str) -> Path:
    res = resources.files(__name__).joinpath("data", name)
    path = Path(str(res))
    if not path.is_file():  # an install from a zip: the package data are not plain files
        raise DataError(f"gidsym.datasets: {name} is not a file on disk ({res}); install gidsym unzipped")
    return path


def walk_path() -> Path:
    """Path of the shipped walking trial (a C3D file), for :func:`gidsym.read_c3d` or ``gidsym run``."""
    return _path(FILES["walk"][0])


def walk(side: str = "right") -> Trial:
    """The shipped walking trial read by :func:`gidsym.read_c3d` for ``side`` (its first plated
    cycle: right 1.66–2.74 s, left 2.22–3.33 s, strike to strike)."""
    from ..lab.c3d import read_c3d

    return read_c3d(walk_path(), side=side)


def licence(name: str = "walk") -> str:
    """The licence notice shipped beside data set ``name``."""
    if name not in FILES:
        raise DataError(f"gidsym.datasets: no data set {name!r} (have: {', '.join(sorted(FILES))})")
    return _path(FILES[name][1]).read_text(encoding="utf-8")


__all__ = ["FILES", "licence", "walk", "walk_path"]
