"""Files of a processed trial: CSV and OpenSim ``.sto`` tables of every joint force, moment and
power, and PNG plots, written atomically.

Table columns: ``time`` (s), then per joint ``J`` (chain order, :func:`gidsym.lab.outputs.joint_names`)
``J_F_a`` (N) and ``J_M_a`` (N·m) for the three components ``a`` of the chosen frame (``e1 e2
e3`` in the JCS, ``X Y Z`` in the ICS, ``x y z`` in a segment's SCS), and ``J_power`` (W), then,
when an uncertainty was propagated, ``J_F_a_std`` and ``J_M_a_std`` (first-order standard
deviations of the same components, N, N·m). SI units, not normalised. The wrench is the one
exerted BY the proximal segment ON the distal one (:mod:`gidsym.lab.outputs` names the other
conventions). Missing values are written ``NaN``.

``.sto`` (OpenSim storage, version 1): the header ``version=1``, ``nRows=R``, ``nColumns=C``
(time included), ``inDegrees=no``, ``endheader``, then the tab-separated column labels and rows,
the time column first.

Nothing is half written: all contents are rendered before the first file is written, every
file goes to a temporary name, then all are renamed into place; if anything fails the old
files are restored, and a write killed midway is rolled back by the next write into the
folder (:func:`gidsym._fs.write_files` and its journal).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from .._fs import write_files
from .arrays import frame_ranges
from .outputs import axis_labels, cycle_frames, joint_names, joint_power, joint_wrench, joint_wrench_std, result_cycle
from .plots import moments_png, power_png
from .process import Result

Array = np.ndarray


def _fmt(x: float) -> str:
    return "NaN" if not np.isfinite(x) else format(float(x), ".10g")


def table(result: Result, frame: str = "jcs", projection: str = "non-orthogonal",
          std: Optional[Dict[str, Array]] = None) -> Tuple[List[str], Array]:
    """Column labels and the (T, 1 + 7 n) array of the output tables (module docstring);
    with ``std`` (``{"F", "M"}`` (T, n, 3), the standard deviations of the components in
    ``frame``: :func:`gidsym.lab.outputs.joint_wrench_std`) each joint also gets ``J_F_a_std``,
    ``J_M_a_std`` after ``J_power`` (T, 1 + 13 n)."""
    w = joint_wrench(result, frame, projection)
    P = joint_power(result)
    t = np.asarray(result.time, dtype=float)
    axes = axis_labels(frame)
    labels = ["time"]
    cols = [t[:, None]]
    for i, j in enumerate(joint_names(result)):
        labels += [f"{j}_F_{a}" for a in axes] + [f"{j}_M_{a}" for a in axes] + [f"{j}_power"]
        cols += [w["F"][:, i], w["M"][:, i], P[:, i : i + 1]]
        if std is not None:
            labels += [f"{j}_F_{a}_std" for a in axes] + [f"{j}_M_{a}_std" for a in axes]
            cols += [std["F"][:, i], std["M"][:, i]]
    return labels, np.concatenate(cols, axis=1)


def nan_frames(labels: Sequence[str], data: Array) -> Dict[str, Array]:
    """Joint → indices of the table rows (frames) where any of its columns is NaN, for the
    joints that have such rows (labels as :func:`table`)."""
    out: Dict[str, Array] = {}
    joints = [lab[: -len("_power")] for lab in labels if lab.endswith("_power")]
    for j in joints:
        cols = [k for k, lab in enumerate(labels) if lab.startswith(j + "_") and not lab.endswith("_std")]
        bad = np.flatnonzero(~np.all(np.isfinite(np.asarray(data)[:, cols]), axis=1))
        if bad.size:
            out[j] = bad
    return out


def nan_summary(result: Result, labels: Sequence[str], data: Array, frame: str,
                side: Optional[str] = None) -> List[str]:
    """One line per joint with NaN rows in the table (components in ``frame``): how many
    frames, which, and how many of them fall within the gait cycle of the plots."""
    bad = nan_frames(labels, data)
    if not bad:
        return []
    cyc = result_cycle(result, side)
    sel = cycle_frames(result, cyc) if cyc is not None else None
    T = len(data)
    lines = []
    for j, rows in bad.items():
        inc = f", {int(sel[rows].sum())} of them in the {cyc.describe()}" if cyc is not None and sel is not None else ""
        lines.append(f"joint {j!r} ({frame}): NaN at {rows.size} of {T} frame(s) ({frame_ranges(rows)}){inc}")
    return lines


def notes_text(result: Result, nan_lines: Sequence[str]) -> str:
    """``STEM_notes.txt``: the processing settings, then the NaN rows per joint of the tables,
    then the text of every note of the reading and processing (``result.notes``), one per line."""
    lines = ["# gidsym run notes", "settings: " + ", ".join(f"{k}={v}" for k, v in result.settings.items())]
    lines += ["# NaN in the tables"] + (list(nan_lines) or ["none"])
    lines += ["# notes of the reading and processing"] + ([n.text for n in result.notes] or ["none"])
    return "\n".join(lines) + "\n"


def csv_text(labels: Sequence[str], data: Array) -> str:
    """Comma-separated text: a header row of ``labels``, one row per frame."""
    lines = [",".join(labels)]
    lines += [",".join(_fmt(v) for v in row) for row in np.asarray(data, dtype=float)]
    return "\n".join(lines) + "\n"


def sto_text(labels: Sequence[str], data: Array) -> str:
    """OpenSim storage text (version 1, tab-separated); ``labels[0]`` must be ``"time"``."""
    if not labels or labels[0] != "time":
        raise ValueError("an OpenSim .sto table starts with the 'time' column")
    data = np.asarray(data, dtype=float)
    head = f"version=1\nnRows={data.shape[0]}\nnColumns={data.shape[1]}\ninDegrees=no\nendheader\n"
    body = ["\t".join(labels)] + ["\t".join(_fmt(v) for v in row) for row in data]
    return head + "\n".join(body) + "\n"


def read_csv(path: Union[str, Path]) -> Tuple[List[str], Array]:
    """Labels and data of a CSV written by :func:`csv_text`."""
    lines = Path(path).read_text().splitlines()
    return lines[0].split(","), np.array([[float(v) for v in ln.split(",")] for ln in lines[1:]])


def read_sto(path: Union[str, Path]) -> Tuple[Dict[str, str], List[str], Array]:
    """Header (key → value), labels and data of a ``.sto`` written by :func:`sto_text`."""
    lines = Path(path).read_text().splitlines()
    end = lines.index("endheader")
    header = dict(ln.split("=", 1) for ln in lines[:end])
    labels = lines[end + 1].split("\t")
    data = np.array([[float(v) for v in ln.split("\t")] for ln in lines[end + 2 :]])
    return header, labels, data


def render(result: Result, stem: str, frame: str = "jcs", projection: str = "non-orthogonal",
           uncertainty: Optional[Mapping[str, Any]] = None, plots: bool = True,
           side: Optional[str] = None) -> Dict[str, bytes]:
    """Every output file of ``result`` as name → bytes, nothing written: ``STEM.csv``,
    ``STEM.sto``, ``STEM_notes.txt`` (:func:`notes_text`: settings, NaN rows per joint, the
    notes of the reading and processing), and with ``plots`` ``STEM_moments.png`` (per joint and axis, per kg,
    time-normalised to the first complete gait cycle of the events, or to the whole trial)
    and ``STEM_power.png``. ``uncertainty``: the output of ``result.propagate(...)``
    (:func:`gidsym.propagate`): the tables get the standard deviation columns and the moment
    plot a ± 1 SD band, all in ``frame``."""
    std = None if uncertainty is None else joint_wrench_std(result, uncertainty, frame, projection)
    labels, data = table(result, frame, projection, std)
    files = {f"{stem}.csv": csv_text(labels, data).encode(), f"{stem}.sto": sto_text(labels, data).encode(),
             f"{stem}_notes.txt": notes_text(result, nan_summary(result, labels, data, frame, side)).encode()}
    if plots:
        cyc = result_cycle(result, side)
        files[f"{stem}_moments.png"] = moments_png(result, frame, projection,
                                                   std_M=None if std is None else std["M"], cycle=cyc)
        files[f"{stem}_power.png"] = power_png(result, cycle=cyc)
    return files


def write_outputs(result: Result, out_dir: Union[str, Path], stem: Optional[str] = None, frame: str = "jcs",
                  projection: str = "non-orthogonal", uncertainty: Optional[Mapping[str, Any]] = None,
                  plots: bool = True, side: Optional[str] = None,
                  extra: Optional[Callable[[Dict[str, bytes]], Mapping[str, bytes]]] = None,
                  unless: Optional[Callable[[Path], bool]] = None) -> List[Path]:
    """Render (:func:`render`) then write (:func:`write_files`) every output of ``result``;
    ``stem`` defaults to the trial's name. ``extra``: a function of the rendered files (name →
    bytes) giving more files written in the same set; ``unless``: :func:`write_files`'s (both
    :mod:`gidsym.lab.cohort`'s: a trial's rows of the cohort table, written once per run).
    Returns the paths written."""
    stem = stem or result.trial.name or "trial"
    files = render(result, stem, frame, projection, uncertainty, plots, side)
    if extra is not None:
        files.update(extra(files))
    return write_files(out_dir, files, unless=unless)
