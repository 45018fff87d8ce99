"""The MATLAB / GNU Octave gateways (gidsym generate --mex), built and run with GNU Octave:
build_mex.m builds them, NAME_mex equals gidsym.evaluate to 1e-12 (NaN frames local, BSP
overrides), the Jacobian and regressor gateways equal gidsym.jacobian / gidsym.regressor, bad
input raises errors with identifiers. Skipped only when Octave is not installed (CI installs
it: .ci/run, which sets GIDSYM_REQUIRE_OCTAVE=1 so that a missing Octave fails instead)."""

import os
import shutil
import subprocess

import numpy as np
import pytest

import gidsym
from gidsym.codegen import folder as c_folder
from gidsym.reference.cases import rel_err

OCTAVE = shutil.which("octave-cli") or shutil.which("octave")
if OCTAVE is None and os.environ.get("GIDSYM_REQUIRE_OCTAVE") == "1":
    raise RuntimeError("GIDSYM_REQUIRE_OCTAVE=1 but GNU Octave is not installed: the MEX tests cannot run")
pytestmark = pytest.mark.skipif(OCTAVE is None, reason="GNU Octave is not installed (apt-get install octave "
                                                        "liboctave-dev; .ci/run installs it)")
T = 7

HELPERS = """1;
function x = rd(f, d)
  fid = fopen(f, 'r'); x = fread(fid, Inf, 'double'); fclose(fid); x = reshape(x, d);
end
function wr(f, x)
  fid = fopen(f, 'w'); fwrite(fid, x(:), 'double'); fclose(fid);
end
"""


def _octave(folder, script, name="case.m"):
    (folder / name).write_text(HELPERS + script)
    res = subprocess.run([OCTAVE, "--norc", "--quiet", "--no-window-system", name], cwd=folder,
                         capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stdout + res.stderr
    return res.stdout


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    chain = gidsym.lower_limb()
    folder = tmp_path_factory.mktemp("mex")
    c_folder.write_folder(chain, folder, jacobians=["bsp"], regressor=True, mex=True)
    _octave(folder, "build_mex();\n", "build.m")
    for f in ("lower_limb_mex", "lower_limb_jacobian_bsp_mex", "lower_limb_regressor_mex"):
        assert list(folder.glob(f"{f}.mex*")), f
    return chain, folder


def _dims(chain, name, a):
    """The MATLAB size of the batch array a: its C-order axes reversed (frame last)."""
    return "[" + " ".join(str(x) for x in reversed(a.shape)) + "]" if a.ndim > 1 else f"[{a.size} 1]"


def _write_inputs(chain, folder, arrays):
    lines = ["in = struct();"]
    for k, v in arrays.items():
        a = np.ascontiguousarray(v, dtype=float)
        a.tofile(folder / f"{k}.bin")
        lines.append(f"in.{k} = rd('{k}.bin', {_dims(chain, k, a)});")
    return "\n".join(lines) + "\n"


def _read(folder, name, shape):
    return np.fromfile(folder / f"{name}.bin").reshape(shape)


def _arrays(chain):
    arrays = c_folder.example_inputs(chain, T=T)
    arrays["p"][3, 1, 2] = np.nan  # a missing frame
    for k in ("cop", "grf", "grm"):  # frame 5: swing (no contact)
        arrays[f"{k}_ground"][5] = np.nan if k == "cop" else 0.0
    return arrays


def test_mex_equals_evaluate_nan_frames_local(built):
    chain, folder = built
    arrays = _arrays(chain)
    rng = np.random.default_rng(5)
    mass = chain.bsp_arrays()["mass"] * 1.1
    com = chain.bsp_arrays()["com"] + rng.uniform(-0.01, 0.01, (chain.n, 3))
    inertia = chain.bsp_arrays()["inertia"] * 0.9
    script = _write_inputs(chain, folder, arrays)
    script += "out = lower_limb_mex(in);\nwr('F.bin', out.F); wr('M.bin', out.M);\n"
    script += "printf('%d %d %d\\n', size(out.F));\n"
    script += _write_inputs(chain, folder, {"mass": mass, "com": com, "inertia": inertia}).replace("in = struct();\n", "")
    script += "out = lower_limb_mex(in);\nwr('F2.bin', out.F); wr('M2.bin', out.M);\n"
    stdout = _octave(folder, script)
    assert stdout.split() == ["3", "3", str(T)]
    ref = gidsym.evaluate(chain, **arrays)
    ref2 = gidsym.evaluate(chain, mass=mass, com=com, inertia=inertia, **arrays)
    for key, r in (("", ref), ("2", ref2)):
        F, M = _read(folder, f"F{key}", (T, chain.n, 3)), _read(folder, f"M{key}", (T, chain.n, 3))
        ok = [t for t in range(T) if t != 3]
        assert np.isnan(M[3]).any() and np.all(np.isfinite(M[ok])) and np.all(np.isfinite(F[5]))
        assert rel_err(F[ok], r["F"][ok]) <= 1e-12 and rel_err(M[ok], r["M"][ok]) <= 1e-12
        assert np.array_equal(np.isnan(M), np.isnan(r["M"]))
    assert rel_err(_read(folder, "M2", (T, chain.n, 3))[0], ref["M"][0]) > 1e-3  # the overrides were used


def test_mex_jacobian_and_regressor_equal_python(built):
    chain, folder = built
    arrays = c_folder.example_inputs(chain, T=T)
    script = _write_inputs(chain, folder, arrays)
    script += ("j = lower_limb_jacobian_bsp_mex(in);\nwr('J.bin', j.J);\nprintf('%d %d %d\\n', size(j.J));\n"
               "printf('%s\\n', j.columns{:});\nprintf('%s\\n', j.rows{:});\n"
               "r = lower_limb_regressor_mex(in);\nwr('Y.bin', r.Y); wr('L.bin', r.W_loads);\n"
               "printf('%d %d\\n', size(r.W_loads));\n")
    out = _octave(folder, script).split("\n")
    n6 = 6 * chain.n
    ref = gidsym.jacobian(chain, "bsp", **arrays)
    k = len(ref["columns"])
    assert out[0].split() == [str(n6), str(k), str(T)]
    assert out[1:1 + k] == ref["columns"] and out[1 + k:1 + k + n6] == ref["rows"]
    J = _read(folder, "J", (T, k, n6)).transpose(0, 2, 1)
    assert rel_err(J, ref["J"]) <= 1e-12
    reg = gidsym.regressor(chain, **arrays)
    Y = _read(folder, "Y", (T, 10 * chain.n, n6)).transpose(0, 2, 1)
    assert rel_err(Y, reg["Y"]) <= 1e-12 and rel_err(_read(folder, "L", (T, n6)), reg["W_loads"]) <= 1e-12
    assert out[1 + k + n6].split() == [str(n6), str(T)]


BAD = [  # (Octave statements making in2 from in, identifier, part of the message)
    ("in2 = rmfield(in, 'qdot');", "missingField", "missing field in.qdot"),
    ("in2 = in; in2.pdot = in.p;", "unknownField", "unknown field in.pdot"),
    ("in2 = in; in2.p = single(in.p);", "badClass", "in.p: expected a full double array, got single"),
    ("in2 = in; in2.q = int8(in.q);", "badClass", "got int8"),
    ("in2 = in; in2.p = complex(in.p, 1);", "notReal", "in.p: expected real numbers"),
    ("in2 = in; in2.p = in.p(:, 1:2, :);", "badSize", "in.p: expected size [3, 3, T] (frames last), got [3, 2, 7]"),
    ("in2 = in; in2.p = permute(in.p, [3 2 1]);", "badSize", "expected size [3, 3, T]"),
    ("in2 = in; in2.qdot = in.qdot(:, :, 1:4);", "badSize", "in.qdot has 4 frames, in.p has 7"),
    ("in2 = in; in2.cop_ground = in.cop_ground(:, 1:3);", "badSize", "in.cop_ground has 3 frames"),
    ("in2 = in; in2.q(:, 2, 4) = 1.1 * in.q(:, 2, 4);", "notUnitQuaternion", "segment 'shank', frame 4 (1-based): "
     "quaternion norm 1.1"),
    ("in2 = in; in2.gravity = [0; NaN; -9.81];", "badValue", "in.gravity: expected finite values"),
    ("in2 = in; in2.gravity = [0; -9.81];", "badSize", "in.gravity: expected 3 values"),
    ("in2 = in; in2.mass = [1 2];", "badSize", "in.mass: expected 3 values"),
    ("in2 = in; in2.mass = [1 -2 3];", "badValue", "segment 'shank': negative mass"),
    # a NaN BSP names its segment, as Python does (it did not)
    ("in2 = in; in2.mass = [1 NaN 3];", "badValue", "in.mass, segment 'shank': expected finite values (kg)"),
    ("in2 = in; in2.com = zeros(3, 3); in2.com(2, 3) = Inf;", "badValue",
     "in.com, segment 'thigh': expected finite values (m, SCS from P_i)"),
    ("in2 = in; in2.inertia = repmat(eye(3), [1 1 3]); in2.inertia(3, 3, 1) = NaN;", "badValue",
     "in.inertia, segment 'foot': expected finite values"),
    ("in2 = in; I = repmat(eye(3), [1 1 3]); I(1, 2, 3) = 0.5; in2.inertia = I;", "badValue",
     "in.inertia, segment 'thigh': not symmetric"),
    ("in2 = in; in2.cop = in.cop_ground;", "badValue", "in.cop_ground given twice"),
    ("in2 = in; in2.gravity = sparse([0; 0; -9.81]);", "badClass",
     "in.gravity: expected a full double array, got a sparse double"),
    ("in2 = in; in2.inertia = repmat(-0.01 * eye(3), [1 1 3]);", "badValue",
     "in.inertia, segment 'foot': not a physical inertia tensor: principal moments [-0.01, -0.01, -0.01] kg*m^2"),
    ("in2 = in; in2.inertia = repmat(eye(3), [1 1 3]); in2.inertia(:, :, 2) = diag([0.01 0.01 0.03]);", "badValue",
     "in.inertia, segment 'shank': not a physical inertia tensor: principal moments [0.01, 0.01, 0.03] kg*m^2 "
     "must be >= 0 and satisfy I1 + I2 >= I3"),
    ("in2 = 5;", "usage", "usage: out = lower_limb_mex(in)"),
]


def test_mex_refuses_bad_input_with_identifiers(built):
    chain, folder = built
    arrays = c_folder.example_inputs(chain, T=T)
    script = _write_inputs(chain, folder, arrays)
    for k, (make, _, _) in enumerate(BAD):
        script += (f"{make}\ntry\n  lower_limb_mex(in2);\n  printf('case {k}: no error\\n');\ncatch e\n"
                   f"  printf('case {k}: %s | %s\\n', e.identifier, e.message);\nend\n")
    lines = [ln for ln in _octave(folder, script).splitlines() if ln.startswith("case ")]
    assert len(lines) == len(BAD), lines
    for k, (make, ident, msg) in enumerate(BAD):
        assert lines[k].startswith(f"case {k}: gidsym:lower_limb:{ident} | "), (make, lines[k])
        assert msg in lines[k], (make, lines[k])


def test_mex_of_a_chain_with_free_bsps_needs_them(tmp_path):
    chain = gidsym.Chain([gidsym.Segment("a", mass="free", com=(0, -0.1, 0), inertia=np.eye(3) * 0.01),
                          gidsym.Segment("b", mass=2.0, com="free", inertia="free")], name="freeleg")
    c_folder.write_folder(chain, tmp_path, mex=True)
    _octave(tmp_path, "build_mex();\n", "build.m")
    arrays = c_folder.example_inputs(chain, T=3)
    bsp = {"mass": np.array([1.5, 2.0]), "com": np.array([[0, -0.1, 0], [0.01, -0.2, 0.0]]),
           "inertia": np.array([np.eye(3) * 0.01, np.diag([0.02, 0.01, 0.02])])}
    script = _write_inputs(chain, tmp_path, arrays)
    script += ("try\n  freeleg_mex(in);\ncatch e\n  printf('%s | %s\\n', e.identifier, e.message);\nend\n"
               "in.mass = [1.5 2];\ntry\n  freeleg_mex(in);\ncatch e\n  printf('%s | %s\\n', e.identifier, e.message);\nend\n")
    script += _write_inputs(chain, tmp_path, bsp).replace("in = struct();\n", "")
    script += "out = freeleg_mex(in); wr('M.bin', out.M);\n"
    out = _octave(tmp_path, script)
    first, second = out.splitlines()[:2]  # Octave puts the function's name before the message, MATLAB not
    assert first.startswith("gidsym:freeleg:missingField | ") and second.startswith("gidsym:freeleg:missingField | ")
    assert "segment 'a': field 'mass' is declared free in chain 'freeleg'; give in.mass" in first
    assert "segment 'b': field 'com' is declared free" in second
    ref = gidsym.evaluate(chain, **bsp, **arrays)
    assert rel_err(_read(tmp_path, "M", (3, 2, 3)), ref["M"]) <= 1e-12


def test_mex_sparse_jacobian_of_a_tree_with_named_loads(tmp_path):
    """A tree whose loads are named (cop_pa, grf_hand ...: the batch names) and the sparse
    layout: out.J [nnz, T] with out.J_row / out.J_col (1-based) as gidsym.jacobian's sparse
    values, row and col."""
    from gidsym.reference.cases import random_tree

    chain = random_tree(np.random.default_rng(11))
    c_folder.write_folder(chain, tmp_path, jacobians=["loads"], jacobian_layout="sparse", mex=True)
    _octave(tmp_path, "build_mex();\n", "build.m")
    arrays = c_folder.example_inputs(chain, T=4)
    assert {"cop_pa", "grf_pb", "grm_hand"} <= set(arrays)
    script = _write_inputs(chain, tmp_path, arrays)
    fn = f"{chain.name}_jacobian_loads_mex"
    script += (f"j = {fn}(in);\nwr('J.bin', j.J); wr('R.bin', j.J_row); wr('C.bin', j.J_col);\n"
               "printf('%d %d\\n', size(j.J));\n")
    out = _octave(tmp_path, script)
    ref = gidsym.jacobian(chain, "loads", layout="sparse", **arrays)
    nnz = ref["values"].shape[1]
    assert out.split() == [str(nnz), "4"]
    assert rel_err(_read(tmp_path, "J", (4, nnz)), ref["values"]) <= 1e-12
    assert np.array_equal(_read(tmp_path, "R", (nnz,)), ref["row"] + 1)
    assert np.array_equal(_read(tmp_path, "C", (nnz,)), ref["col"] + 1)


def test_mex_usage_and_the_regressor_takes_the_same_struct(built):
    """Two outputs asked for: a usage error with an identifier (not Octave's own); the
    regressor gateway accepts in.mass, in.com, in.inertia (as gidsym.regressor: it does not
    use them), so one struct serves every gateway of the folder."""
    chain, folder = built
    arrays = c_folder.example_inputs(chain, T=T)
    bsp = chain.bsp_arrays()
    script = _write_inputs(chain, folder, arrays)
    script += ("try\n  [o1, o2] = lower_limb_mex(in);\n  printf('no error\\n');\ncatch e\n"
               "  printf('%s | %s\\n', e.identifier, e.message);\nend\n"
               "r0 = lower_limb_regressor_mex(in);\n")
    script += _write_inputs(chain, folder, {k: bsp[k] for k in ("mass", "com")}).replace("in = struct();\n", "")
    script += "in.inertia = repmat(eye(3), [1 1 3]);\n"
    script += ("try\n  r = lower_limb_regressor_mex(in);\n  printf('same %d\\n', isequal(r.Y, r0.Y));\ncatch e\n"
               "  printf('%s | %s\\n', e.identifier, e.message);\nend\n")
    first, second = _octave(folder, script).splitlines()[:2]
    assert first.startswith("gidsym:lower_limb:usage | ") and "one output" in first, first
    assert second == "same 1", second


def _unit(arrays):
    """The arrays with exactly normalised quaternions: Y π + W_loads is the wrench for unit ones
    (gidsym.derivatives.regressor); the example's are rounded."""
    arrays = dict(arrays)
    q = np.asarray(arrays["q"], dtype=float)
    arrays["q"] = q / np.linalg.norm(q, axis=-1, keepdims=True)
    return arrays


def _wrench(r):
    """gidsym.evaluate's F, M (T, n, 3) as the regressor's rows (T, 6n): per segment F x y z, M x y z."""
    return np.concatenate([r["F"], r["M"]], axis=2).reshape(r["F"].shape[0], -1)


def test_mex_regressor_gives_pi_so_that_y_pi_plus_w_loads_is_the_wrench(built):
    """out.pi [10n, 1] is gidsym.regressor's pi exactly (the chain's BSPs, then in.mass, in.com,
    in.inertia given), named as out.columns; Y(:, :, t) pi + W_loads(:, t) computed in Octave
    equals gidsym.evaluate's wrench to 1e-12 relative (of the wrench's largest entry)."""
    chain, folder = built
    arrays = _unit(c_folder.example_inputs(chain, T=T))
    n6, n10 = 6 * chain.n, 10 * chain.n
    rng = np.random.default_rng(8)
    bsp = {"mass": chain.bsp_arrays()["mass"] * 0.8,
           "com": chain.bsp_arrays()["com"] + rng.uniform(-0.02, 0.02, (chain.n, 3)),
           "inertia": chain.bsp_arrays()["inertia"] * 1.2}
    script = _write_inputs(chain, folder, arrays)
    check = ("W = zeros({n6}, {T});\nfor t = 1:{T}\n  W(:, t) = r.Y(:, :, t) * r.pi + r.W_loads(:, t);\nend\n"
             "wr('W{k}.bin', W); wr('pi{k}.bin', r.pi); printf('%d %d\\n', size(r.pi)); "
             "printf('%d\\n', isequal(r.columns, reshape(r.columns, [], 1)));\n")
    script += "r = lower_limb_regressor_mex(in);\n" + check.format(n6=n6, T=T, k="0")
    script += _write_inputs(chain, folder, bsp).replace("in = struct();\n", "")
    script += "r = lower_limb_regressor_mex(in);\n" + check.format(n6=n6, T=T, k="1")
    out = _octave(folder, script).split()
    assert out == [str(n10), "1", "1"] * 2
    for k, extra in (("0", {}), ("1", bsp)):
        reg = gidsym.regressor(chain, **extra, **arrays)
        pi = _read(folder, f"pi{k}", (n10,))
        assert np.array_equal(pi, reg["pi"]), k
        ref = _wrench(gidsym.evaluate(chain, **extra, **arrays))
        assert rel_err(_read(folder, f"W{k}", (T, n6)), ref) <= 1e-12, k
    assert not np.array_equal(_read(folder, "pi1", (n10,)), _read(folder, "pi0", (n10,)))  # the overrides were used


def test_mex_regressor_pi_of_free_bsps_is_nan_and_bsps_are_checked(tmp_path):
    """A chain with free BSPs: out.pi is NaN for the segments with a free parameter not given
    (as gidsym.regressor's pi, NaN included), and the BSPs given to the regressor's gateway are
    checked as in the model's (a negative mass is a badValue error)."""
    chain = gidsym.Chain([gidsym.Segment("a", mass="free", com=(0, -0.1, 0), inertia=np.eye(3) * 0.01),
                          gidsym.Segment("b", mass=2.0, com=(0.01, -0.2, 0.0), inertia=np.eye(3) * 0.02),
                          gidsym.Segment("c", mass=1.0, com="free", inertia="free")], name="freereg")
    c_folder.write_folder(chain, tmp_path, regressor=True, mex=True)
    _octave(tmp_path, "build_mex();\n", "build.m")
    arrays = _unit(c_folder.example_inputs(chain, T=3))
    script = _write_inputs(chain, tmp_path, arrays)
    script += ("r = freereg_regressor_mex(in); wr('pi0.bin', r.pi);\nin.mass = [1.5 2 1];\n"
               "r = freereg_regressor_mex(in); wr('pi1.bin', r.pi);\nin.mass = [1.5 -2 1];\n"
               "try\n  freereg_regressor_mex(in);\n  printf('no error\\n');\ncatch e\n"
               "  printf('%s | %s\\n', e.identifier, e.message);\nend\n")
    out = _octave(tmp_path, script)
    assert out.startswith("gidsym:freereg_regressor:badValue | ") and "segment 'b': negative mass" in out, out
    for k, extra in (("0", {}), ("1", {"mass": np.array([1.5, 2.0, 1.0])})):
        pi = _read(tmp_path, f"pi{k}", (30,))
        ref = gidsym.regressor(chain, **extra, **arrays)["pi"]
        assert np.array_equal(pi, ref, equal_nan=True), k
        assert np.isnan(pi[20:]).all() and np.isfinite(pi[10:20]).all()
    assert np.isnan(_read(tmp_path, "pi0", (30,))[:10]).all() and np.isfinite(_read(tmp_path, "pi1", (30,))[:10]).all()


def test_every_identifier_of_octaves_mex_h_is_refused_as_a_mex_folder_name(tmp_path):
    """Every macro, typedef and function that `#include "mex.h"` brings (Octave's headers, read
    with the compiler: -dM, -aux-info, the typedefs of the preprocessed text) is refused as the C
    prefix of a folder with --mex, by the C name rules or the MEX ones (gidsym.codegen.names:
    a static list, since generation cannot read MATLAB's headers): a name the gateway's own
    includes declare would not build."""
    import re

    from gidsym.codegen import names

    mkoct, cc = shutil.which("mkoctfile"), shutil.which("cc") or shutil.which("gcc")
    if mkoct is None or cc is None:
        pytest.skip("mkoctfile or a C compiler is missing")
    inc = subprocess.run([mkoct, "-p", "INCFLAGS"], capture_output=True, text=True, check=True).stdout.split()
    (tmp_path / "probe.c").write_text('#include "mex.h"\n')
    run = dict(cwd=tmp_path, capture_output=True, text=True, check=True)
    macros = subprocess.run([cc, "-std=c99", "-E", "-dM", *inc, "probe.c"], **run).stdout
    text = subprocess.run([cc, "-std=c99", "-E", "-P", *inc, "probe.c"], **run).stdout
    subprocess.run([cc, "-std=c99", "-c", *inc, "-aux-info", "aux.txt", "-o", "probe.o", "probe.c"], **run)
    found = set(re.findall(r"^#define (\w+)", macros, re.M))
    found |= set(re.findall(r"\btypedef\s[^;{}]*?\b(\w+)\s*;", text))
    found |= set(re.findall(r"\btypedef\s+(?:struct|union|enum)\b[^;{}]*\{[^{}]*\}\s*(\w+)\s*;", text))
    found |= set(re.findall(r"\b(\w+) \(", (tmp_path / "aux.txt").read_text()))
    found = {x for x in found if not x.startswith("_") and x not in names.NOT_IDENTIFIERS}
    assert {"mxArray", "mwSize", "mexFunction", "mexErrMsgIdAndTxt", "bool", "int64_t"} <= found, sorted(found)[:50]
    accepted = []
    for x in sorted(found):
        try:
            names.check_identifier("C name", x)
            names.check_folder_name("C name", x, mex=True)
        except ValueError:
            continue
        accepted.append(x)
    assert not accepted, f"identifiers of mex.h accepted as a --mex folder's C prefix: {accepted}"
