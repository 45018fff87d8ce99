"""The generic batch compiler (gidsym.compiled.functions, .cache, .toolchain, .library): any
per-frame CasADi functions, the cache, the compiler errors. Results are checked against CasADi's virtual machine."""

import os
import stat
import subprocess
import sys
import textwrap

import casadi as ca
import numpy as np
import pytest

from gidsym import CompilerError, InputError
from gidsym.compiled import cache as c_cache
from gidsym.compiled.functions import compile_functions


def _functions():
    x = ca.SX.sym("x", 3)
    p = ca.SX.sym("p", 2)
    y = ca.vertcat(x[0] * p[0] + x[2] ** 2, ca.sin(x[1]) / (1 + x[0] ** 2) + p[1])
    J = ca.jacobian(ca.vertcat(x[0] * x[2], x[1] * p[0]), x)  # 2x3, 3 structural nonzeros
    f = ca.Function("f", [x, p], [y, J], ["x", "p"], ["y", "J"])
    g = ca.Function("g", [p, x], [ca.dot(x, x) * p], ["p", "x"], ["z"])  # every input per frame
    return f, g


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    f, g = _functions()
    return compile_functions([f, g], {"f": {"x"}, "g": {"p", "x"}}, "gtest",
                                     cache_dir=tmp_path_factory.mktemp("cache"))


def _vm(f, T, args):
    """CasADi's virtual machine over T frames (map), outputs as (T, nnz) nonzeros."""
    res = f.map(T)(*args)
    res = res if isinstance(res, (list, tuple)) else [res]
    out = []
    for i, r in enumerate(res):
        sparsity = f.sparsity_out(i)
        cols = sparsity.size2()
        nz = np.array([np.array(ca.DM(r[:, t * cols:(t + 1) * cols]).nonzeros()) for t in range(T)])
        out.append(nz.reshape(T, sparsity.nnz()))
    return out


def test_matches_virtual_machine_to_15_digits(lib, rng):
    f, g = _functions()
    T = 37
    X, P = rng.normal(size=(T, 3)), np.array([1.5, -0.25])
    out = lib.call("f", T, {"x": X, "p": P})
    ref = _vm(f, T, [X.T, P])
    assert out["y"].shape == (T, 2) and out["J"].shape == (T, 3)
    for a, b in zip((out["y"], out["J"]), ref):
        np.testing.assert_allclose(a, b, rtol=1e-15, atol=1e-15 * np.abs(b).max())
    # sparse output: nonzeros in CasADi's compressed-column order; dense=True scatters them
    dense = lib.call("f", T, {"x": X, "p": P}, dense=True)["J"]
    assert dense.shape == (T, 6)
    Jd = np.array([np.array(ca.DM(ca.densify(f(X[t], P)[1]))).ravel(order="F") for t in range(T)])
    np.testing.assert_allclose(dense, Jd, rtol=1e-15)
    assert lib.sparsity_out("f", "J") == f.sparsity_out(1)
    PP = rng.normal(size=(T, 2))
    z = lib.call("g", T, {"p": PP, "x": X})["z"]
    np.testing.assert_allclose(z, (X * X).sum(1)[:, None] * PP, rtol=1e-14)


def test_threads_are_bitwise_identical(lib, rng):
    T = 7 * 1024 + 3
    X, P = rng.normal(size=(T, 3)), np.array([0.3, 2.0])
    one = lib.call("f", T, {"x": X, "p": P}, threads=1)
    assert lib.last_threads == 1
    for k in (2, 3, 7):
        many = lib.call("f", T, {"x": X, "p": P}, threads=k)
        assert lib.last_threads == k
        for name in one:
            assert np.array_equal(one[name], many[name])
    lib.call("f", 2000, {"x": X[:2000], "p": P}, threads=4)
    assert lib.last_threads == 1  # one thread per 1024 frames at most


def test_input_layouts_and_errors(lib, rng):
    T = 5
    X = rng.normal(size=(T, 3))
    ref = lib.call("f", T, {"x": X, "p": [1.0, 2.0]})["y"]
    # a Fortran-ordered copy, integers, a (T, 3, 1) shape: converted, same values
    assert np.array_equal(lib.call("f", T, {"x": np.asfortranarray(X), "p": np.array([1, 2])})["y"], ref)
    assert np.array_equal(lib.call("f", T, {"x": X[:, :, None], "p": [[1.0], [2.0]]})["y"], ref)
    with pytest.raises(InputError, match=r"missing input\(s\) \['p'\]"):
        lib.call("f", T, {"x": X})
    with pytest.raises(InputError, match=r"unknown input\(s\) \['w'\]"):
        lib.call("f", T, {"x": X, "p": [1.0, 2.0], "w": 1})
    with pytest.raises(InputError, match=r"input 'x': expected 5 frames of 3 values"):
        lib.call("f", T, {"x": X[:4], "p": [1.0, 2.0]})
    with pytest.raises(InputError, match=r"input 'p' \(constant\): expected 2 values"):
        lib.call("f", T, {"x": X, "p": [1.0, 2.0, 3.0]})
    with pytest.raises(InputError, match="expected a float array"):
        lib.call("f", T, {"x": X.astype(str), "p": [1.0, 2.0]})
    with pytest.raises(KeyError, match="no function 'h'"):
        lib.call("h", T, {})
    with pytest.raises(ValueError, match="threads 0"):
        lib.call("f", T, {"x": X, "p": [1.0, 2.0]}, threads=0)
    only_y = lib.call("f", T, {"x": X, "p": [1.0, 2.0]}, outputs=["y"])
    assert list(only_y) == ["y"] and np.array_equal(only_y["y"], ref)


def test_unit_quaternion_check(tmp_path, rng):
    q = ca.SX.sym("q", 4, 2)
    f = ca.Function("qf", [q], [ca.sum1(q)], ["q"], ["s"])
    lib = compile_functions([f], {"qf": {"q"}}, "qlib", cache_dir=tmp_path)
    T = 2100  # > 2048 frames: two threads check a block each
    Q = rng.normal(size=(T, 2, 4))
    Q /= np.linalg.norm(Q, axis=-1, keepdims=True)
    Q[1, 0] = np.nan  # missing data passes
    lib.call("qf", T, {"q": Q}, unit_quaternions="q", threads=2)
    assert lib.last_threads == 2
    Q[1400, 1] *= 1.01  # second thread's block
    Q[2099, 0] *= 1.01
    with pytest.raises(InputError, match=r"input 'q', frame 1400: a quaternion is not of unit norm .*2 such"):
        lib.call("qf", T, {"q": Q}, unit_quaternions="q", threads=2)
    assert lib.last_threads == 2
    Q[1000, 0] *= 0.99  # and the first's: the first frame wins, the counts add up
    with pytest.raises(InputError, match=r"input 'q', frame 1000: a quaternion is not of unit norm .*3 such"):
        lib.call("qf", T, {"q": Q}, unit_quaternions="q", threads=2)


def test_bad_function_specs(tmp_path):
    f, g = _functions()
    with pytest.raises(ValueError, match="unknown function"):
        compile_functions([f], {"nope": {"x"}}, "bad", cache_dir=tmp_path)
    with pytest.raises(ValueError, match=r"per-frame input\(s\) \['y'\] are not inputs"):
        compile_functions([f], {"f": {"y"}}, "bad", cache_dir=tmp_path)
    with pytest.raises(ValueError, match="two functions named 'f'"):
        compile_functions([f, f], {}, "bad", cache_dir=tmp_path)
    with pytest.raises(ValueError, match="expected a C identifier"):
        compile_functions([f], {}, "int", cache_dir=tmp_path)


# -- the cache -------------------------------------------------------------------------------------


def _lib_dirs(root):
    return sorted(p.name for p in (root / "lib").iterdir() if not p.name.startswith("."))


def test_cache_rebuilds_only_on_change(tmp_path):
    x = ca.SX.sym("x", 2)
    f1 = ca.Function("h", [x], [x * 2], ["x"], ["y"])
    f2 = ca.Function("h", [x], [x * 3], ["x"], ["y"])
    a = compile_functions([f1], {"h": {"x"}}, "clib", cache_dir=tmp_path)
    assert not a.built.cached and len(_lib_dirs(tmp_path)) == 1
    mtime = a.path.stat().st_mtime_ns
    b = compile_functions([f1], {"h": {"x"}}, "clib", cache_dir=tmp_path)
    assert b.path == a.path and b.path.stat().st_mtime_ns == mtime  # not rebuilt
    c = compile_functions([f2], {"h": {"x"}}, "clib", cache_dir=tmp_path)
    assert c.path != a.path and len(_lib_dirs(tmp_path)) == 2
    assert np.array_equal(c.call("h", 1, {"x": [[1.0, 2.0]]})["y"], [[3.0, 6.0]])
    d = compile_functions([f1], {"h": {"x"}}, "clib", opt_level=1, cache_dir=tmp_path)
    assert d.path != a.path and len(_lib_dirs(tmp_path)) == 3  # flags are part of the key


def test_cache_env_var(tmp_path, monkeypatch):
    monkeypatch.setenv("GIDSYM_CACHE_DIR", str(tmp_path / "here"))
    assert c_cache.cache_root() == tmp_path / "here"
    assert c_cache.cache_root(tmp_path / "there") == tmp_path / "there"


_CONCURRENT = textwrap.dedent("""
    import sys, casadi as ca, numpy as np
    from gidsym.compiled.functions import compile_functions
    x = ca.SX.sym("x", 3)
    f = ca.Function("race", [x], [ca.sin(x) * x[0]], ["x"], ["y"])
    lib = compile_functions([f], {"race": {"x"}}, "racelib", cache_dir=sys.argv[1])
    y = lib.call("race", 2, {"x": [[1.0, 2.0, 3.0], [0.5, 0.0, -1.0]]})["y"]
    assert np.allclose(y[0], np.sin([1.0, 2.0, 3.0])), y
    print(lib.path)
""")


def test_two_processes_build_one_good_library(tmp_path):
    script = tmp_path / "race.py"
    script.write_text(_CONCURRENT)
    env = dict(os.environ, PYTHONPATH=os.getcwd() + os.pathsep + os.environ.get("PYTHONPATH", ""))
    procs = [subprocess.Popen([sys.executable, str(script), str(tmp_path / "cache")], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, env=env) for _ in range(3)]
    outs = [p.communicate(timeout=120) for p in procs]
    assert all(p.returncode == 0 for p in procs), [o[1] for o in outs]
    paths = {o[0].strip() for o in outs}
    assert len(paths) == 1
    assert _lib_dirs(tmp_path / "cache") == [os.path.basename(os.path.dirname(paths.pop()))]


# -- compiler errors -------------------------------------------------------------------------------


def test_missing_compiler(tmp_path, monkeypatch):
    f, _ = _functions()
    monkeypatch.setenv("CC", "/nonexistent/gcc")
    with pytest.raises(CompilerError, match=r"'/nonexistent/gcc' not found.*apt-get install gcc"):
        compile_functions([f], {"f": {"x"}}, "nocc", cache_dir=tmp_path)


def test_failing_compiler_shows_its_message(tmp_path, monkeypatch):
    fake = tmp_path / "fakecc"
    fake.write_text("#!/bin/sh\nif [ \"$1\" = --version ]; then echo fakecc 1.0; exit 0; fi\n"
                    "echo 'fakecc: error: the disk is made of cheese' >&2; exit 3\n")
    fake.chmod(fake.stat().st_mode | stat.S_IEXEC)
    f, _ = _functions()
    monkeypatch.setenv("CC", str(fake))
    with pytest.raises(CompilerError, match=r"(?s)failed \(exit 3\).*the disk is made of cheese"):
        compile_functions([f], {"f": {"x"}}, "badcc", cache_dir=tmp_path / "c")
    assert not (tmp_path / "c" / "lib").exists() or _lib_dirs(tmp_path / "c") == []  # nothing half-built


_REUSE = textwrap.dedent("""
    import sys, casadi as ca, numpy as np
    from gidsym.compiled.functions import compile_functions
    x = ca.SX.sym("x", 3)
    f = ca.Function("heal", [x], [ca.sin(x) * x[0]], ["x"], ["y"])
    lib = compile_functions([f], {"heal": {"x"}}, "heallib", cache_dir=sys.argv[1])
    y = lib.call("heal", 2, {"x": [[1.0, 2.0, 3.0], [0.5, 0.0, -1.0]]})["y"]
    assert np.allclose(y[0], np.sin([1.0, 2.0, 3.0])), y
    print(lib.path, lib.built.cached)
""")


def _run_reuse(tmp_path):
    script = tmp_path / "heal.py"
    script.write_text(_REUSE)
    env = dict(os.environ, PYTHONPATH=os.getcwd() + os.pathsep + os.environ.get("PYTHONPATH", ""))
    res = subprocess.run([sys.executable, str(script), str(tmp_path / "cache")], capture_output=True, text=True,
                         env=env, timeout=120)
    assert res.returncode == 0, res.stderr
    path, cached = res.stdout.split()
    return path, cached == "True"


def test_cache_repairs_a_folder_missing_or_with_a_broken_library(tmp_path):
    path, cached = _run_reuse(tmp_path)
    assert not cached
    assert _run_reuse(tmp_path) == (path, True)
    os.remove(path)  # e.g. a cleaner removing *.so files: the folder is incomplete
    assert _run_reuse(tmp_path) == (path, False)
    with open(path, "wb") as fh:  # a truncated copy: present but not loadable
        fh.write(b"\x7fELF garbage")
    assert _run_reuse(tmp_path) == (path, False)
    assert _run_reuse(tmp_path) == (path, True)
    assert len(_lib_dirs(tmp_path / "cache")) == 1


def test_compiler_that_writes_no_library(tmp_path):
    f, _ = _functions()
    for _ in range(2):  # and the cache is not poisoned: the same error again, nothing stored
        with pytest.raises(CompilerError, match=r"'/bin/true' exited 0 but wrote no library libnolib\.so"):
            compile_functions([f], {"f": {"x"}}, "nolib", cache_dir=tmp_path, cc="/bin/true")
        assert _lib_dirs(tmp_path) == []


def _wrapper(path, version, need_arg=None):
    """A compiler wrapper: prints its own --version, else runs gcc (after checking an argument)."""
    check = f'if [ "$1" != {need_arg} ]; then echo "missing {need_arg}" >&2; exit 7; fi; shift\n' if need_arg else ""
    path.write_text(f'#!/bin/sh\n{check}if [ "$1" = --version ]; then echo "{version}"; exit 0; fi\nexec gcc "$@"\n')
    path.chmod(path.stat().st_mode | stat.S_IEXEC)
    return str(path)


def test_cc_may_carry_arguments(tmp_path, monkeypatch):
    x = ca.SX.sym("x", 2)
    f = ca.Function("h", [x], [x * 2], ["x"], ["y"])
    cc = _wrapper(tmp_path / "wrapcc", "wrapcc 1.0 (gcc)", need_arg="--marker")
    monkeypatch.setenv("CC", f"{cc} --marker")  # e.g. CC="ccache gcc" or CC="gcc -m64"
    lib = compile_functions([f], {"h": {"x"}}, "ccargs", cache_dir=tmp_path / "c")
    assert np.array_equal(lib.call("h", 1, {"x": [[1.0, 2.0]]})["y"], [[2.0, 4.0]])
    assert lib.built.manifest["compiler"] == f"{cc} --marker"
    plain = compile_functions([f], {"h": {"x"}}, "ccargs", cache_dir=tmp_path / "c", cc="gcc -O0")
    assert plain.path != lib.path  # the arguments are part of the cache key
    monkeypatch.setenv("CC", "'unbalanced")
    with pytest.raises(CompilerError, match="cannot split it into words"):
        compile_functions([f], {"h": {"x"}}, "ccargs", cache_dir=tmp_path / "c")


def test_compiler_version_is_part_of_the_cache_key(tmp_path):
    x = ca.SX.sym("x", 2)
    f = ca.Function("h", [x], [x * 2], ["x"], ["y"])
    cc = tmp_path / "vcc"
    a = compile_functions([f], {"h": {"x"}}, "vkey", cache_dir=tmp_path / "c", cc=_wrapper(cc, "vcc 1.0"))
    _wrapper(cc, "vcc 2.0")  # the same path, upgraded
    os.utime(cc, (1e9, 1e9))  # a new modification time: find_compiler asks for the version again
    b = compile_functions([f], {"h": {"x"}}, "vkey", cache_dir=tmp_path / "c", cc=str(cc))
    assert b.path != a.path and not b.built.cached
    assert a.built.manifest["compiler_version"] == "vcc 1.0" and b.built.manifest["compiler_version"] == "vcc 2.0"
