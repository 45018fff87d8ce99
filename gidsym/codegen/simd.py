"""SIMD over frames: the per-segment *step functions* of the model printed as C over vectors of
frames (*lane code*), and the tree-walking driver that chains them, for the shared library
gidsym loads from Python (``NAME_lanes.c``; not part of the standalone folder).

Why: the whole-chain function (the reference, :mod:`gidsym.codegen.library`) evaluates one
frame per call, one value per instruction. Here every instruction works on a vector of ``W``
frames (GNU C vector extensions: ``W = 2`` with the SSE2 of every x86-64 or NEON, 4 with AVX,
8 with AVX-512 under an ``-march`` that enables them, e.g. ``march="native"``; the default
build, without ``-march``, also carries an AVX2 variant chosen at run time on a CPU that has
AVX2: :func:`lanes_sources`),
and the model is cut into step functions generated once and called per segment, which keeps
the code (and its compile time) flat in the number of segments (:func:`step_functions`):

* ``step``: Eq. 16 for one segment, ``(kinematics (five inputs), bsp = (mass, com, inertia),
  gravity, FdMd = (F_d, M_d)) → (F, M)`` (:func:`gidsym.core.dynamics.proximal_wrench` of
  :func:`gidsym.core.dynamics.inertial_terms`), reading each input through its own pointer
  (``lane_code(..., pointers=True)``): the driver passes where the values already are (the
  tile's blocked buffer or the blocked arrays, the segment's splatted constants, its distal sum)
  instead of copying about 30 vectors per segment into one argument block (full body at 1e6
  frames 1.80× → 1.67× the memory floor, lower limb 1.41× → 1.37×; in cache 10 % faster);
* ``child``: one distal neighbour's wrench moved to the proximal point, ``(p, p_j, F_j, M_j) →
  (F_j, M_j + (p_j − p) × F_j)`` and ``load``: one external load, ``(p, cop, grf, grm) → (−grf,
  −grm − (cop − p) × grf)`` (both :func:`gidsym.core.dynamics.distal_wrench`);
* ``scs``: ``(q, F, M) → (Rᵀ F, Rᵀ M)`` (:func:`gidsym.core.dynamics.to_scs`).

The driver visits the segments children first, sums the distal terms in the order of
:func:`gidsym.core.dynamics.tree_wrenches` (children in order, then loads), and the step
functions are the CasADi graphs of the same functions, printed instruction by instruction
(:func:`lane_code`): the arithmetic is the same operations on the same operands as the
whole-chain code, so the results are bitwise identical to it (the tests hold them equal).
Blocks of ``W`` frames start at multiples of ``W`` of the absolute frame index (the threaded
runner splits at such multiples); the last ``T mod W`` frames go through the whole-chain code.

The plain call's frame-major driver (``NAME_batch_lanes``: F and M, plain stores) is instead,
for a model of at most :data:`gidsym.codegen.function_lanes.WHOLE_CHAIN_MAX_OPERATIONS`
operations (every preset in the lean form), the whole-chain function of ``NAME.c`` itself
printed over lanes with the driver of the function libraries
(:func:`gidsym.codegen.function_lanes.whole_chain_walk`; ``vector_walk`` of
``_lanes_prelude.j2``): one vector of frames at a time, its inputs transposed into a block, the
kernel (which prefetches the next vector's inputs and output rows, spread through its code),
the outputs transposed back; bitwise the scalar code (the same function's operations). At 1e6
frames with fresh outputs it measured 1.31× → 1.14× the memory floor for the lower limb,
1.66× → 1.59× for a 7-segment chain and 1.49× → 1.43× for the full body against the step
walker (``benchmarks/bench_ab.py``, benchmarks/RESULTS.md): no copies of positions and
wrenches between segments, one prefetch stream spread through a long kernel. That kernel is
printed segment by segment and cut into functions of a few segments
(:func:`gidsym.codegen.function_lanes.recursion_schedule`, :mod:`gidsym.codegen.lane_schedule`:
the full body 10 % faster in cache, 4 % at 1e6 frames). The SCS outputs
(``NAME_scs_batch_lanes``), the streaming stores (``_nt``), the blocked layout and larger
models keep the step walker, whose code and build time stay flat in the chain.

Frame-major arrays (the batch interface) are read by the step walker in *tiles* of 8 or 4
frames (whole vectors,
:func:`tile_frames`): each per-frame input of the tile is transposed into the blocked layout in
a buffer that stays in L1 (``W × W`` register transposes, :func:`transpose_code`; with ``W = 2``
the two frames are read straight from the arrays, cheaper than a transposed copy), the driver
runs on the buffer, and the outputs are transposed back into the frame-major arrays, with
cache-bypassing (streaming) stores when the caller asks for them (see
gidsym.compiled.calls.STREAM_FRAMES). No packing pass over the whole arrays. While a tile
computes, the next tile's inputs are prefetched, one slice after each segment's step (the next
tile's transposes would otherwise read every input in one burst that waits on memory: full body
at 1e6 frames about 30 % faster, lower limb 5-10 %), and one slice of the next tile's output rows
with the intent to write (the plain stores would otherwise read each line from memory first:
full body at 1e6 frames 13 % faster with reused outputs, 8 % with fresh ones; not with
streaming stores). In a frame where a load's centre of
pressure has a NaN and its force and moment are exactly zero (a swing phase), the tile's copy
of the centre of pressure is the loaded segment's proximal point (the rule of
:func:`gidsym.backends.batch.prepare`, as the whole-chain driver applies it): the caller need
not place it (the blocked driver takes its inputs as given). The same driver over the blocked
layout (:mod:`gidsym.compiled.blocked`) is ``NAME_run_blocked_range``. Both walkers take the
segments' constants (mass, centre of mass, inertia) and gravity splatted over the lanes once
per call (``gidsym_splat_constants``; the full body's tiles of 4 frames splatted 153 vectors per
tile before). The lanes files also carry ``NAME_q_candidates``, the vectorised prefilter of the
threaded runner's unit-norm check (four quaternions at a time; ``_lanes_prelude.j2``).

Only the operations the model uses are printed (``+ − × ÷``, negation, square, twice,
constants); anything else raises ``NotImplementedError`` (the whole-chain path still works).
Text only: nothing here writes files or compiles.
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Sequence, Set, Tuple

import casadi as ca

from ..core.dynamics import SEGMENT_INPUTS, distal_wrench, inertial_terms, proximal_wrench, to_scs
from ..model.chain import Chain
from ..core.signature import Signature
from .casadi_c import CASADI_INT, CASADI_REAL
from .lane_schedule import cuts, depth_first, live_across
from .templates import render

#: frames per tile of the frame-major driver (:func:`tile_frames`): at most this many...
TILE_FRAMES = 8
#: ... and fewer (4) when a tile's inputs would take more than this many bytes of L1: the driver
#: keeps the tile's blocked copy and, prefetched while it computes, the next tile's inputs in L1
#: (full body, 288 values per frame: 8 frames measured 14 % slower in cache, 4 frames 30 %
#: faster at 1e6 frames than without prefetching; lower limb, 63 values: 8 frames best)
TILE_L1_BYTES = 8192


def tile_frames(values_per_frame: int) -> int:
    """Frames per tile for ``values_per_frame`` per-frame input values (doubles): 8, or 4 when
    8 frames take more than :data:`TILE_L1_BYTES`. The C rounds it up to the vector width (8
    with AVX-512: a tile is whole vectors)."""
    return TILE_FRAMES if 8 * TILE_FRAMES * values_per_frame <= TILE_L1_BYTES else TILE_FRAMES // 2

_BINARY = {ca.OP_ADD: "+", ca.OP_SUB: "-", ca.OP_MUL: "*", ca.OP_DIV: "/"}
_UNARY = {ca.OP_NEG: "-{0}", ca.OP_SQ: "{0} * {0}", ca.OP_TWICE: "{0} + {0}"}  # twice: exact 2x


#: the vector widths (frames per vector) a lanes build may have (GIDSYM_LANES)
LANE_WIDTHS = (2, 4, 8)


def prefetch_slots(streams: Sequence[Tuple[int, int]], n: int) -> Dict[int, List[str]]:
    """The prefetches of a kernel that spreads them through its code: ``{statement index: C
    statements to put before it}`` over ``n`` statements.

    ``streams``: per stream ``s`` (an array the driver reads or writes for the next vector of
    frames), ``(S, rw)``: ``S`` values per frame and the ``__builtin_prefetch`` write flag. The
    driver passes ``pf[s]``, the stream's first value of the next vector's frames, which span
    ``GIDSYM_LANES * S`` values: ``GIDSYM_LANES * S / 8`` cache lines of 64 bytes. Line ``J``
    (values ``8 J`` on) is prefetched under ``if (8 J < GIDSYM_LANES * S)``, a constant the
    compiler folds, so every address lies inside those frames whatever the width. The lines of
    each width's range (those 2 frames need, those 4 frames add, those 8 add) are spread evenly
    over the statements on their own, so the prefetches of every width are evenly spread (one
    burst of them waits on the cache's miss buffers: measured 15 % slower for the full body's
    kinematics ``vjp`` + W)."""
    levels: Dict[int, List[Tuple[float, int, int]]] = {w: [] for w in LANE_WIDTHS}
    for s, (S, _) in enumerate(streams):
        for J in range(S):  # 8 frames of S values: S lines
            width = next(w for w in LANE_WIDTHS if 8 * J < w * S)
            levels[width].append((J / S, s, J))
    slots: Dict[int, List[str]] = {}
    for width, items in levels.items():
        items.sort()
        for i, (_, s, J) in enumerate(items):
            at = int((i + 0.5) / len(items) * n)
            cond = "" if width == LANE_WIDTHS[0] else f"if ({8 * J} < GIDSYM_LANES * {streams[s][0]}) "
            slots.setdefault(at, []).append(f"  {cond}__builtin_prefetch(pf[{s}] + {8 * J}, {streams[s][1]}, 3);")
    return slots


def values_read(f: ca.Function) -> Dict[int, Set[int]]:
    """``{input: the nonzeros f's algorithm reads}`` of an SX function."""
    values: Dict[int, Set[int]] = {}
    for i in range(f.n_instructions()):
        if f.instruction_id(i) == ca.OP_INPUT:
            j, nz = f.instruction_input(i)[:2]
            values.setdefault(j, set()).add(nz)
    return values


def lane_code(f: ca.Function, cname: str, vector_type: str = "gidsym_v",
              prefetch: Optional[Sequence[Tuple[int, int]]] = None, noinline: bool = False,
              pointers: bool = False, reload: int = 0,
              schedule: Optional[Sequence[Sequence[int]]] = None, chunk_operations: int = 0) -> str:
    """C of ``static void cname(const gidsym_v* restrict a, gidsym_v* restrict r)``: ``f``'s
    algorithm on vectors of frames. Input ``i`` nonzero ``k`` is ``a[offset_i + k]``, output
    ``j`` nonzero ``k`` is ``r[offset_j + k]`` (offsets: cumulative nonzero counts).
    ``vector_type``: the type ``a`` and ``r`` point to (a ``gidsym_v`` of another alignment or
    aliasing, e.g. one that may alias ``double`` buffers); the values are ``gidsym_v``.
    ``prefetch``: streams the kernel prefetches for the driver's next vector of frames, spread
    through its code (:func:`prefetch_slots`); with it (even empty) the kernel takes a third
    argument, ``const double* volatile const* pf``, one pointer per stream. Prefetches change no
    result. ``noinline``: GCC's ``noinline`` attribute (a kernel called once per vector from a
    loop: inlined, its values compete with the loop's for registers). ``pointers``: the inputs
    through one ``restrict`` pointer each, ``const gidsym_vu* restrict a0, a1, ..``, input ``i``
    nonzero ``k`` at ``ai[k]`` (the caller passes where the values already are, no copy into one
    block; one array of pointers instead measured no faster than the copies). ``reload``
    (GNU C): each use of an input reads it from ``a`` again, and every ``reload`` statements an
    empty ``asm`` tells gcc that ``a`` may have changed, so that it reloads an input used far
    apart instead of keeping it in a register and spilling it to the stack (gcc does not
    rematerialise loads through a pointer argument: the lower limb's kinematics
    ``value_and_gradient`` kernel, 2048 instructions, made 1142 stack accesses, 690 with
    ``reload=32``, and ran 9 % faster).

    ``schedule``: groups of output positions (output ``j`` nonzero ``k`` is position
    ``offset_j + k``), each position once: the algorithm printed group by group, each group's
    outputs after the values they need not yet computed, depth first
    (:func:`gidsym.codegen.lane_schedule.depth_first`; CasADi's own order when None), and with
    ``chunk_operations`` cut at group boundaries into chunks of at least that many operations,
    each a ``noinline`` function ``cname_c<k>(a, r, [pf,] s)`` that ``cname`` calls in turn, the
    values used across a cut passed through ``s``, an array of ``cname``'s
    (:mod:`gidsym.codegen.lane_schedule`). Same operations on the same operands: bitwise the
    same results."""
    if not f.is_a("SXFunction"):
        raise NotImplementedError(f"{f.name()}: only SX functions are printed over lanes")
    if pointers and reload:
        raise ValueError(f"{cname}: reload (one buffer pointer changed by asm) does not combine with pointers")
    if schedule is not None:
        if pointers:
            raise ValueError(f"{cname}: a schedule does not combine with pointers")
        return _scheduled_lane_code(f, cname, vector_type, prefetch, noinline, reload, schedule, chunk_operations)
    off_in = [sum(f.nnz_in(j) for j in range(i)) for i in range(f.n_in())]
    off_out = [sum(f.nnz_out(j) for j in range(i)) for i in range(f.n_out())]
    # pf's pointers read as volatile: one load per prefetch, which keeps each in its place (with
    # addresses known at entry, gcc's post-reload scheduler moves every prefetch to the top)
    pf_arg = "" if prefetch is None else ", const double* volatile const* pf"
    attr = "__attribute__((noinline)) " if noinline else ""
    if pointers:
        a_arg = ", ".join(f"const gidsym_vu* restrict a{j}" for j in range(f.n_in()))
    else:  # with reload, a is changed by the asm statements: not restrict
        a_arg = f"const {vector_type}* {'' if reload else 'restrict '}a"
    code: List[str] = []
    held: Dict[int, str] = {}  # with reload: work value -> the input it holds (read again at each use)
    written: Set[int] = set()

    def rd(j: int) -> str:
        return held.get(j, f"w{j}")

    def wr(j: int) -> str:
        held.pop(j, None)
        written.add(j)
        return f"w{j}"

    for k in range(f.n_instructions()):
        op = f.instruction_id(k)
        i = f.instruction_input(k)
        o = f.instruction_output(k)
        if op == ca.OP_INPUT:
            src = f"a{i[0]}[{i[1]}]" if pointers else f"a[{off_in[i[0]] + i[1]}]"
            if reload:
                held[o[0]] = src
                continue
            code.append(f"  {wr(o[0])} = {src};")
        elif op == ca.OP_OUTPUT:
            code.append(f"  r[{off_out[o[0]] + o[1]}] = {rd(i[0])};")
        else:
            template, operands, _ = _operation(f, k)
            expr = template.format(*(rd(j) for j in operands))  # read before the write: w1 = w1 + w2
            code.append(f"  {wr(o[0])} = {expr};")
    if reload:
        code = [x for j, line in enumerate(code)
                for x in ([line, '  __asm__("" : "+r"(a));'] if j % reload == reload - 1 else [line])]
    used = sorted(written)
    lines = [f"{attr}static void {cname}({a_arg}, {vector_type}* restrict r{pf_arg}) {{"]
    for first in range(0, len(used), 12):
        lines.append("  gidsym_v " + ", ".join(f"w{j}" for j in used[first:first + 12]) + ";")
    body = len(lines)
    lines += code
    if pointers:  # an input the algorithm does not read (the step's p: it enters through the distal terms)
        read = values_read(f)
        lines[body:body] = [f"  (void)a{j};" for j in range(f.n_in()) if j not in read]
    if prefetch is not None:
        n = len(lines) - body
        slots = prefetch_slots(prefetch, n)
        lines = lines[:body] + [x for i, line in enumerate(lines[body:]) for x in slots.get(i, []) + [line]]
        lines += [x for i in sorted(slots) if i >= n for x in slots[i]]  # none unless the kernel is empty
        if not prefetch:
            lines.append("  (void)pf;")
    lines.append("}")
    return "\n".join(lines)


def _operation(f: ca.Function, k: int) -> Tuple[str, Tuple[int, ...], int]:
    """Instruction ``k`` of SX function ``f`` (not an input or output) as C over vectors:
    ``(template, operands, operations)``, the template's ``{0}``, ``{1}`` standing for the
    operands (CasADi work values); a constant is splatted, square and twice are exact
    (``x * x``, ``x + x``). ``NotImplementedError`` for any other operation."""
    op = f.instruction_id(k)
    i = f.instruction_input(k)
    if op == ca.OP_CONST:
        return f"GIDSYM_SPLAT({float(f.instruction_constant(k))!r})", (), 0
    if op in _BINARY:
        return f"{{0}} {_BINARY[op]} {{1}}", (i[0], i[1]), 1
    if op in _UNARY:
        return _UNARY[op], (i[0],), 1
    raise NotImplementedError(f"{f.name()}: CasADi operation {op} is not printed over lanes")


def _scheduled_lane_code(f: ca.Function, cname: str, vector_type: str,
                         prefetch: Optional[Sequence[Tuple[int, int]]], noinline: bool, reload: int,
                         schedule: Sequence[Sequence[int]], chunk_operations: int) -> str:
    """:func:`lane_code` with a ``schedule``: every value a node of its own (``w<node>``),
    printed in the order of :func:`gidsym.codegen.lane_schedule.depth_first`."""
    off_in = [sum(f.nnz_in(j) for j in range(i)) for i in range(f.n_in())]
    off_out = [sum(f.nnz_out(j) for j in range(i)) for i in range(f.n_out())]
    expr: List[str] = []  # per node: its C expression, operands as {0}, {1}
    deps: List[Tuple[int, ...]] = []
    inline: List[bool] = []  # an input read again at each use (reload): no statement
    ops: List[int] = []
    cur: Dict[int, int] = {}  # CasADi work value -> node
    out_node = [-1] * sum(f.nnz_out(j) for j in range(f.n_out()))

    def node(e: str, d: Tuple[int, ...], n_ops: int, is_inline: bool = False) -> int:
        expr.append(e)
        deps.append(d)
        ops.append(n_ops)
        inline.append(is_inline)
        return len(expr) - 1

    for k in range(f.n_instructions()):
        op = f.instruction_id(k)
        i = f.instruction_input(k)
        o = f.instruction_output(k)
        if op == ca.OP_INPUT:
            cur[o[0]] = node(f"a[{off_in[i[0]] + i[1]}]", (), 0, bool(reload))
        elif op == ca.OP_OUTPUT:
            out_node[off_out[o[0]] + o[1]] = cur[i[0]]
        else:
            template, operands, n_ops = _operation(f, k)
            cur[o[0]] = node(template, tuple(cur[j] for j in operands), n_ops)
    if -1 in out_node:
        raise NotImplementedError(f"{f.name()}: output position {out_node.index(-1)} is not written by the algorithm")
    seq, ends = depth_first(deps, inline, schedule, out_node)
    chunks = cuts(seq, ends, ops, chunk_operations)
    loads, stores = live_across(seq, chunks, deps, inline, out_node)

    def ref(x: int) -> str:
        return expr[x] if inline[x] else f"w{x}"

    def statement(kind: str, x: int) -> str:
        if kind == "out":
            return f"  r[{x}] = {ref(out_node[x])};"
        return f"  w{x} = {expr[x].format(*(ref(d) for d in deps[x]))};"

    slots = prefetch_slots(prefetch, len(seq)) if prefetch is not None else {}
    attr = "__attribute__((noinline)) " if noinline else ""
    a_arg = f"const {vector_type}* {'' if reload else 'restrict '}a"
    pf_arg = "" if prefetch is None else ", const double* volatile const* pf"
    slot = {x: j for j, x in enumerate(sorted({x for s in stores for x in s}))}
    single = len(chunks) == 1
    lines: List[str] = []
    for c, (s0, s1) in enumerate(chunks):
        body: List[str] = []
        for pos in range(s0, s1):
            body += slots.get(pos, [])
            body.append(statement(*seq[pos]))
            if reload and pos % reload == reload - 1:
                body.append('  __asm__("" : "+r"(a));')
        if c == len(chunks) - 1:
            body += [x for i in sorted(slots) if i >= len(seq) for x in slots[i]]  # none unless empty
        names = sorted({x for kind, x in seq[s0:s1] if kind == "node"} | set(loads[c]))
        if single:
            lines.append(f"{attr}static void {cname}({a_arg}, {vector_type}* restrict r{pf_arg}) {{")
        else:
            lines.append(f"__attribute__((noinline)) static void {cname}_c{c}({a_arg}, {vector_type}* restrict r{pf_arg}, "
                         "gidsym_v* restrict s) {")
        for first in range(0, len(names), 12):
            lines.append("  gidsym_v " + ", ".join(f"w{j}" for j in names[first:first + 12]) + ";")
        # a chunk may read no input, write no output, prefetch nothing: -Wunused-parameter
        lines += ["  (void)a;", "  (void)r;"] + ([] if prefetch is None else ["  (void)pf;"]) + ([] if single else ["  (void)s;"])
        lines += [f"  w{x} = s[{slot[x]}];" for x in loads[c]]
        lines += body
        lines += [f"  s[{slot[x]}] = w{x};" for x in stores[c]]
        lines.append("}")
    if not single:
        args = "a, r" + ("" if prefetch is None else ", pf") + ", s"
        lines.append(f"{attr}static void {cname}({a_arg}, {vector_type}* restrict r{pf_arg}) {{")
        lines.append(f"  gidsym_v s[{max(1, len(slot))}];")
        lines += [f"  {cname}_c{c}({args});" for c in range(len(chunks))]
        lines.append("}")
    return "\n".join(lines)


def transpose_code(width: int) -> str:
    """C statements transposing ``width`` vectors ``r[0] .. r[width - 1]`` of ``width`` lanes
    in place (``r[i]`` lane ``j`` becomes ``r[j]`` lane ``i``), with ``GIDSYM_SHUF(a, b, i0,
    ...)`` (lane ``k`` of the result: lane ``i_k`` of ``a`` if ``i_k < width``, else lane
    ``i_k - width`` of ``b``). ``log2(width)`` stages, each exchanging the off-diagonal
    ``d × d`` blocks of every ``2d × 2d`` block (``d = width / 2, ..., 1``); exact (moves only)."""
    if width < 2 or width & (width - 1):
        raise ValueError(f"width {width}: expected a power of two >= 2")
    lines = ["  gidsym_v lo, hi;"] if width > 1 else []
    d = width // 2
    while d >= 1:
        lo = [j if not j & d else width + j - d for j in range(width)]
        hi = [j + d if not j & d else width + j for j in range(width)]
        for i in range(width):
            if i & d:
                continue
            lines.append(f"  lo = GIDSYM_SHUF(r[{i}], r[{i + d}], {', '.join(map(str, lo))});")
            lines.append(f"  hi = GIDSYM_SHUF(r[{i}], r[{i + d}], {', '.join(map(str, hi))});")
            lines.append(f"  r[{i}] = lo;")
            lines.append(f"  r[{i + d}] = hi;")
        d //= 2
    return "\n".join(lines)


def _sym(name: str, n: int) -> Tuple[ca.SX, Tuple[Any, ...]]:
    s = ca.SX.sym(name, n)
    return s, tuple(s[k] for k in range(n))


def step_functions(entry: str, form: str) -> Dict[str, ca.Function]:
    """The four per-segment step functions as SX functions (see the module docstring)."""
    kin_names = ("p", "pddot", "q", "qdot", "qddot") if entry == "quaternion" else ("p", "q", "omega", "alpha", "acom")
    sizes = {"p": 3, "pddot": 3, "q": 4, "qdot": 4, "qddot": 4, "omega": 3, "alpha": 3, "acom": 3}
    syms: Dict[str, Tuple[ca.SX, tuple]] = {k: _sym(k, sizes[k]) for k in kin_names}
    # bsp: mass, com (3), inertia (6); FdMd: F_d (3), M_d (3): one input each, which the driver
    # passes as one pointer (the segment's splatted constants, its distal sum)
    for k, m in (("bsp", 10), ("gravity", 3), ("FdMd", 6)):
        syms[k] = _sym(k, m)
    v = {k: s[1] for k, s in syms.items()}
    bsp, fdmd = v["bsp"], v["FdMd"]
    seg = SEGMENT_INPUTS[entry](mass=bsp[0], com=bsp[1:4], inertia=bsp[4:10], **{k: v[k] for k in kin_names})
    F, M = proximal_wrench(seg.mass, inertial_terms(seg, form), v["gravity"], fdmd[0:3], fdmd[3:6])
    vec = lambda t: ca.vertcat(*[ca.SX(x) if not isinstance(x, ca.SX) else x for x in t])  # noqa: E731
    step_in = list(kin_names) + ["bsp", "gravity", "FdMd"]
    out = {"step": ca.Function("step", [syms[k][0] for k in step_in], [vec(F), vec(M)], step_in, ["F", "M"])}
    p, pj, Fj, Mj = (_sym(k, 3) for k in ("p", "pj", "Fj", "Mj"))
    dF, dM = distal_wrench(p[1], [(pj[1], Fj[1], Mj[1])], [])
    out["child"] = ca.Function("child", [p[0], pj[0], Fj[0], Mj[0]], [vec(dF), vec(dM)], ["p", "pj", "Fj", "Mj"], ["dF", "dM"])
    cop, grf, grm = (_sym(k, 3) for k in ("cop", "grf", "grm"))
    dF, dM = distal_wrench(p[1], [], [(cop[1], grf[1], grm[1])])
    out["load"] = ca.Function("load", [p[0], cop[0], grf[0], grm[0]], [vec(dF), vec(dM)], ["p", "cop", "grf", "grm"],
                              ["dF", "dM"])
    q = _sym("q", 4)
    F_, M_ = _sym("F", 3), _sym("M", 3)
    out["scs"] = ca.Function("scs", [q[0], F_[0], M_[0]], [vec(to_scs(q[1], F_[1])), vec(to_scs(q[1], M_[1]))],
                             ["q", "F", "M"], ["F_scs", "M_scs"])
    return out


#: The instruction sets of the runtime-dispatched variants (:func:`lanes_sources`): file suffix,
#: GCC ``target`` pragma. One variant: AVX2 (4 frames per vector), which every x86-64 CPU since
#: 2013-2015 has; AVX-512 builds stay with ``march="native"``.
ISA_VARIANTS: Tuple[Tuple[str, str], ...] = (("_avx2", "avx2"),)


def lanes_source(chain: Chain, entry: str, form: str, name: str, origin: str, dispatch: bool = False,
                 isa_suffix: str = "", whole: Optional[Dict[str, object]] = None) -> str:
    """``NAME_lanes.c``: the step functions over lanes and ``NAME_batch_lanes`` / ``NAME_scs_batch_lanes``
    (same arguments and layout as the batch drivers; ``..._lanes_nt``: outputs stored bypassing
    the cache), compiled only where GNU vector extensions and AVX are available (``GIDSYM_LANES`` > 0).
    ``dispatch``: the runtime-dispatched build of :func:`lanes_sources` (``isa_suffix`` ``""``:
    the baseline, whose exported functions pick a variant; ``"_avx2"``: the AVX2 variant, every
    exported name with that suffix). ``whole``: the context of the plain call's whole-chain
    driver (:func:`gidsym.codegen.function_lanes.whole_chain_walk`); None: the step walker runs
    the plain call too."""
    fns = step_functions(entry, form)
    sig = Signature(chain, entry=entry)
    n = chain.n
    slot_index = {s.name: i for i, s in enumerate(sig.inputs)}
    kin = [s for s in sig.inputs if s.per_segment and s.per_frame]
    segments = []
    used: Set[str] = set()  # the kinds of distal term the chain has ("child", "load")
    zero_used = False  # a segment without distal term (its Fd, Md are zero)
    for i in chain.order:
        terms: List[Dict[str, object]] = []
        for j in chain.children[i]:
            terms.append({"kind": "child", "j": j})
        for ld in chain.segment_loads[i]:
            terms.append({"kind": "load", "cop": slot_index[f"cop_{ld}"], "grf": slot_index[f"grf_{ld}"],
                          "grm": slot_index[f"grm_{ld}"]})
        segments.append({"i": i, "name": chain.names[i], "terms": terms})
        used.update(str(t["kind"]) for t in terms)
        zero_used = zero_used or not terms
    step_in = [str(x) for x in fns["step"].name_in()]
    streams = [{"expr": f"in[{slot_index[s.name]}]", "size": s.size(n), "write": 0} for s in sig.inputs if s.per_frame]
    streams += [{"expr": f"out[{j}]", "size": 3 * n, "write": 1} for j in range(2)]
    frame_slots = [{"index": slot_index[s.name], "size": s.size(n)} for s in sig.inputs if s.per_frame]
    tile_offsets: Dict[int, int] = {}
    for fs in frame_slots:  # each per-frame input's tile buffer, in doubles per frame of the tile
        tile_offsets[int(fs["index"])] = sum(int(f["size"]) for f in frame_slots[:len(tile_offsets)])
    return render(
        "lanes.c.j2",
        origin=origin,
        name=name,
        n=n,
        # only the kernels this chain calls, and the vector zero only where a segment has no
        # distal term: the emitted code has no unused function or variable (-Wall -Werror)
        # the step reads its inputs through pointers (no copy per segment: full body at 1e6
        # frames 10 % faster); the small child, load and scs kernels, inlined, from one block
        step_functions={k: lane_code(f, f"gidsym_{k}", pointers=k == "step") for k, f in fns.items()
                        if k not in ("child", "load") or k in used},
        zero_used=zero_used,
        kin=[{"name": s.name, "rows": s.rows, "index": slot_index[s.name], "kl": sum(t.rows for t in kin[:j])}
             for j, s in enumerate(kin)],
        kin_size=sum(s.rows for s in kin),
        index={k: slot_index[k] for k in ("gravity", "mass", "com", "inertia")},
        segments=segments,
        q_input=step_in.index("q"),
        streams=streams,
        frame_slots=frame_slots,
        tile_offsets=tile_offsets,
        tile_in_size=sum(int(f["size"]) for f in frame_slots),
        tile_frames=tile_frames(sum(int(f["size"]) for f in frame_slots)),
        load_slots=[slot_index[f"{k}_{ld}"] for ld in chain.loads for k in ("cop", "grf", "grm")],
        unloaded=[{"load": ld, "segment": i, "segment_name": chain.names[i], "cop": slot_index[f"cop_{ld}"],
                   "grf": slot_index[f"grf_{ld}"], "grm": slot_index[f"grm_{ld}"], "p": slot_index["p"]}
                  for ld, i in chain.loads.items()],
        transposes={w: transpose_code(w) for w in (2, 4, 8)},
        whole=whole,
        dispatch=dispatch,
        isa_suffix=isa_suffix,
        n_in=len(sig.inputs),
        casadi_real=CASADI_REAL,
        casadi_int=CASADI_INT,
    )


def lanes_sources(chain: Chain, entry: str, form: str, name: str, origin: str, dispatch: bool,
                  whole: Optional[Dict[str, object]] = None) -> Dict[str, str]:
    """The lanes translation units of the shared library: ``{file name: C}``. Without
    ``dispatch`` (a build for one ``-march``) the one ``NAME_lanes.c``; with it (the default
    build) also ``NAME_lanes_avx2.c``, the same kernels and drivers compiled for AVX2 by a GCC
    target pragma, which ``NAME_lanes.c``'s exported functions call on a CPU that supports it
    (``__builtin_cpu_supports``; environment ``GIDSYM_LANES_ISA=baseline`` keeps the baseline).
    Same operations on the same operands in every variant: bitwise identical results."""
    files = {f"{name}_lanes.c": lanes_source(chain, entry, form, name, origin, dispatch=dispatch, whole=whole)}
    if dispatch:
        for suffix, _ in ISA_VARIANTS:
            files[f"{name}_lanes{suffix}.c"] = lanes_source(chain, entry, form, name, origin, dispatch=True,
                                                            isa_suffix=suffix, whole=whole)
    return files

