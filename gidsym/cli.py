"""Command line: ``gidsym demo | info | generate | bench | ...`` (``gidsym --help``).

Each command imports what it runs inside its function (the lab runner, files and plots, the
code generator, the compiled solver): ``gidsym --help`` and the other commands do not load
them. None of these imports breaks a cycle.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Tuple

import numpy as np

from .model.bsp import PRESETS, preset
from .errors import GidsymError
from .model.chain import Chain

if TYPE_CHECKING:
    from .lab.process import Result


def _chain(args: argparse.Namespace) -> Chain:
    if getattr(args, "preset", None):
        return preset(args.preset)
    if getattr(args, "chain", None):
        return Chain.load(args.chain)
    raise GidsymError("give a chain file CHAIN.toml or --preset NAME")


def _peaks_per_kg(result: Result) -> List[str]:
    """Lines of peak JCS moments (N·m/kg) and powers (W/kg) over the first gait cycle, by plane
    as the CSV columns name them (``sagittal(e1)``: the plane and the JCS axis behind it)."""
    from .lab import outputs
    from .lab.conventions import joint_moments

    m = outputs.body_mass(result) or 1.0
    unit = "/kg" if outputs.body_mass(result) else ""
    sel = outputs.cycle_frames(result)
    jm = joint_moments(result, "axes", "jcs", "non-orthogonal")
    M = outputs.normalise(jm.M, m)[sel]
    P = outputs.normalise(outputs.joint_power(result), m)[sel]
    lines = []
    for i, j in enumerate(jm.joints):
        comps = "  ".join(f"{c}({jm.axes[i][k]}) {np.nanmin(M[:, i, k]):6.3f} .. {np.nanmax(M[:, i, k]):6.3f}"
                          for k, c in enumerate(jm.components))
        lines.append(f"  {j:6s} moment (N·m{unit}) {comps}   power (W{unit}) "
                     f"{np.nanmin(P[:, i]):6.2f} .. {np.nanmax(P[:, i]):6.2f}")
    return lines


#: The demo's trial: one synthetic gait cycle with 0.5 s recorded before and after it, so that
#: the filter's edge effects fall outside the cycle (as in a lab trial).
DEMO_MARGIN_S = 0.5


def _demo_backend(requested: Optional[str], chain: Chain) -> Tuple[str, str]:
    """``(backend, reason)``: the one asked for, else ``"c"`` when a compiler builds the chain's
    solver (a build of under a second for the lower limb, cached after; benchmarks/RESULTS.md),
    else ``"casadi"``."""
    if requested:
        return requested, "as asked"
    from .compiled.solver import compile as compile_solver
    from .errors import CacheError, CompilerError

    try:
        compile_solver(chain, entry="motion")
    except (CompilerError, OSError) as e:
        first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        if isinstance(e, CacheError):  # the compiler may well work: the cache is the problem
            return "casadi", first  # "the compiled-library cache '...' cannot be used: ..."
        return "casadi", f"no working C compiler ({first})"
    return "c", "compiled C (a compiler works here)"


#: Where ``gidsym demo`` writes when no ``-o``/``--out`` is given (relative to the working folder).
DEMO_OUT = "gidsym-demo"


def _demo_peaks(res: Result) -> None:
    """Print the demo's peak lines: components per kg, then the named peaks against the
    normative ranges (gidsym.lab.normative)."""
    from .lab.normative import NORMATIVE_PEAKS, gait_peaks

    print("peak net joint moments in the JCS (non-orthogonal projection; on the distal segment by the "
          "proximal one) and joint powers over the gait cycle, per kg:")
    for line in _peaks_per_kg(res):
        print(line)
    print("against healthy adult walking (Winter 2009; Perry & Burnfield 2010):")
    for name, (value, at) in gait_peaks(res).items():
        lo, hi, plo, phi = NORMATIVE_PEAKS[name]
        unit = "W/kg" if "power" in name else "N·m/kg"
        inside = "within" if lo <= value <= hi and plo <= at <= phi else "OUTSIDE"
        print(f"  {name:22s} {value:5.2f} {unit:6s} at {at:3.0f} % of the cycle ({inside} the normative "
              f"{lo:g}–{hi:g} {unit} at {plo:g}–{phi:g} %)")


def cmd_demo(args: argparse.Namespace) -> int:
    """The whole path on a walking trial shipped in the package (gidsym.datasets.walk: read,
    gidsym.process, JCS moments per kg, joint power, CSV + .sto + PNG in ./gidsym-demo/), then
    the comparison with the lab's own joint moments stored in the trial. ``--synthetic``: the
    built-in synthetic gait trial (normative curves) instead, and the self-check against its
    exact (analytic) derivatives."""
    from .lab import files as export
    from .lab import runner
    from .lab.process import chain_for, process

    if args.synthetic:
        from .lab.synthetic import gait

        trial = gait(margin_s=DEMO_MARGIN_S)
        what = "synthetic gait trial (normative curves)"
    else:
        from . import datasets

        trial = datasets.walk("right")
        what = f"walking trial {datasets.walk_path().name} (Kinetics Toolkit sample, Apache-2.0), right leg"
    backend, why = _demo_backend(args.backend, chain_for(trial))
    res = process(trial, backend=backend)
    std = {k: runner._std_value(v) for k, v in runner.parse_uncertainty(args.uncertainty or [])}
    unc = res.propagate(std=std) if std else None
    out = Path(args.out or DEMO_OUT)
    files = export.write_outputs(res, out, stem="demo", uncertainty=unc)
    st = res.settings
    print(f"gidsym demo: {what}, {trial.T} frames at {trial.rate:g} Hz "
          f"({trial.time[0]:g} to {trial.time[-1]:g} s), body mass {trial.body_mass:g} kg, chain "
          f"{res.chain.name!r} ({', '.join(res.chain.names)})")
    print(f"processed: {st['derivatives']} (central differences, Butterworth order {st['order']} at "
          f"{st['cutoff_hz']:g} Hz), backend {backend}: {why}")
    _demo_peaks(res)
    if args.synthetic:
        _demo_self_check(res, backend)
    else:
        _demo_lab_comparison(res)
    if unc is not None:
        print(f"uncertainty: {len(unc['params'])} inputs ({', '.join(f'{k}={v}' for k, v in std.items())}), "
              "± 1 SD band on the moment plot, _std columns in the tables")
    print(f"outputs in {out.resolve()}: {', '.join(p.name for p in files)}")
    return 0


def _demo_self_check(res: Result, backend: str) -> None:
    """The synthetic demo's self-check: processed against the trial's exact derivatives, and the
    backend against the numpy reference on the same inputs."""
    from .api import evaluate
    from .lab import outputs
    from .lab.synthetic import gait_result

    print("self-check against the same trial's exact (analytic) derivatives, over the gait cycle:")
    exact = gait_result(margin_s=DEMO_MARGIN_S)
    sel = outputs.cycle_frames(res)
    m = res.trial.body_mass
    Mp, Me = (r.joint_wrench("jcs")["M"][sel] / m for r in (res, exact))
    for i, j in enumerate(outputs.joint_names(res)):
        d, peak = np.abs(Mp[:, i] - Me[:, i]).max(), np.abs(Me[:, i]).max()
        print(f"  {j:6s} max |M processed − M exact| = {d:.4f} N·m/kg ({100 * d / peak:.2f} % of its peak "
              f"{peak:.3f} N·m/kg)")
    inputs: Dict[str, Any] = dict(res.inputs)
    ref = evaluate(res.chain, "numpy", entry=res.entry, **inputs)
    diff = max(float(np.nanmax(np.abs(ref[k] - getattr(res, k)))) for k in ("F", "M"))
    print(f"  backend {backend} vs the numpy reference on the same inputs: max |difference| = {diff:.3g} (N, N·m)")


def _demo_lab_comparison(res: Result) -> None:
    """The real demo's comparison with the lab's Plug-in Gait moments stored in the trial."""
    from . import datasets
    from .datasets.reference import COMPONENTS, compare_with_lab

    agree = compare_with_lab(res, datasets.walk_path(), "right")
    n = next(iter(agree.values())).frames
    print(f"against the lab's own joint moments stored in the trial (Plug-in Gait, its BSPs and filters; "
          f"distal segment's frame, per kg; {n} stance frames on a plate): r, RMS difference, slope of ours on the lab's")
    for joint in ("ankle", "knee", "hip"):
        cells = "   ".join(f"{c} r {a.r:.4f} RMS {a.rms:.3f} slope {a.slope:.3f}"
                           for c, a in ((c, agree[(joint, c)]) for c in COMPONENTS))
        print(f"  {joint:6s} {cells}")


def cmd_info(args: argparse.Namespace) -> int:
    from .backends.casadi_model import SymbolicModel

    chain = _chain(args)
    model = SymbolicModel(chain, entry=args.entry)
    model.function()  # builds the CasADi function: a chain that cannot be built fails here
    print(f"chain {chain.name!r}: {chain.n} segments, loads {dict((k, chain.names[v]) for k, v in chain.loads.items())}, "
          f"entry {args.entry!r}")
    for i, nm in enumerate(chain.names):
        print(f"  {i:2d} {nm:12s} parent {chain.parent_name(i) or '(root)'}")
    print("inputs:")
    for s in model.signature().inputs:
        print(f"  {s.name:10s} {s.rows}x{s.cols(chain.n):<3d} batch {s.batch_shape():12s} {s.frame:9s} {s.unit:8s} "
              f"{s.description}")
    print("outputs:")
    for s in model.signature().outputs:
        print(f"  {s.name:10s} {s.rows}x{s.cols(chain.n):<3d} {s.frame:9s} {s.unit:8s} {s.description}")
    ops = model.operation_count()
    print(f"operations: {ops} ({ops / chain.n:.0f} per segment); with BSPs folded in: "
          f"{model.operation_count(bsp='constant')}")
    _print_generated_functions(chain, args.entry)
    return 0


def _print_generated_functions(chain: Chain, entry: str = "quaternion") -> None:
    """``gidsym info``'s list of the C functions ``gidsym generate --entry ENTRY`` writes: the
    model's and the derivatives' (``--jacobians GROUP,... --regressor``; the regressor with the
    quaternion entry only), their slots, and the rows and columns of the derivative matrices
    (names as :func:`gidsym.jacobian` gives them)."""
    from .codegen.folder_derivatives import JACOBIAN_GROUPS, derivative_specs, wrap_names
    from .core.signature import Signature

    sig = Signature(chain, entry=entry, scs=True)
    ins = " ".join(s.name for s in sig.inputs)
    regressor = entry == "quaternion"
    print(f"generated functions (gidsym generate --entry {entry}; each with NAME_batch, NAME_batch_work and the "
          "slot enums):")
    print(f"  {chain.name}: in {ins}; out F M (3x{chain.n} each)")
    print(f"  {chain.name}_scs: in {ins}; out F M F_scs M_scs (3x{chain.n} each)")
    print("  derivatives (--jacobians " + ",".join(JACOBIAN_GROUPS) + (" --regressor" if regressor else "")
          + "; per frame dense column-major, or --jacobian-layout sparse"
          + ("" if regressor else "; no regressor with this entry: the wrench is not linear in the BSPs") + "):")
    for d in derivative_specs(chain, entry=entry, jacobians=JACOBIAN_GROUPS, regressor=regressor):
        outs = " ".join(f"{o} ({r}x{c})" for o, r, c in d.outputs)
        print(f"  {d.name}: in {' '.join(s.name for s in d.inputs)}; out {outs}")
        for line in wrap_names("    rows:", d.rows) + wrap_names("    columns:", d.columns):
            print(line)


def _c3d_args(args: argparse.Namespace) -> dict:
    """``gidsym run``'s C3D reading options (:func:`gidsym.lab.runner.c3d_options`)."""
    return {"body_mass": args.body_mass, "height": args.height, "static": args.static,
            "plate_units": args.plate_units, "plates": args.plates, "frames": args.frames,
            "measurements": _measurements(args.measurement or []), "edge_contacts": args.edge_contacts}


def _measurements(items: list) -> dict | None:
    """``--measurement NAME=VALUE`` items → ``{NAME: VALUE}`` (None when none given)."""
    out = {}
    for item in items:
        name, eq, value = str(item).partition("=")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            raise GidsymError(f"--measurement {item!r}: expected NAME=VALUE, e.g. MarkerDiameter=9.5 (mm, rad)") from None
        if not (eq and name.strip()):
            raise GidsymError(f"--measurement {item!r}: expected NAME=VALUE, e.g. MarkerDiameter=9.5")
        if not np.isfinite(out[name.strip()]):
            raise GidsymError(f"--measurement {item!r}: expected a finite number (mm, rad)")
        if sum(str(i).partition("=")[0].strip() == name.strip() for i in items) > 1:
            raise GidsymError(f"--measurement: {name.strip()} given twice: give each measurement once")
    return out or None


def _add_entry_arg(p: argparse.ArgumentParser) -> None:
    """``--entry``, the entry point of ``gidsym generate`` and ``gidsym info``
    (:data:`gidsym.core.signature.ENTRIES`)."""
    from .core.signature import ENTRIES

    p.add_argument("--entry", choices=ENTRIES, default="quaternion",
                   help="inputs: quaternion (p, pddot, q, qdot, qddot; default) or motion (omega, alpha, acom)")


def _add_c3d_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--body-mass", type=float, metavar="KG",
                   help="body mass (kg) when the file has none (or to replace it); the notes say where it came from")
    p.add_argument("--height", type=float, metavar="M", help="height (m), likewise")
    p.add_argument("--static", metavar="FILE.c3d",
                   help="the session's static trial: body mass and height from it where the trial has none, and "
                        "the calibration of a marker set's clusters (--frames FILE.toml)")
    p.add_argument("--plate-units", metavar="FORCE[,MOMENT]",
                   help="units of the plates' channels when their labels are not units or wrong: N (N and N × the "
                        "point unit, what ANALOG:SCALE gives), N,Nmm, N,Nm, kN,Nm")
    p.add_argument("--frames", default="axis-points", metavar="axis-points|markers|plug-in-gait|isb|FILE.toml",
                   help="segment frames of a C3D trial: the stored axis points (default), a preset marker set "
                        "(plug-in-gait: CGM1.0 rebuilt from markers and PROCESSING; isb) or a marker-set file")
    p.add_argument("--measurement", action="append", metavar="NAME=VALUE",
                   help="a subject measurement the marker set needs, instead of PROCESSING's (mm, angles in rad), "
                        "e.g. MarkerDiameter=9.5 or RKneeWidth=105; repeatable")
    p.add_argument("--plates", metavar="K=SIDE[,...]",
                   help="which foot stands on which plate, e.g. 1=left,2=right (others: none); default: decided "
                        "from the feet's markers and the centre of pressure")
    p.add_argument("--edge-contacts", choices=("drop", "keep"), default=None,
                   help="a plate contact cut by the start or end of the recording (loaded at its first or last frame): "
                        "drop (default, as Vicon Nexus: no foot gets it, NaN for a foot over it) or keep (use it)")


def _add_convention_args(p: argparse.ArgumentParser) -> None:
    """``gidsym run``'s --convention and --filter-loads (gidsym.lab.conventions, gidsym.lab.forceplate)."""
    p.add_argument("--convention", choices=("axes", "plug-in-gait", "isb-internal"), default="axes",
                   help="sign convention of the moments (columns by plane: J_M_sagittal, J_M_frontal, J_M_transverse): "
                        "axes = internal moment, components as the frame's axes give (default); plug-in-gait = "
                        "external moment in the distal frame, + as the joint angles (flexion, adduction, internal "
                        "rotation, dorsiflexion) on both sides, N·m/kg; isb-internal = internal moment in the JCS, "
                        "+ extensor, abductor, external rotator, plantarflexor on both sides")
    p.add_argument("--filter-loads", action="store_true",
                   help="low-pass the force plate loads with the kinematics' filter and cut-off (removes the "
                        "foot-strike spikes of the knee and hip moments; smooths the impact peak)")


def cmd_run(args: argparse.Namespace) -> int:
    """Process a trial (or a folder of trials) and write CSV, .sto and PNG outputs."""
    from ._fs import recover
    from .lab import runner

    for note in recover(args.out):  # a write into it that was killed: completed or rolled back first
        print(f"gidsym: note: {note}", file=sys.stderr)
    from .lab import conventions

    conventions.resolve(conventions.convention(args.convention), args.frame, args.projection)  # fails once, here
    paths = runner.find_trials(Path(args.trial))
    opts = runner.RunOptions(out=args.out, chain_file=args.chain, preset=args.preset, frame=args.frame,
                             projection=args.projection, derivatives=args.derivatives, cutoff_hz=args.cutoff,
                             backend=args.backend, side=args.side, plots=not args.no_plots,
                             uncertainty=runner.parse_uncertainty(args.uncertainty or []),
                             convention=args.convention, filter_loads=args.filter_loads, **_c3d_args(args))
    runner.user_chain(opts)  # a bad chain file fails once, here, not once per trial
    if opts.frames not in ("axis-points", "markers"):  # a bad marker set likewise
        from .lab.markerset import load_markerset

        load_markerset(opts.frames)
    if args.scheduler or args.jobs is not None or args.resume:  # a Dask cluster and the cohort table
        return _run_cohort(args, paths, opts)
    progress = runner.Progress(len(paths)) if len(paths) > 1 else None
    reports = runner.run_many(paths, opts, jobs=1, progress=progress)
    out, err = runner.summarise(reports)
    for line in out:
        print(line)
    for line in err:
        print(line, file=sys.stderr)
    return 0 if not err else (2 if len(reports) == 1 else 1)


def _run_cohort(args: argparse.Namespace, paths: List[Path], opts: Any) -> int:
    """``gidsym run`` with ``--jobs``, ``--scheduler`` or ``--resume``: each trial a task on a
    Dask cluster, then ``OUT/cohort.parquet`` (:mod:`gidsym.lab.cohort`)."""
    from .lab import cohort, runner

    if args.scheduler and args.jobs is not None:
        raise GidsymError("give either --jobs N (a local cluster) or --scheduler ADDRESS (an existing one), not both")
    done = cohort.run(paths, opts, scheduler=args.scheduler, jobs=1 if args.jobs is None else args.jobs, resume=args.resume,
                      progress=runner.Progress(len(paths)))
    out, err = runner.summarise(done.reports)
    resumed = {runner.report_label(r) for r in done.reports if r.stem in done.resumed}  # the lines' labels
    for line in out:
        stem = line.split(": ", 1)[0]
        print(f"{stem}: unchanged since the run that wrote its outputs (same input content and settings), not "
              "processed again" if stem in resumed else line)
    ok = sum(r.error is None for r in done.reports)
    print(f"cohort table: {done.table} ({done.rows} rows, {ok} trial{'' if ok == 1 else 's'}"
          + (f", {len(done.resumed)} of them unchanged (--resume)" if done.resumed else "") + ")")
    for line in err:
        print(line, file=sys.stderr)
    return 0 if not err else (2 if len(done.reports) == 1 else 1)


def cmd_report(args: argparse.Namespace) -> int:
    """The group curves of a cohort table: PNG per quantity and a self-contained HTML page."""
    from .lab.report import write_report

    for p in write_report(args.out):
        print(p)
    return 0


def cmd_generate(args: argparse.Namespace) -> int:
    """Write the standalone C folder of a chain."""
    from .codegen.folder import write_folder

    from .codegen.folder_derivatives import check_layout, parse_jacobians

    chain = _chain(args)
    try:
        written = write_folder(chain, args.output, entry=args.entry, form=args.form, name=args.name,
                               jacobians=parse_jacobians(args.jacobians), regressor=args.regressor,
                               jacobian_layout=check_layout(args.jacobian_layout), simd=args.simd, mex=args.mex)
    except OSError as e:  # a parent that is a file, a name too long, no permission, a full disk ...
        where = f" ({e.filename})" if e.filename and str(e.filename) != str(args.output) else ""
        raise GidsymError(f"output folder {args.output}: cannot write it{where}: {e.strerror or e}; give a folder "
                          "path that can be created and written") from e
    print(f"gidsym generate: chain {chain.name!r} ({chain.n} segments, entry {args.entry!r}) -> {args.output}/")
    for p in written.paths:
        print(f"  {p.name}")
    for p in written.removed:
        print(f"  removed {p.name} (written by gidsym before, not part of this folder now)")
    for p in written.kept:
        print(f"  kept {p.name}: gidsym wrote it before and it is not part of this folder now, but it was "
              "edited since, so it is yours now (delete it if it is not needed)")
    print(f"build and run the example: make -C {args.output} run")
    if args.jacobians or args.regressor or args.simd:
        print(f"self-test: make -C {args.output} check")
    if args.mex:
        print(f"MATLAB / Octave: cd {args.output}; build_mex")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    """Run benchmarks/bench_solver.py (needs a source checkout: the benchmarks folder)."""
    import importlib.util
    from pathlib import Path

    script = Path(__file__).resolve().parents[1] / "benchmarks" / "bench_solver.py"
    if not script.is_file():
        raise GidsymError(f"gidsym bench needs a source checkout of gidsym: {script} not found")
    spec = importlib.util.spec_from_file_location("bench_solver", script)
    assert spec and spec.loader
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return int(mod.main(args.bench_args))


def add_chain_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("chain", nargs="?", help="chain file (TOML)")
    p.add_argument("--preset", choices=sorted(PRESETS), help="a preset chain instead of a file")


DESCRIPTION = ("3D inverse dynamics of body-segment chains (Dumas et al. 2004) compiled to CasADi and C: "
               "process trials (run, demo, report), inspect and export chains (info, generate), benchmark "
               "(bench). Each command's options: gidsym COMMAND --help.")

UNCERTAINTY_HELP = ("propagate input uncertainty to the joint forces and moments (first order, exact "
                    "derivatives): _std columns in the CSV/.sto, a ± 1 SD band on the moment plot; "
                    "names as gidsym.propagate takes them, e.g. --uncertainty mass=10%%,com=0.02,inertia=10%% "
                    "(repeatable; com in m, percentages of each nominal value)")


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="gidsym", description=DESCRIPTION)
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("demo", help="run the whole path on a walking trial shipped in the package (lower-limb preset) "
                                    "and compare with the lab's own moments")
    p.add_argument("-o", "--out", help=f"output folder (default: ./{DEMO_OUT})")
    p.add_argument("--synthetic", action="store_true",
                   help="the synthetic gait trial (normative curves) and its exact-derivative self-check instead")
    p.add_argument("--backend", choices=("numpy", "casadi", "c"),
                   help="inverse dynamics backend (default: c when a C compiler works, else casadi)")
    p.add_argument("--uncertainty", action="append", metavar="NAME=STD[,...]", help=UNCERTAINTY_HELP)
    p.set_defaults(func=cmd_demo)
    p = sub.add_parser("info", help="print a chain's signature and operation counts")
    add_chain_args(p)
    _add_entry_arg(p)
    p.set_defaults(func=cmd_info)
    p = sub.add_parser("run", help="joint forces, moments and powers of a trial (.c3d file or Dumas folder, "
                                   "or a folder of trials): CSV, OpenSim .sto and PNG plots")
    add_chain_args(p)
    p.add_argument("trial", help="a .c3d file, a folder of Dumas's toolbox (Segment.mat, Joint.mat), "
                                 "or a folder of such trials")
    p.add_argument("-o", "--out", required=True, help="output folder (created if needed)")
    p.add_argument("--frame", choices=("jcs", "ics", "proximal", "distal"),
                   help="frame of the written forces and moments (default: the convention's; jcs for 'axes')")
    p.add_argument("--projection", choices=("non-orthogonal", "orthogonal"),
                   help="projection on the JCS axes (default: non-orthogonal)")
    _add_convention_args(p)
    p.add_argument("--derivatives", choices=("differentiate-then-filter", "filter-then-differentiate"),
                   help="order of numerical differentiation and low-pass filtering (default: gidsym.process's)")
    p.add_argument("--cutoff", type=float, metavar="HZ", help="low-pass cut-off frequency (Hz)")
    p.add_argument("--backend", choices=("numpy", "casadi", "c"), help="inverse dynamics backend")
    p.add_argument("--side", choices=("right", "left"),
                   help="the leg read from a C3D file, whose foot strikes delimit the plotted gait cycle "
                        "(default: both legs of a C3D file, STEM_right.* and STEM_left.*; a Dumas folder has one side)")
    p.add_argument("--jobs", type=int, metavar="N",
                   help="N worker processes of a local Dask cluster, one trial per task, and the cohort table "
                        "OUT/cohort.parquet (needs gidsym[cohort]; default: one worker process, no table)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="run the trials on an existing Dask cluster (tcp://host:port; its workers write into OUT, "
                        "a shared folder), and write the cohort table OUT/cohort.parquet")
    p.add_argument("--resume", action="store_true",
                   help="skip the trials whose outputs in OUT were made from the same input content and settings "
                        "(the cohort table is rebuilt from all)")
    p.add_argument("--no-plots", action="store_true", help="write the tables only")
    p.add_argument("--uncertainty", action="append", metavar="NAME=STD[,...]", help=UNCERTAINTY_HELP)
    _add_c3d_args(p)
    p.set_defaults(func=cmd_run)
    p = sub.add_parser("report", help="group curves of a cohort (gidsym run --jobs/--scheduler): each trial's "
                                      "normalised curves and the mean ± SD, PNG and a self-contained HTML page")
    p.add_argument("out", help="the output folder holding cohort.parquet (or the file itself)")
    p.set_defaults(func=cmd_report)
    p = sub.add_parser("generate", help="write the standalone C folder of a chain (sources, header, example, Makefile)")
    add_chain_args(p)
    p.add_argument("-o", "--output", required=True, help="output folder")
    _add_entry_arg(p)
    p.add_argument("--form", choices=("lean", "paper"), default="lean",
                   help="lean (default) or the paper's Eqs. 18-25 written literally (equal to rounding)")
    p.add_argument("--name", default=None, help="C symbol prefix and file names (default: the chain name)")
    p.add_argument("--jacobians", metavar="GROUP[,...]",
                   help="add NAME_jacobian_GROUP for these groups (bsp, kinematics, loads, gravity) and make check")
    p.add_argument("--regressor", action="store_true", help="add NAME_regressor (Y, W_loads: W = Y pi + W_loads)")
    p.add_argument("--jacobian-layout", choices=("dense", "sparse"), default="dense",
                   help="per-frame derivative outputs: dense column-major (default) or CasADi's compressed-column "
                        "nonzeros (pattern in the header)")
    p.add_argument("--simd", action="store_true",
                   help="add NAME_simd.c/.h: SIMD over frames when built with -DGIDSYM_SIMD (plain C99 without)")
    p.add_argument("--mex", action="store_true", help="add MATLAB / GNU Octave gateways NAME_mex.c and build_mex.m")
    p.set_defaults(func=cmd_generate)
    p = sub.add_parser("bench", help="benchmark: the goals table of benchmarks/RESULTS.md, each row with its floor "
                                     "or peer measured in the same run (--quick: a smoke test; --grid: ns per frame "
                                     "vs CasADi, numpy, Pinocchio)", add_help=False)
    p.set_defaults(func=cmd_bench)  # its options are benchmarks/bench_goals.py's / bench_solver.py's (gidsym bench --help)
    return ap


def main(argv: List[str] | None = None) -> int:
    """The ``gidsym`` command. Its output piped into a reader that stops early (``gidsym info
    ... | head``) ends it quietly with exit status 1 (Python's recipe for SIGPIPE: stdout
    redirected to devnull so that the interpreter's final flush does not fail again)."""
    try:
        status = _main(argv)
        sys.stdout.flush()  # a broken pipe here, not at the interpreter's exit
        return status
    except BrokenPipeError:
        try:
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())
        except (OSError, ValueError, AttributeError):  # no real stdout file (captured by a test)
            pass
        return 1


def _main(argv: List[str] | None) -> int:
    ap = parser()
    args, rest = ap.parse_known_args(argv)
    if args.command == "bench":
        args.bench_args = rest
    elif rest:
        ap.error(f"unrecognized arguments: {' '.join(rest)}")
    try:
        return int(args.func(args))
    except GidsymError as e:
        print(f"gidsym: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:  # Ctrl-C: no traceback; gidsym run has rolled back the write it cut
        cohort = args.command == "run" and (args.scheduler or args.jobs is not None or args.resume)
        tail = ("" if args.command != "run" else
                " (the trials written before stay; a write the interrupt cut is rolled back by the next run)" if cohort
                else " (the outputs written before stay; none is left half written)")
        print(f"gidsym: interrupted{tail}", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
