"""The shape of a chain or tree as the recursion needs it: who is whose parent, in which order
the segments are solved, which external loads act on which segment.

A :class:`Topology` holds indices and load names only, no body segment parameters and no
validation messages: :class:`gidsym.Chain` validates the user's description (names, cycles,
exactly one root, unique load names, with ``file:line`` errors) and then builds its topology
with :meth:`Topology.from_parents`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Sequence, Tuple


@dataclass(frozen=True)
class Topology:
    """The segments ``0 .. n−1`` of a chain or tree and their loads.

    ``parent[i]``: index of the proximal neighbour of segment ``i`` (−1 for the root);
    ``children[i]``: indices of its distal neighbours, increasing; ``order``: every segment
    once, each child before its parent (the order of the recursion, distal to proximal);
    ``segment_loads[i]``: names of the external loads acting on segment ``i``.
    """

    parent: Tuple[int, ...]
    children: Tuple[Tuple[int, ...], ...]
    order: Tuple[int, ...]
    segment_loads: Tuple[Tuple[str, ...], ...]

    @classmethod
    def from_parents(cls, parent: Sequence[int], segment_loads: Sequence[Sequence[str]]) -> "Topology":
        """The topology of a validated tree: ``parent`` (n,) with exactly one −1 and no cycle.

        ``order`` is a depth-first post-order from the root, children in increasing index:
        the order of the operations of every model built from it.
        """
        n = len(parent)
        kids: List[List[int]] = [[] for _ in range(n)]
        for j, p in enumerate(parent):
            if p >= 0:
                kids[p].append(j)  # j increasing: each list is sorted
        children = tuple(tuple(k) for k in kids)
        # iterative post-order (a chain of thousands of segments exceeds Python's recursion limit)
        order: List[int] = []
        stack: List[Tuple[int, int]] = [(list(parent).index(-1), 0)]
        while stack:
            i, k = stack[-1]
            if k < len(children[i]):
                stack[-1] = (i, k + 1)
                stack.append((children[i][k], 0))
            else:
                stack.pop()
                order.append(i)
        return cls(tuple(parent), children, tuple(order), tuple(tuple(lds) for lds in segment_loads))

    @property
    def n(self) -> int:
        """Number of segments."""
        return len(self.parent)

    @property
    def root(self) -> int:
        """Index of the segment without parent."""
        return self.parent.index(-1)

    @property
    def loads(self) -> Dict[str, int]:
        """Load name → index of the segment it acts on, in segment then declaration order."""
        return {ld: i for i, lds in enumerate(self.segment_loads) for ld in lds}
