"""Make gidsym/datasets/data/walk_crop.c3d from the Kinetics Toolkit's sample walk.c3d (Apache-2.0).

    python tools/crop_walk.py PATH/TO/walk.c3d gidsym/datasets/data/walk_crop.c3d

What is kept: every frame (221 at 100 Hz, 1.52 to 3.72 s), the events, the subject and
processing parameters, the four force plates and their 24 analog channels (2000 Hz), the
markers and Plug-in Gait axis points gidsym's reader uses (both legs), and the lab's joint
moments, powers and ground reaction forces. What is cut: the 224 EMG/IMU analog channels, the
toe axis points, and the lab's angles, joint forces, ground reaction moments and normalised
forces (so 4.6 MB become about 0.65 MB). Numbers are copied, not recomputed.
"""

from __future__ import annotations

import sys

import ezc3d
import numpy as np

KEEP_SUFFIX = ("AnkleMoment", "KneeMoment", "HipMoment", "AnklePower", "KneePower", "HipPower", "GroundReactionForce")
AXIS = tuple(f"{s}{a}" for s in ("PEL", "RFE", "RTI", "RFO", "LFE", "LTI", "LFO") for a in "OALP")
MARKERS = ("LASI", "RASI", "LPSI", "RPSI", "LTHI2", "LTHI", "LKNE", "LTIB", "LANK", "LHEE", "LTOE",
           "RTHI2", "RTHI", "RKNE", "RTIB", "RANK", "RHEE", "RTOE", "LKJC", "RKJC", "LAJC", "RAJC")
N_FORCE_CHANNELS = 24


def crop(src: str, dst: str) -> None:
    c = ezc3d.c3d(src)
    P = c["parameters"]
    labels = list(P["POINT"]["LABELS"]["value"])
    keep = [i for i, n in enumerate(labels) if n in AXIS or n in MARKERS or n[1:] in KEEP_SUFFIX]
    kept = [labels[i] for i in keep]
    c["data"]["points"] = np.ascontiguousarray(c["data"]["points"][:, keep, :])
    for k in ("residuals", "camera_masks"):
        if k in c["data"]["meta_points"]:
            c["data"]["meta_points"][k] = np.ascontiguousarray(c["data"]["meta_points"][k][:, keep, :])
    P["POINT"]["USED"]["value"] = np.array([len(keep)])
    P["POINT"]["LABELS"]["value"] = kept
    P["POINT"]["DESCRIPTIONS"]["value"] = [list(P["POINT"]["DESCRIPTIONS"]["value"])[i] for i in keep]
    for group in ("ANGLES", "FORCES", "MOMENTS", "POWERS", "MODELED_MARKERS"):
        P["POINT"][group]["value"] = [n for n in P["POINT"][group]["value"] if n in kept] or [""]
    a = slice(0, N_FORCE_CHANNELS)
    c["data"]["analogs"] = np.ascontiguousarray(c["data"]["analogs"][:, a, :])
    P["ANALOG"]["USED"]["value"] = np.array([N_FORCE_CHANNELS])
    for k in ("LABELS", "DESCRIPTIONS", "UNITS", "SCALE", "OFFSET"):
        v = P["ANALOG"][k]["value"]
        P["ANALOG"][k]["value"] = list(v)[a] if isinstance(v, list) else np.asarray(v)[a]
    c.write(dst)


if __name__ == "__main__":
    crop(sys.argv[1], sys.argv[2])
