"""Chain descriptions: validation (one clear error each), trees, chain files, presets."""

import numpy as np
import pytest

import gidsym
from gidsym import Chain, ChainError, Segment

I0 = ((0.01, 0, 0), (0, 0.02, 0), (0, 0, 0.025))


def seg(name, **kw):
    kw.setdefault("mass", 1.0)
    kw.setdefault("com", (0.0, -0.1, 0.0))
    kw.setdefault("inertia", I0)
    return Segment(name, **kw)


def test_serial_chain_defaults():
    c = Chain([seg("foot"), seg("shank"), seg("thigh")])
    assert c.parent_index == (1, 2, -1)
    assert c.loads == {"ground": 0} and c.order == (0, 1, 2)


def test_tree_any_order_and_loads():
    c = Chain([seg("pelvis"), seg("r", parent="pelvis", loads=("plate1", "plate2")), seg("l", parent="pelvis", loads=("hand",))])
    assert c.order.index(0) == 2 and c.children[0] == (1, 2)
    assert c.loads == {"plate1": 1, "plate2": 1, "hand": 2}


@pytest.mark.parametrize("segments, message", [
    ([seg("a"), seg("a")], "duplicate segment name 'a'"),
    ([seg("a", parent="b"), seg("b", parent="zz")], "field 'parent': unknown segment 'zz'"),
    ([seg("a", parent="b"), seg("b", parent="a"), seg("c")], "cycle in the tree: "),
    ([seg("a", parent="c"), seg("b"), seg("c")], "exactly one root"),
    ([seg("a", mass=0.0)], "segment 'a' field 'mass': expected a finite mass > 0"),
    ([seg("a", mass=float("nan"))], "field 'mass'"),
    ([seg("a", mass="heavy")], "field 'mass'"),
    ([seg("a", com=(0, 1))], "segment 'a' field 'com': expected 3 numbers"),
    ([seg("a", inertia=((1, 0.1, 0), (0, 1, 0), (0, 0, 1)))], "field 'inertia': the tensor is not symmetric"),
    ([seg("a", inertia=((1, 0, 0), (0, 1, 0), (0, 0, 3)))], "field 'inertia': not a physical inertia tensor"),
    ([seg("a", inertia=((-1, 0, 0), (0, 1, 0), (0, 0, 1)))], "not a physical"),
    ([seg("a", inertia=((1, 0), (0, 1)))], "expected a 3×3 tensor"),
    ([seg("1a")], "segment name '1a': expected an identifier"),
    ([seg("foot\n")], "segment name 'foot\\n': expected an identifier"),
    ([seg("a__b")], "segment name 'a__b'"),
    ([seg("_a")], "segment name '_a'"),
    ([seg("a", loads=("x__y",))], "load name 'x__y'"),
    ([seg("a", mass=True)], "field 'mass': expected a number (kg), got the boolean True"),
    ([seg("a", mass=float("inf"))], "field 'mass': expected a finite mass"),
    ([seg("a", com=(True, 0, 0))], "field 'com': expected 3 numbers"),
    ([seg("a", com=(np.nan, 0, 0))], "field 'com': expected finite numbers"),
    ([seg("a", inertia=np.full((3, 3), np.nan))], "field 'inertia': expected finite numbers"),
    ([seg("a", parent="a"), seg("b")], "segment 'a' is its own parent"),
    ([seg("a", loads=("x",)), seg("b", loads=("x",))], "duplicate load name 'x'"),
    ([seg("a", loads=("b",)), seg("b")], "load name 'b' is also a segment name"),
])
def test_validation_errors(segments, message):
    with pytest.raises(ChainError) as e:
        Chain(segments)
    assert message in str(e.value)
    assert "\n" not in str(e.value)


@pytest.mark.parametrize("name", ["jac", "int", "x__y", "lower\n"])
def test_bad_chain_names(name):
    with pytest.raises(ChainError, match="chain name"):
        Chain([seg("a")], name=name)


def test_long_names_are_refused_with_the_maximum(tmp_path):
    """issue 10 item 12: names of 246+ characters gave OSError ENAMETOOLONG or a CasADi
    assertion. Now at most MAX_NAME_LENGTH characters, a ChainError saying so (with file:line
    from a chain file)."""
    from gidsym.codegen.names import MAX_NAME_LENGTH

    assert MAX_NAME_LENGTH == 64
    # the maximum itself is fine, and so are the names derived from it (NAME_jacobian_kinematics,
    # the slot cop_<load>: 68 characters gave generate a ValueError before)
    longest = Chain([seg("a" * 64, loads=["g" * 64])], name="c" * 64)
    from gidsym.codegen import folder as c_folder

    c_folder.write_folder(longest, tmp_path / "longest", jacobians=("kinematics", "loads"), regressor=True)
    for n in (65, 246, 300):
        with pytest.raises(ChainError, match=rf"chain name 'c+'\.\.\. \({n} characters\): too long, at most 64"):
            Chain([seg("a")], name="c" * n)
        with pytest.raises(ChainError, match=rf"segment name 'a+'\.\.\. \({n} characters\): too long, at most 64"):
            Chain([seg("a" * n)])
        with pytest.raises(ChainError, match=rf"load name 'g+'\.\.\. \({n} characters\): too long"):
            Chain([seg("a", loads=["g" * n])])
    good = 'mass = 1.0\ncom = [0.0, 0.0, 0.0]\ninertia = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n'
    path = tmp_path / "long.toml"
    path.write_text(f'name = "{"c" * 246}"\n[[segment]]\nname = "a"\n' + good)
    with pytest.raises(ChainError, match=r"long\.toml:1: chain name 'c+'\.\.\. \(246 characters\): too long") as e:
        Chain.load(path)
    assert "\n" not in str(e.value)
    path.write_text(f'name = "c"\n[[segment]]\nname = "{"s" * 300}"\n' + good)
    with pytest.raises(ChainError, match=r"long\.toml:3: segment name 's+'\.\.\. \(300 characters\)"):
        Chain.load(path)


def test_toml_round_trip(tmp_path):
    for chain in (gidsym.lower_limb(), gidsym.full_body(),
                  Chain([seg("foot", mass="free"), seg("shank", com="free")], name="partly_free")):
        path = tmp_path / f"{chain.name}.toml"
        chain.save(path)
        back = Chain.load(path)
        assert back == chain
        assert back.to_toml() == chain.to_toml()
        assert back.content_hash() == chain.content_hash()


def test_toml_errors_name_file_and_line(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('name = "c"\n[[segment]]\nname = "foot"\nmass = -1.0\ncom = [0, 0, 0]\n'
                    'inertia = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n')
    with pytest.raises(ChainError, match=r"bad\.toml:4: segment 'foot' field 'mass'"):
        Chain.load(path)
    path.write_text('[[segment]]\nname = "foot"\nmas = 1.0\n')
    with pytest.raises(ChainError, match=r"bad\.toml:3: segment 'foot': unknown field"):
        Chain.load(path)
    path.write_text("[[segment\n")
    with pytest.raises(ChainError, match="invalid TOML"):
        Chain.load(path)
    good = 'com = [0.0, 0.0, 0.0]\ninertia = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n'
    path.write_text('[[ segment ]]\nname = "foot"\nmass = -1.0\n' + good + '[[segment]]\nname = "shank"\nmass = 1.0\n' + good)
    with pytest.raises(ChainError, match=r"bad\.toml:3: segment 'foot' field 'mass'"):
        Chain.load(path)
    path.write_text('[[segment]]\nname = "foot"\n' + good)
    with pytest.raises(ChainError, match=r"bad\.toml:2: segment 'foot' field 'mass': missing; give a value or 'free'"):
        Chain.load(path)
    path.write_text('nme = "c"\n[[segment]]\nname = "foot"\nmass = 1.0\n' + good)
    with pytest.raises(ChainError, match=r"unknown top-level key\(s\) \['nme'\]"):
        Chain.load(path)
    path.write_text("segment = [1]\n")
    with pytest.raises(ChainError, match=r"expected one or more \[\[segment\]\] tables"):
        Chain.load(path)
    path.write_text('name = "c"\n[[segment]]\nname = "a"\nmass = 1.0\n' + good + 'parent = "b"\n'
                    '[[segment]]\nname = "b"\nmass = 1.0\n' + good + '[[segment]]\nname = "c"\nmass = 1.0\n' + good)
    with pytest.raises(ChainError, match=r"bad\.toml:14: a tree needs exactly one root"):
        Chain.load(path)
    path.write_text('name = "jac"\n[[segment]]\nname = "a"\nmass = 1.0\n' + good)
    with pytest.raises(ChainError, match=r"bad\.toml:1: chain name 'jac'"):
        Chain.load(path)
    with pytest.raises(ChainError, match="cannot read chain file"):
        Chain.load(tmp_path / "missing.toml")


def test_free_bsp_needs_a_runtime_value(rng):
    from gidsym.reference.cases import smooth_motion, batch_inputs
    chain = Chain([seg("foot", mass="free"), seg("shank")])
    case = batch_inputs(smooth_motion(chain, 3, rng))
    with pytest.raises(gidsym.InputError, match=r"\['foot'\]: field 'mass' is declared free"):
        gidsym.evaluate(chain, **case)
    r = gidsym.evaluate(chain, mass=np.array([2.0, 1.0]), **case)
    ref = gidsym.evaluate(Chain([seg("foot", mass=2.0), seg("shank")]), **case)
    assert np.array_equal(r["M"], ref["M"])


def test_dumas_table_scaling():
    """Thigh, male, 80 kg, 0.45 m, by hand from METHOD §8: rxy 7, rxz 2i, ryz 7i."""
    m, com, I = gidsym.model.bsp.segment_bsp("thigh", 80.0, 0.45, "M")
    assert m == pytest.approx(80 * 0.123, rel=1e-15)
    assert np.allclose(com, [-0.041 * 0.45, -0.429 * 0.45, 0.033 * 0.45], rtol=1e-14)
    k = m * 0.45**2
    assert I[0, 0] == pytest.approx(k * 0.29**2, rel=1e-14) and I[1, 1] == pytest.approx(k * 0.15**2, rel=1e-14)
    assert I[0, 1] == pytest.approx(k * 0.07**2, rel=1e-14) and I[0, 2] == pytest.approx(-k * 0.02**2, rel=1e-14)
    assert I[1, 2] == pytest.approx(-k * 0.07**2, rel=1e-14)
    _, com_l, I_l = gidsym.model.bsp.segment_bsp("thigh", 80.0, 0.45, "M", side="left")
    assert com_l[2] == -com[2] and I_l[0, 2] == -I[0, 2] and I_l[1, 2] == -I[1, 2] and I_l[0, 1] == I[0, 1]


def test_presets_are_valid_and_physical():
    for name in ("lower_limb", "upper_limb", "full_body"):
        for sex in ("M", "F"):
            c = gidsym.preset(name, sex=sex, body_mass=60.0)
            assert all(s.mass > 0 for s in c.segments)
    fb = gidsym.full_body(body_mass=80.0)
    assert fb.n == 15 and fb.loads == {"plate_r": fb.index("r_foot"), "plate_l": fb.index("l_foot")}
    total = sum(s.mass for s in fb.segments)
    assert total == pytest.approx(80.0 * (2 * (1.2 + 4.8 + 12.3 + 2.4 + 1.7 + 0.6) + 14.2 + 33.3 + 6.7) / 100)
    torso = fb.segment("torso")
    assert torso.com[1] == pytest.approx(0.48 * (100 - 42.0) / 100)  # CoM from L5/S1, above it
    with pytest.raises(ValueError, match="unknown preset"):
        gidsym.preset("tail")


def test_nonphysical_table_row_is_corrected_and_only_that_one():
    from gidsym.model.bsp import TABLE, segment_bsp
    changed = []
    for kind, sex in TABLE:
        _, _, raw = segment_bsp(kind, 70.0, 0.4, sex, physical=False)
        _, _, fixed = segment_bsp(kind, 70.0, 0.4, sex)
        if not np.array_equal(raw, fixed):
            changed.append((kind, sex))
            w_raw, w_fix = np.linalg.eigvalsh(raw), np.linalg.eigvalsh(fixed)
            assert w_raw[0] + w_raw[1] < w_raw[2]
            assert np.allclose(w_fix[:2], w_raw[:2], rtol=1e-12)
            assert w_fix[2] == pytest.approx(w_fix[0] + w_fix[1], rel=1e-12)
    assert changed == [("torso", "F")]


def test_table_matches_method_md():
    """Every row of bsp.TABLE against the table of ../shared/METHOD.md §8, parsed from the text
    (an independent transcription check: mass %, CoM, radii and their 'i' marks)."""
    from tests.helpers import DATA
    from gidsym.model.bsp import TABLE
    method = DATA.parent / "METHOD.md"
    if not method.exists():
        pytest.skip(f"{method} is absent (the shared folder is not beside the project)")

    def num(cell):
        """``"12, −3i"`` → ``[12.0, -3.0]`` (a marked ``i`` entry is negative)."""
        values = [x.strip() for x in cell.split(",")]
        return [(-1 if x.endswith("i") else 1) * float(x.rstrip("i").replace("−", "-")) for x in values]

    rows = {}
    last = None
    for line in method.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 6 or cells[1] not in ("M", "F"):
            continue
        seg_name = cells[0].split()[0].rstrip(",") if cells[0] else last
        seg_name = {"head": "head"}.get(seg_name, seg_name)
        last = seg_name
        rows[(seg_name, cells[1])] = (float(cells[2]), tuple(num(cells[3])), tuple(num(cells[4])), tuple(num(cells[5])))
    assert len(rows) == 18
    for key, (pct, com, rd, rp) in rows.items():
        t_pct, t_com, t_rd, t_rp = TABLE[key]
        assert (pct, com, rd, rp) == (t_pct, tuple(t_com), tuple(t_rd), tuple(t_rp)), key
