"""What the readers and :func:`gidsym.process` found and did, as notes with a level (:class:`Note`).

A note is created with its level where it is written: ``"warning"`` when data are missing,
unknown or left out (NaN frames, a plate ignored, a load not applied), ``"info"`` for what was
done (gravity chosen, matrices re-orthonormalised, plates negated). A caller filters them by
``level`` (``[n for n in result.notes if n.level == "warning"]``), never by their words; the
text is what ``Result.notes``, ``STEM_notes.txt`` and ``gidsym run``'s report show.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Tuple

Level = Literal["info", "warning"]
LEVELS: Tuple[Level, ...] = ("info", "warning")

#: ``Note.topic`` of the notes on a joint wrench NaN at some frames (one per segment of
#: ``Result.missing``); ``gidsym run`` restates them per joint in the output frame.
WRENCH_NAN = "wrench-nan"


@dataclass(frozen=True)
class Note:
    """One note: ``level`` (``"info"`` or ``"warning"``), ``text`` (one line), and ``topic``,
    a tag for the notes a caller may want to tell apart (:data:`WRENCH_NAN`), else ``""``."""

    level: Level
    text: str
    topic: str = ""

    def __post_init__(self) -> None:
        if self.level not in LEVELS:
            raise ValueError(f"note level {self.level!r}: expected one of {LEVELS}")

    def __str__(self) -> str:
        return self.text


def info(text: str) -> Note:
    """A note of what was done."""
    return Note("info", text)


def warning(text: str, topic: str = "") -> Note:
    """A note of data missing, unknown or left out."""
    return Note("warning", text, topic)
