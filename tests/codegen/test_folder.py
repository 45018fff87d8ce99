"""The standalone folder: strict C99 build with make (and CMake), the example program's output
against the Python solver, sanitizers, no CasADi dependency, no static mutable memory,
deterministic emission."""

import re
import shutil
import subprocess

import numpy as np
import pytest

import gidsym
from gidsym.reference.cases import random_tree, rel_err
from gidsym.codegen import folder as c_folder
from gidsym.core.signature import Signature

STRICT = "-std=c99 -Wall -Wextra -Werror -pedantic -Wmissing-prototypes -O2"
SANITIZE = ("-std=c99 -Wall -Wextra -Werror -pedantic -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all "
            "-fno-omit-frame-pointer")


def _chains():
    return {"lower_limb": gidsym.lower_limb(), "tree": random_tree(np.random.default_rng(11))}


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    out = {}
    for key, chain in _chains().items():
        d = tmp_path_factory.mktemp(key)
        c_folder.write_folder(chain, d)
        out[key] = (chain, d)
    return out


def _make(folder, cflags, ldflags=""):
    if shutil.which("make") is None:
        pytest.fail("make is needed to test the emitted Makefile (apt-get install make)")
    res = subprocess.run(["make", "-B", f"CFLAGS={cflags}", f"LDFLAGS={ldflags}", "example"], cwd=folder,
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "warning" not in (res.stdout + res.stderr).lower()


def _run_example(folder, exe="./example"):
    res = subprocess.run([exe, "example_input.csv"], cwd=folder, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert res.stderr == ""
    return res.stdout


def _read_csv_inputs(chain, folder):
    """The example input, mapped back to the batch interface by its column names."""
    lines = [ln for ln in (folder / "example_input.csv").read_text().splitlines() if not ln.startswith("#")]
    names = lines[0].split(",")
    table = np.array([[float(x) for x in ln.split(",")] for ln in lines[1:]])
    col = {nm: table[:, j] for j, nm in enumerate(names)}
    T = table.shape[0]
    arrays = {}
    for s in Signature(chain).inputs:
        if s.per_frame:
            comps = s.component_names(chain)
            arrays[s.name] = np.stack([col[c] for c in comps], axis=1).reshape((T, chain.n, s.rows) if s.per_segment else (T, 3))
    arrays["gravity"] = np.array([col["gravity.x"][0], col["gravity.y"][0], col["gravity.z"][0]])
    return arrays


def _parse_output(chain, text):
    lines = text.strip().splitlines()
    assert lines[0] == "frame,segment,F.x,F.y,F.z,M.x,M.y,M.z"
    rows = [ln.split(",") for ln in lines[1:]]
    T = len(rows) // chain.n
    F = np.empty((T, chain.n, 3))
    M = np.empty((T, chain.n, 3))
    for r in rows:
        t, i = int(r[0]), chain.names.index(r[1])
        F[t, i] = [float(x) for x in r[2:5]]
        M[t, i] = [float(x) for x in r[5:8]]
    return F, M


@pytest.mark.parametrize("key", ["lower_limb", "tree"])
def test_strict_build_and_example_matches_python(key, folders):
    chain, folder = folders[key]
    _make(folder, STRICT)
    F, M = _parse_output(chain, _run_example(folder))
    inputs = _read_csv_inputs(chain, folder)
    ref = gidsym.compile(chain)(**inputs)
    assert F.shape == ref["F"].shape == (c_folder.EXAMPLE_FRAMES, chain.n, 3)
    assert rel_err(F, ref["F"]) <= 1e-14 and rel_err(M, ref["M"]) <= 1e-14
    num = gidsym.evaluate(chain, "numpy", **inputs)
    assert rel_err(M, num["M"]) <= 1e-12


def test_example_unloaded_frames_like_python(folders):
    """A swing frame (cop NaN, grf = grm = 0: a force plate below its threshold) is finite in
    the C driver as in Python; a NaN cop with a force stays NaN in its frame only."""
    chain, folder = folders["lower_limb"]
    _make(folder, STRICT)
    lines = (folder / "example_input.csv").read_text().splitlines()
    header = [ln for ln in lines if not ln.startswith("#")][0].split(",")
    data = [ln.split(",") for ln in lines if not ln.startswith("#")][1:]
    for c in ("x", "y", "z"):
        data[1][header.index(f"ground.cop.{c}")] = "nan"  # frame 1: swing
        data[1][header.index(f"ground.grf.{c}")] = "0"
        data[1][header.index(f"ground.grm.{c}")] = "-0"
    data[2][header.index("ground.cop.y")] = "nan"  # frame 2: a force without a cop: missing data
    (folder / "swing.csv").write_text("\n".join([",".join(header)] + [",".join(r) for r in data]) + "\n")
    res = subprocess.run(["./example", "swing.csv"], cwd=folder, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    F, M = _parse_output(chain, res.stdout)
    arrays = _read_csv_inputs(chain, folder)
    for nm in ("cop", "grf", "grm"):
        arrays[f"{nm}_ground"][1] = 0.0
    arrays["cop_ground"][1] = [0.3, -0.2, 0.1]  # any finite point: a zero load has no effect
    num = gidsym.evaluate(chain, "numpy", **arrays)
    ok = [0, 1, 3]
    assert np.all(np.isfinite(M[ok])) and np.all(np.isnan(M[2]).any(axis=-1))
    assert rel_err(F[ok], num["F"][ok]) <= 1e-12 and rel_err(M[ok], num["M"][ok]) <= 1e-12
    arrays["cop_ground"][1] = np.nan
    arrays["cop_ground"][2, 1] = np.nan
    solver = gidsym.compile(chain)(**arrays)  # the Solver on the same frames
    assert np.array_equal(solver["M"], M, equal_nan=True) and np.array_equal(solver["F"], F, equal_nan=True)


def test_exported_symbols_are_declared_in_the_header(folders):
    """Every global symbol of the objects is declared in NAME.h (CasADi's helpers are static)."""
    if shutil.which("nm") is None:
        pytest.skip("nm (binutils) is not installed")
    chain, folder = folders["lower_limb"]
    _make(folder, STRICT)
    header = (folder / "lower_limb.h").read_text()
    for obj in ("lower_limb.o", "lower_limb_batch.o"):
        res = subprocess.run(["nm", "-g", "--defined-only", obj], cwd=folder, capture_output=True, text=True)
        assert res.returncode == 0, res.stderr
        symbols = [ln.split()[-1] for ln in res.stdout.splitlines() if ln.strip()]
        assert symbols and all(re.search(rf"\b{s}\b", header) for s in symbols), (obj, symbols)
        assert not any(s.endswith("__sq") for s in symbols)


def test_sanitizers(folders):
    chain, folder = folders["lower_limb"]
    _make(folder, SANITIZE, "-fsanitize=address,undefined")
    F, M = _parse_output(chain, _run_example(folder))
    ref = gidsym.compile(chain)(**_read_csv_inputs(chain, folder))
    assert rel_err(M, ref["M"]) <= 1e-14


def test_cmake_build(folders, tmp_path):
    if shutil.which("cmake") is None:
        pytest.skip("cmake is not installed: the CMakeLists.txt is not exercised")
    chain, folder = folders["lower_limb"]
    build = tmp_path / "build"
    for cmd in (["cmake", "-S", str(folder), "-B", str(build), "-DCMAKE_C_FLAGS=-Wall -Wextra -Werror -pedantic"],
                ["cmake", "--build", str(build)]):
        res = subprocess.run(cmd, capture_output=True, text=True)
        assert res.returncode == 0, res.stdout + res.stderr
    F, M = _parse_output(chain, _run_example(folder, str(build / "lower_limb_example")))
    assert rel_err(M, gidsym.compile(chain)(**_read_csv_inputs(chain, folder))["M"]) <= 1e-14


def test_standalone_and_reentrant(folders):
    """Only the C standard library and math.h; no static data but constants."""
    chain, folder = folders["tree"]
    allowed = {"<math.h>", "<stdio.h>", "<stdlib.h>", "<string.h>", f'"{chain.name}.h"'}
    for path in folder.iterdir():
        if path.suffix not in (".c", ".h"):
            continue
        text = path.read_text()
        includes = set(re.findall(r"#include\s+(\S+)", text))
        assert includes <= allowed, (path.name, includes - allowed)
        assert "casadi/" not in text
        for line in text.splitlines():
            if line.startswith("static") and path.name != "example.c":
                assert line.startswith("static const") or "(" in line, (path.name, line)
        for line in text.splitlines():  # file-scope variables are const
            m = re.match(r"^(?!static|extern|typedef|#|/\*| \*|\s|}|enum)\w", line)
            if m and path.suffix == ".c" and "(" not in line:
                assert line.startswith("const "), (path.name, line)


def test_every_file_says_it_is_generated(folders):
    chain, folder = folders["lower_limb"]
    for path in sorted(folder.iterdir()):
        if path.is_file() and path.name in c_folder.folder_sources(chain):
            head = "\n".join(path.read_text().splitlines()[:3])
            assert "GENERATED FILE: DO NOT EDIT" in head, path.name
            assert chain.content_hash() in head, path.name
            if path.name != "example_input.csv":
                assert re.search(r"gidsym/codegen/templates/\S+\.j2", head), path.name


def test_emission_is_deterministic_and_documents_slots():
    chain = gidsym.upper_limb()
    a, b = c_folder.folder_sources(chain), c_folder.folder_sources(chain)
    assert a == b
    assert "CasADi 3." not in a["upper_limb.c"]  # the version banner is normalised
    header = a["upper_limb.h"]
    for s in Signature(chain).inputs + Signature(chain, scs=True).outputs:
        row = re.search(rf"^ \*\s+\d+\s+{s.name}\s+(\S+)\s+(\d+)\s+(per frame|constant)\s+(\S+)\s+(\S+)\s", header, re.M)
        assert row, s.name
        assert row.group(1) == f"{s.rows}x{s.cols(chain.n)}" and int(row.group(2)) == s.size(chain.n)
        assert row.group(4) == s.frame and row.group(5) == s.unit


def test_names_that_would_break_the_c_code_are_refused():
    """A chain named like a C library function (sqrt, exit) would redefine it; one named
    'example' would overwrite example.c: one clear ChainError naming the field, before any gcc."""
    seg = gidsym.Segment("a", mass=2.0, com=(0, -0.1, 0), inertia=np.eye(3) * 0.01)
    for bad in ("sqrt", "exit", "printf", "example", "Example", "math", "stdio"):
        chain = gidsym.Chain([seg], name=bad)
        with pytest.raises(gidsym.ChainError, match=rf"chain name \(the chain file's 'name' field.*\) '{bad}' .*choose another"):
            c_folder.folder_sources(chain)
        with pytest.raises(gidsym.ChainError, match=rf"chain name .*'{bad}'"):
            gidsym.compile(chain)
        assert "ok_name.h" in c_folder.folder_sources(chain, name="ok_name")  # another C prefix works
    with pytest.raises(gidsym.ChainError, match=r"C name \(name= / --name\) 'example' would be the name of a file"):
        c_folder.folder_sources(gidsym.lower_limb(), name="example")
    with pytest.raises(gidsym.ChainError, match=r"C name \(name= / --name\) 'casadi_f' starts with a prefix reserved"):
        c_folder.folder_sources(gidsym.lower_limb(), name="casadi_f")


@pytest.mark.parametrize("bad", ["test", "all", "help", "install", "clean", "edit_cache", "rebuild_cache", "package",
                                 "package_source", "preinstall", "list_install_components", "depend", "ZERO_CHECK",
                                 "RUN_TESTS", "Install", "zero", "check", "run"])
def test_cmake_and_make_target_names_are_refused(bad):
    """--name test broke CMakeLists.txt ("The target name "test" is reserved when CTest testing is
    enabled", seen failing; likewise all, help, install, clean, edit_cache, package): a ChainError
    at generation naming the target, for the chain name as for --name; NAME_check must not be
    ZERO_CHECK either (ignoring case: one project file per target on Windows). The Makefile's own
    targets (check, run; all, clean, example) are refused too."""
    seg = gidsym.Segment("a", mass=2.0, com=(0, -0.1, 0), inertia=np.eye(3) * 0.01)
    why = "is a target of the folder's Makefile" if bad in ("check", "run") else "a name CMake reserves"
    with pytest.raises(gidsym.ChainError, match=rf"C name \(name= / --name\) '{bad}'.*{why}.*choose another name"):
        c_folder.folder_sources(gidsym.lower_limb(), name=bad)
    with pytest.raises(gidsym.ChainError, match=rf"chain name \(the chain file's 'name' field.*\) '{bad}'.*{why}"):
        c_folder.folder_sources(gidsym.Chain([seg], name=bad))
    if bad == "test":  # the compiled library has no CMakeLists.txt: its names are not refused
        assert gidsym.compile(gidsym.Chain([seg], name=bad)) is not None


def test_names_next_to_reserved_ones_build_with_cmake(tmp_path):
    """Names close to the reserved ones (tests, checks, zero_) are accepted and configure, build
    and pass ctest with CMake."""
    if shutil.which("cmake") is None:
        pytest.skip("cmake is not installed")
    c_folder.write_folder(gidsym.lower_limb(), tmp_path / "src", name="tests", regressor=True)
    build = tmp_path / "build"
    for cmd in (["cmake", "-S", str(tmp_path / "src"), "-B", str(build), "-DCMAKE_C_FLAGS=-Wall -Wextra -Werror -pedantic"],
                ["cmake", "--build", str(build)], ["ctest"]):
        res = subprocess.run(cmd, capture_output=True, text=True, cwd=build if cmd == ["ctest"] else None)
        assert res.returncode == 0, " ".join(cmd) + "\n" + res.stdout + res.stderr


def test_banner_hash_is_the_canonical_chain_hash(tmp_path):
    """The banner's hash is of chain.to_toml(), said so: not the sha256 of the file read."""
    import hashlib

    chain = gidsym.lower_limb()
    path = tmp_path / "leg.toml"
    path.write_text("# my lab's leg\n" + chain.to_toml())
    loaded = gidsym.Chain.load(path)
    canonical = hashlib.sha256(loaded.to_toml().encode()).hexdigest()
    head = c_folder.folder_sources(loaded)["lower_limb.h"].splitlines()[1]
    assert f"canonical chain sha256 {canonical}" in head
    assert hashlib.sha256(path.read_bytes()).hexdigest() not in head and "chain file sha256" not in head


def test_example_of_a_chain_with_free_bsps_says_so(tmp_path):
    """The example has no values for free BSPs (NAN defaults): it says so instead of printing NaN."""
    chain = gidsym.Chain([gidsym.Segment("a", mass="free", com=(0, -0.1, 0), inertia=np.eye(3) * 0.01),
                          gidsym.Segment("b", mass=2.0, com="free", inertia="free")], name="freeleg")
    c_folder.write_folder(chain, tmp_path)
    _make(tmp_path, STRICT)
    res = subprocess.run(["./example", "example_input.csv"], cwd=tmp_path, capture_output=True, text=True)
    assert res.returncode == 2 and res.stdout == ""
    assert "declares free body segment parameters (a.mass, b.com, b.inertia)" in res.stderr


def _asan_works(folder):
    """Whether gcc's -fsanitize=address (with LeakSanitizer) links and runs here."""
    probe = folder / "asan_probe.c"
    probe.write_text("#include <stdlib.h>\nint main(void) { free(malloc(8)); return 0; }\n")
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        return False
    res = subprocess.run([cc, "-fsanitize=address", "-o", "asan_probe", "asan_probe.c"], cwd=folder, capture_output=True)
    ok = res.returncode == 0 and subprocess.run(["./asan_probe"], cwd=folder, capture_output=True).returncode == 0
    for p in ("asan_probe.c", "asan_probe"):
        (folder / p).unlink(missing_ok=True)
    return ok


@pytest.mark.parametrize("entry", ["quaternion", "motion"])
def test_example_refuses_quaternions_that_are_not_of_unit_norm(entry, tmp_path):
    """The example printed wrong wrenches for a non-unit quaternion (exit 0; Python and the MEX
    refuse it: seen failing). Now it refuses the row naming its line, frame and segment (exit 1),
    with Python's tolerance (QUAT_NORM_TOL); a row within it, and a NaN (a missing frame), pass.
    The header says the C functions themselves do not check q."""
    from gidsym.backends.batch import QUAT_NORM_TOL

    chain = gidsym.lower_limb()
    c_folder.write_folder(chain, tmp_path, entry=entry)
    _make(tmp_path, STRICT)
    lines = (tmp_path / "example_input.csv").read_text().splitlines()
    header_at = next(i for i, ln in enumerate(lines) if not ln.startswith("#"))
    cols = lines[header_at].split(",")
    row = header_at + 3  # frame 2, line row + 1

    def case(key, edits):
        out = [ln.split(",") for ln in lines]
        for col, value in edits.items():
            out[row][cols.index(col)] = value(float(out[row][cols.index(col)]))
        (tmp_path / f"{key}.csv").write_text("\n".join(",".join(r) for r in out) + "\n")
        return subprocess.run(["./example", f"{key}.csv"], cwd=tmp_path, capture_output=True, text=True)

    quat = [f"shank.q.{c}" for c in "sxyz"]
    bad = {"off": {"shank.q.x": lambda x: repr(1.01 * x)}, "huge": {"shank.q.y": lambda x: "1e200"},
           "zero": {c: (lambda x: "0") for c in quat}}
    for key, edits in bad.items():
        res = case(key, edits)
        assert res.returncode == 1 and res.stdout == "", (key, res.returncode, res.stdout[:200])
        assert re.search(rf"^example: {key}.csv: line {row + 1} \(frame 2\), segment 'shank': quaternion norm \S+; "
                         rf"expected a unit quaternion \(\| \|q\| - 1 \| <= {QUAT_NORM_TOL:g}\)$", res.stderr), res.stderr
    res = case("within", {c: (lambda x: repr(x * (1 + 0.5 * QUAT_NORM_TOL))) for c in quat})
    assert res.returncode == 0 and res.stderr == "", res.stderr
    res = case("nan", {"shank.q.s": lambda x: "nan"})  # a missing frame: NaN wrenches in that frame only
    assert res.returncode == 0 and "nan" in res.stdout.lower(), res.stderr
    header = (tmp_path / "lower_limb.h").read_text()
    assert "The C functions do not check them: that is the caller's contract." in header


def test_example_refuses_rows_of_the_wrong_length_and_frees_on_every_exit(tmp_path):
    """issue 10 item 9: rows with 67 or 68 numbers, or a NUL after a full row, were read as if
    they had the expected count (columns shifted, exit 0); 10 of 13 error exits leaked. Now each
    bad row is refused naming the line and the counts (exit 1), and every exit frees (checked
    with LeakSanitizer where -fsanitize=address works)."""
    chain = gidsym.lower_limb()
    c_folder.write_folder(chain, tmp_path)
    asan = _asan_works(tmp_path)
    _make(tmp_path, SANITIZE if asan else STRICT, "-fsanitize=address,undefined" if asan else "")
    text = (tmp_path / "example_input.csv").read_text()
    lines = text.splitlines()
    header_at = next(i for i, ln in enumerate(lines) if not ln.startswith("#"))
    n_cols = len(lines[header_at].split(","))
    row = header_at + 1  # the first data row, line row + 1 of the file

    def with_row(new):
        out = list(lines)
        out[row] = new
        return "\n".join(out) + "\n"

    cases = {
        "extra1": (with_row(lines[row] + ",1.5"), rf"line {row + 1}: expected {n_cols} values, found {n_cols + 1}"),
        "extra2": (with_row(lines[row] + ",1.5,2"), rf"line {row + 1}: expected {n_cols} values, found {n_cols + 2}"),
        "short": (with_row(lines[row].rsplit(",", 1)[0]), rf"line {row + 1}: expected {n_cols} values, found {n_cols - 1}"),
        "trailing_comma": (with_row(lines[row] + ","), rf"line {row + 1}: expected {n_cols} values, found {n_cols + 1}"),
        "nul": (with_row(lines[row] + "\0"), rf"line {row + 1}: a NUL byte in the row"),
        "nul_then_values": (with_row(lines[row] + "\0" + ",3,4"),
                            rf"line {row + 1}: expected {n_cols} values, found {n_cols + 2}"),
        "not_a_number": (with_row(lines[row].replace(",", ",x", 1)), rf"line {row + 1}, column 2: not a number"),
        "header": (text.replace(lines[header_at], lines[header_at] + ",extra"),
                   rf"line {header_at + 1}: unexpected header"),
        "no_frames": ("\n".join(lines[:row]) + "\n", r"no frames read"),
        "empty": ("", r"no frames read"),
    }
    for key, (content, message) in cases.items():
        (tmp_path / f"{key}.csv").write_bytes(content.encode())
        res = subprocess.run(["./example", f"{key}.csv"], cwd=tmp_path, capture_output=True, text=True)
        assert res.returncode == 1 and res.stdout == "", (key, res.returncode, res.stdout[:200])
        assert re.search(message, res.stderr), (key, res.stderr)
        assert "LeakSanitizer" not in res.stderr and "ERROR" not in res.stderr, (key, res.stderr)
    res = subprocess.run(["./example", "missing.csv"], cwd=tmp_path, capture_output=True, text=True)
    assert res.returncode == 1 and "cannot open missing.csv" in res.stderr and "LeakSanitizer" not in res.stderr
    # the valid file is still read, and a full row stays a full row
    assert _run_example(tmp_path, "./example").count("\n") == 1 + c_folder.EXAMPLE_FRAMES * chain.n
    if not asan:
        pytest.skip("gcc's -fsanitize=address does not work here: the leak check of the error exits was not run "
                    "(the messages and exit codes were)")


#: issue 10 item 11: names that passed validation and then failed inside gcc (POSIX names that
#: <pthread.h>, <stdlib.h> under _POSIX_C_SOURCE and <immintrin.h> declare), and names of the
#: emitted code's own parameters and locals (a function "w" called where a local "w" hides it).
POSIX_NAMES = ("setenv", "unsetenv", "mkstemp", "mkdtemp", "posix_memalign", "clock_nanosleep", "clock_getcpuclockid",
               "CLOCK_PROCESS_CPUTIME_ID", "TIMER_ABSTIME", "SCHED_FIFO", "locale_t")
LOCAL_NAMES = ("w", "arg", "res", "in", "t0", "iw", "F", "read_line", "segment_names", "expected_header")


def _one_segment(name, **kw):
    return gidsym.Chain([gidsym.Segment("a", mass=2.0, com=(0, -0.1, 0), inertia=np.eye(3) * 0.01, loads=["g"])],
                        name=name, **kw)


@pytest.mark.parametrize("name", POSIX_NAMES + LOCAL_NAMES)
def test_c_library_and_template_names_build_or_are_refused_first(name, tmp_path):
    """Every name builds and runs, in the compiled library and in the standalone folder (the
    emitted code's own names carry the prefix gidsym_, the sources that include POSIX or
    intrinsics headers do not see the chain's header), or gives a ChainError naming the field
    before gcc runs; none fails inside gcc."""
    from gidsym.reference.cases import batch_inputs, smooth_motion

    chain = _one_segment(name)
    inp = batch_inputs(smooth_motion(chain, 9, np.random.default_rng(1)))
    ref = gidsym.evaluate(chain, "numpy", **inp)
    out = gidsym.compile(chain)(**inp)
    assert rel_err(out["M"], ref["M"]) <= 1e-12
    c_folder.write_folder(chain, tmp_path)
    _make(tmp_path, STRICT)
    F, M = _parse_output(chain, _run_example(tmp_path))
    assert rel_err(M, gidsym.compile(chain)(**_read_csv_inputs(chain, tmp_path))["M"]) <= 1e-14


def test_c_library_names_as_segment_and_load_names(tmp_path):
    """The same names as segment and load names (slots cop_<load>, CSV columns, comments):
    both ways round, compiled and standalone."""
    from gidsym.reference.cases import batch_inputs, smooth_motion

    for k, (seg_names, load_names) in enumerate(((POSIX_NAMES, LOCAL_NAMES), (LOCAL_NAMES, POSIX_NAMES))):
        loads = {i: [] for i in range(len(seg_names))}
        for j, ld in enumerate(load_names):
            loads[j % len(seg_names)].append(ld)
        segs = [gidsym.Segment(nm, mass=2.0, com=(0, -0.1, 0), inertia=np.eye(3) * 0.01,
                               parent=seg_names[i - 1] if i else None, loads=loads[i]) for i, nm in enumerate(seg_names)]
        chain = gidsym.Chain(segs, name=f"posixy{k}")
        inp = batch_inputs(smooth_motion(chain, 9, np.random.default_rng(2)))
        ref = gidsym.evaluate(chain, "numpy", **inp)
        assert rel_err(gidsym.compile(chain)(**inp)["M"], ref["M"]) <= 1e-12
        folder = tmp_path / chain.name
        c_folder.write_folder(chain, folder)
        _make(folder, STRICT)
        F, M = _parse_output(chain, _run_example(folder))
        assert rel_err(M, gidsym.compile(chain)(**_read_csv_inputs(chain, folder))["M"]) <= 1e-14


def test_header_probe_refuses_an_exported_name_the_headers_declare():
    """The compiled library's check before gcc: a source that declares an exported name which
    its own system headers also declare (as this compiler has them) is a ChainError naming the
    field; the same name beside other headers passes."""
    from gidsym.compiled.solver import check_header_names
    from gidsym.compiled.toolchain import DEFAULT_OPTIONS

    files = {"leg_threads.c": "#define _POSIX_C_SOURCE 200809L\n#include <stdlib.h>\nint setenv_batch(void);\n"
                              "int setenv(void);\n"}
    with pytest.raises(gidsym.ChainError, match=r"my field 'setenv': the generated symbol\(s\) setenv of leg_threads.c "
                                                 r"are also identifiers of the C library headers it includes \(<stdlib.h>"):
        check_header_names(files, "setenv", "my field", DEFAULT_OPTIONS)
    check_header_names({"x.c": "#include <math.h>\nint setenv(void);\n"}, "setenv", "my field", DEFAULT_OPTIONS)
    with pytest.raises(gidsym.ChainError, match=r"sqrt"):
        check_header_names({"x.c": "#include <math.h>\nint sqrt_batch(void);\nint sqrt(int);\n"}, "sqrt", "f",
                           DEFAULT_OPTIONS)
