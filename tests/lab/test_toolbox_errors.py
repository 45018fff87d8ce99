"""Bad body segment parameters in a Dumas toolbox folder (issue 10, item 25): the ChainError
names the .mat file and the struct's index, not only the segment."""

import numpy as np
import pytest
from scipy import io

import gidsym
from gidsym import ChainError

T = 6
I_GOOD = np.diag([0.01, 0.02, 0.025])


def write_folder(folder, m=(1.0, 3.5, 9.0), Is=(I_GOOD, I_GOOD, I_GOOD)):
    """A minimal toolbox folder: plate, foot, shank, thigh, pelvis standing still, 700 N."""
    folder.mkdir()
    seg = np.empty((1, 5), dtype=[("Q", "O"), ("m", "O"), ("rCs", "O"), ("Is", "O")])
    for k in range(5):  # Segment(1) the plate, (2..4) foot, shank, thigh, (5) the pelvis
        y = 0.4 * k
        Q = np.concatenate([[1.0, 0, 0], [0, y, 0], [0, y + 0.4, 0], [0, 0, 1.0]])
        seg[0, k]["Q"] = np.repeat(Q[:, None, None], T, axis=2)
        mass, inertia = (m[k - 1], Is[k - 1]) if 1 <= k <= 3 else (10.0, I_GOOD)
        seg[0, k]["m"] = np.array([[mass]])
        seg[0, k]["rCs"] = np.array([[0.0], [-0.2], [0.0]])
        seg[0, k]["Is"] = np.asarray(inertia, dtype=float)
    io.savemat(folder / "Segment.mat", {"Segment": seg})
    joint = np.empty((1, 1), dtype=[("F", "O"), ("M", "O")])
    joint[0, 0]["F"] = np.repeat(np.array([0.0, -700.0, 0.0])[:, None, None], T, axis=2)
    joint[0, 0]["M"] = np.zeros((3, 1, T))
    io.savemat(folder / "Joint.mat", {"Joint": joint})
    return folder


def test_a_good_folder_reads(tmp_path):
    trial = gidsym.read_dumas_mat(write_folder(tmp_path / "Lower_ok"))
    assert trial.chain.names == ("foot", "shank", "thigh") and trial.chain.segments[1].mass == 3.5


@pytest.mark.parametrize("kw, index, message", [
    (dict(Is=(I_GOOD, np.diag([1.0, 1.0, 3.0]), I_GOOD)), "Segment(3) (shank)", "field 'inertia': not a physical"),
    (dict(Is=(I_GOOD, I_GOOD, np.diag([1e308] * 3))), "Segment(4) (thigh)", "field 'inertia': entries too large"),
    (dict(m=(-1.0, 3.5, 9.0)), "Segment(2) (foot)", "field 'mass': expected a finite mass > 0"),
])
def test_bad_bsp_names_the_mat_file(tmp_path, kw, index, message):
    folder = write_folder(tmp_path / "Lower_bad", **kw)
    with pytest.raises(ChainError) as e:
        gidsym.read_dumas_mat(folder)
    msg = str(e.value)
    assert msg.startswith(f"{folder / 'Segment.mat'}: {index}: ") and message in msg, msg
    assert "\n" not in msg
