"""The compiled-library cache under damage and hostile conditions (gidsym.compiled.cache, .library):
a damaged entry is never loaded and is rebuilt, an unusable cache or a compiler that writes no
library gives one clear gidsym error, leftovers of killed builds are cleaned, waits are reported.

Loads that could crash (a truncated or bit-flipped library) run in fresh processes, so that a
regression kills a child, not the test suite."""

import json
import logging
import os
import shutil
import stat
import subprocess
import sys
import tempfile
import textwrap
import threading
import time

import casadi as ca
import numpy as np
import pytest

from gidsym import CompilerError
from gidsym.compiled import cache as c_cache
from gidsym.compiled.functions import compile_functions
from gidsym.errors import CacheError

# a fresh process: one tiny function library and one tiny solver (it goes through the recipes)
_SCRIPT = textwrap.dedent("""
    import json, sys, casadi as ca, numpy as np, gidsym
    from gidsym.compiled.functions import compile_functions
    x = ca.SX.sym("x", 3)
    f = ca.Function("heal", [x], [ca.sin(x) * x[0]], ["x"], ["y"])
    lib = compile_functions([f], {"heal": {"x"}}, "heallib", cache_dir=sys.argv[1])
    y = lib.call("heal", 2, {"x": [[1.0, 2.0, 3.0], [0.5, 0.0, -1.0]]})["y"]
    assert np.allclose(y[0], np.sin([1.0, 2.0, 3.0])), y
    chain = gidsym.Chain([gidsym.Segment("s0", mass=3.0, com=(0, -0.1, 0), inertia=np.eye(3) * 0.01)], name="heal")
    s = gidsym.compile(chain, cache_dir=sys.argv[1])
    inp = dict(p=np.zeros((1, 1, 3)), pddot=np.ones((1, 1, 3)), q=np.array([[[1.0, 0, 0, 0]]]),
               qdot=np.zeros((1, 1, 4)), qddot=np.zeros((1, 1, 4)), gravity=(0, 0, -10.0), cop_ground=np.zeros((1, 3)),
               grf_ground=np.zeros((1, 3)), grm_ground=np.zeros((1, 3)))
    F = s(**inp)["F"]
    assert np.allclose(F, [[[3.0, 3.0, 33.0]]]), F
    print(json.dumps({"f": [str(lib.path), lib.built.cached], "s": [str(s.library.path), s.library.built.cached]}))
""")


def _env(**extra):
    env = dict(os.environ, PYTHONPATH=os.getcwd() + os.pathsep + os.environ.get("PYTHONPATH", ""))
    env.update(extra)
    return env


def _fresh_process(script, root):
    res = subprocess.run([sys.executable, str(script), str(root)], capture_output=True, text=True, env=_env(),
                         timeout=300)
    assert res.returncode == 0, f"exit {res.returncode}: {res.stderr[-3000:]}"
    out = json.loads(res.stdout.strip().splitlines()[-1])
    return out, res.stderr


@pytest.fixture(scope="module")
def pristine(tmp_path_factory):
    """A cache holding the function library and the solver (with its recipe), and the script."""
    base = tmp_path_factory.mktemp("pristine")
    script = base / "heal.py"
    script.write_text(_SCRIPT)
    out, _ = _fresh_process(script, base / "cache")
    assert not out["f"][1] and not out["s"][1]
    rel = {k: os.path.relpath(v[0], base / "cache") for k, v in out.items()}
    return script, base / "cache", rel


def _flip_bit(path, where=0.5):
    data = bytearray(path.read_bytes())
    data[int(len(data) * where)] ^= 0x10
    path.write_bytes(bytes(data))


def _manifest(lib):
    return lib.parent / "manifest.json"


def _damage(root, rel, kinds):
    F, S = root / rel["f"], root / rel["s"]
    recipe = next((root / "recipes").iterdir())
    for kind in kinds:
        if kind == "F truncated":
            with open(F, "r+b") as fh:
                fh.truncate(F.stat().st_size // 2)
        elif kind == "S bit flip":
            _flip_bit(S)
        elif kind == "F bit flip":
            _flip_bit(F, 0.3)
        elif kind == "F foreign library":  # a real, loadable library of another name
            shutil.copyfile(S, F)
        elif kind == "F manifest of another library":
            shutil.copyfile(_manifest(S), _manifest(F))
        elif kind == "S manifest []":
            _manifest(S).write_text("[]")
        elif kind == "S manifest without functions":  # consistent otherwise: its checksum recomputed
            man = json.loads(_manifest(S).read_text())
            del man["functions"]
            man["manifest_sha256"] = c_cache._manifest_digest(man)
            _manifest(S).write_text(json.dumps(man))
        elif kind == "F manifest without size and sha256":  # as an older gidsym wrote it
            man = json.loads(_manifest(F).read_text())
            for k in ("library_size", "library_sha256", "manifest_sha256"):
                man.pop(k, None)
            _manifest(F).write_text(json.dumps(man))
        elif kind == "recipe a folder":
            recipe.unlink()
            recipe.mkdir()
            (recipe / "x").write_text("x")
        elif kind == "recipe naming another library":
            recipe.write_text(json.dumps({"key": F.parent.name, "library": F.name}))
        elif kind == "lib a file":
            shutil.rmtree(root / "lib")
            (root / "lib").write_text("not a folder")
        elif kind == "locks a file":
            shutil.rmtree(root / "locks")
            (root / "locks").write_text("not a folder")
        else:  # pragma: no cover
            raise AssertionError(kind)


@pytest.mark.parametrize("kinds, rebuilt", [
    (("F truncated", "S bit flip"), (True, True)),  # issue 10 item 3: a Bus error / wrong numbers before
    (("F foreign library", "S manifest []"), (True, True)),
    (("F manifest of another library", "S manifest without functions"), (True, True)),
    (("F manifest without size and sha256", "recipe a folder"), (True, False)),
    (("F bit flip", "locks a file", "recipe naming another library"), (True, False)),
    (("lib a file",), (True, True)),
])
def test_a_damaged_entry_is_rebuilt_never_loaded(pristine, tmp_path, kinds, rebuilt):
    """Issue 10 items 3 and 16: every kind of damage is a cache miss in the next process (which
    says so on stderr), rebuilt once; the process after that finds the healed cache."""
    script, clean, rel = pristine
    root = tmp_path / "cache"
    shutil.copytree(clean, root)
    _damage(root, rel, kinds)
    out, err = _fresh_process(script, root)
    assert (not out["f"][1], not out["s"][1]) == rebuilt, (out, err)
    assert "rebuilding" in err or "moved aside" in err or "removed" in err, err
    if kinds[0] in ("F truncated", "lib a file", "F bit flip"):
        again, err2 = _fresh_process(script, root)
        assert again == {k: [v[0], True] for k, v in out.items()}, err2
        assert "rebuilding" not in err2


def test_no_entry_without_its_record_is_used_in_process(tmp_path):
    """The check itself: size, SHA-256 and the manifest's own checksum, the function list."""
    x = ca.SX.sym("x", 2)
    f = ca.Function("h", [x], [x * 2], ["x"], ["y"])
    lib = compile_functions([f], {"h": {"x"}}, "reclib", cache_dir=tmp_path)
    man = lib.built.manifest
    assert man["library_size"] == lib.path.stat().st_size
    assert man["library_sha256"] == c_cache.file_sha256(lib.path)
    assert c_cache.check_entry(lib.built.folder, lib.path) == (man, "")
    copy = tmp_path / "copy" / lib.built.folder.name  # not the loaded file: rewriting it would crash this process
    shutil.copytree(lib.built.folder, copy)
    assert c_cache.check_entry(copy, copy / lib.path.name) == (man, "")
    _flip_bit(copy / lib.path.name, 0.9)
    assert "SHA-256" in c_cache.check_entry(copy, copy / lib.path.name)[1]
    shutil.copyfile(lib.path, copy / lib.path.name)
    (copy / "manifest.json").write_text((copy / "manifest.json").read_text().replace('"lanes": false', '"lanes": true'))
    assert "own checksum" in c_cache.check_entry(copy, copy / lib.path.name)[1]
    assert c_cache.check_entry(tmp_path / "lib" / "nope", tmp_path / "lib" / "nope" / "x.so") == (None, "")


# -- a compiler that writes no library (item 18) ----------------------------------------------------


def _script_cc(path, body):
    path.write_text('#!/bin/sh\nif [ "$1" = --version ]; then echo junkcc 1.0; exit 0; fi\n'
                    'out=; prev=; for a in "$@"; do [ "$prev" = -o ] && out=$a; prev=$a; done\n' + body)
    path.chmod(path.stat().st_mode | stat.S_IEXEC)
    return str(path)


def _lib_dirs(root):
    return sorted(p.name for p in (root / "lib").iterdir() if not p.name.startswith(".")) if (root / "lib").exists() else []


def test_compiler_that_writes_a_non_library(tmp_path):
    x = ca.SX.sym("x", 2)
    f = ca.Function("h", [x], [x * 2], ["x"], ["y"])
    junk = _script_cc(tmp_path / "junkcc", 'printf "this is no library" > "$out"; exit 0\n')
    for _ in range(2):  # and nothing is stored: the same error again
        with pytest.raises(CompilerError, match=r"(?s)C compiler '.*junkcc' exited 0 but the libjunk\.so it wrote "
                                                r"\(18 bytes, starting b'this is ' *\) is not a shared library"):
            compile_functions([f], {"h": {"x"}}, "junk", cache_dir=tmp_path / "c", cc=junk)
        assert _lib_dirs(tmp_path / "c") == []
    # an ELF file that is not a shared library (an object file): it does not load
    obj = _script_cc(tmp_path / "objcc", 'printf "int gidsym_x;" > "$out.c"; exec gcc -c -x c "$out.c" -o "$out"\n')
    for _ in range(2):
        with pytest.raises(CompilerError, match=r"libobj\.so' that C compiler '.*objcc' just built does not load"):
            compile_functions([f], {"h": {"x"}}, "obj", cache_dir=tmp_path / "c", cc=obj)


# -- no home folder (item 6) -------------------------------------------------------------------------


def _no_home(monkeypatch, tmp):
    import pwd

    for var in ("HOME", "XDG_CACHE_HOME", c_cache.ENV_CACHE_DIR):
        monkeypatch.delenv(var, raising=False)

    def no_entry(uid):
        raise KeyError(f"getpwuid(): uid not found: {uid}")

    monkeypatch.setattr(pwd, "getpwuid", no_entry)
    monkeypatch.setattr(tempfile, "tempdir", str(tmp))
    c_cache._WARNED.clear()


def test_no_home_folder_falls_back_to_a_private_temporary_cache(tmp_path, monkeypatch, caplog):
    _no_home(monkeypatch, tmp_path)
    x = ca.SX.sym("x", 2)
    f = ca.Function("h", [x], [x * 2], ["x"], ["y"])
    with caplog.at_level(logging.WARNING, "gidsym.cache"):
        lib = compile_functions([f], {"h": {"x"}}, "nohome")
    where = tmp_path / f"gidsym-cache-{os.getuid()}"
    assert lib.path.is_relative_to(where)
    assert stat.S_IMODE(where.stat().st_mode) == 0o700
    assert np.array_equal(lib.call("h", 1, {"x": [[1.0, 2.0]]})["y"], [[2.0, 4.0]])
    text = caplog.text
    assert "no home folder" in text and str(where) in text and "GIDSYM_CACHE_DIR" in text
    assert text.count("no home folder") == 1  # said once per process


def test_no_home_folder_and_an_unsafe_temporary_cache(tmp_path, monkeypatch):
    _no_home(monkeypatch, tmp_path)
    where = tmp_path / f"gidsym-cache-{os.getuid()}"
    where.mkdir()
    where.chmod(0o777)  # anyone could have put libraries there
    with pytest.raises(CacheError, match=r"no home folder .* not a private folder .*GIDSYM_CACHE_DIR"):
        c_cache.cache_root()


# -- an unusable cache (item 17) --------------------------------------------------------------------


def test_cache_that_is_a_file(tmp_path, monkeypatch):
    x = ca.SX.sym("x", 2)
    f = ca.Function("h", [x], [x * 2], ["x"], ["y"])
    blocker = tmp_path / "afile"
    blocker.write_text("mine")
    monkeypatch.setenv(c_cache.ENV_CACHE_DIR, str(blocker))
    with pytest.raises(CacheError, match=r"cache '.*afile' \(GIDSYM_CACHE_DIR=.*afile\) cannot be used: .* is not a "
                                         r"folder; choose another cache folder .* GIDSYM_CACHE_DIR"):
        compile_functions([f], {"h": {"x"}}, "afile")
    assert blocker.read_text() == "mine"
    assert issubclass(CacheError, CompilerError)


def test_demo_names_the_cache_not_the_compiler(tmp_path, monkeypatch):
    from gidsym import cli
    from gidsym.compiled import solver as c_solver

    blocker = tmp_path / "afile"
    blocker.write_text("")
    monkeypatch.setenv(c_cache.ENV_CACHE_DIR, str(blocker))
    c_solver._SOLVERS.clear()
    backend, why = cli._demo_backend(None, _small_chain())
    assert backend == "casadi"
    assert why.startswith(f"the compiled-library cache '{blocker}' (GIDSYM_CACHE_DIR={blocker}) cannot be used: ")
    assert "GIDSYM_CACHE_DIR" in why and "no working C compiler" not in why


def _small_chain():
    import gidsym

    return gidsym.Chain([gidsym.Segment("s0", mass=3.0, com=(0, -0.1, 0), inertia=np.eye(3) * 0.01)], name="demo1")


def test_read_only_cache(tmp_path, monkeypatch):
    x = ca.SX.sym("x", 2)
    f = ca.Function("h", [x], [x * 2], ["x"], ["y"])
    ro = tmp_path / "ro"
    ro.mkdir()
    if hasattr(os, "getuid") and os.getuid() == 0:  # root writes read-only folders: refuse as the kernel would
        real_mkdir = os.mkdir

        def mkdir(path, *a, **k):
            if str(path).startswith(str(ro)):
                raise PermissionError(13, "Permission denied", str(path))
            return real_mkdir(path, *a, **k)

        monkeypatch.setattr(os, "mkdir", mkdir)
    ro.chmod(0o555)
    try:
        with pytest.raises(CacheError, match=r"cache '.*ro' cannot be used: cannot create the folder '.*ro/locks' "
                                             r"\(Permission denied.*\); choose another .*GIDSYM_CACHE_DIR"):
            compile_functions([f], {"h": {"x"}}, "ro", cache_dir=ro)
    finally:
        ro.chmod(0o755)


# -- killed builds and waits (item 20) --------------------------------------------------------------


def _key_of(tmp_path, name):
    """Build a tiny library once to learn its key, then remove it (the next call builds it)."""
    x = ca.SX.sym("x", 2)
    f = ca.Function("h", [x], [x * 2], ["x"], ["y"])
    lib = compile_functions([f], {"h": {"x"}}, name, cache_dir=tmp_path)
    shutil.rmtree(lib.built.folder)
    return f, lib.built.folder.name


def test_leftover_build_folders_are_removed(tmp_path, caplog):
    f, key = _key_of(tmp_path, "left")
    lib_dir = tmp_path / "lib"
    other = "ab" * 32
    old = time.time() - 2 * getattr(c_cache, "STALE_BUILD_SECONDS", 3600)
    mine = lib_dir / f".build-{key}-killed"  # this key's, just killed: its next build removes it
    stale = lib_dir / f".build-{other}-killed"  # another key's, old, unlocked: removed
    legacy = lib_dir / ".build-0123456789ab-killed"  # an older gidsym's name, old: removed
    aside = lib_dir / f".stale-{other}-killed"
    young = lib_dir / f".build-{'cd' * 32}-running"  # young: maybe building now, kept
    held = lib_dir / f".build-{'ef' * 32}-running"  # old but its lock is held: kept
    for d in (mine, stale, legacy, aside, young, held):
        (d / "sub").mkdir(parents=True)
        (d / "sub" / "x.o").write_text("x")
    for d in (stale, legacy, aside, held):
        os.utime(d, (old, old))
    import fcntl

    with open(tmp_path / "locks" / f"{'ef' * 32}.lock", "a+") as fh:
        fcntl.flock(fh.fileno(), fcntl.LOCK_EX)
        with caplog.at_level(logging.WARNING, "gidsym.cache"):
            compile_functions([f], {"h": {"x"}}, "left", cache_dir=tmp_path)
    assert not mine.exists() and not stale.exists() and not legacy.exists() and not aside.exists()
    assert young.exists() and held.exists()
    assert "left by a build that did not finish" in caplog.text


def test_a_wait_for_another_build_is_reported_and_ends(tmp_path, monkeypatch, caplog):
    f, key = _key_of(tmp_path, "wait")
    monkeypatch.setattr(c_cache, "LOCK_NOTE_SECONDS", 0.2, raising=False)
    held, release = threading.Event(), threading.Event()

    def holder():  # another build of the same library, stalled until released (20 s at most: no hang before the fix)
        with c_cache._locked(tmp_path / "locks" / f"{key}.lock", tmp_path):
            held.set()
            release.wait(20.0)

    thread = threading.Thread(target=holder)
    thread.start()
    try:
        assert held.wait(20.0)
        monkeypatch.setenv("GIDSYM_LOCK_TIMEOUT", "1.5")
        with caplog.at_level(logging.WARNING, "gidsym.cache"):
            with pytest.raises(CompilerError, match=r"gave up after \d+ s waiting for the build lock .*" + key +
                                                    rf"\.lock', held by process {os.getpid()} on .*GIDSYM_LOCK_TIMEOUT"):
                compile_functions([f], {"h": {"x"}}, "wait", cache_dir=tmp_path)
        assert f"waiting for the build lock {tmp_path}" in caplog.text and f"process {os.getpid()}" in caplog.text
        # released while a second process waits: it goes on and builds
        monkeypatch.setenv("GIDSYM_LOCK_TIMEOUT", "60")
        threading.Timer(0.6, release.set).start()
        caplog.clear()
        with caplog.at_level(logging.WARNING, "gidsym.cache"):
            lib = compile_functions([f], {"h": {"x"}}, "wait", cache_dir=tmp_path)
        assert not lib.built.cached and "got the build lock" in caplog.text
        monkeypatch.setenv("GIDSYM_LOCK_TIMEOUT", "soon")
        with pytest.raises(CompilerError, match=r"GIDSYM_LOCK_TIMEOUT='soon': expected a number of seconds"):
            c_cache.lock_timeout()
    finally:
        release.set()
        thread.join()
