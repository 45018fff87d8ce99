"""``gidsym run``: find the trials, read, process and write each one, in parallel if asked.

A trial is a ``.c3d`` file (read by ``gidsym.read_c3d``) or a folder of Dumas's toolbox
(``Segment.mat`` + ``Joint.mat``, read by ``gidsym.read_dumas_mat``); a folder holding such files
or folders is a set of trials. Each trial is processed by ``gidsym.process`` with the options
given, then :func:`gidsym.lab.files.write_outputs` writes ``STEM.csv``, ``STEM.sto``,
``STEM_notes.txt`` (every note, NaN frames per joint), ``STEM_moments.png`` and
``STEM_power.png`` into the output folder, ``STEM`` being the file's
stem and the side (``walk_right``) or the folder's real name (:func:`trial_stem`; two trials of one
stem are refused before anything is written). A trial that fails is reported with its reason and the others go
on; nothing of a failed trial is left half written.

Every trial runs in a worker process (:func:`run_many`, also with one job): a reader or a
compiled library that crashes the process (a damaged C3D file can segfault ezc3d) ends that
trial only, reported as ``crashed: signal 11 in the C3D reader``; a new worker takes the rest.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import sys
import time
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, TextIO, Tuple, Union

from .._fs import recover
from ..errors import DataError, GidsymError
from ..model.chain import Chain
from .c3d import read_c3d
from .conventions import DEFAULT as DEFAULT_CONVENTION
from .conventions import convention as named_convention
from .conventions import resolve
from .files import nan_summary, table, write_outputs
from .notes import WRENCH_NAN
from .outputs import result_cycle
from .process import Result, process, scaled_preset
from .toolbox import read_dumas_mat
from .trial import Trial

#: The file that marks a folder of Dumas's toolbox.
DUMAS_MARK = "Segment.mat"


@dataclass(frozen=True)
class RunOptions:
    """What ``gidsym run`` does with each trial (picklable: sent to worker processes).

    ``uncertainty``: ``(name, std)`` pairs of :func:`gidsym.propagate` (``("mass", "10%")``,
    ``("com", "0.02")``): propagated to every joint force and moment (CSV/.sto ``_std``
    columns, a ± 1 SD band on the moment plot); empty: none. ``convention``: the sign
    convention of the tables and plots (:mod:`gidsym.lab.conventions`); ``frame``,
    ``projection``: ``None`` for the convention's (``axes``: ``jcs``, ``non-orthogonal``);
    ``filter_loads``: the loads filtered as the kinematics (``gidsym.process(filter_loads=True)``)."""

    out: str
    chain_file: Optional[str] = None
    preset: Optional[str] = None
    frame: Optional[str] = None
    projection: Optional[str] = None
    derivatives: Optional[str] = None
    cutoff_hz: Optional[float] = None
    backend: Optional[str] = None
    side: Optional[str] = None
    plots: bool = True
    uncertainty: Tuple[Tuple[str, str], ...] = ()
    #: C3D reading (:func:`c3d_options`): subject data, a static trial, plate units and feet
    body_mass: Optional[float] = None
    height: Optional[float] = None
    static: Optional[str] = None
    plate_units: Optional[str] = None
    plates: Optional[str] = None
    #: segment frames (``read_c3d(frames=)``) and subject measurements for a marker set
    frames: str = "axis-points"
    measurements: Optional[Dict[str, float]] = None
    convention: str = DEFAULT_CONVENTION
    filter_loads: bool = False
    #: ``read_c3d(edge_contacts=)``: ``"drop"`` (its default) or ``"keep"`` the plate contacts cut by the recording
    edge_contacts: Optional[str] = None


def parse_uncertainty(specs: List[str]) -> Tuple[Tuple[str, str], ...]:
    """``["mass=10%,com=0.02", "inertia=20%"]`` → ``(("mass", "10%"), ("com", "0.02"),
    ("inertia", "20%"))``: ``NAME=STD`` items, comma-separated, names as :func:`gidsym.propagate`
    takes them, ``STD`` a number in the input's unit or a percentage. A malformed item raises
    :class:`GidsymError`, and so does a name given twice (``mass=10%,mass=5%``); the names are
    checked against each trial's chain."""
    out: List[Tuple[str, str]] = []
    for spec in specs:
        for item in filter(None, (x.strip() for x in spec.split(","))):
            name, eq, value = item.partition("=")
            name, value = name.strip(), value.strip()
            ok = bool(eq and name and value)
            if ok and not value.endswith("%"):
                try:
                    float(value)
                except ValueError:
                    ok = False
            if not ok:
                raise GidsymError(f"--uncertainty {item!r}: expected NAME=STD, e.g. mass=10% or com=0.02 "
                                  "(names as gidsym.propagate takes them: mass, com, inertia, bsp, foot.mass, cop...)")
            earlier = next((v for n, v in out if n == name), None)
            if earlier is not None:
                raise GidsymError(f"--uncertainty: parameter {name!r} given twice ({earlier} and {value}): "
                                  "give each name once")
            out.append((name, value))
    return tuple(out)


def _std_value(value: str) -> Union[float, str]:
    return value if value.endswith("%") else float(value)


@dataclass
class TrialReport:
    """The outcome of one trial: files written, or the error."""

    path: str
    stem: str
    files: List[str] = field(default_factory=list)
    error: Optional[str] = None
    seconds: float = 0.0
    summary: List[str] = field(default_factory=list)
    #: printed with the summary: the NaN rows per joint of the tables, then the text of each
    #: warning note of the reading and processing (the notes on NaN joint wrenches aside, which
    #: the table lines restate); every note is in ``STEM_notes.txt``.
    warnings: List[str] = field(default_factory=list)


def is_dumas_folder(path: Path) -> bool:
    return path.is_dir() and (path / DUMAS_MARK).is_file()


def find_trials(path: Path) -> List[Path]:
    """The trials at ``path``: itself if it is a ``.c3d`` file or a Dumas folder (a ``.mat`` file
    stands for its folder), else the ``.c3d`` files and Dumas folders directly inside it."""
    if not path.exists():
        raise GidsymError(f"trial {str(path)!r} does not exist")
    if path.is_file():
        if path.suffix.lower() == ".c3d":
            return [path]
        if path.suffix.lower() == ".mat" and is_dumas_folder(path.parent):
            return [_named(path.parent)]
        raise GidsymError(f"trial {str(path)!r}: expected a .c3d file or a folder of Dumas's toolbox "
                          f"(with {DUMAS_MARK}), or a folder of such trials")
    if is_dumas_folder(path):
        return [_named(path)]
    found = sorted(p for p in path.iterdir() if (p.is_file() and p.suffix.lower() == ".c3d") or is_dumas_folder(p))
    if not found:
        raise GidsymError(f"folder {str(path)!r} holds no trial: no .c3d file and no folder with {DUMAS_MARK}")
    return found


def _named(folder: Path) -> Path:
    """``folder`` itself, or resolved when its path does not end with its name (``.``, ``..``,
    ``sub/..``): a trial folder's name is its stem and the trial's name."""
    return folder.resolve() if folder.name in ("", ".", "..") else folder


def trial_stem(path: Path, side: Optional[str] = None) -> str:
    """The output stem of a trial: ``NAME_SIDE`` for a C3D file (``walk_right``: one file gives
    a trial per leg), the folder's real name for a Dumas folder (it has one side; ``.`` is
    the folder's own name)."""
    if path.suffix.lower() == ".c3d":
        return f"{path.stem}_{side or 'right'}"
    return _named(path).name


def trial_stems(paths: List[Path], side: Optional[str] = None) -> List[str]:
    """:func:`trial_stem` of every trial; two trials whose outputs would overwrite each other
    (the same stem, case ignored: ``walk.c3d`` and ``walk.C3D``, or a folder ``walk_right``)
    raise :class:`GidsymError` naming both, before anything is written."""
    stems = [trial_stem(p, side) for p in paths]
    seen: Dict[str, Path] = {}
    for p, s in zip(paths, stems):
        if s.casefold() in seen:
            raise GidsymError(f"trials {str(seen[s.casefold()])!r} and {str(p)!r} would both write the outputs "
                              f"{s}.*: rename one, or run them into different output folders")
        seen[s.casefold()] = p
    return stems


def c3d_options(opts: RunOptions) -> Dict[str, Any]:
    """The keywords of ``gidsym.read_c3d`` that ``gidsym run``'s options give (``--body-mass``,
    ``--height``, ``--static``, ``--plate-units``, ``--plates``, ``--edge-contacts``); those not given are left out."""
    kw = {"body_mass": opts.body_mass, "height": opts.height, "static": opts.static,
          "plate_units": opts.plate_units, "plates": opts.plates, "measurements": opts.measurements,
          "frames": None if opts.frames == "axis-points" else opts.frames, "edge_contacts": opts.edge_contacts}
    return {k: v for k, v in kw.items() if v is not None}


def _refuse_c3d_only(path: Path, opts: RunOptions) -> None:
    """A :class:`DataError` when options that only a C3D trial uses are given for a toolbox folder
    (it holds its own frames and loads): ``--frames``, ``--measurement``, ``--static``, ``--plates``,
    ``--plate-units``, ``--edge-contacts``."""
    given = [flag for flag, v in (("--frames", opts.frames != "axis-points"), ("--measurement", opts.measurements),
                                  ("--static", opts.static), ("--plates", opts.plates),
                                  ("--plate-units", opts.plate_units), ("--edge-contacts", opts.edge_contacts)) if v]
    if given:
        raise DataError(f"{path}: {', '.join(given)} apply to .c3d trials only (a toolbox folder holds its own "
                        "segment frames and loads): leave them out for this trial")


def read_trial(path: Path, side: Optional[str] = None, **c3d: Any) -> Trial:
    """Read one trial: ``gidsym.read_c3d`` for a ``.c3d`` file (the ``side`` leg, default the
    right; ``c3d``: more of its keywords, :func:`c3d_options`), ``gidsym.read_dumas_mat`` for a
    Dumas toolbox folder, which holds one side: a ``side`` it does not hold raises
    :class:`DataError` naming the folder and both sides (its gait cycle, in the plots, is that side's)."""
    if path.suffix.lower() == ".c3d":
        return read_c3d(str(path), side=side or "right", **c3d)
    trial = read_dumas_mat(str(_named(path)))
    if side is not None and trial.side is not None and side != trial.side:
        raise DataError(f"{path}: --side {side} was asked, but this toolbox folder holds the {trial.side} "
                        f"{'upper' if 'handrim' in trial.loads else 'lower'} limb (its events: "
                        f"{', '.join(sorted(trial.events)) or 'none'}); give --side {trial.side} or none")
    return trial


def trial_sides(path: Path, side: Optional[str] = None) -> List[Optional[str]]:
    """The legs ``gidsym run`` processes: ``side`` when given; both legs of a C3D file without
    it (outputs ``STEM_right.*`` and ``STEM_left.*``); a Dumas folder's one side."""
    if side is not None or path.suffix.lower() != ".c3d":
        return [side]
    return ["right", "left"]


def user_chain(opts: RunOptions) -> Optional[Chain]:
    """The chain file's chain (loaded once, here: a bad file fails before any trial), else None."""
    if opts.chain_file and opts.preset:
        raise GidsymError("give either a chain file or --preset, not both")
    return Chain.load(opts.chain_file) if opts.chain_file else None


def trial_chain(trial: Trial, opts: RunOptions, chain: Optional[Chain] = None) -> Chain:
    """The chain a trial is processed with: ``chain`` (the chain file's), else ``--preset``
    scaled to the trial (:func:`gidsym.lab.process.scaled_preset`: body mass, segment
    lengths, side), else the trial's own BSPs (a Dumas folder has them)."""
    if chain is not None:
        return chain
    if opts.preset:
        return scaled_preset(trial, opts.preset)
    if trial.chain is None:
        raise GidsymError("this trial carries no body segment parameters: give a chain file or --preset")
    return trial.chain


def process_trial(trial: Trial, opts: RunOptions, chain: Optional[Chain] = None) -> Result:
    """``gidsym.process(trial, chain, ...)`` with the options given on the command line (the
    options not given keep ``gidsym.process``'s defaults)."""
    kw: Dict[str, Any] = {k: v for k, v in (("derivatives", opts.derivatives), ("cutoff_hz", opts.cutoff_hz),
                                            ("backend", opts.backend)) if v is not None}
    return process(trial, chain=trial_chain(trial, opts, chain), filter_loads=opts.filter_loads, **kw)


#: The steps of a trial, as a crash report names them (:func:`run_trial`'s ``stage``).
STAGE_READ, STAGE_PROCESS, STAGE_WRITE = "read", "process", "write"


def stage_text(path: str, stage: str) -> str:
    """Where a trial's process died: ``in the C3D reader``, ``while processing``..."""
    if stage == STAGE_READ:
        return "in the C3D reader" if Path(path).suffix.lower() == ".c3d" else "in the toolbox (.mat) reader"
    return {STAGE_PROCESS: "while processing", STAGE_WRITE: "while writing the outputs"}.get(stage, "while starting")


#: What a trial's writer may add to each leg's set of outputs (:func:`run_trial`'s
#: ``write_args``): called with the leg's result, stem and side, it returns more keywords of
#: :func:`gidsym.lab.files.write_outputs` (``extra``, ``unless``; :mod:`gidsym.lab.cohort`).
WriteArgs = Callable[[Result, str, Optional[str]], Dict[str, Any]]


def leg_stems(path: Path, stem: str, side: Optional[str] = None) -> List[Tuple[Optional[str], str]]:
    """``(side, output stem)`` of each leg :func:`run_trial` processes (:func:`trial_sides`):
    ``stem`` itself for one leg, ``NAME_right`` and ``NAME_left`` for both legs of a C3D file."""
    sides = trial_sides(path, side)
    return [(sd, stem if len(sides) == 1 else _leg_stem(stem, sd)) for sd in sides]


def run_trial(path: str, opts: RunOptions, stem: Optional[str] = None,
              stage: Optional[Callable[[str], None]] = None, write_args: Optional[WriteArgs] = None) -> TrialReport:
    """Read, process and write one trial (outputs ``stem``, default :func:`trial_stem`; each leg
    of :func:`trial_sides`, a C3D file without ``--side`` giving ``STEM_right`` and
    ``STEM_left``); errors are caught and reported, never raised. A leg that cannot be built
    (a marker missing) is reported in the summary and the other leg kept; the trial is an
    error when no leg could be processed. ``stage`` is called with each step begun
    (:data:`STAGE_READ`...). The one per-trial function of both the process pool
    (:func:`run_many`) and the Dask tasks (:mod:`gidsym.lab.cohort`, whose ``write_args``
    adds each leg's rows of the cohort table to its outputs)."""
    p = Path(path)
    sides = trial_sides(p, opts.side)
    rep = TrialReport(path=path, stem=stem or trial_stem(p, opts.side))
    t0 = time.perf_counter()
    errors: Dict[Optional[str], str] = {}
    for sd, leg_stem in leg_stems(p, rep.stem, opts.side):
        err = _run_leg(p, sd, opts, leg_stem, rep, stage or (lambda s: None), write_args)
        if err is not None:
            errors[sd] = err
    if len(errors) == len(sides):  # the trial failed: one error (the file's) or one per leg
        msgs = list(errors.values())
        rep.error = msgs[0] if len(set(msgs)) == 1 else "; ".join(
            f"{sd} leg: {_without_path(path, e)}" for sd, e in errors.items())
    else:
        rep.warnings += [f"{sd} leg not processed: {e}" for sd, e in errors.items()]
    rep.seconds = time.perf_counter() - t0
    return rep


def _leg_stem(stem: str, side: Optional[str]) -> str:
    """``walk_right`` → ``walk_left`` for the other leg (the stem of :func:`trial_stem`)."""
    base = stem[: -len("_right")] if stem.endswith("_right") else stem
    return f"{base}_{side}"


def _run_leg(p: Path, side: Optional[str], opts: RunOptions, stem: str, rep: TrialReport,
             step: Callable[[str], None], write_args: Optional[WriteArgs] = None) -> Optional[str]:
    """One leg of :func:`run_trial` into ``rep`` (files, summary, warnings); its error, else None."""
    try:
        step(STAGE_READ)
        if p.suffix.lower() != ".c3d":
            _refuse_c3d_only(p, opts)
        trial = read_trial(p, side, **(c3d_options(opts) if p.suffix.lower() == ".c3d" else {}))
        step(STAGE_PROCESS)
        result = process_trial(trial, opts, user_chain(opts))
        unc = None
        if opts.uncertainty:
            unc = result.propagate(std={k: _std_value(v) for k, v in opts.uncertainty})
        step(STAGE_WRITE)
        files = write_outputs(result, opts.out, stem=stem, frame=opts.frame, projection=opts.projection,
                              uncertainty=unc, plots=opts.plots, side=side, convention=opts.convention,
                              **(write_args(result, stem, side) if write_args else {}))
        rep.files += [str(f) for f in files]
        cyc = result_cycle(result, side)
        lead = f"{side}: " if side and opts.side is None and p.suffix.lower() == ".c3d" else ""
        rep.summary.append(lead + f"{len(result.time)} frames; " + (
            f"{cyc.describe()} {cyc.start:.3f}-{cyc.end:.3f} s" if cyc else "no complete gait cycle in the events"))
        if unc is not None:
            rep.summary.append(f"uncertainty of {len(unc['params'])} inputs propagated")
        labels, data = table(result, opts.frame, opts.projection, convention=opts.convention)
        frame = resolve(named_convention(opts.convention), opts.frame, opts.projection)[0]
        rep.warnings += [lead + w for w in nan_summary(result, labels, data, frame, side)]
        rep.warnings += [lead + n.text for n in result.notes
                         if n.level == "warning" and n.topic != WRENCH_NAN]  # the per-joint lines above say it
    except GidsymError as e:
        return str(e)
    except Exception as e:  # bad data must not crash a batch: name the error and go on
        return f"{type(e).__name__}: {e}"
    return None


class Progress:
    """A plain-text progress bar on ``stream`` (stderr): redrawn in place on a terminal, one line
    per step otherwise."""

    def __init__(self, total: int, stream: TextIO | None = None, width: int = 30) -> None:
        self.total, self.done, self.width = total, 0, width
        self.stream = stream or sys.stderr
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())

    def step(self, label: str) -> None:
        self.done += 1
        fill = int(self.width * self.done / max(self.total, 1))
        bar = f"[{'#' * fill}{'.' * (self.width - fill)}] {self.done}/{self.total} {label}"
        if self.tty:
            self.stream.write("\r\x1b[K" + bar + ("\n" if self.done == self.total else ""))
        else:
            self.stream.write(bar + "\n")
        self.stream.flush()


def run_many(paths: List[Path], opts: RunOptions, jobs: int = 1,
             progress: Optional[Progress] = None) -> List[TrialReport]:
    """Run every trial in ``jobs`` worker processes (one with ``jobs <= 1``), each taking the
    next trial when done; reports in input order. A worker that dies (a reader or a compiled
    library crashing, out of memory, killed) fails its trial only, reported with the signal
    and the step (``crashed: signal 11 in the C3D reader``); its interrupted writes are rolled
    back (:func:`gidsym._fs.recover`) and a new worker takes the remaining trials. Interrupted
    (Ctrl-C, ``KeyboardInterrupt``): the workers are killed and a write they had begun rolled
    back before the interrupt goes on (the trials written before stay, whole; none half)."""
    stems = dict(zip(map(str, paths), trial_stems(paths, opts.side)))
    reports: Dict[str, TrialReport] = {}
    todo = [str(p) for p in paths]
    ctx = multiprocessing.get_context()
    if ctx.get_start_method() == "fork" and len(todo) > 1:
        _preload(opts.plots)  # once here, not in every worker (and in the one replacing a crashed worker)
    workers: List[_Worker] = []

    def done(rep: TrialReport) -> None:
        reports[rep.path] = rep
        if progress:
            progress.step(f"{rep.stem} {'failed' if rep.error else 'done'}")

    def give(w: _Worker) -> None:
        if todo:
            w.assign(todo.pop(0), stems)
        else:
            w.stop()
            workers.remove(w)

    try:
        for _ in range(min(max(1, jobs), len(todo))):
            workers.append(_Worker(ctx, opts))
        for w in list(workers):
            give(w)
        while workers:
            for conn in wait([w.conn for w in workers]):
                w = next(x for x in workers if x.conn is conn)
                rep = w.receive()
                if rep is None:  # a stage message
                    continue
                done(rep)
                if w.dead:
                    workers.remove(w)
                    if todo:
                        workers.append(_Worker(ctx, opts))
                        give(workers[-1])
                else:
                    give(w)
    except KeyboardInterrupt:  # Ctrl-C: the trials' writes that were cut are rolled back, then it goes on up
        for w in workers:
            w.kill()
        recover(opts.out)
        raise
    finally:
        for w in workers:
            w.kill()
    return [reports[str(p)] for p in paths]


def _preload(plots: bool) -> None:
    """Import the modules the readers, the filters and the plots import lazily (scipy.signal
    takes seconds): forked workers inherit them."""
    import importlib

    for name in ("scipy.signal", "scipy.interpolate", "scipy.io", "ezc3d") + (
            ("matplotlib.figure", "matplotlib.backends.backend_agg") if plots else ()):
        try:
            importlib.import_module(name)
        except ImportError:  # the trial that needs it says so
            pass


def _worker_main(conn: Connection, opts: RunOptions, parent: int) -> None:
    """A worker process: runs the trials it is sent (``(path, stem)``, ``None`` to stop) and
    sends back each step begun and the report; exits when its parent is gone."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    while True:
        while not conn.poll(1.0):
            if os.getppid() != parent:
                return
        task = conn.recv()
        if task is None:
            return
        path, stem = task
        rep = run_trial(path, opts, stem, stage=lambda s: conn.send(("stage", s)))
        conn.send(("report", rep))


class _Worker:
    """One worker process of :func:`run_many` and the trial it is on."""

    def __init__(self, ctx: Any, opts: RunOptions) -> None:
        self.opts = opts
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_worker_main, args=(child, opts, os.getpid()))  # not a daemon: a trial
        # may start processes of its own; killed by run_many when done, and exits when its parent is gone
        self.proc.start()
        child.close()
        self.path: Optional[str] = None
        self.stem = ""
        self.stage = ""
        self.dead = False

    def assign(self, path: str, stems: Dict[str, str]) -> None:
        self.path, self.stem, self.stage = path, stems[path], ""
        try:
            self.conn.send((path, self.stem))
        except OSError:  # died while idle: receive() reports it
            pass

    def receive(self) -> Optional[TrialReport]:
        """The report of the current trial when it is done (or the worker died), else None."""
        assert self.path is not None
        try:
            kind, value = self.conn.recv()
        except (EOFError, OSError):
            return self._died()
        if kind == "stage":
            self.stage = value
            return None
        self.path = None
        return value

    def _died(self) -> TrialReport:
        assert self.path is not None
        self.dead = True
        self.proc.join(5.0)
        code = self.proc.exitcode
        name = ""
        if code is not None and code < 0:
            how = f"signal {-code}"
            try:
                name = f" ({signal.Signals(-code).name})"
            except ValueError:
                pass
        else:
            how = f"exit code {code}"
        tail = "no output of this trial written"
        if self.stage == STAGE_WRITE:
            try:
                if recover(self.opts.out):
                    tail = "its interrupted write rolled back (the earlier outputs, if any, as they were)"
            except GidsymError as e:
                tail = f"its outputs could not be restored: {e}"
        rep = TrialReport(path=self.path, stem=self.stem,
                          error=f"crashed: {how} {stage_text(self.path, self.stage)}{name}; {tail}")
        self.path = None
        return rep

    def stop(self) -> None:
        try:
            self.conn.send(None)
        except OSError:
            pass
        self.proc.join(5.0)
        self.kill()

    def kill(self) -> None:
        if self.proc.is_alive():
            self.proc.kill()
            self.proc.join()
        self.conn.close()


def _without_path(path: str, message: str) -> str:
    """``message`` without its leading ``path: `` (each leg's error of a trial whose legs all
    failed: the report leads with the path once, not again after ``right leg:``)."""
    for p in (str(Path(path)), path):
        if message.startswith(p + ": "):
            return message[len(p) + 2:]
    return message


def _with_path(path: str, message: str) -> str:
    """``message`` led by the trial's path, unless it already starts with it (the readers name
    the file they fail on: ``walk.c3d: not a C3D file``, ``trial/Segment.mat: ...``)."""
    p = str(Path(path))
    if message.startswith((p + ":", p + os.sep, path + ":")):
        return message
    return f"{path}: {message}"


def report_label(r: TrialReport) -> str:
    """What a run's lines about ``r`` start with: its stem, or the C3D file's name when both legs
    were processed (each line then names its leg: ``walk.c3d: left: ...``, not ``walk_right: left: ...``)."""
    if any(s.startswith(("right: ", "left: ")) for s in r.summary):
        return Path(r.path).name
    return r.stem


def summarise(reports: List[TrialReport]) -> Tuple[List[str], List[str]]:
    """(stdout lines, stderr lines) of a run."""
    out, err = [], []
    for r in reports:
        if r.error:
            err.append(f"gidsym: error: {_with_path(r.path, r.error)}")
        else:
            label = report_label(r)
            out.append(f"{label}: {'; '.join(r.summary)}; wrote {', '.join(Path(f).name for f in r.files)} "
                       f"({r.seconds:.1f} s)")
            out += [f"  {label}: {w}" for w in r.warnings]
    ok = sum(r.error is None for r in reports)
    if len(reports) > 1:
        out.append(f"{ok} of {len(reports)} trials processed")
    return out, err
