"""``gidsym report OUT``: the group curves of a cohort, from its table (``OUT/cohort.parquet``,
:mod:`gidsym.lab.cohort`) alone.

Per quantity (moment, force, power), one PNG (``OUT/cohort_moment.png``, ``cohort_force.png``,
``cohort_power.png``): a panel per joint and component with each trial side's curve (thin, grey)
and the mean ± 1 SD across the trial sides (the band: the sample SD, ddof 1; none with one
curve); and ``OUT/cohort_report.html``, a page that holds the three images (base64 ``data:``
URIs, nothing else to fetch) and the list of the trial sides drawn. Written as one file set
(:func:`gidsym._fs.write_files`).

**The curves** (:func:`cohort_curves`). A cycle's curve is its rows' values interpolated
linearly on ``points`` instants from 0 to 100 % of the cycle (the table's ``percent``; its rows
bracket the cycle, so no extrapolation). A trial side's curve is the mean of its cycles with a
plate under their stance (``plated``), of all its cycles when none has one; a trial side with
no complete cycle is left out (and listed). Values are divided by the subject's body mass
(N/kg, N·m/kg, W/kg) when every trial side drawn has one, else drawn in SI units. The figures
are drawn by :func:`gidsym.lab.plots.curves_figure`, as the per-trial plots are.
"""

from __future__ import annotations

import base64
import html
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Dict, List, Optional, Tuple, Union

import numpy as np

from .._fs import write_files
from ..errors import GidsymError
from .cohort import QUANTITIES, TABLE, read_cohort
from .plots import curves_figure, png_bytes

if TYPE_CHECKING:
    import pandas

Array = np.ndarray

#: The files :func:`write_report` writes into the output folder.
REPORT_HTML = "cohort_report.html"
PNG_NAMES = {q: f"cohort_{q}.png" for q in QUANTITIES}
_TITLES = {"moment": "net joint moments", "force": "net joint forces", "power": "joint power (> 0: generation)"}


@dataclass
class GroupCurves:
    """One quantity's curves: ``curves`` (C, P, n, k), one per trial side (``labels``, with the
    number of cycles averaged in ``cycles``), joints (n) and components (k) as the table names
    them, on ``percent`` (P,) 0–100; ``unit`` (``N·m/kg`` when ``per_kg``); ``left_out``: the
    trial sides with no complete cycle."""

    quantity: str
    joints: Tuple[str, ...]
    components: Tuple[str, ...]
    curves: Array
    labels: List[str]
    cycles: List[int]
    plated: List[bool]
    unit: str
    axes: str
    per_kg: bool
    percent: Array
    left_out: List[str] = field(default_factory=list)

    def mean_sd(self) -> Tuple[Array, Optional[Array]]:
        """(P, n, k) mean and sample SD (ddof 1; None with one curve) across the trial sides;
        NaN where no curve has a value."""
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN instants stay NaN
            mean = np.nanmean(self.curves, axis=0)
            sd = np.nanstd(self.curves, axis=0, ddof=1) if len(self.curves) > 1 else None
        return mean, sd


def cohort_curves(df: "pandas.DataFrame", quantity: str = "moment", points: int = 101,
                  per_kg: Optional[bool] = None) -> GroupCurves:
    """The time-normalised curves of ``quantity`` of every trial side of the table ``df``
    (:func:`gidsym.lab.cohort.read_cohort`; module docstring); ``per_kg``: divide by body
    mass (default: when every trial side has one)."""
    if quantity not in QUANTITIES:
        raise GidsymError(f"quantity {quantity!r}: expected one of {', '.join(QUANTITIES)}")
    d = df[df["quantity"] == quantity]
    if d.empty:
        raise GidsymError(f"the cohort table has no {quantity} rows")
    joints = tuple(str(j) for j in d["joint"].unique())
    comps = tuple(str(c) for c in d["component"].unique())
    axes = ", ".join(str(a) for a in d["coordinates"].unique())
    x = np.linspace(0.0, 100.0, int(points))
    curves, labels, ncycles, plated_used, masses, left_out = [], [], [], [], [], []
    for (trial, side), g in d.groupby(["trial", "side"], sort=False):
        label = f"{trial} {side}".strip()
        g = g[g["cycle"] >= 0]
        if g.empty:
            left_out.append(label)
            continue
        on_plate = g[g["plated"]]
        use = on_plate if not on_plate.empty else g
        per_cycle = []
        for _, gc in use.groupby("cycle", sort=True):
            arr = np.full((x.size, len(joints), len(comps)), np.nan)
            for (joint, comp), gs in gc.groupby(["joint", "component"], sort=False):
                gs = gs.sort_values("percent")
                arr[:, joints.index(str(joint)), comps.index(str(comp))] = np.interp(
                    x, gs["percent"].to_numpy(float), gs["value"].to_numpy(float))
            per_cycle.append(arr)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            curves.append(np.nanmean(per_cycle, axis=0))
        labels.append(label)
        ncycles.append(len(per_cycle))
        plated_used.append(not on_plate.empty)
        masses.append(float(g["body_mass"].iloc[0]))
    if not curves:
        raise GidsymError(f"no trial of the cohort table has a complete gait cycle ({', '.join(left_out)})")
    stack = np.stack(curves)
    m = np.asarray(masses)
    has_mass = bool(np.all(np.isfinite(m) & (m > 0)))
    if per_kg is None:
        per_kg = has_mass
    elif per_kg and not has_mass:
        raise GidsymError("per kg: some trials of the cohort table have no body mass")
    unit = str(d["unit"].iloc[0])
    if per_kg:
        stack = stack / m[:, None, None, None]
        unit += "/kg"
    return GroupCurves(quantity, joints, comps, stack, labels, ncycles, plated_used, unit, axes, per_kg, x, left_out)


def curves_png(g: GroupCurves) -> bytes:
    """The PNG of one quantity (module docstring)."""
    mean, sd = g.mean_sd()
    each = g.curves
    joints, comps = list(g.joints), list(g.components)
    if g.components == ("",):  # power: one panel per joint, in a row
        mean, each = mean[:, None, :, 0], each[:, :, None, :, 0]
        sd = None if sd is None else sd[:, None, :, 0]
        joints, comps = [""], list(g.joints)
    band = f"mean ± 1 SD of {len(g.curves)} trial sides" if sd is not None else "1 trial side"
    fig = curves_figure(mean, joints, comps, sd, x=g.percent, ylabel=f"{g.quantity} ({g.unit})",
                        xlabel="% gait cycle (foot strike to foot strike)", each=each,
                        title=f"cohort: {_TITLES[g.quantity]}, {g.axes} components; each trial side (grey), {band}")
    return png_bytes(fig)


def report_html(groups: Dict[str, GroupCurves], images: Dict[str, bytes], source: str) -> str:
    """The self-contained page: the images inline (base64), the trial sides drawn."""
    first = next(iter(groups.values()))
    rows = "\n".join(
        f"<tr><td>{html.escape(lab)}</td><td>{n}</td><td>{'plated' if p else 'all (none plated)'}</td></tr>"
        for lab, n, p in zip(first.labels, first.cycles, first.plated))
    parts = [
        "<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">', "<title>gidsym cohort report</title>",
        "<style>body{font-family:sans-serif;max-width:1100px;margin:1em auto}img{max-width:100%}"
        "td,th{padding:2px 8px;text-align:left}</style></head><body>",
        "<h1>gidsym cohort report</h1>",
        f"<p>From <code>{html.escape(source)}</code>: {len(first.labels)} trial sides. Each trial side's curve is "
        "the mean of its gait cycles with a plate under their stance (of all its cycles when none has one), "
        "time-normalised to 0–100 % of the cycle; the band is the mean ± 1 SD across the trial sides. "
        f"{'Values per kg of body mass.' if first.per_kg else 'SI units (not every trial has a body mass).'} "
        "The wrench is the one exerted by the proximal segment on the distal one.</p>",
    ]
    if first.left_out:
        parts.append(f"<p>Left out (no complete gait cycle): {html.escape(', '.join(first.left_out))}</p>")
    for q, g in groups.items():
        b64 = base64.b64encode(images[q]).decode("ascii")
        parts += [f"<h2>{html.escape(_TITLES[q].capitalize())} ({html.escape(g.unit)})</h2>",
                  f'<img alt="{html.escape(q)} curves" src="data:image/png;base64,{b64}">']
    parts += ["<h2>Trial sides</h2>", "<table><tr><th>trial side</th><th>cycles</th><th>which</th></tr>", rows,
              "</table>", "</body></html>"]
    return "\n".join(parts) + "\n"


def write_report(out: Union[str, Path], points: int = 101) -> List[Path]:
    """Read ``out/cohort.parquet`` and write the PNGs and the HTML page into ``out`` (module
    docstring); the paths written."""
    folder = Path(out)
    df = read_cohort(folder)
    groups = {q: cohort_curves(df, q, points) for q in QUANTITIES if (df["quantity"] == q).any()}
    if not groups:
        raise GidsymError(f"{folder / TABLE}: the cohort table has no rows (no trial was processed)")
    images = {q: curves_png(g) for q, g in groups.items()}
    files = {PNG_NAMES[q]: b for q, b in images.items()}
    files[REPORT_HTML] = report_html(groups, images, str(folder / TABLE)).encode()
    return write_files(folder if folder.is_dir() else folder.parent, files)
