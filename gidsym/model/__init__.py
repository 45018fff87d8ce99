"""What is being modelled: :class:`Segment`, :class:`Chain` (topology, validation, TOML chain
files with ``file:line`` errors) and the body segment parameter tables and presets."""

from .bsp import full_body, lower_limb, preset, upper_limb
from .chain import FREE, Chain, Segment

__all__ = ["FREE", "Chain", "Segment", "full_body", "lower_limb", "preset", "upper_limb"]
