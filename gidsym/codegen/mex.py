"""MATLAB / GNU Octave gateways of a standalone folder (placeholder, filled below)."""
from __future__ import annotations

from typing import Dict, Sequence

from ..model.chain import Chain


def mex_sources(chain: Chain, entry: str, form: str, name: str, origin: str, derivatives: Sequence[object],
                layout: str) -> Dict[str, str]:
    return {}
