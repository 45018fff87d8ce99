"""Files of a processed trial: CSV and OpenSim ``.sto`` tables of every joint force, moment and
power, and PNG plots, written atomically.

Table columns: ``time`` (s), then per joint ``J`` (chain order, :func:`gidsym.lab.outputs.joint_names`)
``J_F_c`` and ``J_M_c`` for the three components ``c`` named by plane, ``sagittal``, ``frontal``,
``transverse`` (the frame's axes they are about, e.g. the knee's ``e1 e2 e3``, the ankle's
``e1 e3 e2``, are in the header; the laboratory frame ``ics`` has no planes: ``X Y Z``), in a
named sign convention (:mod:`gidsym.lab.conventions`: ``axes`` by default, the components as
the axes give, N and N·m; ``plug-in-gait``, per kg; ``isb-internal``), and ``J_power`` (W, W/kg
per kg), then, when an uncertainty was propagated, ``J_F_c_std`` and ``J_M_c_std``
(first-order standard deviations of the same components). Missing values are written ``NaN``.
Earlier versions named the columns by axis (``knee_M_e1``); the header lines say which
axis each plane column holds (``knee_M: sagittal (e1) + = extensor; ...``).

The CSV starts with ``#`` lines (the convention, frame, units and the meaning of ``+`` per
joint and component: :meth:`gidsym.lab.conventions.JointMoments.header`), then the column
labels (``pandas.read_csv(path, comment="#")`` reads it). ``.sto`` (OpenSim storage, version 1):
the same lines as ``key=value`` (``convention=...``, ``knee_M=...``), then ``version=1``,
``nRows=R``, ``nColumns=C`` (time included), ``inDegrees=no``, ``endheader``, then the
tab-separated column labels and rows, the time column first.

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
from .conventions import DEFAULT as DEFAULT_CONVENTION
from .conventions import JointMoments, convention as named_convention, joint_moments, resolve
from .outputs import cycle_frames, joint_power, joint_wrench_std, result_cycle
from .plots import moments_png, power_png
from .process import Result

Array = np.ndarray


def _fmt(x: float) -> str:
    return "NaN" if not np.isfinite(x) else format(float(x), ".10g")


def table(result: Result, frame: Optional[str] = None, projection: Optional[str] = None,
          std: Optional[Dict[str, Array]] = None, convention: str = DEFAULT_CONVENTION,
          moments: Optional[JointMoments] = None) -> Tuple[List[str], Array]:
    """Column labels and the (T, 1 + 7 n) array of the output tables (module docstring) in the
    named ``convention`` (``frame``, ``projection``: as :func:`gidsym.lab.conventions.joint_moments`;
    ``moments``: its result when already computed); with ``std`` (``{"F", "M"}`` (T, n, 3),
    the standard deviations of the components in the frame's axis order:
    :func:`gidsym.lab.outputs.joint_wrench_std`) each joint also gets ``J_F_c_std``,
    ``J_M_c_std`` after ``J_power`` (T, 1 + 13 n)."""
    jm = moments if moments is not None else joint_moments(result, convention, frame, projection)
    P = joint_power(result) * jm.scale
    t = np.asarray(result.time, dtype=float)
    sd = None if std is None else {k: jm.apply(std[k], k, std=True) for k in ("F", "M")}
    labels = ["time"]
    cols = [t[:, None]]
    for i, j in enumerate(jm.joints):
        labels += [f"{j}_F_{c}" for c in jm.components] + [f"{j}_M_{c}" for c in jm.components] + [f"{j}_power"]
        cols += [jm.F[:, i], jm.M[:, i], P[:, i : i + 1]]
        if sd is not None:
            labels += [f"{j}_F_{c}_std" for c in jm.components] + [f"{j}_M_{c}_std" for c in jm.components]
            cols += [sd["F"][:, i], sd["M"][:, i]]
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


def notes_text(result: Result, nan_lines: Sequence[str], header: Sequence[Tuple[str, str]] = ()) -> str:
    """``STEM_notes.txt``: the processing settings, the convention of the tables (``header``:
    :meth:`gidsym.lab.conventions.JointMoments.header`), then the NaN rows per joint of the
    tables, then the text of every note of the reading and processing (``result.notes``), one
    per line."""
    lines = ["# gidsym run notes", "settings: " + ", ".join(f"{k}={v}" for k, v in result.settings.items())]
    if header:
        lines += ["# the tables' convention, units and signs"] + [f"{k}: {v}" for k, v in header]
    lines += ["# NaN in the tables"] + (list(nan_lines) or ["none"])
    lines += ["# notes of the reading and processing"] + ([n.text for n in result.notes] or ["none"])
    return "\n".join(lines) + "\n"


def csv_text(labels: Sequence[str], data: Array, header: Sequence[Tuple[str, str]] = ()) -> str:
    """Comma-separated text: ``# key: value`` lines of ``header``, a row of ``labels``, one
    row per frame."""
    lines = [f"# {k}: {v}" for k, v in header] + [",".join(labels)]
    lines += [",".join(_fmt(v) for v in row) for row in np.asarray(data, dtype=float)]
    return "\n".join(lines) + "\n"


def sto_text(labels: Sequence[str], data: Array, header: Sequence[Tuple[str, str]] = ()) -> str:
    """OpenSim storage text (version 1, tab-separated), ``header`` as ``key=value`` lines first;
    ``labels[0]`` must be ``"time"``."""
    if not labels or labels[0] != "time":
        raise ValueError("an OpenSim .sto table starts with the 'time' column")
    data = np.asarray(data, dtype=float)
    head = "".join(f"{k}={v}\n" for k, v in header)
    head += f"version=1\nnRows={data.shape[0]}\nnColumns={data.shape[1]}\ninDegrees=no\nendheader\n"
    body = ["\t".join(labels)] + ["\t".join(_fmt(v) for v in row) for row in data]
    return head + "\n".join(body) + "\n"


def read_csv(path: Union[str, Path]) -> Tuple[List[str], Array]:
    """Labels and data of a CSV written by :func:`csv_text` (its ``#`` lines skipped)."""
    lines = [ln for ln in Path(path).read_text().splitlines() if not ln.startswith("#")]
    return lines[0].split(","), np.array([[float(v) for v in ln.split(",")] for ln in lines[1:]])


def read_sto(path: Union[str, Path]) -> Tuple[Dict[str, str], List[str], Array]:
    """Header (key → value), labels and data of a ``.sto`` written by :func:`sto_text`."""
    lines = Path(path).read_text().splitlines()
    end = lines.index("endheader")
    header = dict(ln.split("=", 1) for ln in lines[:end])
    labels = lines[end + 1].split("\t")
    data = np.array([[float(v) for v in ln.split("\t")] for ln in lines[end + 2 :]])
    return header, labels, data


def render(result: Result, stem: str, frame: Optional[str] = None, projection: Optional[str] = None,
           uncertainty: Optional[Mapping[str, Any]] = None, plots: bool = True,
           side: Optional[str] = None, convention: str = DEFAULT_CONVENTION) -> Dict[str, bytes]:
    """Every output file of ``result`` as name → bytes, nothing written: ``STEM.csv``,
    ``STEM.sto``, ``STEM_notes.txt`` (:func:`notes_text`: settings, NaN rows per joint, the
    notes of the reading and processing), and with ``plots`` ``STEM_moments.png`` (per joint and axis, per kg,
    time-normalised to the first complete gait cycle of the events, or to the whole trial)
    and ``STEM_power.png``. ``uncertainty``: the output of ``result.propagate(...)``
    (:func:`gidsym.propagate`): the tables get the standard deviation columns and the moment
    plot a ± 1 SD band, all in ``frame``. ``convention``: the sign convention of the tables and
    the moment plot (:mod:`gidsym.lab.conventions`; it may fix the frame)."""
    frame, projection = resolve(named_convention(convention), frame, projection)
    std = None if uncertainty is None else joint_wrench_std(result, uncertainty, frame, projection)
    jm = joint_moments(result, convention, frame, projection)
    labels, data = table(result, std=std, moments=jm)
    head = jm.header()
    files = {f"{stem}.csv": csv_text(labels, data, head).encode(), f"{stem}.sto": sto_text(labels, data, head).encode(),
             f"{stem}_notes.txt": notes_text(result, nan_summary(result, labels, data, frame, side), head).encode()}
    if plots:
        cyc = result_cycle(result, side)
        files[f"{stem}_moments.png"] = moments_png(result, frame, projection,
                                                   std_M=None if std is None else std["M"], cycle=cyc,
                                                   convention=convention)
        files[f"{stem}_power.png"] = power_png(result, cycle=cyc)
    return files


def write_outputs(result: Result, out_dir: Union[str, Path], stem: Optional[str] = None, frame: Optional[str] = None,
                  projection: Optional[str] = None, uncertainty: Optional[Mapping[str, Any]] = None,
                  plots: bool = True, side: Optional[str] = None, convention: str = DEFAULT_CONVENTION,
                  extra: Optional[Callable[[Dict[str, bytes]], Mapping[str, bytes]]] = None,
                  unless: Optional[Callable[[Path], bool]] = None) -> List[Path]:
    """Render (:func:`render`) then write (:func:`write_files`) every output of ``result``;
    ``stem`` defaults to the trial's name. ``extra``: a function of the rendered files (name →
    bytes) giving more files written in the same set; ``unless``: :func:`write_files`'s (both
    :mod:`gidsym.lab.cohort`'s: a trial's rows of the cohort table, written once per run).
    Returns the paths written."""
    stem = stem or result.trial.name or "trial"
    files = render(result, stem, frame, projection, uncertainty, plots, side, convention)
    if extra is not None:
        files.update(extra(files))
    return write_files(out_dir, files, unless=unless)
