"""C3D files as other labs' systems write them (issue 9): each quirk on a file built with
ezc3d or patched from a copy of a shared sample, and the c3d.org sample01 encodings."""

import shutil

import numpy as np
import pytest
from tests.helpers import DATA

from gidsym import DataError
from gidsym.lab.c3d import C3DFile, check_size

SAMPLE01 = DATA / "c3dorg_sample01"
WALK = DATA / "walk.c3d"
needs_sample01 = pytest.mark.skipif(not SAMPLE01.is_dir(), reason=f"{SAMPLE01} is absent (c3d.org sample01)")
needs_walk = pytest.mark.skipif(not WALK.is_file(), reason=f"{WALK} is absent (the Kinetics Toolkit sample)")
READABLE = ("pi", "pr", "vi", "vr")  # Intel and DEC, integer and real: ezc3d reads them


# -- 1. processor formats ---------------------------------------------------------------------------------
@needs_sample01
def test_sample01_every_readable_encoding_gives_the_same_numbers():
    files = {e: C3DFile(SAMPLE01 / f"Eb015{e}.c3d") for e in READABLE}
    ref = files["pi"]
    assert ref.T == 450 and ref.rate == 50 and ref.analog_rate == 200
    for e, f in files.items():
        assert f.T == ref.T and f.t0 == ref.t0 and list(f.points) == list(ref.points), e
        for name, xyz in ref.points.items():
            assert np.array_equal(f.points[name], xyz, equal_nan=True), (e, name)
        assert np.array_equal(f.analogs, ref.analogs, equal_nan=True), e


@needs_sample01
def test_dec_integer_file_is_not_taken_for_a_truncated_real_one():
    for e in ("vi", "vr"):
        check_size(SAMPLE01 / f"Eb015{e}.c3d")  # complete: no error


@needs_sample01
@pytest.mark.parametrize("enc", ["si", "sr"])
def test_sgi_mips_file_one_clear_error(enc):
    with pytest.raises(DataError, match=r"Eb015%s\.c3d: SGI/MIPS \(big-endian\) C3D file" % enc):
        C3DFile(SAMPLE01 / f"Eb015{enc}.c3d")


@needs_sample01
def test_truncated_dec_file_is_still_refused(tmp_path):
    for e in ("vi", "vr"):
        raw = (SAMPLE01 / f"Eb015{e}.c3d").read_bytes()
        p = tmp_path / f"cut_{e}.c3d"
        p.write_bytes(raw[: len(raw) * 2 // 3])
        with pytest.raises(DataError, match="truncated or damaged: the header announces 450 frames"):
            C3DFile(p)
