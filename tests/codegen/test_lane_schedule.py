"""The order and the cuts of a scheduled kernel (gidsym.codegen.lane_schedule), and what the
plain call's whole-chain kernel gets from them (gidsym.codegen.function_lanes.recursion_schedule).

The results of the scheduled kernels are checked bitwise against the scalar code by the SIMD
tests (tests/codegen/test_simd.py: every plain call of the full body, the 7-segment tree at the
operation limit); here: the bookkeeping on a hand-made graph, and the full body's kernel
structure (the cuts keep few values alive, which is what the schedule is for)."""

from __future__ import annotations

import re

import pytest

import gidsym
from gidsym.codegen import lane_schedule as ls
from gidsym.codegen.function_lanes import CHUNK_OPERATIONS, lane_kernels, recursion_schedule, row_schedule, whole_chain_walk
from gidsym.codegen.library import c_function, chain_context
from gidsym.derivatives.reduced import reduced_function

# nodes: 0, 1 inputs read at each use (no statement); 2 = 0 * 1; 3 = 2 + 0; 4 = 2 * 2; 5 = 4 - 3
DEPS = [(), (), (0, 1), (2, 0), (2, 2), (4, 3)]
DONE = [True, True, False, False, False, False]
OPS = [0, 0, 1, 1, 1, 1]
OUT_NODE = [3, 5, 2]  # output positions 0, 1, 2


def _check_order(seq, groups):
    seen = set(i for i, d in enumerate(DONE) if d)
    outs = []
    for kind, x in seq:
        if kind == "node":
            assert all(d in seen for d in DEPS[x]), f"node {x} before its operands"
            assert x not in seen, f"node {x} computed twice"
            seen.add(x)
        else:
            assert OUT_NODE[x] in seen, f"output {x} before its value"
            outs.append(x)
    assert outs == [o for g in groups for o in g]


def test_depth_first_emits_each_group_after_what_it_needs_once():
    groups = [[2], [0], [1]]
    seq, ends = ls.depth_first(DEPS, DONE, groups, OUT_NODE)
    _check_order(seq, groups)
    # group [2] needs node 2 only; [0] then node 3; [1] nodes 4, 5
    assert seq == [("node", 2), ("out", 2), ("node", 3), ("out", 0), ("node", 4), ("node", 5), ("out", 1)]
    assert ends == [2, 4, 7]


@pytest.mark.parametrize("groups", [[[0], [1]], [[0, 1], [2, 2]], [[0, 1, 2, 3]], [[0], [1], [2], [0]]])
def test_depth_first_refuses_groups_that_miss_or_repeat_an_output(groups):
    with pytest.raises(ValueError, match="output positions"):
        ls.depth_first(DEPS, DONE, groups, OUT_NODE)


def test_cuts_close_at_a_group_end_after_enough_operations():
    seq, ends = ls.depth_first(DEPS, DONE, [[2], [0], [1]], OUT_NODE)
    assert ls.cuts(seq, ends, OPS, 0) == [(0, 7)]
    assert ls.cuts(seq, ends, OPS, 1) == [(0, 2), (2, 4), (4, 7)]
    assert ls.cuts(seq, ends, OPS, 2) == [(0, 4), (4, 7)]
    assert ls.cuts(seq, ends, OPS, 99) == [(0, 7)]


def test_live_across_stores_what_later_chunks_read_and_only_that():
    seq, ends = ls.depth_first(DEPS, DONE, [[2], [0], [1]], OUT_NODE)
    chunks = ls.cuts(seq, ends, OPS, 1)
    loads, stores = ls.live_across(seq, chunks, DEPS, DONE, OUT_NODE)
    # node 2 (chunk 0) is read by node 3 (chunk 1) and node 4 (chunk 2); node 3 by node 5 (chunk 2);
    # the inputs 0 and 1 are read where they are used, never passed
    assert loads == [[], [2], [2, 3]]
    assert stores == [[2], [3], []]


def test_recursion_schedule_is_the_segments_in_recursion_order():
    chain = gidsym.full_body()
    groups = recursion_schedule(chain)
    n3 = 3 * chain.n
    assert [g[0] // 3 for g in groups] == list(chain.topology.order)
    assert sorted(o for g in groups for o in g) == list(range(2 * n3))
    assert all(g[3:] == [n3 + x for x in g[:3]] for g in groups)  # F_i then M_i


def test_full_body_kernel_is_cut_where_few_values_are_alive():
    """The full body's whole-chain kernel: chunks of at least CHUNK_OPERATIONS operations at
    segment ends, and across each cut only a few wrenches pass (CasADi's own order keeps
    120-250 values alive at the same places; a schedule that fell back to it fails here)."""
    chain = gidsym.full_body()
    code = str(whole_chain_walk(chain, "quaternion", "lean", chain.name)["kernel"])
    chunks = re.findall(r"static void gidsym_kernel_0_c(\d+)\(", code)
    assert len(chunks) >= 3
    passed = re.search(r"gidsym_v s\[(\d+)\];", code)
    assert passed is not None
    # the four limbs' proximal wrenches reach the trunk (24 values), the rest stays in its chunk
    assert int(passed.group(1)) <= 36
    bodies = re.split(r"static void gidsym_kernel_0_c\d+\(", code)[1:]
    for body in bodies[:-1]:  # every chunk but the last holds at least CHUNK_OPERATIONS operations
        assert len(re.findall(r"^  w\d+ = (?!GIDSYM_SPLAT)[^;]*[-+*/][^;]*;$", body, re.M)) >= CHUNK_OPERATIONS


def test_forward_mode_reduced_kernels_are_scheduled_and_the_others_not():
    """The reduced kernels whose outputs are the 6n wrench rows (jvp's Jv and W) get the
    recursion's schedule (their results are checked bitwise against the scalar build by
    tests/compiled/test_reduced_lanes.py); vjp's (Jᵀ r: columns, not rows) keep CasADi's order."""
    chain = gidsym.lower_limb()
    groups = row_schedule(chain, 2)
    assert groups[0] == [0, 1, 2, 3, 4, 5, 18, 19, 20, 21, 22, 23]  # segment 0: its rows of Jv, then of W
    f = reduced_function(chain, "kinematics", "jvp", value=True)
    per_frame = [s for s in f.name_in() if s not in ("gravity", "mass", "com", "inertia")]
    fn = c_function(f, per_frame)
    scheduled = lane_kernels([fn], chain_context(chain), {fn.name: row_schedule(chain, f.n_out())})[fn.name]
    plain = lane_kernels([fn], chain_context(chain))[fn.name]
    assert scheduled is not None and plain is not None
    assert "gidsym_kernel_0_c1(" in scheduled.code and "gidsym_kernel_0_c1(" not in plain.code
    with pytest.raises(ValueError, match="output positions"):
        lane_kernels([fn], chain_context(chain), {fn.name: row_schedule(chain, 1)})  # W's rows missing
