"""Cohorts: every trial of a set as a task on a Dask cluster, and one tidy table of them all.

:func:`run_cohort` (``gidsym run ... --jobs N`` or ``--scheduler ADDRESS``) sends each trial to
a Dask worker as one task, :func:`_trial_task`, which runs the runner's per-trial function
(:func:`gidsym.lab.runner.run_trial`, the same as the process pool's) and adds to each leg's
outputs its rows of the cohort table, ``STEM_table.parquet``, written in the same file set
(:func:`gidsym._fs.write_files`: all of the leg's files or none). The client then concatenates
the parts of the trials processed (or left as they were by ``resume``) into
``OUT/cohort.parquet`` (:data:`TABLE`), written atomically; :func:`read_cohort` reads it.

**The cluster.** ``client``: a ``dask.distributed.Client`` of an existing cluster; else
``scheduler`` (``tcp://host:port``); else a local cluster of ``jobs`` worker processes (one
thread each, on 127.0.0.1, closed at the end). Workers import gidsym (the same environment),
read the trials and write into ``out``: a folder every worker sees (a shared file system for
a cluster of several machines).

**A worker that dies.** Dask gives its task to another worker (up to the scheduler's
``allowed-failures``, 3 by default; then the trial is reported ``crashed`` by name and the
others go on). The client keeps as many trials in flight as the cluster has threads, so a
worker holds only the trial it runs: Dask counts a death against every task on the worker, and
a trial that crashes its workers must not use up the retries of trials queued behind it. A
first attempt killed while writing left a journal: the next write into the
folder (the retry's) rolls it back under the folder's lock before writing, and no temporary
of those names is left (:mod:`gidsym._fs`). A first attempt that was only cut off and finishes
late (a "zombie") finds, under the same lock, the leg's part already written by this run (its
run id in the part's metadata) and writes nothing: each leg's files are written once per run
(on a file system without ``flock`` the check and the write are not one step: a late attempt
may then write the same files again, atomically). Temporaries of a write killed before its
journal existed, of a trial that no retry wrote, are removed by the next write of those names.

**The table** (:data:`COLUMNS`): one row per trial, side, joint, quantity (``force``,
``moment``, ``power``), plane (``sagittal``, ``frontal``, ``transverse``; ``""`` for power and
in the ICS, which has no anatomical planes), component (the frame's axis the value is about or
along: ``e1 e2 e3`` in the JCS, ``x y z`` in the ICS or a segment's SCS; ``""`` for power; the
plane's axis differs between joints: the ankle's transverse component is ``e2``, the knee's
``e3``), recorded frame and gait cycle, with ``coordinates`` (the frame of the components:
``jcs``, ``ics``, ``proximal``, ``distal``), ``convention`` (the sign convention of the run,
:mod:`gidsym.lab.conventions`), ``time`` (s), ``percent`` (of the cycle), ``plated`` (the
cycle's stance has a plate under it, :func:`gidsym.lab.outputs.cycle_on_plate`), ``value`` in
``unit`` and the subject's ``body_mass`` (kg) and ``height`` (m), NaN when unknown. The values
are the per-trial CSV's numbers: the columns of
:func:`gidsym.lab.conventions.joint_moments` (``--convention``, ``--frame``, ``--projection``;
signed and scaled by the convention: ``axes`` gives the internal wrench BY the proximal segment
ON the distal one about the frame's axes, in N, N·m, with the left leg's frontal and transverse
signs opposite to the right's, docs/method.md §11; ``plug-in-gait`` is per kg: N/kg, N·m/kg,
W/kg) and :func:`gidsym.lab.outputs.joint_power` (scaled alike), computed from the leg's
:class:`gidsym.lab.process.Result` arrays, not read back from the CSV. Cycles: every
complete gait cycle of the leg's side within the recorded times, numbered from 0; a cycle's
rows run from the last frame at or before its foot strike to the first frame at or after the
next one, so ``percent`` reaches a little (less than a frame) below 0 and above 100 and a curve
interpolated on 0–100 % needs no extrapolation (a frame at the boundary of two cycles is in
both). Frames in no complete cycle have ``cycle`` −1 and ``percent`` NaN.

**Resume.** Each part records (parquet metadata) the SHA-256 of the trial's input content (the
C3D file's bytes, or every file of a toolbox folder), of the settings (every option, the
convention included, frame and projection as the convention resolves them, the chain file's
and static trial's content instead of their paths, gidsym's version, the table's columns), the
run's id, the convention, frame and projection, and the leg's other files. With ``resume``, a
trial whose every leg has such a part matching the current input and settings, and all its
files, is not processed again (a run with another ``--convention`` processes every trial
again); its parts go into the table as they are. The table is always rebuilt from the parts of every trial of the run.
"""

from __future__ import annotations

import dataclasses
import hashlib
import importlib.metadata
import io
import json
import logging
import secrets
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from .._fs import file_sha256, recover, write_atomic
from ..errors import GidsymError
from ..model.chain import Chain
from . import runner
from .conventions import DEFAULT as DEFAULT_CONVENTION
from .conventions import PLANES, joint_moments, resolve
from .conventions import convention as named_convention
from .events import gait_cycles
from .outputs import body_mass, cycle_on_plate, joint_power
from .process import Result

if TYPE_CHECKING:
    import pandas
    import pyarrow

#: The cohort table in the output folder, and the suffix of each leg's part of it.
TABLE = "cohort.parquet"
PART_SUFFIX = "_table.parquet"
#: The table's columns, in order.
COLUMNS = ("trial", "side", "joint", "quantity", "plane", "component", "coordinates", "convention", "frame", "time",
           "cycle", "plated", "percent", "value", "unit", "body_mass", "height")
#: Quantity → (its SI unit, number of components); the table's ``unit`` is the convention's
#: (:class:`gidsym.lab.conventions.JointMoments`: ``N·m/kg``... for ``plug-in-gait``).
QUANTITIES = {"force": ("N", 3), "moment": ("N·m", 3), "power": ("W", 1)}
#: The parquet metadata key of a part's (and the table's) record.
META_KEY = b"gidsym.cohort"

NEED_EXTRA = ("Dask runs and the cohort table need gidsym's cohort extra (dask[distributed], pyarrow, pandas): "
              "pip install 'gidsym[cohort]'")


def _pa() -> Any:
    try:
        import pyarrow
        import pyarrow.parquet  # noqa: F401  (pyarrow.parquet used through the package)
    except ImportError as e:
        raise GidsymError(NEED_EXTRA) from e
    return pyarrow


# -- the table ------------------------------------------------------------------------------------
def schema() -> "pyarrow.Schema":
    """The pyarrow schema of the table (:data:`COLUMNS`)."""
    pa = _pa()
    s, f8 = pa.string(), pa.float64()
    types = {"trial": s, "side": s, "joint": s, "quantity": s, "plane": s, "component": s, "coordinates": s,
             "convention": s, "frame": pa.int32(),
             "time": f8, "cycle": pa.int32(), "plated": pa.bool_(), "percent": f8, "value": f8, "unit": s,
             "body_mass": f8, "height": f8}
    return pa.schema([(c, types[c]) for c in COLUMNS])


def cycle_rows(result: Result, side: Optional[str] = None) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(frame, cycle, percent, plated)``, each (R,): the rows of one series of the table
    (module docstring: every complete gait cycle of ``side`` within the recorded times, its
    bracketing frames included, then the frames in no cycle with cycle −1), by frame."""
    t = np.asarray(result.time, dtype=float)
    half = 0.5 * float(np.min(np.diff(t))) if t.size > 1 else 0.0
    side = side or result.trial.side
    cycles = [c for c in gait_cycles(result.trial.events or {}, side)
              if c.start >= t[0] - half and c.end <= t[-1] + half]
    frames, numbers, percents, plated = [], [], [], []
    covered = np.zeros(t.size, bool)
    for k, c in enumerate(cycles):
        i0 = max(int(np.searchsorted(t, c.start, side="right")) - 1, 0)
        i1 = min(int(np.searchsorted(t, c.end, side="left")), t.size - 1)
        idx = np.arange(i0, i1 + 1)
        covered[idx] = True
        frames.append(idx)
        numbers.append(np.full(idx.size, k))
        percents.append(100.0 * (t[idx] - c.start) / (c.end - c.start))
        plated.append(np.full(idx.size, cycle_on_plate(result, c)))
    rest = np.flatnonzero(~covered)
    frames.append(rest)
    numbers.append(np.full(rest.size, -1))
    percents.append(np.full(rest.size, np.nan))
    plated.append(np.zeros(rest.size, bool))
    f, n, p, pl = (np.concatenate(x) for x in (frames, numbers, percents, plated))
    order = np.lexsort((n, f))
    return f[order], n[order], p[order], pl[order]


def leg_table(result: Result, trial: str, side: Optional[str] = None, convention: str = DEFAULT_CONVENTION,
              frame: Optional[str] = None, projection: Optional[str] = None) -> "pyarrow.Table":
    """The rows of one processed leg (:data:`COLUMNS`): every joint's force and moment columns
    and its power as the per-trial CSV holds them (:func:`gidsym.lab.conventions.joint_moments`
    in the named ``convention``, ``frame``, ``projection``: None for the convention's), at the
    frames of :func:`cycle_rows`; ``trial``: its name in the table."""
    pa = _pa()
    jm = joint_moments(result, convention, frame, projection)
    values = {"force": jm.F, "moment": jm.M, "power": joint_power(result)[:, :, None] * jm.scale}
    units = {"force": jm.unit_F, "moment": jm.unit_M, "power": jm.unit_power}
    planes = jm.components == PLANES  # the ICS has none: its columns are X Y Z
    fr, cyc, pct, plated = cycle_rows(result, side)
    t = np.asarray(result.time, dtype=float)
    R = fr.size
    mass = body_mass(result)  # None (NaN) unless finite and > 0
    height = result.trial.height
    series = [(i, j, q, k) for i, j in enumerate(jm.joints) for q, (_, nk) in QUANTITIES.items()
              for k in range(nk)]
    S = len(series)

    def strings(per_series: Sequence[str]) -> Any:
        return pa.DictionaryArray.from_arrays(np.repeat(np.arange(S, dtype=np.int32), R),
                                              pa.array(list(per_series), pa.string())).cast(pa.string())

    def const(v: Optional[float]) -> np.ndarray:
        return np.full(S * R, np.nan if v is None else float(v))

    cols = {
        "trial": pa.array(np.full(S * R, trial, dtype=object), pa.string()),
        "side": pa.array(np.full(S * R, side or result.trial.side or "", dtype=object), pa.string()),
        "joint": strings([j for _, j, _, _ in series]),
        "quantity": strings([q for _, _, q, _ in series]),
        "plane": strings([jm.components[k] if q != "power" and planes else "" for _, _, q, k in series]),
        "component": strings([jm.axes[i][k].lower() if q != "power" else "" for i, _, q, k in series]),
        "coordinates": pa.array(np.full(S * R, jm.frame, dtype=object), pa.string()),
        "convention": pa.array(np.full(S * R, jm.convention.name, dtype=object), pa.string()),
        "frame": np.tile(fr, S).astype(np.int32),
        "time": np.tile(t[fr], S),
        "cycle": np.tile(cyc, S).astype(np.int32),
        "plated": np.tile(plated, S),
        "percent": np.tile(pct, S),
        "value": np.concatenate([values[q][fr, i, k] for i, _, q, k in series]) if S else np.zeros(0),
        "unit": strings([units[q] for _, _, q, _ in series]),
        "body_mass": const(mass),
        "height": const(height),
    }
    return pa.table([pa.array(cols[c]) if isinstance(cols[c], np.ndarray) else cols[c] for c in COLUMNS],
                    schema=schema())


def parquet_bytes(table: "pyarrow.Table", record: Optional[Mapping[str, Any]] = None) -> bytes:
    """``table`` as parquet file content, with ``record`` (JSON) in its metadata (:data:`META_KEY`)."""
    pa = _pa()
    if record is not None:
        table = table.replace_schema_metadata({META_KEY: json.dumps(record, sort_keys=True).encode()})
    buf = io.BytesIO()
    pa.parquet.write_table(table, buf)
    return buf.getvalue()


def part_record(path: Path) -> Optional[Dict[str, Any]]:
    """The record of a leg's part (:func:`parquet_bytes`), None when there is no readable one."""
    pa = _pa()
    try:
        meta = pa.parquet.read_schema(path).metadata or {}
        rec = json.loads(meta[META_KEY])
    except (OSError, KeyError, ValueError, pa.ArrowException):
        return None
    return rec if isinstance(rec, dict) else None


def read_cohort(out: Union[str, Path]) -> "pandas.DataFrame":
    """The cohort table of ``out`` (the output folder of :func:`run_cohort`, or the
    ``cohort.parquet`` file itself) as a pandas DataFrame, columns :data:`COLUMNS`."""
    pa = _pa()
    path = Path(out)
    if not path.exists():
        raise GidsymError(f"{path}: no such folder or file (the output folder of gidsym run ... --jobs N, "
                          "or its cohort.parquet)")
    if path.is_dir():
        path = path / TABLE
    if not path.is_file():
        raise GidsymError(f"{path}: no cohort table here: run the trials with gidsym run ... --jobs N "
                          "(or --scheduler ADDRESS) into that folder first")
    try:
        table = pa.parquet.read_table(path)
    except (OSError, pa.ArrowException) as e:
        raise GidsymError(f"{path}: cannot read the cohort table: {e}") from e
    missing = [c for c in COLUMNS if c not in table.column_names]
    if missing:
        raise GidsymError(f"{path}: not a cohort table of this gidsym version (no column {', '.join(missing)}): "
                          "run the trials into that folder again (--resume redoes every trial of an older layout)")
    return table.to_pandas()


# -- hashes ---------------------------------------------------------------------------------------
def input_digest(path: Path) -> str:
    """SHA-256 of a trial's content: a file's bytes; for a folder (Dumas's toolbox), every
    file in it (its relative path and its bytes' SHA-256, sorted by path)."""
    if path.is_file():
        return file_sha256(path)
    h = hashlib.sha256()
    folder = path.resolve()
    for p in sorted(q for q in folder.rglob("*") if q.is_file()):
        h.update(f"{p.relative_to(folder).as_posix()}\0{file_sha256(p)}\n".encode())
    return h.hexdigest()


def _version() -> str:
    try:
        return importlib.metadata.version("gidsym")
    except importlib.metadata.PackageNotFoundError:  # run from a source tree
        return "unknown"


def settings_digest(opts: runner.RunOptions) -> str:
    """SHA-256 of what a trial's outputs depend on besides its input: every option but the
    output folder (the convention among them; ``frame`` and ``projection`` as the convention
    resolves them, so ``None`` and ``"jcs"`` of ``axes`` are one setting), the chain file and
    the static trial by their content, gidsym's version and the table's columns (a part of an
    older layout is never resumed)."""
    d = dataclasses.asdict(opts)
    d.pop("out")
    d["frame"], d["projection"] = resolve(named_convention(opts.convention), opts.frame, opts.projection)
    d["table_columns"] = list(COLUMNS)
    for key in ("chain_file", "static"):
        if d.get(key):
            d[key] = "sha256:" + file_sha256(Path(d[key]))
    d["gidsym"] = _version()
    return hashlib.sha256(json.dumps(d, sort_keys=True, default=str).encode()).hexdigest()


# -- one trial on a worker ------------------------------------------------------------------------
@dataclass(frozen=True)
class RunRecord:
    """What every task of a run shares: the run's id, the settings' hash, ``resume``."""

    id: str
    settings: str
    resume: bool = False
    convention: str = DEFAULT_CONVENTION


@dataclass
class Outcome:
    """A task's result: the trial's report, the parts (file names in the output folder) that go
    into the table, and whether the trial was left as it was (``resume``)."""

    report: runner.TrialReport
    parts: List[str] = field(default_factory=list)
    resumed: bool = False


def _trial_name(path: Path) -> str:
    return path.stem if path.suffix.lower() == ".c3d" else runner.trial_stem(path)


def _resumable(out: Path, legs: Sequence[Tuple[Optional[str], str]], digest: str, run: RunRecord) -> Optional[List[str]]:
    """The parts of every leg when all are there with all their files, made from this input
    content and these settings; else None."""
    parts = []
    for _, stem in legs:
        rec = part_record(out / f"{stem}{PART_SUFFIX}")
        if (rec is None or rec.get("input_sha256") != digest or rec.get("settings_sha256") != run.settings
                or not all((out / f).is_file() for f in rec.get("files", []))):
            return None
        parts.append(f"{stem}{PART_SUFFIX}")
    return parts


def _trial_task(path: str, stem: str, opts: runner.RunOptions, run: RunRecord) -> Outcome:
    """The task of one trial (on a Dask worker): ``resume`` check, then
    :func:`gidsym.lab.runner.run_trial` with each leg's part added to its file set, written
    unless this run already wrote it (module docstring)."""
    p, out = Path(path), Path(opts.out)
    legs = runner.leg_stems(p, stem, opts.side)
    try:
        digest = input_digest(p)
    except OSError as e:
        return Outcome(runner.TrialReport(path=path, stem=stem, error=f"cannot read the trial: {e.strerror or e}"))
    if run.resume:
        parts = _resumable(out, legs, digest, run)
        if parts is not None:
            files = [str(out / f) for part in parts for f in (part_record(out / part) or {}).get("files", [])]
            return Outcome(runner.TrialReport(path=path, stem=stem, files=files + [str(out / x) for x in parts],
                                              summary=["unchanged since the run that wrote its outputs (same input "
                                                       "content and settings): not processed again (--resume)"]),
                           parts, resumed=True)
    name = _trial_name(p)

    def write_args(result: Result, leg: str, side: Optional[str]) -> Dict[str, Any]:
        part = f"{leg}{PART_SUFFIX}"

        def extra(files: Mapping[str, bytes]) -> Dict[str, bytes]:
            table = leg_table(result, name, side, opts.convention, opts.frame, opts.projection)
            frame, projection = resolve(named_convention(opts.convention), opts.frame, opts.projection)
            record = {"run": run.id, "input_sha256": digest, "settings_sha256": run.settings,
                      "files": sorted(files), "trial": name, "side": side or result.trial.side or "",
                      "convention": opts.convention, "frame": frame, "projection": projection}
            return {part: parquet_bytes(table, record)}

        def written(folder: Path) -> bool:  # under the folder's lock: another attempt of this run wrote it
            rec = part_record(folder / part)
            return rec is not None and rec.get("run") == run.id

        return {"extra": extra, "unless": written}

    rep = runner.run_trial(path, opts, stem, write_args=write_args)
    parts = [f"{leg}{PART_SUFFIX}" for _, leg in legs
             if (part_record(out / f"{leg}{PART_SUFFIX}") or {}).get("run") == run.id]
    return Outcome(rep, parts if rep.error is None else [])


# -- the client -----------------------------------------------------------------------------------
@dataclass
class CohortRun:
    """What :func:`run_cohort` did: a report per trial (input order), the table written and its
    number of rows, the stems of the trials left as they were (``resume``)."""

    reports: List[runner.TrialReport]
    table: Path
    rows: int
    resumed: List[str] = field(default_factory=list)


#: The local cluster's scheduler: no task queued on a worker behind the one it runs (with
#: :func:`run`'s trials in flight limited to the cluster's threads).
LOCAL_SCHEDULER = {"distributed.scheduler.worker-saturation": 1.0}


@contextmanager
def dask_client(client: Any = None, scheduler: Optional[str] = None, jobs: int = 1) -> Iterator[Any]:
    """``client`` as given; else a client of the scheduler at ``scheduler``; else of a new local
    cluster of ``jobs`` worker processes (one thread each, 127.0.0.1, its HTTP port any free one,
    :data:`LOCAL_SCHEDULER`), closed at the end."""
    if client is not None:
        yield client
        return
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError as e:
        raise GidsymError(NEED_EXTRA) from e
    if scheduler:
        try:
            c = Client(scheduler, timeout=30)
        except (OSError, ValueError) as e:
            raise GidsymError(f"cannot reach the Dask scheduler {scheduler!r}: {e}") from e
        try:
            yield c
        finally:
            c.close()
        return
    if jobs < 1:
        raise GidsymError(f"--jobs {jobs}: expected a number of worker processes >= 1")
    import dask

    with dask.config.set(LOCAL_SCHEDULER), LocalCluster(
            n_workers=jobs, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address="127.0.0.1:0",
            silence_logs=logging.ERROR) as cluster, Client(cluster) as c:
        yield c


def _slots(client: Any) -> int:
    """The number of threads of the cluster's workers now (at least 1)."""
    try:
        return max(1, sum(client.nthreads().values()))
    except (OSError, ValueError):
        return 1


def _crash_text(e: BaseException) -> str:
    if type(e).__name__ == "KilledWorker":
        return ("crashed: every Dask worker that ran it died (a reader or a compiled library crashing, out of memory, "
                "killed), as many times as the scheduler's allowed-failures let it retry; any interrupted write of "
                "its outputs was rolled back")
    return f"failed on the cluster: {type(e).__name__}: {e}"


def run(paths: Sequence[Path], opts: runner.RunOptions, client: Any = None, scheduler: Optional[str] = None,
        jobs: int = 1, resume: bool = False, progress: Optional[runner.Progress] = None) -> CohortRun:
    """Run every trial of ``paths`` as a task (:func:`_trial_task`) on the cluster of
    :func:`dask_client`, then write the table (module docstring); what ``gidsym run --jobs``
    and :func:`run_cohort` call."""
    _pa()
    out = Path(opts.out)
    stems = runner.trial_stems(list(paths), opts.side)
    runner.user_chain(opts)  # a bad chain file fails here, once
    recover(out)
    record = RunRecord(id=secrets.token_hex(8), settings=settings_digest(opts), resume=resume,
                       convention=opts.convention)
    outcomes: Dict[str, Outcome] = {}
    with dask_client(client, scheduler, jobs) as c:
        from dask.distributed import as_completed

        todo = [(str(p), s) for p, s in zip(paths, stems)]
        futures: Dict[Any, Tuple[str, str]] = {}

        def submit() -> Any:
            path, stem = todo.pop(0)
            fut = c.submit(_trial_task, path, stem, opts, record, key=f"gidsym-trial-{stem}-{record.id}", pure=False)
            futures[fut] = (path, stem)
            return fut

        # as many trials in flight as the cluster has threads: a worker holds only the trial it runs, so a
        # trial that kills its worker counts against no other trial's retries (Dask counts a death
        # against every task on the worker)
        running = as_completed([submit() for _ in range(min(len(todo), _slots(c)))])
        for fut in running:
            path, stem = futures.pop(fut)
            try:
                o = fut.result()
            except Exception as e:  # the worker died too often, the cluster went away: this trial only
                o = Outcome(runner.TrialReport(path=path, stem=stem, error=_crash_text(e)))
            outcomes[path] = o
            if progress:
                progress.step(f"{stem} {'failed' if o.report.error else 'unchanged' if o.resumed else 'done'}")
            while todo and len(futures) < _slots(c):
                running.add(submit())
    recover(out)  # journals of attempts that died and were not retried
    ordered = [outcomes[str(p)] for p in paths]
    rows = write_table(out, [part for o in ordered for part in o.parts], record)
    return CohortRun([o.report for o in ordered], out / TABLE, rows, [o.report.stem for o in ordered if o.resumed])


def write_table(out: Path, parts: Sequence[str], record: RunRecord) -> int:
    """Concatenate the parts (file names in ``out``) into ``out/cohort.parquet``, written
    atomically; its number of rows."""
    pa = _pa()
    tables = []
    for part in parts:
        try:
            tables.append(pa.parquet.read_table(out / part).replace_schema_metadata(None))
        except (OSError, pa.ArrowException) as e:
            raise GidsymError(f"{out / part}: cannot read this trial's part of the cohort table: {e}") from e
    table = pa.concat_tables(tables) if tables else schema().empty_table()
    write_atomic(out / TABLE, parquet_bytes(table, {"run": record.id, "settings_sha256": record.settings,
                                                    "convention": record.convention, "parts": list(parts)}))
    return int(table.num_rows)


def _options(out: Union[str, Path], chain: Union[None, str, Path, Chain], process_options: Mapping[str, Any]
             ) -> runner.RunOptions:
    """:class:`gidsym.lab.runner.RunOptions` of :func:`run_cohort`'s arguments."""
    known = {f.name for f in dataclasses.fields(runner.RunOptions)} - {"out", "chain_file", "preset"}
    bad = sorted(set(process_options) - known)
    if bad:
        raise GidsymError(f"run_cohort: unknown option(s) {', '.join(bad)}; expected some of {', '.join(sorted(known))}")
    kw = dict(process_options)
    if "uncertainty" in kw and isinstance(kw["uncertainty"], (str, list)):
        kw["uncertainty"] = runner.parse_uncertainty([kw["uncertainty"]] if isinstance(kw["uncertainty"], str)
                                                     else kw["uncertainty"])
    chain_file = preset = None
    if isinstance(chain, Chain):  # the workers read it from the output folder, kept there as a record
        Path(out).mkdir(parents=True, exist_ok=True)
        chain_file = str(Path(out) / "cohort_chain.toml")
        chain.save(chain_file)
    elif chain is not None and Path(chain).suffix.lower() == ".toml":
        chain_file = str(chain)
    elif chain is not None:
        preset = str(chain)
    return runner.RunOptions(out=str(out), chain_file=chain_file, preset=preset, **kw)


def run_cohort(trials: Union[str, Path, Sequence[Union[str, Path]]], chain: Union[None, str, Path, Chain] = None,
               out: Union[str, Path] = "", client: Any = None, *, scheduler: Optional[str] = None, jobs: int = 1,
               resume: bool = False, progress: bool = False, **process_options: Any) -> CohortRun:
    """Process ``trials`` (a trial or folder of trials, or a list of them: as ``gidsym run``
    finds them) into ``out``, each trial a task on a Dask cluster (``client``, else
    ``scheduler``, else a local cluster of ``jobs`` workers), and write ``out/cohort.parquet``
    (module docstring). ``chain``: a chain file (``.toml``), a preset name
    (``"lower_limb"``), a :class:`gidsym.Chain` (saved as ``out/cohort_chain.toml`` for the
    workers), or None (the trials' own BSPs). ``process_options``: those of ``gidsym run``
    (:class:`gidsym.lab.runner.RunOptions`: ``convention``, ``frame``, ``projection``, ``derivatives``,
    ``cutoff_hz``, ``backend``, ``side``, ``plots``, ``uncertainty``, ``body_mass``...).
    ``progress``: a progress bar on stderr. A trial that fails is in the reports with its
    error; the others go on. A script calling it with a local cluster (``jobs``) must do so under
    ``if __name__ == "__main__":``: Dask starts the workers by spawn, which imports the script
    (without the guard: ``RuntimeError: Nanny failed to start``)."""
    if not str(out):
        raise GidsymError("run_cohort: give the output folder, out=")
    opts = _options(out, chain, process_options)
    items = [trials] if isinstance(trials, (str, Path)) else list(trials)
    paths = [p for x in items for p in runner.find_trials(Path(x))]
    bar = runner.Progress(len(paths)) if progress else None
    return run(paths, opts, client=client, scheduler=scheduler, jobs=jobs, resume=resume, progress=bar)
