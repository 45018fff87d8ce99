"""Hostile chain descriptions (issue 10): deep chains, odd Python types, overflowing tensors,
malformed ``loads`` and chain files that are not UTF-8. Each gets one clear ChainError naming
the segment and field (and the file:line of a chain file), or is handled in full."""

import os
import subprocess
import sys

import numpy as np
import pytest

import gidsym
from gidsym import Chain, ChainError, Segment
from gidsym.cli import main

I0 = ((0.01, 0, 0), (0, 0.02, 0), (0, 0, 0.025))
GOOD = 'com = [0.0, -0.1, 0.0]\ninertia = [[0.01, 0, 0], [0, 0.02, 0], [0, 0, 0.025]]\n'


def seg(name, **kw):
    kw.setdefault("mass", 1.0)
    kw.setdefault("com", (0.0, -0.1, 0.0))
    kw.setdefault("inertia", I0)
    return Segment(name, **kw)


def one_line_error(segments):
    with pytest.raises(ChainError) as e:
        Chain(segments)
    assert "\n" not in str(e.value)
    return str(e.value)


# -- item 5: deep chains ----------------------------------------------------------------------

DEEP = 2000


def test_deep_serial_chain(tmp_path, rng, capsys):
    """A serial chain far deeper than Python's recursion limit: built, evaluated, saved, reloaded
    and described by ``gidsym info`` (formerly RecursionError in the topology's visit)."""
    chain = Chain([seg(f"s{i}") for i in range(DEEP)], name="deep")
    assert chain.order == tuple(range(DEEP)) and chain.parent_index[-1] == -1
    path = tmp_path / "deep.toml"
    chain.save(path)
    assert Chain.load(path) == chain
    from gidsym.reference.cases import batch_inputs, smooth_motion
    case = batch_inputs(smooth_motion(chain, 2, rng))
    r = gidsym.evaluate(chain, **case)
    assert r["F"].shape == (2, DEEP, 3) and np.all(np.isfinite(r["M"]))
    # the wrench on segment i depends on segments 0..i only: the first three are a short chain's
    short = Chain([seg(f"s{i}") for i in range(3)])
    cut = {k: v[:, :3] if k in ("p", "pddot", "q", "qdot", "qddot") else v for k, v in case.items()}
    r3 = gidsym.evaluate(short, **cut)
    assert np.array_equal(r["F"][:, :3], r3["F"]) and np.array_equal(r["M"][:, :3], r3["M"])


#: ``gidsym info`` builds the CasADi function twice (about 50 µs per SX operation in CasADi's
#: bindings: 2000 segments took 90 s of CPU), so its test uses a depth just past the former
#: limit of 997 segments.
DEEP_INFO = 1000


def test_deep_chain_info(tmp_path, capsys):
    """``gidsym info`` on a chain file deeper than the recursion limit (formerly a traceback)."""
    path = tmp_path / "deep.toml"
    Chain([seg(f"s{i}") for i in range(DEEP_INFO)], name="deep").save(path)
    assert main(["info", str(path)]) == 0
    out = capsys.readouterr().out
    assert f"chain 'deep': {DEEP_INFO} segments" in out and "operations:" in out


def test_deep_tree_and_deep_cycle():
    """The same depth given as a tree (explicit parents, any order), and a cycle through it."""
    segs = [seg(f"s{i}", parent=f"s{i + 1}" if i + 1 < DEEP else None) for i in range(DEEP)]
    tree = Chain(segs[::-1])
    assert tree.order[0] == DEEP - 1 and len(tree.order) == DEEP
    segs[-1] = seg(f"s{DEEP - 1}", parent="s0")
    segs.append(seg("root"))
    msg = one_line_error(segs)
    assert "cycle in the tree: s0 → s1 → " in msg


def test_topology_order_unchanged_on_a_branching_tree():
    """The iterative post-order is the former recursive one: children in increasing index."""
    c = Chain([seg("pelvis"), seg("r", parent="pelvis"), seg("rf", parent="r"), seg("l", parent="pelvis"),
               seg("lf", parent="l"), seg("trunk", parent="pelvis")])
    assert c.order == (2, 1, 4, 3, 5, 0)
    assert c.children == ((1, 3, 5), (2,), (), (4,), (), ())


# -- item 10: odd types ------------------------------------------------------------------------

@pytest.mark.parametrize("kw, message", [
    (dict(mass=np.complex128(2.0 + 1e-9j)), "field 'mass': expected a real number (kg), got a complex"),
    (dict(mass=np.complex64(2.0)), "field 'mass': expected a real number (kg), got a complex"),
    (dict(mass=2.0 + 0j), "field 'mass': expected a real number (kg), got a complex"),
    (dict(mass=np.array([2.0])), "field 'mass': expected one number (kg)"),
    (dict(mass=np.ma.masked_array(2.0, mask=True)), "field 'mass': masked arrays are not accepted"),
    (dict(mass=np.ma.masked_array(2.0)), "field 'mass': masked arrays are not accepted"),
    (dict(mass=np.float64(np.nan)), "field 'mass': expected a finite mass"),
    (dict(com=np.array([0, -0.1, 0], dtype=complex)), "field 'com': expected 3 numbers (real"),
    (dict(com=[0, -0.1 + 0j, 0]), "field 'com': expected 3 numbers (real"),
    (dict(com=np.ma.masked_array([0, -0.1, 0], mask=[0, 1, 0])), "field 'com': masked arrays are not accepted"),
    (dict(com=[np.ma.masked_array(0.0, mask=True), -0.1, 0]), "field 'com': masked arrays are not accepted"),
    (dict(com=["0", "0", "0"]), "field 'com': expected 3 numbers (real"),
    (dict(com=[np.True_, 0, 0]), "field 'com': expected 3 numbers (real"),
    (dict(com=np.array([0, 0, 0], dtype=object)), "field 'com': expected 3 numbers (real"),
    (dict(inertia=np.ma.masked_array(I0, mask=np.eye(3))), "field 'inertia': masked arrays are not accepted"),
    (dict(inertia=np.ma.masked_array(I0)), "field 'inertia': masked arrays are not accepted"),
    (dict(inertia=[np.ma.masked_array(I0[0], mask=[1, 0, 0]), I0[1], I0[2]]),
     "field 'inertia': masked arrays are not accepted"),
    (dict(inertia=np.array(I0, dtype=complex)), "field 'inertia': expected a 3×3 tensor of real numbers"),
    (dict(inertia=np.array(I0) > 0), "field 'inertia': expected a 3×3 tensor of real numbers"),
    (dict(loads={"plate": 1}), "field 'loads': expected a list or tuple of load names"),
    (dict(loads={"b_plate", "a_plate"}), "field 'loads': expected a list or tuple of load names"),
    (dict(loads=frozenset({"plate"})), "field 'loads': expected a list or tuple of load names"),
    (dict(loads=iter(["plate"])), "field 'loads': expected a list or tuple of load names"),
    (dict(loads=5), "field 'loads': expected a list or tuple of load names, got 5"),
    (dict(loads=b"plate"), "field 'loads': expected a list or tuple of load names"),
])
def test_odd_types_are_refused(kw, message):
    msg = one_line_error([seg("a", **kw), seg("b")])
    assert "segment 'a'" in msg and message in msg, msg


def test_real_numpy_scalars_and_arrays_are_accepted():
    a = Chain([seg("a", mass=np.float32(2.0), com=np.array([0, -0.1, 0], dtype=np.float32),
                   inertia=np.array(I0)), seg("b", mass=np.int64(3), com=[np.float64(0), 0, 0])])
    assert a.segments[0].mass == 2.0 and type(a.segments[0].mass) is float
    assert a.segments[1].mass == 3.0 and type(a.segments[1].mass) is float
    assert type(a.segments[0].com[1]) is float


def test_load_order_does_not_depend_on_the_hash_seed():
    """Load names are a list or tuple: their order, the ABI's slot order and the chain's hash are
    the user's, whatever PYTHONHASHSEED; a set is refused (above)."""
    code = ("import gidsym; from gidsym import Chain, Segment; I=((1,0,0),(0,1,0),(0,0,1));"
            "c = Chain([Segment('a', 1.0, (0,0,0), I, loads=('plate_b', 'plate_a', 'hand'))]);"
            "print(list(c.loads), c.content_hash())")
    outs = set()
    for seed in ("1", "2", "3"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        outs.add(subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                                check=True).stdout)
    assert len(outs) == 1 and outs.pop().startswith("['plate_b', 'plate_a', 'hand']")


# -- item 13: overflowing tensors ------------------------------------------------------------

@pytest.mark.parametrize("inertia, message", [
    (((1e308, 0, 0), (0, 1e308, 0), (0, 0, 1e308)), "field 'inertia': entries too large"),
    (((1e308, 0, 0), (0, 1, 0), (0, 0, 1)), "field 'inertia': entries too large"),
    (((np.inf, 0, 0), (0, 1, 0), (0, 0, 1)), "field 'inertia': expected finite numbers"),
    (((1, 0, 0), (0, 1, 0), (0, 0, 1e306)), "field 'inertia': not a physical inertia tensor"),
])
def test_overflowing_inertia(inertia, message):
    msg = one_line_error([seg("a", inertia=inertia)])
    assert "segment 'a'" in msg and message in msg, msg


def test_huge_and_tiny_physical_tensors_are_checked_at_their_own_scale():
    """The check is scale-free: a physical tensor is accepted at any finite magnitude that does
    not overflow, a non-physical one refused."""
    for s in (1e300, 1e-300):
        Chain([seg("a", inertia=tuple(tuple(s * x for x in row) for row in ((2, 0.1, 0), (0.1, 2, 0), (0, 0, 3))))])
        with pytest.raises(ChainError, match="not a physical"):
            Chain([seg("a", inertia=((s, 0, 0), (0, s, 0), (0, 0, 3 * s)))])


def test_overflowing_inertia_in_a_chain_file_names_the_line(tmp_path):
    path = tmp_path / "big.toml"
    path.write_text('[[segment]]\nname = "foot"\nmass = 1.0\ncom = [0, 0, 0]\n'
                    'inertia = [[1e308, 0, 0], [0, 1e308, 0], [0, 0, 1e308]]\n')
    with pytest.raises(ChainError, match=r"big\.toml:5: segment 'foot' field 'inertia': entries too large"):
        Chain.load(path)


# -- item 14: loads of the wrong TOML type --------------------------------------------------------

@pytest.mark.parametrize("value", ["5", "3.5", "true", '"plate"', "{plate = 1}", "[1, 2]", "[[\"a\"]]"])
def test_toml_loads_of_the_wrong_type(tmp_path, value):
    path = tmp_path / "loads.toml"
    path.write_text(f'[[segment]]\nname = "foot"\nmass = 1.0\n{GOOD}loads = {value}\n')
    with pytest.raises(ChainError, match=r"loads\.toml:6: segment 'foot' field 'loads': expected a list|"
                                         r"loads\.toml:6: load name") as e:
        Chain.load(path)
    assert "\n" not in str(e.value)


# -- item 15: chain files that are not UTF-8 ----------------------------------------------------------

@pytest.mark.parametrize("encoding, where", [("latin-1", "line 3, column 14"), ("utf-16", "line 1, column 1")])
def test_chain_file_not_utf8(tmp_path, encoding, where):
    path = tmp_path / "enc.toml"
    path.write_bytes(f'# chain\n[[segment]]\nname = "pied_é"\nmass = 1.0\n{GOOD}'.encode(encoding))
    with pytest.raises(ChainError) as e:
        Chain.load(path)
    msg = str(e.value)
    assert msg.startswith(f"{path}: not UTF-8 text") and "must be UTF-8" in msg and where in msg, msg
    assert "\n" not in msg


def test_chain_file_with_a_utf8_bom_is_read(tmp_path):
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + f'[[segment]]\nname = "foot"\nmass = 1.0\n{GOOD}'.encode())
    assert Chain.load(path).names == ("foot",)
