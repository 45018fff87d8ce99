"""PNG pictures of joint moment (and power) curves, time-normalised to a gait cycle.

matplotlib is used through its object API with the Agg canvas (``Figure`` +
``FigureCanvasAgg``): no display is needed and the global backend of the caller's
matplotlib (pyplot) is left untouched. Every function returns the PNG bytes; the caller
writes them (atomically, see :mod:`gidsym.lab.files`).
"""

from __future__ import annotations

import io
from typing import Any, Optional, Sequence

import numpy as np

from . import outputs

Array = np.ndarray


def curves_figure(curves: Array, joints: Sequence[str], axes: Sequence[str], std: Optional[Array] = None,
                  x: Optional[Array] = None, ylabel: str = "moment (N·m)", xlabel: str = "% gait cycle",
                  title: str = "", titles: Optional[Sequence[Sequence[str]]] = None) -> Any:
    """A grid figure, one row per joint, one column per axis: ``curves`` (P, n, k) against
    ``x`` (P,) (default 0–100), with a shaded band ``curves ± std`` when ``std`` (P, n, k) is
    given; ``titles`` (n × k) of the panels, default ``"joint axis"``. Returns a
    ``matplotlib.figure.Figure``."""
    from matplotlib.figure import Figure

    curves = np.asarray(curves, dtype=float)
    P, n, k = curves.shape
    if len(joints) != n or len(axes) != k:
        raise ValueError(f"curves {curves.shape}: expected {len(joints)} joints × {len(axes)} axes")
    if std is not None and np.shape(std) != curves.shape:
        raise ValueError(f"std {np.shape(std)}: expected the shape of the curves {curves.shape}")
    x = np.linspace(0.0, 100.0, P) if x is None else np.asarray(x, dtype=float)
    fig = Figure(figsize=(3.2 * k, 2.3 * n + 0.6), dpi=100, layout="constrained")
    grid = fig.subplots(n, k, squeeze=False, sharex=True)
    for i in range(n):
        for j in range(k):
            ax = grid[i][j]
            y = curves[:, i, j]
            if std is not None:
                s = np.asarray(std, dtype=float)[:, i, j]
                ax.fill_between(x, y - s, y + s, alpha=0.3, linewidth=0, color="C0", label="± 1 SD")
            ax.plot(x, y, color="C0", linewidth=1.5)
            ax.axhline(0.0, color="0.6", linewidth=0.6)
            ax.set_title(titles[i][j] if titles is not None else f"{joints[i]} {axes[j]}".strip(), fontsize=9)
            ax.grid(True, linewidth=0.3)
            ax.tick_params(labelsize=8)
            if j == 0:
                ax.set_ylabel(ylabel, fontsize=8)
            if i == n - 1:
                ax.set_xlabel(xlabel, fontsize=8)
    if title:
        fig.suptitle(title, fontsize=10)
    return fig


def png_bytes(fig: Any) -> bytes:
    """The figure rendered to PNG by the Agg canvas."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    buf = io.BytesIO()
    FigureCanvasAgg(fig).print_png(buf)
    return buf.getvalue()


def axis_labels(frame: str) -> tuple:
    """Component names of a frame: ``e1 e2 e3`` (JCS), ``X Y Z`` (ICS), ``x y z`` (SCS)."""
    return {"jcs": ("e1", "e2", "e3"), "ics": ("X", "Y", "Z")}.get(frame, ("x", "y", "z"))


#: What each JCS axis carries at the joints gidsym's readers name (docs/method.md §7; Wu et al. 2002):
#: the ankle (``zyx``: e3 the foot's X axis), the knee and hip (``zxy``: e3 the distal Y axis).
JCS_AXIS_NAMES = {
    "ankle": ("dorsi-/plantarflexion", "int./ext. rotation", "inversion–eversion"),
    "knee": ("flexion–extension", "ab-/adduction", "int./ext. rotation"),
    "hip": ("flexion–extension", "ab-/adduction", "int./ext. rotation"),
}
#: Other joints: what the axes are (``zyx``: e3 the distal X axis, ``zxy``: its Y axis).
JCS_AXES = {"zyx": ("proximal Z", "floating", "distal X"), "zxy": ("proximal Z", "floating", "distal Y")}


def _panel_titles(result: Any, frame: str) -> list:
    """One title per (joint, axis): ``"knee e1: flexion–extension"`` in the JCS."""
    joints = outputs.joint_names(result)
    axes = axis_labels(frame)
    if frame != "jcs":
        where = {"ics": "ICS", "proximal": "proximal SCS", "distal": "distal SCS"}[frame]
        return [[f"{j} {a} ({where})" for a in axes] for j in joints]
    seqs = outputs.joint_sequences(result)
    return [[f"{j} {a}: {nm}" for a, nm in zip(axes, JCS_AXIS_NAMES.get(j.lower(), JCS_AXES[s]))]
            for j, s in zip(joints, seqs)]


def _per_kg(result: Any, *arrays: Optional[Array]) -> tuple:
    """The arrays per kg of body mass when the trial has one: ``(arrays..., "/kg" or "")``."""
    m = outputs.body_mass(result)
    if m is None:
        return (*arrays, "")
    return (*(None if a is None else outputs.normalise(a, m) for a in arrays), "/kg")


def _xlabel(cycle: Optional[outputs.Cycle]) -> str:
    if cycle is None:
        return "% of the trial (no complete gait cycle in its events)"
    if cycle.describe().endswith("gait cycle"):
        return f"% gait cycle ({cycle.side} foot strike to foot strike)"
    return f"% cycle ({cycle.event} to the next)"


def moments_png(result: Any, frame: str = "jcs", projection: str = "non-orthogonal",
                std_M: Optional[Array] = None, cycle: Any = None, points: int = 101) -> bytes:
    """Joint moment curves per joint and axis of ``result`` in ``frame``, per kg of body mass
    when the trial has one, time-normalised to ``cycle`` (see
    :func:`gidsym.lab.outputs.cycle_window`: default the first complete gait cycle, else the whole
    trial); a ± 1 SD band from ``std_M`` (T, n, 3): the standard deviations of the components
    in ``frame`` (:func:`gidsym.lab.outputs.joint_wrench_std`)."""
    M = outputs.joint_wrench(result, frame, projection)["M"]
    if std_M is not None and np.shape(std_M) != M.shape:
        raise ValueError(f"std_M {np.shape(std_M)}: expected the shape of the moments {M.shape}")
    M, std, per = _per_kg(result, M, std_M)
    a, b, cyc = outputs.cycle_window(result, cycle)
    Mc = outputs.time_normalise(M, result.time, a, b, points)
    sc = None if std is None else outputs.time_normalise(std, result.time, a, b, points)
    what = f"JCS, {projection} projection" if frame == "jcs" else {"ics": "ICS", "proximal": "proximal SCS",
                                                                   "distal": "distal SCS"}[frame]
    name = getattr(getattr(result, "trial", None), "name", "") or ""
    band = ", band ± 1 SD" if std is not None else ""
    fig = curves_figure(Mc, outputs.joint_names(result), axis_labels(frame), sc, ylabel=f"moment (N·m{per})",
                        xlabel=_xlabel(cyc), title=f"{name}: net joint moments, {what}{band} "
                        "(on the distal segment by the proximal one)", titles=_panel_titles(result, frame))
    return png_bytes(fig)


def power_png(result: Any, cycle: Any = None, points: int = 101) -> bytes:
    """Joint power curves (W/kg when the trial has a body mass), one panel per joint,
    time-normalised as :func:`moments_png`."""
    P, per = _per_kg(result, outputs.joint_power(result))
    a, b, cyc = outputs.cycle_window(result, cycle)
    Pc = outputs.time_normalise(P, result.time, a, b, points)
    joints = outputs.joint_names(result)
    name = getattr(getattr(result, "trial", None), "name", "") or ""
    fig = curves_figure(Pc[:, None, :], [""], joints, ylabel=f"power (W{per})", xlabel=_xlabel(cyc),
                        title=f"{name}: joint power (> 0: generation, < 0: absorption)")
    return png_bytes(fig)
