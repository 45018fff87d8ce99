"""Pictures: PNG joint moment (and power) curves time-normalised to a gait cycle, and the
uncertainty bands of :func:`gidsym.propagate` (:func:`plot_band`, :func:`plot_bands`).

matplotlib is used through its object API with the Agg canvas (``Figure`` +
``FigureCanvasAgg``): no display is needed and the global backend of the caller's
matplotlib (pyplot) is left untouched; it is imported inside the functions (importing it is
slow, and ``import gidsym`` does not need it). The PNG functions return the bytes; the caller
writes them (atomically, see :mod:`gidsym.lab.files`).
"""

from __future__ import annotations

import io
import warnings
from typing import Any, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from .events import Cycle
from .conventions import DEFAULT as DEFAULT_CONVENTION
from .conventions import JointMoments, joint_moments
from .outputs import (CycleSpec, body_mass, cycle_window, joint_names, joint_power, normalise, plate_cycles, time_normalise)
from .process import Result

Array = np.ndarray


def curves_figure(curves: Array, joints: Sequence[str], axes: Sequence[str], std: Optional[Array] = None,
                  x: Optional[Array] = None, ylabel: str = "moment (N·m)", xlabel: str = "% gait cycle",
                  title: str = "", titles: Optional[Sequence[Sequence[str]]] = None,
                  each: Optional[Array] = None, ylabels: Optional[Sequence[Sequence[str]]] = None) -> Any:
    """A grid figure, one row per joint, one column per axis: ``curves`` (P, n, k) against
    ``x`` (P,) (default 0–100), with a shaded band ``curves ± std`` when ``std`` (P, n, k) is
    given; ``each`` (C, P, n, k): C curves drawn thin under it (the cycles ``curves`` is the
    mean of); ``titles`` (n × k) of the panels, default ``"joint axis"``; ``ylabels`` (n × k):
    every panel's own y label (e.g. what ``+`` means), default ``ylabel`` on the first column.
    Returns a ``matplotlib.figure.Figure``."""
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
            if each is not None:
                for c in np.asarray(each, dtype=float)[:, :, i, j]:
                    ax.plot(x, c, color="0.55", linewidth=0.7)
            if std is not None:
                s = np.asarray(std, dtype=float)[:, i, j]
                ax.fill_between(x, y - s, y + s, alpha=0.3, linewidth=0, color="C0", label="± 1 SD")
            ax.plot(x, y, color="C0", linewidth=1.5)
            ax.axhline(0.0, color="0.6", linewidth=0.6)
            ax.set_title(titles[i][j] if titles is not None else f"{joints[i]} {axes[j]}".strip(), fontsize=9)
            ax.grid(True, linewidth=0.3)
            ax.tick_params(labelsize=8)
            if ylabels is not None:
                ax.set_ylabel(ylabels[i][j], fontsize=7)
            elif j == 0:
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


def _per_kg(result: Result, *arrays: Optional[Array]) -> Tuple[List[Optional[Array]], str]:
    """The arrays per kg of body mass when the trial has one, and the unit's suffix
    (``"/kg"`` or ``""``)."""
    m = body_mass(result)
    if m is None:
        return list(arrays), ""
    return [None if a is None else normalise(a, m) for a in arrays], "/kg"


def _xlabel(cycle: Optional[Cycle]) -> str:
    if cycle is None:
        return "% of the trial (no complete gait cycle in its events)"
    if cycle.describe().endswith("gait cycle"):
        return f"% gait cycle ({cycle.side} foot strike to foot strike)"
    return f"% cycle ({cycle.event} to the next)"


def _moment_labels(jm: JointMoments, unit: str) -> Tuple[List[List[str]], List[List[str]]]:
    """Panel titles (``"knee sagittal (e1)"``) and y labels saying what each sign means
    (``"+ extensor / − flexor (N·m/kg)"``) of the moment plot."""
    titles = [[f"{j} {c} ({a})" for c, a in zip(jm.components, jm.axes[i])] for i, j in enumerate(jm.joints)]
    ext = " (internal)" if jm.convention.external else ""
    ylabels = [[f"+ {pos}{ext}\n− {neg}\n({unit})" for pos, neg in jm.positive_M[i]] for i in range(len(jm.joints))]
    return titles, ylabels


def moments_png(result: Result, frame: Optional[str] = None, projection: Optional[str] = None,
                std_M: Optional[Array] = None, cycle: CycleSpec = None, points: int = 101,
                convention: str = DEFAULT_CONVENTION) -> bytes:
    """Joint moment curves per joint and plane of ``result`` in the sign ``convention``
    (:func:`gidsym.lab.conventions.joint_moments`; ``frame``, ``projection`` as it takes them),
    per kg of body mass when the trial has one, each panel's y axis labelled with what ``+``
    and ``−`` mean, the title naming the convention; time-normalised to ``cycle`` (see
    :func:`gidsym.lab.outputs.cycle_window`: default the first complete gait cycle with a plate
    under its stance, else the first, else the whole trial); a ± 1 SD band from ``std_M``
    (T, n, 3): the standard deviations of the components in ``frame``
    (:func:`gidsym.lab.outputs.joint_wrench_std`). With the default ``cycle`` and several
    cycles of the side with a plate under their stance
    (:func:`gidsym.lab.outputs.plate_cycles`): each cycle drawn thin, and their mean ± 1 SD
    (across the cycles, ``std_M`` unused)."""
    jm = joint_moments(result, convention, frame, projection)
    if std_M is not None and np.shape(std_M) != jm.M.shape:
        raise ValueError(f"std_M {np.shape(std_M)}: expected the shape of the moments {jm.M.shape}")
    std_c = None if std_M is None else jm.apply(std_M, "M", std=True)
    M: Optional[Array] = jm.M
    std, unit = std_c, jm.unit_M
    if not jm.convention.per_kg:
        (M, std), per = _per_kg(result, jm.M, std_c)
        unit = f"{jm.unit_M}{per}"
    assert M is not None  # given, so normalised
    frame, projection = jm.frame, jm.projection
    what = f"JCS, {projection} projection" if frame == "jcs" else {"ics": "ICS", "proximal": "proximal SCS",
                                                                   "distal": "distal SCS"}[frame]
    sense = "external" if jm.convention.external else "internal, on the distal segment by the proximal one"
    titles, ylabels = _moment_labels(jm, unit)
    name = result.trial.name
    plated = list(plate_cycles(result)) if cycle is None else []
    each = None
    if len(plated) > 1:  # several cycles with a plate under their stance: each, and their mean ± SD
        each = np.stack([time_normalise(M, result.time, c.start, c.end, points) for c in plated])
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # a frame NaN in every cycle
            Mc, sc = np.nanmean(each, axis=0), np.nanstd(each, axis=0, ddof=1)
        cyc: Optional[Cycle] = plated[0]
        band = f", {len(plated)} plated cycles (grey), mean ± 1 SD"
    else:
        a, b, cyc = cycle_window(result, cycle)
        Mc = time_normalise(M, result.time, a, b, points)
        sc = None if std is None else time_normalise(std, result.time, a, b, points)
        band = ", band ± 1 SD" if std is not None else ""
    fig = curves_figure(Mc, jm.joints, jm.components, sc, ylabel=f"moment ({unit})",
                        xlabel=_xlabel(cyc), title=f"{name}: net joint moments, convention {jm.convention.name} "
                        f"({sense}; {what}){band}", titles=titles, each=each, ylabels=ylabels)
    return png_bytes(fig)


def power_png(result: Result, cycle: CycleSpec = None, points: int = 101) -> bytes:
    """Joint power curves (W/kg when the trial has a body mass), one panel per joint,
    time-normalised as :func:`moments_png`."""
    (P,), per = _per_kg(result, joint_power(result))
    assert P is not None  # given, so normalised
    a, b, cyc = cycle_window(result, cycle)
    Pc = time_normalise(P, result.time, a, b, points)
    joints = joint_names(result)
    name = result.trial.name
    fig = curves_figure(Pc[:, None, :], [""], joints, ylabel=f"power (W{per})", xlabel=_xlabel(cyc),
                        title=f"{name}: joint power (> 0: generation, < 0: absorption)")
    return png_bytes(fig)


# -- uncertainty bands ---------------------------------------------------------------------------
_UNITS = {"F": "N", "M": "N·m"}


def plot_band(
    result: Mapping[str, Any],
    segment: str,
    axis: Union[str, int] = "z",
    quantity: str = "M",
    *,
    k: float = 1.0,
    time: Optional[Array] = None,
    ax: Any = None,
    label: Optional[str] = None,
    color: Optional[str] = None,
) -> Any:
    """Draw the mean curve of one wrench component and its band ``mean ± k·std``.

    ``result``: the output of :func:`propagate`; ``segment``: the segment whose proximal wrench
    is drawn (the joint proximal to it: ``"foot"`` → the ankle); ``axis``: ``"x"``, ``"y"``,
    ``"z"`` (ICS) or 0-2; ``quantity``: ``"F"`` or ``"M"``; ``time``: (T,) abscissa (default the
    frame index); ``ax``: a matplotlib Axes (default a new Figure's, no pyplot state).
    Returns the Axes (``matplotlib.axes.Axes``).
    """
    if quantity not in _UNITS:
        raise ValueError(f"quantity {quantity!r}: expected 'F' or 'M'")
    a = "xyz".index(axis) if isinstance(axis, str) and axis in ("x", "y", "z") else axis
    if not isinstance(a, int) or not 0 <= a <= 2:
        raise ValueError(f"axis {axis!r}: expected 'x', 'y', 'z' or 0, 1, 2")
    segments = list(result["segments"])
    if segment not in segments:
        raise ValueError(f"segment {segment!r}: expected one of {', '.join(segments)}")
    i = segments.index(segment)
    mean = np.asarray(result[quantity])[:, i, a]
    sd = np.asarray(result[f"{quantity}_std"])[:, i, a]
    t = np.arange(mean.shape[0]) if time is None else np.asarray(time, dtype=float)
    if ax is None:
        from matplotlib.figure import Figure

        ax = Figure().add_subplot()
    name = label or f"{segment} {quantity}_{'xyz'[a]}"
    (line,) = ax.plot(t, mean, color=color, label=name)
    ax.fill_between(t, mean - k * sd, mean + k * sd, color=line.get_color(), alpha=0.25,
                    linewidth=0, label=f"± {k:g} SD")
    ax.set_ylabel(f"{quantity}_{'xyz'[a]} ({_UNITS[quantity]}, ICS)")
    ax.set_xlabel("frame" if time is None else "time (s)")
    return ax


def plot_bands(
    result: Mapping[str, Any],
    quantity: str = "M",
    segments: Optional[Sequence[str]] = None,
    *,
    k: float = 1.0,
    time: Optional[Array] = None,
) -> Any:
    """A grid of :func:`plot_band`: one row per segment, one column per ICS axis. Returns the
    ``matplotlib.figure.Figure``."""
    from matplotlib.figure import Figure

    segs = list(segments or result["segments"])
    fig = Figure(figsize=(10, 2.2 * len(segs)), layout="constrained")
    axes = fig.subplots(len(segs), 3, squeeze=False, sharex=True)
    for r, seg in enumerate(segs):
        for a in range(3):
            plot_band(result, seg, a, quantity, k=k, time=time, ax=axes[r, a])
            axes[r, a].set_title(f"{seg}: {quantity}_{'xyz'[a]}", fontsize=9)
    return fig
