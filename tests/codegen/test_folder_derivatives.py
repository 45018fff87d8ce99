"""The derivatives of the standalone folder (gidsym generate --jacobians ... --regressor
[--jacobian-layout sparse] [--simd]): strict C99 builds, `make check` (passes, and fails when a
value is wrong), the C outputs called through ctypes against gidsym.jacobian / gidsym.regressor,
the header's rows, columns and patterns, NaN locality, the SIMD drivers, `gidsym info`."""

import ctypes
import re
import shutil
import subprocess

import numpy as np
import pytest

import gidsym
from gidsym.cli import main
from gidsym.codegen import folder as c_folder
from gidsym.codegen import folder_derivatives
from gidsym.core.spatial import sym6_from_matrix
from gidsym.derivatives.jacobians import columns as jacobian_columns
from gidsym.errors import InputError
from gidsym.reference.cases import random_tree, rel_err

STRICT = "-std=c99 -Wall -Wextra -Werror -pedantic -Wmissing-prototypes -O1"
ALL_GROUPS = ["bsp", "kinematics", "loads", "gravity"]


def _cases():
    return {
        "dense": (gidsym.lower_limb(), dict(jacobians=ALL_GROUPS, regressor=True, simd=True)),
        "sparse": (random_tree(np.random.default_rng(11)), dict(jacobians=["bsp", "loads"], regressor=True,
                                                                jacobian_layout="sparse")),
    }


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    out = {}
    for key, (chain, opts) in _cases().items():
        d = tmp_path_factory.mktemp(key)
        c_folder.write_folder(chain, d, **opts)
        out[key] = (chain, d, opts)
    return out


def _make(folder, target, cflags=STRICT):
    if shutil.which("make") is None:
        pytest.fail("make is needed to test the emitted Makefile (apt-get install make)")
    return subprocess.run(["make", "-B", f"CFLAGS={cflags}", target], cwd=folder, capture_output=True, text=True)


def _check_ok(folder, cflags=STRICT):
    res = _make(folder, "check", cflags)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "warning" not in res.stderr.lower(), res.stderr
    return res.stdout


@pytest.mark.parametrize("key", ["dense", "sparse"])
def test_make_check_passes_with_the_strict_flags(key, folders):
    chain, folder, opts = folders[key]
    out = _check_ok(folder)
    names = [d.name for d in folder_derivatives.derivative_specs(chain, jacobians=opts["jacobians"], regressor=True)]
    for nm in names:
        assert re.search(rf"^{nm}: .*: ok$", out, re.M), out
    assert out.strip().endswith("ok: 0 check(s) failed")


def test_make_check_with_and_without_the_simd_macro(folders):
    """--simd: the strict build passes with and without -DGIDSYM_SIMD; with it the vector
    drivers run (2 frames per vector with the default SSE2) and equal the scalar ones bitwise."""
    chain, folder, _ = folders["dense"]
    plain = _check_ok(folder)
    assert re.search(r"lower_limb_batch_lanes: 37 frames, scalar build \(-DGIDSYM_SIMD for vectors\): bitwise equal",
                     plain), plain  # was "0 per vector in this build"
    simd = _check_ok(folder, STRICT + " -DGIDSYM_SIMD")
    assert re.search(r"lower_limb_batch_lanes: 37 frames, [248] per vector in this build: bitwise equal", simd), simd
    assert re.search(r"lower_limb_scs_batch_lanes: 37 frames, [248] per vector", simd)


def test_simd_folder_of_one_segment_builds_strictly_with_the_macro(tmp_path):
    """A chain without child segments (one segment): the lanes kernels' child-wrench helper is
    unused; the strict build with -DGIDSYM_SIMD still passes (seen failing:
    -Werror=unused-function) and the vector drivers equal the scalar ones."""
    chain = gidsym.Chain([gidsym.Segment("s", mass=2.0, com=(0, -0.1, 0), inertia=np.diag([0.01, 0.02, 0.025]))],
                         name="uno")
    c_folder.write_folder(chain, tmp_path, simd=True)
    out = _check_ok(tmp_path, STRICT + " -DGIDSYM_SIMD")
    assert re.search(r"uno_batch_lanes: 37 frames, [248] per vector in this build: bitwise equal", out), out



def test_simd_self_test_passes_in_gnu_c_mode_on_an_fma_target(tmp_path):
    """make CFLAGS="-O2 -march=native -DGIDSYM_SIMD" check (GNU C mode: gcc contracts a*b+c
    into FMAs, differently in the scalar and the vector code) failed the lanes checks on an FMA
    machine (seen failing); they now pass to 1e-12 of the wrench's scale, saying so, and stay
    bitwise in ISO mode (test above)."""
    chain = random_tree(np.random.default_rng(11))
    c_folder.write_folder(chain, tmp_path, simd=True)
    out = _check_ok(tmp_path, "-O2 -march=native -DGIDSYM_SIMD -Wall -Wextra -Werror")
    for fn in ("batch_lanes", "scs_batch_lanes"):
        assert re.search(rf"^{chain.name}_{fn}: 37 frames, \d+ per vector in this build: (bitwise equal to the scalar "
                         r"driver|max \|lanes - scalar\| = \S+ \(tolerance \S+: FMA contraction differs; -std=c99 "
                         r"makes it bitwise\)), ok$", out, re.M), out


def _perturbed(folder, tmp_path, function, output_index, delta):
    """A copy of the folder where the first value function writes to output output_index is
    off by delta (an edit of CasADi's generated code)."""
    work = tmp_path / "perturbed"
    shutil.copytree(folder, work)
    src = next(work.glob("*_derivatives.c"))
    text = src.read_text()
    wrapper = text.index(f"int {function}(const casadi_real** arg")
    call = re.search(r"return (casadi_f\d+)\(arg, res, iw, w, mem\);", text[wrapper:]).group(1)
    fstart = text.index(f"static int {call}(")
    m = re.compile(rf"if \(res\[{output_index}\]!=0\) res\[{output_index}\]\[(\d+)\]=(\w+);").search(text, fstart)
    assert m, "no output assignment found"
    new = f"if (res[{output_index}]!=0) res[{output_index}][{m.group(1)}]={m.group(2)}+{delta!r};"
    src.write_text(text[:m.start()] + new + text[m.end():])
    return work


@pytest.mark.parametrize("function,output,delta", [("lower_limb_jacobian_kinematics", 0, 1e-3),
                                                   ("lower_limb_regressor", 1, 1e-6)])
def test_make_check_fails_when_a_value_is_wrong(function, output, delta, folders, tmp_path):
    """Seen failing: one value of the generated code off by delta makes `make check` exit 1,
    naming the function (the other checks pass)."""
    chain, folder, _ = folders["dense"]
    work = _perturbed(folder, tmp_path, function, output, delta)
    res = _make(work, "check")
    assert res.returncode != 0, res.stdout
    assert re.search(rf"^{function}: .*FAILED$", res.stdout, re.M), res.stdout
    assert len(re.findall(r"FAILED$", res.stdout, re.M)) == 1, res.stdout


# -- the C outputs through ctypes ----------------------------------------------------------------
class Library:
    """The folder's sources built as a shared library, its batch drivers called with ctypes."""

    def __init__(self, folder, tmp):
        srcs = [str(p) for p in sorted(folder.glob("*.c")) if p.name != "example.c" and not p.name.endswith("_check.c")
                and not p.name.endswith("_mex.c")]
        so = tmp / "libfolder.so"
        res = subprocess.run(["cc", "-std=c99", "-O1", "-shared", "-fPIC", "-o", str(so), *srcs, "-lm"],
                             capture_output=True, text=True)
        assert res.returncode == 0, res.stderr
        self.lib = ctypes.CDLL(str(so))

    def run(self, fn, inputs, out_sizes, T):
        ll = ctypes.c_longlong
        work = getattr(self.lib, f"{fn}_batch_work")
        iw, w = ll(), ll()
        work(ctypes.byref(iw), ctypes.byref(w))
        arrays = [np.ascontiguousarray(a, dtype=float) for a in inputs]
        ins = (ctypes.POINTER(ctypes.c_double) * len(arrays))(
            *[a.ctypes.data_as(ctypes.POINTER(ctypes.c_double)) for a in arrays])
        outs = [np.full((T, s), -7.0) for s in out_sizes]
        res = (ctypes.POINTER(ctypes.c_double) * len(outs))(
            *[o.ctypes.data_as(ctypes.POINTER(ctypes.c_double)) for o in outs])
        iwa = np.zeros(max(iw.value, 1), dtype=np.int64)
        wa = np.zeros(max(w.value, 1))
        f = getattr(self.lib, f"{fn}_batch")
        f.restype = ctypes.c_int
        rc = f(ll(0), ll(T), ins, res, iwa.ctypes.data_as(ctypes.c_void_p), wa.ctypes.data_as(ctypes.c_void_p))
        assert rc == 0
        return outs


@pytest.fixture(scope="module")
def libraries(folders, tmp_path_factory):
    return {k: Library(d, tmp_path_factory.mktemp(f"lib_{k}")) for k, (_, d, _) in folders.items()}


def _inputs(chain, T=6, seed=3):
    arrays = c_folder.example_inputs(chain, T=T)
    b = chain.bsp_arrays()
    slots = dict(arrays, mass=b["mass"], com=b["com"], inertia=sym6_from_matrix(b["inertia"]))
    return arrays, slots


def _call(lib, d, slots, T):
    ins = [slots[p.name] for p in d.c.inputs]
    return lib.run(d.spec.name, ins, [p.nnz for p in d.c.outputs], T)


@pytest.mark.parametrize("key", ["dense", "sparse"])
def test_c_jacobians_and_regressor_equal_python(key, folders, libraries):
    chain, folder, opts = folders[key]
    layout = opts.get("jacobian_layout", "dense")
    T = 6
    arrays, slots = _inputs(chain, T)
    ders = folder_derivatives.derivative_functions(chain, jacobians=opts["jacobians"], regressor=True, layout=layout)
    for d in ders:
        out = _call(libraries[key], d, slots, T)
        if d.spec.kind == "jacobian":
            ref = gidsym.jacobian(chain, d.spec.group, layout=layout, **arrays)
            assert tuple(ref["rows"]) == d.spec.rows and tuple(ref["columns"]) == d.spec.columns
            if layout == "dense":
                got = out[0].reshape(T, len(d.spec.columns), 6 * chain.n).transpose(0, 2, 1)  # column-major
                assert got.shape == ref["J"].shape
                assert rel_err(got, ref["J"]) <= 1e-12, d.spec.name
            else:
                assert rel_err(out[0], ref["values"]) <= 1e-12, d.spec.name
        else:
            ref = gidsym.regressor(chain, **arrays)
            assert tuple(ref["columns"]) == d.spec.columns
            if layout == "dense":
                Y = out[0].reshape(T, 10 * chain.n, 6 * chain.n).transpose(0, 2, 1)
                L = out[1]
            else:
                Y = np.zeros((T, 6 * chain.n, 10 * chain.n))
                sp = d.patterns["Y"]
                r, c = sp.get_triplet()
                Y[:, r, c] = out[0]
                L = np.zeros((T, 6 * chain.n))
                r, c = d.patterns["W_loads"].get_triplet()
                L[:, r] = out[1]
            assert rel_err(Y, ref["Y"]) <= 1e-12 and rel_err(L, ref["W_loads"]) <= 1e-12
            W = gidsym.evaluate(chain, "numpy", **arrays)
            rows = np.concatenate([W["F"], W["M"]], axis=-1).reshape(T, -1)
            assert rel_err(np.einsum("trc,c->tr", Y, ref["pi"]) + L, rows) <= 1e-8  # |q| = 1 to 9 digits


def test_nan_frames_stay_local_in_the_derivative_drivers(folders, libraries):
    chain, folder, opts = folders["dense"]
    T = 5
    arrays, slots = _inputs(chain, T)
    slots = {k: np.array(v, dtype=float) for k, v in slots.items()}
    clean = {k: v.copy() for k, v in slots.items()}
    slots["p"][2, 1, 0] = np.nan  # every output depends on p (W_loads on p and the cops only)
    slots["qdot"][2, 1, 0] = np.nan
    for d in folder_derivatives.derivative_functions(chain, jacobians=["kinematics"], regressor=True):
        a = _call(libraries["dense"], d, slots, T)
        b = _call(libraries["dense"], d, clean, T)
        for x, y in zip(a, b):
            assert np.isnan(x[2]).any()
            keep = [0, 1, 3, 4]
            assert np.array_equal(x[keep], y[keep])


def test_header_lists_rows_columns_and_the_pattern(folders):
    chain, folder, opts = folders["sparse"]
    header = (folder / f"{chain.name}_derivatives.h").read_text()
    for d in folder_derivatives.derivative_specs(chain, jacobians=opts["jacobians"], regressor=True):
        block = header[header.index(f" * {d.name}: "):]
        block = block[:block.index("*/")]
        listed = re.findall(r"\b\d+:(\S+)", block)
        assert listed == list(d.rows) + list(d.columns), d.name
    ref = gidsym.jacobian(chain, "bsp", layout="sparse", **c_folder.example_inputs(chain))

    def array(name):
        body = re.search(rf"static const casadi_int {name}\[\d+\] = \{{(.*?)\}};", header, re.S).group(1)
        return np.array([int(x) for x in body.replace(",", " ").split()])

    colind = array(f"{chain.name}_jacobian_bsp_J_colind")
    row = array(f"{chain.name}_jacobian_bsp_J_row")
    cols = np.repeat(np.arange(len(colind) - 1), np.diff(colind))
    assert np.array_equal(row, ref["row"]) and np.array_equal(cols, ref["col"])
    assert re.search(rf"{chain.name}_jacobian_bsp_SIZE_OUT_J = {len(row)}\b", header)
    dense = (folders["dense"][1] / "lower_limb_derivatives.h").read_text()
    assert re.search(r"lower_limb_jacobian_bsp_SIZE_OUT_J = 540\b", dense)  # 18 x 30


def test_derivative_options_are_checked():
    chain = gidsym.lower_limb()
    with pytest.raises(InputError, match="regressor needs entry 'quaternion'"):
        folder_derivatives.derivative_specs(chain, entry="motion", regressor=True)
    with pytest.raises(InputError, match="unknown group\\(s\\) 'legs': expected a comma-separated list"):
        folder_derivatives.parse_jacobians("bsp,legs")  # names the bad group (it did not: seen failing)
    with pytest.raises(InputError, match="jacobian-layout"):
        folder_derivatives.check_layout("csr")
    with pytest.raises(InputError, match="expected a comma-separated list"):
        folder_derivatives.parse_jacobians("")  # --jacobians '' is not "no Jacobians"
    assert folder_derivatives.parse_jacobians(None) == []
    unloaded = gidsym.Chain([gidsym.Segment("a", mass=1.0, com=(0, -0.1, 0), inertia=np.eye(3) * 0.01, loads=())],
                            name="unloaded")  # no load: the loads Jacobian would have no column (zero-size C arrays)
    with pytest.raises(InputError, match=r"--jacobians loads: chain 'unloaded' has no load"):
        c_folder.folder_sources(unloaded, jacobians=["bsp", "loads"])
    with pytest.raises(InputError, match=r"--jacobian-layout sparse: .*add --jacobians GROUP,\.\.\. or --regressor"):
        c_folder.folder_sources(chain, jacobian_layout="sparse")  # an option without effect is not ignored
    with pytest.raises(InputError, match=r"exceed MATLAB's 63 characters; choose a shorter C prefix with --name"):
        c_folder.folder_sources(chain, name="a" * 40, jacobians=["kinematics"], mex=True)
    assert "b" * 40 + "_mex.c" in c_folder.folder_sources(chain, name="b" * 40, jacobians=["loads"], mex=True)
    with pytest.raises(InputError, match=r"--mex: the gateway build_mex would be shadowed by .*choose another --name"):
        c_folder.folder_sources(chain, name="build", mex=True)  # build_mex.c next to the build script build_mex.m
    loaded = gidsym.Chain([gidsym.Segment("s", mass=1.0, com=(0, 0, 0), inertia=np.eye(3) * 0.01, loads=("l" * 60,))],
                          name="zz")  # slot cop_lll... of 64 characters: a C name, not a MATLAB field name
    with pytest.raises(InputError, match=r"--mex: the input field\(s\) cop_l+, grf_l+, grm_l+ exceed MATLAB's 63"):
        c_folder.folder_sources(loaded, mex=True)


def test_motion_entry_jacobians_pass_make_check(tmp_path):
    chain = gidsym.upper_limb()
    c_folder.write_folder(chain, tmp_path, entry="motion", jacobians=["kinematics", "gravity"])
    out = _check_ok(tmp_path)
    assert "upper_limb_jacobian_kinematics: " in out and out.strip().endswith("ok: 0 check(s) failed")
    cols = [c.name for c in jacobian_columns(chain, "kinematics", "motion")]
    assert any(".omega." in c for c in cols)


def test_generate_and_info_commands(tmp_path, capsys):
    out = tmp_path / "leg"
    assert main(["generate", "--preset", "lower_limb", "-o", str(out), "--jacobians", "bsp,loads", "--regressor",
                 "--jacobian-layout", "sparse"]) == 0
    for f in ("lower_limb_derivatives.h", "lower_limb_derivatives.c", "lower_limb_derivatives_batch.c", "lower_limb_check.c"):
        assert (out / f).is_file()
    assert "make -C" in capsys.readouterr().out
    assert main(["generate", "--preset", "lower_limb", "-o", str(out), "--jacobians", "bsp,hands"]) == 2
    assert "--jacobians 'bsp,hands'" in capsys.readouterr().err
    assert main(["info", "--preset", "lower_limb"]) == 0
    text = capsys.readouterr().out
    chain = gidsym.lower_limb()
    for group in ALL_GROUPS:
        assert f"lower_limb_jacobian_{group}: in p pddot q" in text
        for i, c in enumerate(jacobian_columns(chain, group)):
            assert f"{i}:{c.name}" in text
    assert "lower_limb_regressor: in p pddot q qdot qddot gravity cop_ground grf_ground grm_ground; out Y (18x30) " \
           "W_loads (18x1)" in text
    assert "0:foot.F.x" in text and "29:thigh.inertia_P.yz" in text


def test_every_new_file_says_it_is_generated_and_emission_is_deterministic():
    chain = gidsym.upper_limb()
    opts = dict(jacobians=["loads"], regressor=True, simd=True, mex=True, jacobian_layout="sparse")
    a, b = c_folder.folder_sources(chain, **opts), c_folder.folder_sources(chain, **opts)
    assert a == b
    new = set(a) - set(c_folder.folder_sources(chain))
    assert new == {"upper_limb_derivatives.h", "upper_limb_derivatives.c", "upper_limb_derivatives_batch.c",
                   "upper_limb_simd.h", "upper_limb_simd.c", "upper_limb_check.c", "upper_limb_mex.c",
                   "upper_limb_jacobian_loads_mex.c", "upper_limb_regressor_mex.c", "build_mex.m"}
    for name in new:
        head = "\n".join(a[name].splitlines()[:3])
        assert "GENERATED FILE: DO NOT EDIT" in head and chain.content_hash() in head, name
        assert re.search(r"gidsym/codegen/templates/\S+\.j2", head), name


#: Option combinations the other tests of this file do not build on their own (each a few
#: seconds): `make check` of a folder with only a regressor failed -Werror=unused-const-variable
#: (gidsym_size, gidsym_per_frame: used by the Jacobian and SIMD checks only; seen failing).
COMBINATIONS = {
    "regressor": dict(regressor=True),
    "regressor-sparse": dict(regressor=True, jacobian_layout="sparse"),
    "jacobians": dict(jacobians=["loads"]),
    "jacobians-sparse": dict(jacobians=["bsp"], jacobian_layout="sparse"),
    "simd": dict(simd=True),
    "mex": dict(mex=True),
    "mex-regressor-sparse": dict(mex=True, regressor=True, jacobian_layout="sparse"),
}


@pytest.mark.parametrize("key", sorted(COMBINATIONS))
def test_every_option_combination_builds_strictly(key, tmp_path):
    """The folder of each combination builds with the strict flags (every C file: `make all`,
    `make check` where there is a self-test, which must pass; the MEX gateways compiled against
    Octave's mex.h with the same flags when Octave's headers are installed)."""
    opts = COMBINATIONS[key]
    chain = gidsym.lower_limb()
    c_folder.write_folder(chain, tmp_path, **opts)
    res = _make(tmp_path, "all")
    assert res.returncode == 0 and "warning" not in res.stderr.lower(), res.stdout + res.stderr
    has_check = (tmp_path / "lower_limb_check.c").is_file()
    assert has_check == bool(opts.get("regressor") or opts.get("jacobians") or opts.get("simd"))
    if has_check:
        out = _check_ok(tmp_path)
        assert out.strip().endswith("ok: 0 check(s) failed"), out
        if opts.get("simd"):
            assert "ok" in _check_ok(tmp_path, STRICT + " -DGIDSYM_SIMD")
    if opts.get("mex"):
        mkoct = shutil.which("mkoctfile")
        if mkoct is None:
            pytest.skip("mkoctfile (Octave's headers) not installed: the gateways' strict compile is not run")
        inc = subprocess.run([mkoct, "-p", "INCFLAGS"], capture_output=True, text=True, check=True).stdout.split()
        gateways = sorted(tmp_path.glob("*_mex.c"))
        assert len(gateways) == 1 + bool(opts.get("regressor"))
        for g in gateways:
            res = subprocess.run(["cc", *STRICT.split(), "-fsyntax-only", *inc, f"-I{tmp_path}", str(g)],
                                 capture_output=True, text=True)
            assert res.returncode == 0 and not res.stderr, g.name + res.stderr


@pytest.mark.parametrize("entry", ["quaternion", "motion"])
@pytest.mark.parametrize("form", ["lean", "paper"])
@pytest.mark.parametrize("preset", ["lower_limb", "upper_limb", "full_body"])
def test_fresh_folder_passes_its_self_test_for_every_preset_form_and_entry(preset, form, entry, tmp_path):
    """`gidsym generate --preset P --form F --entry E --regressor` (quaternion entry) passes its
    own `make check`. The paper form's regressor identity failed (1.06e-9 > 7.2e-10 for the lower
    limb: seen failing) because the example's rates, rounded to 9 digits, are off the unit-norm
    manifold by ~1e-9, where the paper form differs from Y pi + W_loads; the check now makes them
    consistent (q.qdot = 0, q.qddot + |qdot|^2 = 0) and the identity holds to rounding."""
    opts = dict(regressor=True) if entry == "quaternion" else dict(jacobians=["gravity"])
    c_folder.write_folder(gidsym.preset(preset), tmp_path, entry=entry, form=form, **opts)
    out = _check_ok(tmp_path, "-std=c99 -Wall -Wextra -Werror -pedantic -O0")
    assert out.strip().endswith("ok: 0 check(s) failed"), out
    if entry == "quaternion":
        m = re.search(r"_regressor: max \|Y pi \+ W_loads - W\| = (\S+) at row \d+ \(tolerance (\S+)\): ok", out)
        assert m and float(m.group(1)) < 1e-3 * float(m.group(2)), out  # rounding, far below the tolerance


def _uno(name="uno"):
    return gidsym.Chain([gidsym.Segment("a", mass=2.0, com=(0, -0.1, 0), inertia=np.eye(3) * 0.01)], name=name)


MEX_API_NAMES = ["mex", "mexFunction", "mxArray", "mwSize", "mwIndex", "mexErrMsgIdAndTxt", "mxMalloc",
                 "mxCreateDoubleMatrix", "real_T", "int32_T", "bool", "true", "int64_t", "uint8_t", "INT32_MAX",
                 "PRId64", "HAVE_OCTAVE", "MATLAB_MEX_FILE", "Matrix"]


def test_mex_api_names_are_refused_with_mex_only():
    """A chain or --name mex, mexFunction, mxArray... passed --mex generation and the gateway did
    not compile (NAME.h's declarations against mex.h's; mex.h of the folder shadowing the API's:
    seen failing). A ChainError at generation now; the same name without --mex is a valid prefix."""
    for bad in MEX_API_NAMES:
        with pytest.raises(gidsym.ChainError, match=rf"C name \(name= / --name\) '{bad}' is an identifier of the "
                                                    r"MATLAB / Octave MEX API.*choose another name"):
            c_folder.folder_sources(_uno(), name=bad, mex=True)
        with pytest.raises(gidsym.ChainError, match=rf"chain name \(the chain file's 'name' field.*\) '{bad}' is an "
                                                    "identifier of the MATLAB"):
            c_folder.folder_sources(_uno(bad), mex=True)
    assert "mex.h" in c_folder.folder_sources(_uno(), name="mex") and "bool.h" in c_folder.folder_sources(_uno("bool"))
    for ok in ("mexproto", "mexican", "mixer", "in", "w", "Mex_leg"):  # not the API's (mexproto.h: found beside mex.h)
        assert f"{ok}_mex.c" in c_folder.folder_sources(_uno(), name=ok, mex=True)
