"""generated/: the committed standalone folders of the presets (with their derivatives) are what
the code emits now, and each builds strictly and passes its `make check`.

Regenerates each preset into a temporary folder and fails with a diff when the committed
files are stale; ``pytest --update-golden`` rewrites them (and removes files no longer
emitted)."""

import difflib
from pathlib import Path

import pytest

import gidsym
from gidsym.codegen import folder as c_folder

GENERATED = Path(__file__).resolve().parents[2] / "generated"
PRESETS = ("lower_limb", "upper_limb", "full_body")
#: What generated/ holds for each preset: `gidsym generate --preset NAME --jacobians
#: bsp,kinematics,loads --regressor` (dense layout; the code size does not depend on the layout).
OPTIONS = dict(jacobians=["bsp", "kinematics", "loads"], regressor=True)


def _files(folder: Path):
    return {p.name: p.read_text() for p in sorted(folder.iterdir()) if p.is_file()} if folder.is_dir() else {}


@pytest.mark.parametrize("preset", PRESETS)
def test_generated_folder_is_up_to_date(preset, request, tmp_path):
    chain = gidsym.preset(preset)
    c_folder.write_folder(chain, tmp_path, **OPTIONS)
    fresh = _files(tmp_path)
    folder = GENERATED / preset
    if request.config.getoption("--update-golden"):
        for name in set(_files(folder)) - set(fresh):
            (folder / name).unlink()
        c_folder.write_folder(chain, folder, **OPTIONS)
        return
    committed = _files(folder)
    problems = []
    for name in sorted(set(fresh) | set(committed)):
        if name not in committed:
            problems.append(f"{folder / name}: missing (emitted now)")
        elif name not in fresh:
            problems.append(f"{folder / name}: no longer emitted")
        elif committed[name] != fresh[name]:
            diff = difflib.unified_diff(committed[name].splitlines(), fresh[name].splitlines(),
                                        f"committed/{preset}/{name}", f"emitted/{preset}/{name}", lineterm="", n=2)
            problems.append("\n".join(list(diff)[:60]))
    assert not problems, ("generated/ is stale: run `python -m pytest tests/codegen/test_generated.py --update-golden` "
                          "and commit the result\n" + "\n".join(problems))


@pytest.mark.parametrize("preset", PRESETS)
def test_generated_folder_passes_make_check(preset, tmp_path):
    """The committed folder (a copy) builds with the strict flags and its self-test passes
    (-O0: the full body's Jacobians compile in seconds instead of minutes)."""
    import shutil
    import subprocess

    folder = GENERATED / preset
    if not (folder / f"{preset}_check.c").is_file():
        pytest.fail(f"{folder}: no {preset}_check.c (regenerate generated/ with --update-golden)")
    work = tmp_path / preset
    shutil.copytree(folder, work)
    res = subprocess.run(["make", "CFLAGS=-std=c99 -Wall -Wextra -Werror -pedantic -O0", "check"], cwd=work,
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr
    assert res.stdout.strip().endswith("ok: 0 check(s) failed")
