"""``gidsym report OUT``: the group curves of a cohort, from its table (``OUT/cohort.parquet``,
:mod:`gidsym.lab.cohort`) alone.

Per quantity (moment, force, power), one PNG (``OUT/cohort_moment.png``, ``cohort_force.png``,
``cohort_power.png``): a panel per joint and plane (sagittal, frontal, transverse; per joint and
component ``x y z`` in the ICS, which has no planes; per joint for power) with each trial side's
curve (thin, grey) and the mean ± 1 SD across the trial sides (the band: the sample SD, ddof 1;
none with one curve); and ``OUT/cohort_report.html``, a page that holds the three images (base64
``data:`` URIs, nothing else to fetch) and the list of the trial sides drawn. Written as one file
set (:func:`gidsym._fs.write_files`).

**Planes, not axes.** A panel holds one plane of one joint, whatever axis carries it (the
table's ``plane``: the knee's transverse component is ``e3``, the ankle's ``e2``); its title
names the plane, the axis, and what ``+`` means in the table's ``convention`` (``knee sagittal
(e1)`` / ``+ extensor``; for ``plug-in-gait``, an external convention, ``+ extensor
(internal)``, i.e. an external flexion moment, as the per-trial plots say it), derived from
the table's convention, joint, plane and side by :func:`gidsym.lab.conventions.meaning`.

**Sides under the ``axes`` convention.** With ``axes`` (the default of ``gidsym run``) the
components are signed by the frame's axes, and every segment frame has Z to the subject's right
on both legs: the frontal and transverse moments of a left leg have the opposite sign of the
same motion's on the right leg (an adductor moment is ``+e2`` on the right, ``−e2`` on the
left; the medio-lateral force likewise; docs/method.md §11). Averaging both sides would cancel
them. So for an ``axes`` table holding both sides, forces and moments are **drawn per side**: a
mean ± 1 SD band for each side (right blue, left orange; each trial side's curve grey under
them), never pooled; the panel titles say what ``+`` means on each side (``+ adductor (R),
abductor (L)``). Power (a scalar) and the
tables of the named conventions (``isb-internal``, ``plug-in-gait``: the same sign for the same
motion on both sides) are pooled across sides. To pool every plane, run the trials with
``--convention isb-internal`` (or ``plug-in-gait``).

**The curves** (:func:`cohort_curves`). A cycle's curve is its rows' values interpolated
linearly on ``points`` instants from 0 to 100 % of the cycle (the table's ``percent``; its rows
bracket the cycle, so no extrapolation). A trial side's curve is the mean of its cycles with a
plate under their stance (``plated``), of all its cycles when none has one; a trial side with
no complete cycle is left out (and listed). Values already per kg (the table's ``unit``, e.g.
``N·m/kg`` of ``plug-in-gait``) are drawn as they are; SI values are divided by the subject's
body mass (N/kg, N·m/kg, W/kg) when every trial side drawn has one, else drawn in SI units. A
table whose trials were processed in different conventions or frames (``coordinates``), or
with different units, is refused, naming them: their numbers cannot be averaged. The figures
are drawn by :func:`gidsym.lab.plots.curves_figure`, as the per-trial plots are.
"""

from __future__ import annotations

import base64
import html
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from .._fs import write_files
from ..errors import GidsymError, InputError
from .cohort import QUANTITIES, TABLE, read_cohort
from .conventions import AGENT, CONVENTIONS, PLANES, Convention, meaning
from .conventions import convention as named_convention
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
    """One quantity's curves: ``curves`` (C, P, n, k), one per trial side (``labels``, its side
    in ``sides``, with the number of cycles averaged in ``cycles``), joints (n) and panel
    columns (k) ``components``: the planes, or the frame's components where the table has no
    planes (ICS), ``("",)`` for power; on ``percent`` (P,) 0–100; ``unit`` (``N·m/kg`` when
    ``per_kg``); ``convention`` and ``axes`` (the frame) of the table; ``titles`` (n × k) of the
    panels; ``by_side``: drawn as one band per side, not pooled (module docstring);
    ``left_out``: the trial sides with no complete cycle."""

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
    sides: List[str] = field(default_factory=list)
    convention: str = ""
    by_side: bool = False
    titles: List[List[str]] = field(default_factory=list)

    def mean_sd(self, side: Optional[str] = None) -> Tuple[Array, Optional[Array]]:
        """(P, n, k) mean and sample SD (ddof 1; None with one curve) across the trial sides
        (those of ``side`` only, when given); NaN where no curve has a value."""
        curves = self.curves if side is None else self.curves[[s == side for s in self.sides]]
        if len(curves) == 0:
            raise GidsymError(f"no {side!r} trial side among {', '.join(self.labels)}")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN instants stay NaN
            mean = np.nanmean(curves, axis=0)
            sd = np.nanstd(curves, axis=0, ddof=1) if len(curves) > 1 else None
        return mean, sd

    def bands(self) -> List[Tuple[str, int, Array, Optional[Array]]]:
        """What the figure draws: ``(side, count, mean, sd)``, one per side (in the order
        right, left, others) when ``by_side``, else one pooled, side ``""``."""
        if not self.by_side:
            return [("", len(self.curves), *self.mean_sd())]
        order = sorted(set(self.sides), key=lambda s: ({"right": 0, "left": 1}.get(s, 2), s))
        return [(s, self.sides.count(s), *self.mean_sd(s)) for s in order]


def _names(trials: Sequence[str], most: int = 5) -> str:
    ts = sorted(set(trials))
    return ", ".join(ts[:most]) + (f" and {len(ts) - most} more" if len(ts) > most else "")


def _one(d: "pandas.DataFrame", column: str, what: str, hint: str) -> str:
    """The one value of ``column`` in ``d``; several: :class:`GidsymError` naming them and their trials."""
    values = [str(v) for v in d[column].unique()]
    if len(values) == 1:
        return values[0]
    said = "; ".join(f"{v!r} (trials {_names(list(d.loc[d[column] == v, 'trial'].astype(str)))})" for v in values)
    raise GidsymError(f"the cohort table mixes {what}: {said}; a group curve needs one: {hint}")


def _positive(conv: Optional[Convention], quantity: str, joint: str, plane: str, component: str,
              sides: Sequence[str]) -> str:
    """What ``+`` means in a panel (module docstring), per side where the sides differ; ``""``
    without a plane or a known convention."""
    if conv is None or not plane or quantity == "power":
        return ""
    q = "M" if quantity == "moment" else "F"
    said = []
    for side in sides:
        pos = meaning(conv, joint, plane, side or None, q, component)[0]
        if q == "M" and conv.external and pos in AGENT.values():  # as the per-trial plots say it
            pos = f"{pos} (internal)"
        said.append((side, pos))
    if len({p for _, p in said}) == 1:
        return f"+ {said[0][1]}"
    return "+ " + ", ".join(f"{p} ({s[:1].upper() or '?'})" for s, p in said)  # (R), (L)


def cohort_curves(df: "pandas.DataFrame", quantity: str = "moment", points: int = 101,
                  per_kg: Optional[bool] = None) -> GroupCurves:
    """The time-normalised curves of ``quantity`` of every trial side of the table ``df``
    (:func:`gidsym.lab.cohort.read_cohort`; module docstring), per joint and plane; ``per_kg``:
    divide SI values by body mass (default: when every trial side has one; values already per
    kg are never divided again)."""
    if quantity not in QUANTITIES:
        raise GidsymError(f"quantity {quantity!r}: expected one of {', '.join(QUANTITIES)}")
    d = df[df["quantity"] == quantity]
    if d.empty:
        raise GidsymError(f"the cohort table has no {quantity} rows")
    conv_name = _one(df, "convention", "sign conventions",
                     "run those trials again with the same --convention (gidsym run ... --convention NAME)")
    frame = _one(df, "coordinates", "frames (coordinates)", "run those trials again with the same --frame")
    unit = _one(d, "unit", f"{quantity} units", "run those trials again with the same --convention")
    column = "plane" if (d["plane"] != "").any() else "component"
    joints = tuple(str(j) for j in d["joint"].unique())
    comps = tuple(str(c) for c in d[column].unique())
    if column == "plane":
        comps = tuple(p for p in PLANES if p in comps) + tuple(c for c in comps if c not in PLANES)
    sides_all = sorted({str(s) for s in d["side"].unique()}, key=lambda s: ({"right": 0, "left": 1}.get(s, 2), s))
    by_side = conv_name == "axes" and quantity != "power" and len(sides_all) > 1
    try:
        conv: Optional[Convention] = named_convention(conv_name)
    except InputError:  # a convention this version does not know: titles without the meaning of +
        conv = None
    axis_of = {(str(j), str(p)): str(c) for j, p, c in d[["joint", "plane", "component"]].drop_duplicates()
               .itertuples(index=False)}
    titles = []
    for j in joints:
        row = []
        for c in comps:
            if column == "plane":
                comp = axis_of.get((j, c), "")
                pos = _positive(conv, quantity, j, c, comp, sides_all)
                row.append(f"{j} {c} ({comp})" + (f"\n{pos}" if pos else ""))
            else:
                row.append(f"{j} {c}".strip())
        titles.append(row)
    x = np.linspace(0.0, 100.0, int(points))
    curves, labels, ncycles, plated_used, masses, left_out, sides = [], [], [], [], [], [], []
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
            for (joint, comp), gs in gc.groupby(["joint", column], sort=False):
                gs = gs.sort_values("percent")
                arr[:, joints.index(str(joint)), comps.index(str(comp))] = np.interp(
                    x, gs["percent"].to_numpy(float), gs["value"].to_numpy(float))
            per_cycle.append(arr)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            curves.append(np.nanmean(per_cycle, axis=0))
        labels.append(label)
        sides.append(str(side))
        ncycles.append(len(per_cycle))
        plated_used.append(not on_plate.empty)
        masses.append(float(g["body_mass"].iloc[0]))
    if not curves:
        raise GidsymError(f"no trial of the cohort table has a complete gait cycle ({', '.join(left_out)})")
    stack = np.stack(curves)
    m = np.asarray(masses)
    has_mass = bool(np.all(np.isfinite(m) & (m > 0)))
    if unit.endswith("/kg"):  # per kg already (plug-in-gait): never divided again
        if per_kg is False:
            raise GidsymError(f"the cohort table's {quantity} values are per kg already ({unit}, convention "
                              f"{conv_name!r}): they cannot be drawn in SI units")
        per_kg = True
    else:
        if per_kg is None:
            per_kg = has_mass
        elif per_kg and not has_mass:
            raise GidsymError("per kg: some trials of the cohort table have no body mass")
        if per_kg:
            stack = stack / m[:, None, None, None]
            unit += "/kg"
    return GroupCurves(quantity, joints, comps, stack, labels, ncycles, plated_used, unit, frame, per_kg, x, left_out,
                       sides, conv_name, by_side, titles)


#: The colour of each side's band (matplotlib's cycle: right C0, left C1).
SIDE_COLOURS = {"right": "C0", "left": "C1"}


def curves_figure_of(g: GroupCurves) -> Any:
    """The figure of one quantity (module docstring): :func:`gidsym.lab.plots.curves_figure`
    with the first band, the other sides' bands (``by_side``) drawn on its panels."""
    bands = g.bands()
    side0, n0, mean, sd = bands[0]
    each = g.curves
    joints, comps, titles = list(g.joints), list(g.components), g.titles
    power = g.components == ("",)
    if power:  # power: one panel per joint, in a row
        mean, each = mean[:, None, :, 0], each[:, :, None, :, 0]
        sd = None if sd is None else sd[:, None, :, 0]
        joints, comps, titles = [""], list(g.joints), [list(g.joints)]
    if g.by_side:
        band = "mean ± 1 SD per side, not pooled (axes convention: the sides' signs differ)"
    else:
        band = f"mean ± 1 SD of {n0} trial sides" if sd is not None else "1 trial side"
    fig = curves_figure(mean, joints, comps, sd, x=g.percent, ylabel=f"{g.quantity} ({g.unit})",
                        xlabel="% gait cycle (foot strike to foot strike)", each=each, titles=titles,
                        title=f"cohort: {_TITLES[g.quantity]}, convention {g.convention}, {g.axes} frame\n"
                              f"each trial side (grey), {band}")
    if g.by_side:
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch

        panels = fig.axes[: len(joints) * len(comps)]  # row-major, as curves_figure made them
        for k, (side, _, m, s) in enumerate(bands[1:], start=1):
            colour = SIDE_COLOURS.get(side, f"C{k + 1}")
            for idx, ax in enumerate(panels):
                i, j = divmod(idx, len(comps))
                if s is not None:
                    ax.fill_between(g.percent, m[:, i, j] - s[:, i, j], m[:, i, j] + s[:, i, j], alpha=0.3,
                                    linewidth=0, color=colour)
                ax.plot(g.percent, m[:, i, j], color=colour, linewidth=1.5)
        handles: List[Any] = []
        for k, (side, n, _, s) in enumerate(bands):
            colour = "C0" if k == 0 else SIDE_COLOURS.get(side, f"C{k + 1}")
            handles.append(Patch(color=colour, alpha=0.3 if s is not None else 1.0,
                                 label=f"{side}: mean{' ± 1 SD' if s is not None else ''} of {n}"))
        handles.append(Line2D([], [], color="0.55", linewidth=0.7, label="each trial side"))
        panels[0].legend(handles=handles, fontsize=6, loc="best")
    return fig


def curves_png(g: GroupCurves) -> bytes:
    """The PNG of one quantity (:func:`curves_figure_of`)."""
    return png_bytes(curves_figure_of(g))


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
        f"{'Values per kg of body mass.' if first.per_kg else 'SI units (not every trial has a body mass).'}</p>",
        f"<p>Sign convention <code>{html.escape(first.convention)}</code>"
        f"{': ' + html.escape(CONVENTIONS[first.convention].description) if first.convention in CONVENTIONS else ''}"
        f"; components in the <code>{html.escape(first.axes)}</code> frame. Each panel is one plane of one joint "
        "(its title names the frame axis carrying it and what + means).</p>",
    ]
    if any(g.by_side for g in groups.values()):
        parts.append("<p><b>Sides drawn apart.</b> In the <code>axes</code> convention the frontal and transverse "
                     "moments (and the medio-lateral force) of a left leg have the opposite sign of the same motion's "
                     "on the right leg, so the forces and moments are drawn as one mean ± 1 SD band per side "
                     "(right blue, left orange), not pooled. Run the trials with <code>--convention isb-internal</code> "
                     "or <code>--convention plug-in-gait</code> to pool both sides.</p>")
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
