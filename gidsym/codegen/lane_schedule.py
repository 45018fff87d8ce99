"""The order and the cuts of a kernel over lanes (:func:`gidsym.codegen.simd.lane_code` with
``schedule``): its algorithm re-ordered output group by output group, and cut into functions.

CasADi orders a function's algorithm for all its outputs at once: a whole-chain function's F
of every segment, then every M, keeps 120-250 values alive across the middle of the full body's
kernel. Given groups of outputs (for the plain call a segment's F and M, distal segments first,
the recursion's order), :func:`depth_first` emits each group's outputs after the values they
need that are not yet computed, depth first, operands in CasADi's order. Between two groups
then stays alive little more than what the parent needs (a wrench: six values). :func:`cuts`
closes a chunk at the first group boundary after at least ``chunk_operations`` operations;
the printer makes each chunk a function of its own, the values used across a cut
(:func:`live_across`) stored at the end of the chunk that computes them and loaded at the
start of those that use them.

Why (benchmarks/RESULTS.md, 2026-12-24 08:40-09:30; ``benchmarks/bench_kernels.py``): in L1,
the lower limb's kernel (about 1000 instructions) called five times ran 0.122 ns an operation,
the full body's whole-chain kernel (5063 instructions, as many operations) 0.175, with the same
mix of instructions; in chunks of three segments it runs 0.164, and the full body's plain call
ran 10 % faster in cache, 4 % at 1e6 frames. (What remains is the code size per vector: five
distinct chunks in turn are slower than each alone; RESULTS.md.) The operations and their operands are those of
CasADi's algorithm, only their order changes: the results are bitwise the same.

Pure bookkeeping on node indices: nothing here knows C or CasADi.
"""

from __future__ import annotations

from typing import List, Sequence, Set, Tuple

#: one statement: ``("node", node index)`` (a value computed) or ``("out", output position)``
Item = Tuple[str, int]


def depth_first(deps: Sequence[Sequence[int]], done: Sequence[bool], groups: Sequence[Sequence[int]],
                out_node: Sequence[int]) -> Tuple[List[Item], List[int]]:
    """The statements in order, and after each group the index in that list where it ends.

    ``deps[x]``: the operands of node ``x`` (node indices); ``done[x]``: node ``x`` needs no
    statement (an input read at each use); ``groups``: output positions, each once;
    ``out_node[o]``: the node output position ``o`` holds. Raises ``ValueError`` when the groups
    do not hold every output position exactly once."""
    flat = [o for g in groups for o in g]
    if sorted(flat) != list(range(len(out_node))):
        raise ValueError(f"the schedule's groups hold {len(flat)} output positions ({len(set(flat))} distinct), "
                         f"expected each of the {len(out_node)} once")
    emitted = list(done)
    seq: List[Item] = []
    ends: List[int] = []
    for g in groups:
        for o in g:
            stack = [(out_node[o], False)]
            while stack:
                x, ready = stack.pop()
                if emitted[x]:
                    continue
                if ready:
                    emitted[x] = True
                    seq.append(("node", x))
                    continue
                stack.append((x, True))
                stack.extend((d, False) for d in reversed(deps[x]) if not emitted[d])
            seq.append(("out", o))
        ends.append(len(seq))
    return seq, ends


def cuts(seq: Sequence[Item], ends: Sequence[int], ops: Sequence[int], chunk_operations: int) -> List[Tuple[int, int]]:
    """``[(start, end)]`` of each chunk in ``seq``: a chunk closes at the first group end after
    at least ``chunk_operations`` operations (``ops[x]`` of node ``x``); 0: one chunk."""
    bounds = [0]
    acc = 0
    start = 0
    for e in ends:
        acc += sum(ops[x] for kind, x in seq[start:e] if kind == "node")
        start = e
        if chunk_operations and acc >= chunk_operations and e < len(seq):
            bounds.append(e)
            acc = 0
    bounds.append(len(seq))
    return list(zip(bounds[:-1], bounds[1:]))


def live_across(seq: Sequence[Item], chunks: Sequence[Tuple[int, int]], deps: Sequence[Sequence[int]],
                done: Sequence[bool], out_node: Sequence[int]) -> Tuple[List[List[int]], List[List[int]]]:
    """Per chunk, the nodes it loads (computed by an earlier chunk, used in it) and those it
    stores (computed in it, used by a later one), each sorted."""
    chunk_of = {}
    for c, (s0, s1) in enumerate(chunks):
        for kind, x in seq[s0:s1]:
            if kind == "node":
                chunk_of[x] = c
    loads: List[Set[int]] = [set() for _ in chunks]
    stores: List[Set[int]] = [set() for _ in chunks]
    for c, (s0, s1) in enumerate(chunks):
        for kind, x in seq[s0:s1]:
            for d in (deps[x] if kind == "node" else (out_node[x],)):
                if not done[d] and chunk_of[d] != c:
                    loads[c].add(d)
                    stores[chunk_of[d]].add(d)
    return [sorted(s) for s in loads], [sorted(s) for s in stores]
