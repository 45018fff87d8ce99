"""Gait events: what a label means, gait cycles, stance phases (numpy only).

A trial's events are a mapping label → times (s, on the trial's clock), as C3D files store
them (``"Right Foot Strike"``, ``"Left Foot Off"``) or as other tools name them
(``"right:heel strike"``, ``"RHS"``, ``"Left Initial Contact"``). One parser reads them all
(:func:`event_kind`); the readers (stance phases for the plate-to-foot assignment) and the
outputs (gait cycles for the time normalisation) both go through it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from ..errors import InputError

Array = np.ndarray

#: Words of a label that make it a foot strike (or hand contact), and a foot off (or release).
STRIKE_WORDS = ("strike", "contact")
OFF_WORDS = ("off", "release")
_ABBREV = {"rhs": ("right", "strike"), "rfs": ("right", "strike"), "ric": ("right", "strike"),
           "lhs": ("left", "strike"), "lfs": ("left", "strike"), "lic": ("left", "strike"),
           "rto": ("right", "off"), "rfo": ("right", "off"), "lto": ("left", "off"), "lfo": ("left", "off")}


@dataclass(frozen=True)
class Cycle:
    """One cycle: a foot strike (or hand contact) to the next one of the same side (s);
    ``event``: the label it was read from (not compared)."""

    side: str
    start: float
    end: float
    event: str = field(default="", compare=False)

    def describe(self) -> str:
        """``"right gait cycle"`` for foot events (or unnamed), ``"right cycle (Right Hand
        Contact to the next)"`` for others."""
        e = self.event.lower()
        if not e or any(w in e for w in ("foot", "heel", "toe")) or e in _ABBREV:
            return f"{self.side} gait cycle"
        return f"{self.side} cycle ({self.event} to the next)"


def event_kind(name: str) -> Tuple[Optional[str], Optional[str]]:
    """``(side, kind)`` of an event label: side ``"right"``, ``"left"`` or None, kind
    ``"strike"`` (foot strike, heel strike, initial contact, hand contact), ``"off"`` (foot off,
    toe off, release) or None.

    Recognised: labels containing right/left and one of those words, e.g. ``"Right Foot
    Strike"``, ``"Left_Foot_Off"``, ``"right:heel strike"``, and ``RHS``, ``LFS``, ``RIC``,
    ``RTO``, ``LFO``.
    """
    k = name.strip().lower()
    if k in _ABBREV:
        return _ABBREV[k]
    words = re.split(r"[^a-z]+", k)
    side = "right" if "right" in words else "left" if "left" in words else None
    if any(w in words for w in STRIKE_WORDS):
        return side, "strike"
    if any(w in words for w in OFF_WORDS):
        return side, "off"
    return side, None


def _labelled_times(events: Mapping[str, Sequence[float]] | None, kind: str,
                    side: Optional[str] = None) -> Dict[str, Tuple[Array, str]]:
    out: Dict[str, List[float]] = {}
    labels: Dict[str, str] = {}
    for name, times in (events or {}).items():
        s, k = event_kind(str(name))
        if k != kind:
            continue
        key = s or "unknown"
        if side is not None and key != side:
            continue
        vals = np.atleast_1d(np.asarray(times, dtype=float)).ravel()
        out.setdefault(key, []).extend(float(v) for v in vals if np.isfinite(v))
        labels.setdefault(key, str(name))
    return {k: (np.unique(np.asarray(v)), labels[k]) for k, v in out.items()}


def event_times(events: Mapping[str, Sequence[float]] | None, kind: str,
                side: Optional[str] = None) -> Dict[str, Array]:
    """Sorted, unique times (s) of the events of ``kind`` (``"strike"`` or ``"off"``) per side
    (``"right"``, ``"left"``, ``"unknown"`` for labels without a side); with ``side``, that
    side only. Non-finite times are dropped."""
    return {k: t for k, (t, _) in _labelled_times(events, kind, side).items()}


def foot_strikes(events: Mapping[str, Sequence[float]] | None, side: Optional[str] = None) -> Dict[str, Array]:
    """Sorted foot-strike times (s) per side (:func:`event_times` of kind ``"strike"``)."""
    return event_times(events, "strike", side)


def gait_cycles(events: Mapping[str, Sequence[float]] | None, side: Optional[str] = None) -> List[Cycle]:
    """Every gait cycle in ``events``: each foot strike to the next one of the same side,
    sorted by start time; ``side`` (``"right"``, ``"left"``) keeps that side only."""
    if side not in (None, "right", "left", "unknown"):
        raise InputError(f"side {side!r}: expected 'right', 'left' or None")
    cycles = [Cycle(s, float(a), float(b), label) for s, (t, label) in _labelled_times(events, "strike", side).items()
              for a, b in zip(t[:-1], t[1:])]
    return sorted(cycles, key=lambda c: (c.start, c.side))


def stance_mask(events: Mapping[str, Sequence[float]] | None, side: str, time: Array,
                margin: int = 0) -> Optional[Array]:
    """(T,) True at the frames of ``time`` (s) where the ``side`` foot is on the ground: from
    each foot strike to the next foot off (from the start when the first event is a foot off,
    to the end when the last one is a strike), shrunk by ``margin`` frames at each event
    (plate thresholds and event detection differ by a frame or two). ``None`` when ``events``
    hold no strike or off of that side, or when they do not alternate (two strikes without a
    foot off between them, or two foot offs: events left out, e.g. only the foot strikes or
    only the foot offs marked): the stance phases cannot be told from them
    (:func:`events_alternate`)."""
    strikes = event_times(events, "strike", side).get(side, np.zeros(0))
    offs = event_times(events, "off", side).get(side, np.zeros(0))
    marks = sorted([(float(t), 1) for t in strikes] + [(float(t), 0) for t in offs])
    if not marks or not events_alternate(events, side):
        return None
    time = np.asarray(time, dtype=float)
    mask = np.zeros(len(time), bool)
    edges = [time[0] - 1.0] + [t for t, _ in marks] + [time[-1] + 1.0]
    states = [1 - marks[0][1]] + [k for _, k in marks]  # in stance before a first foot off
    dt = (time[1] - time[0]) if len(time) > 1 else 1.0
    for t_a, t_b, on in zip(edges[:-1], edges[1:], states):
        if on:
            mask |= (time >= t_a + margin * dt) & (time <= t_b - margin * dt)
    return mask


#: two events of one kind and side closer than this (s) are one event detected twice
DUPLICATE_EVENT_S = 0.03


def events_alternate(events: Mapping[str, Sequence[float]] | None, side: str) -> bool:
    """The ``side`` foot's strikes and offs alternate in time (none of them: True). A strike
    followed by a strike (or an off by an off) means events are missing between them; two of
    a kind within :data:`DUPLICATE_EVENT_S` are one event stored twice (its stance edges are
    the same to that much)."""
    strikes = event_times(events, "strike", side).get(side, np.zeros(0))
    offs = event_times(events, "off", side).get(side, np.zeros(0))
    marks = sorted([(float(t), 1) for t in strikes] + [(float(t), 0) for t in offs])
    return all(a[1] != b[1] or b[0] - a[0] < DUPLICATE_EVENT_S for a, b in zip(marks[:-1], marks[1:]))


def _strike_times(events: Mapping[str, Sequence[float]]) -> Array:
    return np.concatenate([t for t in event_times(events, "strike").values()] or [np.zeros(0)])


def _shift(events: Mapping[str, Sequence[float]], dt: float) -> Dict[str, List[float]]:
    return {k: [float(t) + dt for t in v] for k, v in events.items()}


def align_events(events: Mapping[str, Sequence[float]], start: float, end: float, rate: float,
                 onsets: Sequence[float] = ()) -> Tuple[Dict[str, List[float]], List[str], List[str]]:
    """Put events stored on another clock than the frames' onto it: ``(events, infos, warnings)``.

    The frames cover ``start``…``end`` (s). Events that all fall there are kept as they are,
    unless the same events read relative to the trial's start (0 s at the first frame, i.e.
    shifted by ``start``) also fall there and their foot strikes meet more of the plates'
    contact onsets ``onsets`` (s). Events outside the frames' time range are shifted by
    ``start`` when that brings them all inside; else by the one offset that puts at least two
    foot strikes within 3 frames of a contact onset and every event inside, when exactly one
    does. Otherwise the events outside the range are dropped (a warning names them): they
    cannot be placed on the frames."""
    evs = {k: [float(t) for t in v if np.isfinite(t)] for k, v in events.items()}
    evs = {k: v for k, v in evs.items() if v}
    infos: List[str] = []
    warns: List[str] = []
    allt = np.array([t for v in evs.values() for t in v])
    if not allt.size:
        return evs, infos, warns
    tol = 1.0 / rate
    on = np.asarray(onsets, float)
    near = max(3.0 / rate, 0.02)
    strikes = _strike_times(evs)

    def inside(o: float) -> bool:
        return bool(np.all((allt + o >= start - tol) & (allt + o <= end + tol)))

    def matched(o: float) -> int:
        if not on.size or not strikes.size:
            return 0
        return int(sum(np.min(np.abs(on - (s + o))) <= near for s in strikes))

    rel = "relative to the trial's start (0 s at the first frame)"
    if inside(0.0):
        if start != 0 and inside(start) and matched(start) > matched(0.0):
            infos.append(f"events: read {rel}, shifted by {start:+.4g} s: so {matched(start)} foot strike(s) meet "
                         f"the plates' contact onsets (as stored: {matched(0.0)})")
            return _shift(evs, start), infos, warns
        return evs, infos, warns
    span = f"{start:.4g}–{end:.4g} s"
    if start != 0 and inside(start):
        infos.append(f"events: all at {allt.min():.4g}–{allt.max():.4g} s, outside the frames' {span}; read {rel} "
                     f"(the header's first frame at {start:.4g} s): shifted by {start:+.4g} s")
        return _shift(evs, start), infos, warns
    cands = sorted({round((o - s) * rate) / rate for o in on for s in strikes})
    scored = [(matched(c), c) for c in cands if inside(c)]
    best = max((m for m, _ in scored), default=0)
    top = [c for m, c in scored if m == best]
    if best >= 2 and max(top) - min(top) <= 2.0 / rate:
        c = float(np.mean(top))
        infos.append(f"events: all at {allt.min():.4g}–{allt.max():.4g} s, outside the frames' {span}; shifted "
                     f"by {c:+.4g} s, which puts {best} foot strike(s) on the plates' contact onsets")
        return _shift(evs, c), infos, warns
    kept = {k: [t for t in v if start - tol <= t <= end + tol] for k, v in evs.items()}
    dropped = [f"{k} {t:.4g} s" for k, v in evs.items() for t in v if not start - tol <= t <= end + tol]
    warns.append(f"events outside the frames' {span} on no clock the file explains (not relative to the first "
                 f"frame, no offset matching the plates' contacts): ignored: {', '.join(dropped)}")
    return {k: v for k, v in kept.items() if v}, infos, warns
