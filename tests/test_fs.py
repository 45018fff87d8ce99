"""gidsym._fs: a file set written by ``write_files`` is, after a kill at ANY step, the old set or
the new set entirely once the folder is recovered (by the next ``write_files`` into it, or
``recover``), never a mix and never a lost old file; with hard links, no file of the old set is
ever missing, even between the kill and the recovery.

Each case forks a child that runs ``write_files`` with the folder-changing calls of ``os``
(``replace``, ``rename``, ``link``, ``unlink``, ``fsync``) wrapped to SIGKILL the child just
before the k-th one, for every k of a whole write; then the parent checks the folder."""

from __future__ import annotations

import errno
import os
import shutil
import signal
from pathlib import Path
from typing import Dict

import pytest

from gidsym import _fs
from gidsym.errors import GidsymError

pytestmark = pytest.mark.skipif(not hasattr(os, "fork"), reason="the kill tests fork")

OLD = {"t.csv": b"old csv", "t.sto": b"old sto", "t_moments.png": b"old png", "t_extra.txt": b"old only"}
NEW = {"t.csv": b"new csv", "t.sto": b"new sto", "t_moments.png": b"new png", "t_power.png": b"new power"}
THIRD = {"t.csv": b"3rd csv", "t.sto": b"3rd sto", "t_moments.png": b"3rd png", "t_power.png": b"3rd power"}
MUTATIONS = ("replace", "rename", "link", "unlink", "fsync")


def _visible(folder: Path) -> Dict[str, bytes]:
    return {p.name: p.read_bytes() for p in folder.iterdir() if not p.name.startswith(".")}


def _hidden(folder: Path):
    return sorted(p.name for p in folder.iterdir() if p.name.startswith("."))


def _count_mutations(folder: Path, files, no_links: bool = False) -> int:
    count = [0]
    mp = pytest.MonkeyPatch()
    for nm in MUTATIONS:
        real = getattr(os, nm)

        def wrap(*a, _real=real, _nm=nm, **kw):
            count[0] += 1
            if no_links and _nm == "link":
                raise OSError(errno.EPERM, "Operation not permitted")
            if _nm == "fsync":  # counted, not done: a killed process loses nothing written (and the disk is slow)
                return None
            return _real(*a, **kw)

        mp.setattr(os, nm, wrap)
    try:
        _fs.write_files(folder, files)
    finally:
        mp.undo()
    return count[0]


def _write_killed_at(folder: Path, files, k: int, no_links: bool = False) -> bool:
    """``write_files(folder, files)`` in a forked child SIGKILLed just before its k-th call of
    :data:`MUTATIONS`; True if it was killed, False if it finished (it never fails otherwise)."""
    pid = os.fork()
    if pid == 0:  # the child: never returns into pytest
        code = 0
        try:
            count = [0]
            for nm in MUTATIONS:
                real = getattr(os, nm)

                def wrap(*a, _real=real, _nm=nm, **kw):
                    count[0] += 1
                    if count[0] == k:
                        os.kill(os.getpid(), signal.SIGKILL)
                    if no_links and _nm == "link":
                        raise OSError(errno.EPERM, "Operation not permitted")
                    if _nm == "fsync":
                        return None
                    return _real(*a, **kw)

                setattr(os, nm, wrap)
            _fs.write_files(folder, files)
        except BaseException:
            code = 1
        finally:
            os._exit(code)
    _, status = os.waitpid(pid, 0)
    if os.WIFSIGNALED(status):
        assert os.WTERMSIG(status) == signal.SIGKILL
        return True
    assert os.WEXITSTATUS(status) == 0, "write_files failed in the child"
    return False


def _old_or_new_file_by_file(folder: Path, before: Dict[str, bytes], files: Dict[str, bytes]) -> None:
    """Between a kill and the recovery: no file of the old set is missing, each holds its old
    or its new content."""
    seen = _visible(folder)
    for name, data in before.items():
        assert name in seen, f"{name} missing after the kill (its old content only in a hidden file)"
        assert seen[name] in (data, files.get(name, data))
    for name in seen.keys() - before.keys():
        assert seen[name] == files[name]


def _only_new_temporaries(folder: Path, *sets: Dict[str, bytes]) -> None:
    """After a recovery, the hidden files left (if any) are temporaries of a write killed
    before it recorded them, ``.NAME.xxxx``, holding (part of) the new content of one of the
    writes: never an old file (the next write of those names removes them)."""
    for h in _hidden(folder):
        name = next((n for n in sets[0] if h.startswith(f".{n}.")), None)
        assert name is not None, f"hidden file {h} left"
        data = (folder / h).read_bytes()
        assert any(s[name].startswith(data) for s in sets), f"{h} holds old content"


def _one_set(folder: Path, sets) -> Dict[str, bytes]:
    seen = _visible(folder)
    assert seen in sets, f"a mixed set: {seen}"
    return seen


def _setup(folder: Path) -> None:
    folder.mkdir()
    for k, v in OLD.items():
        (folder / k).write_bytes(v)


@pytest.mark.parametrize("no_links", [False, True], ids=["hard-links", "renames-only"])
def test_a_kill_at_every_step_leaves_the_old_or_the_new_set(tmp_path, monkeypatch, no_links):
    probe = tmp_path / "probe"
    _setup(probe)
    n = _count_mutations(probe, NEW, no_links)
    assert n >= 8
    new_set = {**OLD, **NEW}
    outcomes = set()
    for k in range(1, n + 2):
        folder = tmp_path / f"k{k}"
        _setup(folder)
        killed = _write_killed_at(folder, NEW, k, no_links)
        assert killed == (k <= n)
        if not no_links:
            _old_or_new_file_by_file(folder, OLD, NEW)
        notes = _fs.recover(folder)
        got = _one_set(folder, [OLD, new_set])
        outcomes.add("old" if got == OLD else "new")
        if not killed:
            assert got == new_set and not notes
        _only_new_temporaries(folder, NEW)
        # the next write into the folder starts from a whole set and leaves nothing hidden
        _fs.write_files(folder, THIRD)
        assert _visible(folder) == {**got, **THIRD} and _hidden(folder) == []
    assert outcomes == {"old", "new"}


def test_a_second_interrupted_write_never_loses_the_old_files(tmp_path, monkeypatch):
    """The reported case: a run killed midway, then the next one killed too: the folder holds
    one whole set (the last committed one, or the newest), and the old content survives."""
    monkeypatch.setattr(os, "fsync", lambda fd: None)  # not the subject here, and slow
    probe = tmp_path / "probe"
    _setup(probe)
    n = _count_mutations(probe, NEW)
    for k in range(1, n + 1):
        for j in sorted({*range(1, n + 1, 4), n}):  # every step of the first, one in four of the second
            folder = tmp_path / f"k{k}j{j}"
            _setup(folder)
            _write_killed_at(folder, NEW, k)
            _write_killed_at(folder, THIRD, j)
            seen = _visible(folder)  # before the recovery: every old file there, each of one of the sets
            for name in OLD:
                assert seen[name] in {OLD[name], NEW.get(name, OLD[name]), THIRD.get(name, OLD[name])}
            _fs.recover(folder)
            got = _one_set(folder, [OLD, {**OLD, **NEW}, {**OLD, **THIRD}])
            assert got["t_extra.txt"] == OLD["t_extra.txt"]
            _only_new_temporaries(folder, THIRD, NEW)
            shutil.rmtree(folder)


def _mixed_folder(tmp_path: Path) -> Path:
    """A folder of OLD whose write of NEW was killed at the first step that leaves a mixed set
    until the recovery (t.csv new, the others old)."""
    for k in range(1, 40):
        folder = tmp_path / f"k{k}"
        _setup(folder)
        _write_killed_at(folder, NEW, k)
        if _visible(folder).get("t.csv") == NEW["t.csv"] and _visible(folder).get("t.sto") == OLD["t.sto"]:
            return folder
    pytest.fail("no step leaves a mixed set before recovery")


def test_recovery_says_what_it_did_and_a_damaged_journal_is_named(tmp_path):
    folder = _mixed_folder(tmp_path)
    notes = _fs.recover(folder)
    assert len(notes) == 1 and "rolled back an interrupted write" in notes[0] and "t.csv" in notes[0]
    assert str(folder) in notes[0]
    assert _visible(folder) == OLD and _hidden(folder) == []
    assert _fs.recover(folder) == []
    (folder / ".gidsym-journal-0123456789ab.json").write_text("{not json")
    with pytest.raises(GidsymError, match=r"gidsym-journal-0123456789ab.json.*damaged"):
        _fs.write_files(folder, NEW)
    assert _visible(folder) == OLD


def test_a_journal_cannot_reach_outside_its_folder(tmp_path):
    folder = tmp_path / "out"
    folder.mkdir()
    victim = tmp_path / "victim.txt"
    victim.write_text("keep")
    (folder / ".gidsym-journal-00000000000a.json").write_text(
        '{"gidsym_file_set": 1, "committed": false, "files": [{"name": "../victim.txt", "temp": null, "backup": null}]}')
    with pytest.raises(GidsymError, match="damaged"):
        _fs.recover(folder)
    assert victim.read_text() == "keep"


def test_write_files_refuses_names_that_are_not_plain_file_names(tmp_path):
    for bad in ("../x.csv", "sub/x.csv", "", ".", ".."):
        with pytest.raises(GidsymError, match="plain file name"):
            _fs.write_files(tmp_path, {bad: b"1"})
    (tmp_path / "x.csv").mkdir()
    with pytest.raises(GidsymError, match=r"'x.csv'.*is a folder"):
        _fs.write_files(tmp_path, {"x.csv": b"1", "y.csv": b"2"})
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.csv"]


def test_without_flock_a_write_leaves_other_journals_to_recover(tmp_path, monkeypatch):
    """On a file system without flock a journal found may be another process's live write:
    write_files leaves it; recover (gidsym run calls it before its writes) settles it."""
    import fcntl

    folder = _mixed_folder(tmp_path)
    journal = [h for h in _hidden(folder) if h.startswith(_fs.JOURNAL_PREFIX)]
    assert len(journal) == 1

    def no_flock(fd, op):
        raise OSError(errno.ENOLCK, "No locks available")

    monkeypatch.setattr(fcntl, "flock", no_flock)
    _fs.write_files(folder, {"other.csv": b"x"})
    assert [h for h in _hidden(folder) if h.startswith(_fs.JOURNAL_PREFIX)] == journal
    assert "rolled back" in _fs.recover(folder)[0]
    assert _visible(folder) == {**OLD, "other.csv": b"x"} and _hidden(folder) == []
