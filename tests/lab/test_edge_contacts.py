"""Plate contacts cut by the start or the end of the recording (loaded at its first or last
frame): not used by default (``read_c3d(edge_contacts="drop")``, as Vicon Nexus's plate
auto-assignment: the lab's stored ``GroundReactionForce`` of walk.c3d is absent there), kept
with ``edge_contacts="keep"`` / ``gidsym run --edge-contacts keep``."""

from __future__ import annotations

import numpy as np
import pytest
from tests.lab.test_c3d_quirks import WALK, rewrite

from gidsym.errors import InputError
from gidsym.lab.c3d import C3DFile, cut_contacts, read_c3d

needs_walk = pytest.mark.skipif(not WALK.is_file(), reason=f"{WALK} is absent (the Kinetics Toolkit sample; CI has it)")


def test_cut_contacts_are_the_runs_touching_the_first_or_last_frame():
    c = np.array([1, 1, 0, 0, 1, 1, 1, 0, 1, 1], bool)
    assert cut_contacts(c).tolist() == [1, 1, 0, 0, 0, 0, 0, 0, 1, 1]
    assert not cut_contacts(np.array([0, 1, 1, 0], bool)).any()
    assert not cut_contacts(np.ones(4, bool)).any()  # never unloaded (an offset): no contact to tell apart


def _loaded_from_the_start(tmp_path):
    """walk.c3d with plate 4 (the right foot's, contact frames 15–84) loaded from frame 0: its
    channels' samples before frame 40 set to those at frame 40 (the vertical force stays
    above the threshold from frame 0 to 84). Plate 1 is loaded to the last frame already."""

    def edit(c):
        fp = c["parameters"]["FORCE_PLATFORM"]
        chans = np.asarray(fp["CHANNEL"]["value"], int)[:, 3] - 1  # plate 4's channels, 0-based
        ratio = int(round(c["header"]["analogs"]["frame_rate"] / c["header"]["points"]["frame_rate"]))
        a = np.array(c["data"]["analogs"], float)
        a[0, chans, :40 * ratio] = a[0, chans, 40 * ratio][:, None]
        c["data"]["analogs"] = a

    return rewrite(tmp_path, "edge_start.c3d", edit)


def _applied(ld):
    """(T,) frames where a load is applied (finite and not zero)."""
    return np.all(np.isfinite(ld.grf), axis=1) & np.any(ld.grf != 0, axis=1)


@needs_walk
def test_contacts_cut_by_the_recording_are_nan_with_one_note_and_keep_uses_them(tmp_path):
    """Plate 4 loaded at frame 0, plate 1 at the last frame: by default the right foot gets
    neither over those contacts (NaN wherever 'keep' applies them, applied nowhere), one
    warning each names the plate, the frames and why; the left foot's plate 2 contact (inside
    the recording) is bitwise the same in both modes; 'keep' applies the plates' own wrench
    where the frame-by-frame assignment puts the foot (seen failing before: no such option,
    and the cut contacts applied)."""
    p = _loaded_from_the_start(tmp_path)
    f = C3DFile(p)
    plate = {d.name: d for d in f.plate_data(20.0)}
    assert cut_contacts(plate["plate4"].contact).sum() == 85 and plate["plate4"].contact[:85].all()
    drop, keep = read_c3d(p, side="right"), read_c3d(p, side="right", edge_contacts="keep")
    cut = [n for n in drop.notes if "cut by" in n.text]
    assert len(cut) == 2 and all(n.level == "warning" for n in cut), [n.text for n in cut]
    assert cut[0].text.startswith("plate1 contact frames 123–220: contact cut by the end of the recording")
    assert cut[1].text.startswith("plate4 contact frames 0–84: contact cut by the start of the recording")
    assert all("--edge-contacts keep" in n.text for n in cut)
    assert not any("cut by" in n.text for n in keep.notes)
    for name in ("plate1", "plate4"):
        used = _applied(keep.loads[name])
        assert used.sum() >= 40, name
        assert np.all(np.isnan(drop.loads[name].grf[used])), name
        assert not _applied(drop.loads[name]).any(), name
        ks = np.flatnonzero(used)  # keep: the plate's own wrench and CoP there, unchanged
        assert np.array_equal(keep.loads[name].grf[ks], plate[name].F[ks])
        assert np.array_equal(keep.loads[name].cop[ks], plate[name].cop[ks])
    ldrop, lkeep = read_c3d(p, side="left"), read_c3d(p, side="left", edge_contacts="keep")
    for name in ("plate2", "unmeasured"):
        for k in ("cop", "grf", "grm"):
            assert np.array_equal(getattr(ldrop.loads[name], k), getattr(lkeep.loads[name], k), equal_nan=True)


def test_edge_contacts_must_be_drop_or_keep():
    with pytest.raises(InputError, match="edge_contacts 'maybe': expected one of"):
        read_c3d(WALK, edge_contacts="maybe")


def test_run_passes_edge_contacts_to_read_c3d():
    """``gidsym run --edge-contacts keep`` reaches ``read_c3d(edge_contacts="keep")``; not given,
    read_c3d's default applies (the keyword is left out)."""
    from gidsym import cli
    from gidsym.lab import runner

    args = cli.parser().parse_args(["run", "--preset", "lower_limb", "t.c3d", "-o", "o", "--edge-contacts", "keep"])
    opts = runner.RunOptions(out="o", **cli._c3d_args(args))
    assert runner.c3d_options(opts)["edge_contacts"] == "keep"
    args = cli.parser().parse_args(["run", "--preset", "lower_limb", "t.c3d", "-o", "o"])
    assert "edge_contacts" not in runner.c3d_options(runner.RunOptions(out="o", **cli._c3d_args(args)))
