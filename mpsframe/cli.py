"""The ``mpsframe`` command line: parse, call the library, map errors to exit codes.

Exit codes (:mod:`mpsframe.cli_errors`): 0 success, 2 bad input (config, files), 3 the run
diverged or its numbers broke inside a step.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from mpsframe.cli_compile import add_compile_command
from mpsframe.cli_errors import (
    EXIT_DIVERGED,
    EXIT_INPUT,
    EXIT_OK,
    InputError,
    Parser,
    failure_text,
    finite_number,
    output_command,
    positive_integer,
    reporting_errors,
)

__all__ = ["main", "build_parser", "InputError", "EXIT_OK", "EXIT_INPUT", "EXIT_DIVERGED"]


def _load(args, advise: bool = False):
    """The config of ``args`` (``MPSFRAME_SET``, then ``--set``); with ``advise``, print a
    one-line warning on stderr for each setting outside the range measured stable
    (``mpsframe.config.stability_advice``)."""
    from mpsframe.cli_env import blaming_env, with_env
    from mpsframe.config import load_config
    from mpsframe.config.stability_advice import stability_warnings

    with blaming_env(args.set):
        config = load_config(args.config, with_env(args.set), argument="--set")
    if advise:
        for warning in stability_warnings(config):
            print(f"mpsframe: warning: {warning}", file=sys.stderr)
    return config


def _threads(value: str) -> str | int:
    """``--threads``: auto or a positive integer."""
    if value == "auto":
        return value
    try:
        return positive_integer(value)
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(
            f"expected auto or a positive integer, got {value!r}"
        ) from None


def cmd_run(args) -> int:
    """Run, saying on stderr when numba compiles (once after install; not with ``-q``)."""
    from mpsframe.compile_notice import CompileNotice

    with CompileNotice(announce=not args.quiet):
        return _run(args)


def _run(args) -> int:
    from mpsframe.config import ConfigError
    from mpsframe.output.checkpoint import ResumeError, checkpoint_position
    from mpsframe.output.hdf5 import OutputExistsError, check_output_path
    from mpsframe.simulation import Simulation

    config = _load(args, advise=True)
    if args.resume:
        resume = Path(args.resume)
        if not resume.is_file():
            raise InputError(f"cannot resume: no run file {resume}")
        sim = Simulation(config, output=resume, progress=not args.quiet, threads=args.threads)
        if (at := checkpoint_position(resume)) is not None:
            print(f"resuming {resume} from its checkpoint at t = {at[0]:.4g} s (step {at[1]})")
    else:
        resume = None
        sim = Simulation(
            config, output=args.output, overwrite=args.overwrite, progress=not args.quiet,
            threads=args.threads,
        )  # fmt: skip
        check_output_path(sim.output_path)
        if sim.output_path.exists() and not args.overwrite:
            raise InputError(
                f"output file exists: {sim.output_path} (use --overwrite to replace it, "
                "or --resume to continue it)"
            )
    try:
        result = sim.run(resume=resume)
    except OutputExistsError as exc:
        raise InputError(str(exc)) from None
    except (ConfigError, ResumeError, OSError):
        raise  # bad input and the file system's refusals: one line, exit 2 (main)
    except Exception as exc:  # the numbers broke inside a step: the file says "failed"
        if os.environ.get("MPSFRAME_TRACEBACK"):
            raise
        kept = f"frames so far kept in {sim.output_path if resume is None else resume}"
        if sim.step_index == 0 and resume is None:
            kept = "no file written"
        print(f"mpsframe: run failed in step {sim.step_index + 1} (t = {sim.time:.6g} s): "
              f"{failure_text(exc)}; {kept}", file=sys.stderr)  # fmt: skip
        return EXIT_DIVERGED
    rate = result.steps / result.wall_time if result.wall_time > 0 else 0.0
    summary = (
        f"{result.steps} steps to t = {result.time:.4g} s in {result.wall_time:.1f} s "
        f"({rate:.1f} steps/s) -> {result.path}"
    )
    if result.status == "diverged":
        print(f"mpsframe: {result.message}; frames so far kept in {result.path}", file=sys.stderr)
        print(f"diverged: {summary}")
        return EXIT_DIVERGED
    print(f"{result.status}: {summary}")
    return EXIT_OK


def cmd_validate(args) -> int:
    from mpsframe.method import build_method

    config = _load(args, advise=True)
    build_method(config)  # the checks across components (pair rule, intervals) as a run does
    print(f"{args.config}: valid ({config.name})")
    return EXIT_OK


def cmd_show_config(args) -> int:
    from mpsframe.config import dump_config

    print(dump_config(_load(args)), end="")
    return EXIT_OK


def cmd_plugins(args) -> int:
    from mpsframe.interfaces import INTERFACES
    from mpsframe.registry import get_registry

    registry = get_registry()
    if args.json:
        out = []
        for slot in INTERFACES:
            for name in registry.names(slot):
                info = registry.info(slot, name)
                out.append(
                    {
                        "slot": slot,
                        "name": name,
                        "package": info.package,
                        "version": info.version,
                        "plugin": info.plugin,
                        "summary": info.cls.summary,
                        "params": _param_table(info.cls),
                    }
                )
        print(json.dumps(out, indent=2))
        return EXIT_OK
    for slot in INTERFACES:
        names = registry.names(slot)
        print(f"{slot}:")
        if not names:
            print("    (none installed)")
        for name in names:
            info = registry.info(slot, name)
            pkg = f"{info.package} {info.version}".strip()
            print(f"    {name:<22} [{pkg}]  {info.cls.summary}")
            for pname, default, desc in _param_table(info.cls):
                print(f"        {pname} = {default}" + (f"  # {desc}" if desc else ""))
    return EXIT_OK


def _param_table(cls) -> list:
    rows = []
    for pname, field in cls.Params.model_fields.items():
        default = field.default if not field.is_required() else "(required)"
        rows.append(
            [pname, repr(default) if isinstance(default, str) else default, field.description or ""]
        )
    return rows


def cmd_intervals(args) -> int:
    from mpsframe.intervals import plot_feasible_region, solve_intervals, weight_dependence

    best = solve_intervals(args.eq23, (args.weight_a, args.weight_b))
    print(f"eq. 23 {args.eq23}, minimise {args.weight_a:g} a + {args.weight_b:g} b:")
    for key, value in best.table().items():
        unit = "" if key in ("a", "b") else " l0^2"
        print(f"  {key:<6} = {value:.6g}{unit}")
    print(f"  optimum unique: {'yes' if best.unique else 'no'}")
    print("  weight ratio w_a/w_b -> (a, b):")
    for res in weight_dependence(args.eq23):
        print(f"    {res.weights[0] / res.weights[1]:>6.3g} -> ({res.a:.6g}, {res.b:.6g})")
    if args.plot:
        plot_feasible_region(args.eq23, args.plot)
        print(f"  wrote {args.plot}")
    return EXIT_OK


def cmd_schema(args) -> int:
    from mpsframe.config import config_model

    print(json.dumps(config_model().model_json_schema(), indent=2))
    return EXIT_OK


@output_command
def cmd_plot(args) -> int:
    from mpsframe.plots import plot_file

    print(f"wrote {plot_file(args.run, args.kind, args.output, args.time, args.color)}")
    return EXIT_OK


@output_command
def cmd_compare(args) -> int:
    from mpsframe.plots import compare_file

    print(f"wrote {compare_file(args.runs, args.output, args.curves.split(','))}")
    return EXIT_OK


@output_command
def cmd_animate(args) -> int:
    from mpsframe.plots import animate_file

    path = animate_file(args.run, args.output, args.color, args.fps, args.dpi, args.every)
    print(f"wrote {path}")
    return EXIT_OK


@output_command
def cmd_info(args) -> int:
    from mpsframe.output.summary import describe, format_rows, open_checked

    with open_checked(args.run) as run:
        if args.config:  # the stored resolved config, a config file of its own (for --resume)
            print(run.attrs["config"], end="")
        else:
            print(format_rows(describe(run)))
    return EXIT_OK


@output_command
def cmd_export(args) -> int:
    from mpsframe.output.summary import open_checked
    from mpsframe.output.vtk import export_vtk
    from mpsframe.output.xdmf import write_xdmf

    if not (args.vtk or args.xdmf):
        raise InputError("nothing to export: give --vtk DIR and/or --xdmf")
    with open_checked(args.run) as run:
        if args.vtk:
            paths = export_vtk(run, args.vtk)
            print(f"wrote {len(paths) - 1} .vtu files and {paths[-1]}")
    if args.xdmf:
        print(f"wrote {write_xdmf(args.run)}")
    return EXIT_OK


def _add_output_commands(sub) -> None:
    """plot, compare, animate, info, export: reading a run file."""
    colors = "pressure, diameter or velocity (default: pressure)"
    p = sub.add_parser("plot", help="draw a figure of a run (front, diagnostics, snapshot)")
    p.add_argument("run", help="run file (HDF5)")
    p.add_argument("kind", help="front, diagnostics, snapshot or probes")
    p.add_argument("--time", type=float, action="append",
                   help="snapshot time (s; default: the last frame); repeat for a strip")
    p.add_argument("--color", default="pressure", help=f"snapshot colour: {colors}")
    p.add_argument("-o", "--output", help="PNG or SVG file (default: RUN_KIND.png)")
    p.set_defaults(func=cmd_plot)
    p = sub.add_parser("compare", help="particle count, wall time and front of several runs")
    p.add_argument("runs", nargs="+", help="run files (HDF5)")
    p.add_argument("-o", "--output", help="PNG or SVG file (default: RUN1_compare.png)")
    p.add_argument("--curves", default="n_fluid,wall_time,front",
                   help="comma-separated panels: front, diagnostics (NAME.x/.y for vectors), "
                        "probe:NAME (a probe's pressure) "
                        "(default: n_fluid,wall_time,front)")  # fmt: skip
    p.set_defaults(func=cmd_compare)
    p = sub.add_parser("animate", help="every frame as a GIF or MP4 (MP4 needs ffmpeg)")
    p.add_argument("run", help="run file (HDF5)")
    p.add_argument("-o", "--output", help=".gif or .mp4 file (default: RUN.gif)")
    p.add_argument("--color", default="pressure", help=f"particle colour: {colors}")
    p.add_argument("--fps", type=int, default=10, help="frames per second (default: 10)")
    p.add_argument("--dpi", type=int, default=100, help="800 x 500 pixels at 100 (default)")
    p.add_argument("--every", type=int, default=1, help="every N-th frame (default: 1, all)")
    p.set_defaults(func=cmd_animate)
    p = sub.add_parser("info", help="summary of a run file (and whether it was interrupted)")
    p.add_argument("run", help="run file (HDF5)")
    p.add_argument("--config", action="store_true",
                   help="print the resolved config the run stores (a config file for --resume)")
    p.set_defaults(func=cmd_info)
    p = sub.add_parser("export", help="write a run for other tools (VTK, XDMF)")
    p.add_argument("run", help="run file (HDF5)")
    p.add_argument("--vtk", metavar="DIR", help="one .vtu per frame and a .pvd collection")
    p.add_argument("--xdmf", action="store_true", help="(re)write the RUN.xdmf sidecar")
    p.set_defaults(func=cmd_export)


def cmd_sweep(args) -> int:
    import signal
    from collections import Counter

    from mpsframe.cli_env import blaming_env, with_env
    from mpsframe.sweep import RESULTS, SweepError, sweep

    def terminated(signum, frame):  # `kill PID` stops the workers too, like Ctrl-C
        raise KeyboardInterrupt

    try:
        previous = signal.signal(signal.SIGTERM, terminated)
    except ValueError:  # not the main thread
        previous = None
    try:
        with blaming_env(args.set):
            rows = sweep(
                args.sweep,
                args.output,
                jobs=args.jobs,
                dask=args.dask,
                resume=args.resume,
                overrides=with_env(args.set),
                progress=not args.quiet,
                argument="--set",
            )
    except SweepError as exc:
        raise InputError(str(exc)) from None
    except KeyboardInterrupt:
        print(
            f"mpsframe: sweep interrupted; finished points are in {Path(args.output) / RESULTS} "
            "(continue with --resume)",
            file=sys.stderr,
        )
        return 130
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)
    counts = Counter(row["status"] for row in rows)
    print(
        f"sweep: {len(rows)} points ({counts['ok']} ok, {counts['diverged']} diverged, "
        f"{counts['failed']} failed) -> {Path(args.output) / RESULTS}"
    )
    return EXIT_OK


@output_command
def cmd_plot_sweep(args) -> int:
    from mpsframe.plots import plot_sweep_file

    path, notes = plot_sweep_file(args.dir, args.output, args.error, args.cost, args.atlas)
    for note in notes:
        print(note)
    print(f"wrote {path}")
    return EXIT_OK


def _add_sweep_commands(sub) -> None:
    """sweep (run a sweep file) and plot-sweep (its charts)."""
    p = sub.add_parser("sweep", help="run a sweep file: many points, one results table")
    p.add_argument("sweep", help="sweep file (YAML)")
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="results directory")
    p.add_argument("--jobs", type=int, default=1, help="points run at once (default: 1)")
    p.add_argument(
        "--dask",
        metavar="local|tcp://HOST:PORT",
        help="run the points on dask (a local cluster of --jobs processes, or a scheduler)",
    )
    p.add_argument(
        "--resume", action="store_true", help="skip the points DIR/results.csv already holds"
    )
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="PATH=VALUE",
        help="override one setting of every point (repeatable)",
    )
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_sweep)
    p = sub.add_parser("plot-sweep", help="speed-accuracy chart or stability atlas of a sweep")
    p.add_argument("dir", help="sweep directory (holding results.csv)")
    p.add_argument(
        "-o", "--output", help="PNG or SVG file (default: DIR/speed_accuracy.png or "
        "DIR/stability_atlas.png)"
    )
    p.add_argument(
        "--error",
        help="metric on the x axis (default: the sweep's first of front_rms, body_force_error, "
        "momentum_budget_error, volume_drift)",
    )
    p.add_argument(
        "--cost",
        help="column on the log y axis (default: cpu_time, the points' process CPU seconds; "
        "run_wall_time or wall_time for tables without it)",
    )
    p.add_argument(
        "--atlas",
        nargs=2,
        metavar=("AXIS1", "AXIS2"),
        help="draw the stability atlas over two axes instead",
    )
    p.set_defaults(func=cmd_plot_sweep)


def build_parser() -> argparse.ArgumentParser:
    from mpsframe import __version__

    parser = Parser(
        prog="mpsframe", description="MPS simulations with adaptive variable-size particles."
    )
    parser.add_argument("--version", action="version", version=f"mpsframe {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    def with_config(p):
        p.add_argument("config", help="YAML configuration file")
        p.add_argument(
            "--set",
            action="append",
            default=[],
            metavar="PATH=VALUE",
            help="override one setting, e.g. --set method.pressure.tol=1e-6 (repeatable; "
            "applied after those of MPSFRAME_SET)",
        )
        return p

    run = with_config(sub.add_parser("run", help="run a simulation"))
    run.add_argument("-o", "--output", help="HDF5 output file (default: output.path)")
    run.add_argument("--overwrite", action="store_true", help="replace an existing output file")
    run.add_argument("-q", "--quiet", action="store_true",
                     help="no progress bar, no notice of compiling")  # fmt: skip
    run.add_argument(
        "--resume", metavar="RUN.h5", help="continue RUN.h5 from its last checkpoint"
    )
    run.add_argument(
        "--threads", default="auto", type=_threads,
        help="numba threads: auto (the cores other processes leave free, re-read every 2 s; "
        "at most NUMBA_NUM_THREADS) or a number",
    )  # fmt: skip
    run.set_defaults(func=cmd_run)
    with_config(sub.add_parser("validate", help="check a configuration")).set_defaults(
        func=cmd_validate
    )
    with_config(
        sub.add_parser("show-config", help="print the resolved configuration")
    ).set_defaults(func=cmd_show_config)
    plugins = sub.add_parser("plugins", help="list installed components and their parameters")
    plugins.add_argument("--json", action="store_true")
    plugins.set_defaults(func=cmd_plugins)
    sub.add_parser("schema", help="print the configuration's JSON schema").set_defaults(
        func=cmd_schema
    )
    iv = sub.add_parser("intervals", help="optimal resolution intervals (LP of eqs. 20-26)")
    iv.add_argument("--eq23", choices=["printed", "corrected"], default="printed")
    for name in ("a", "b"):
        iv.add_argument(f"--weight-{name}", type=finite_number, default=1.0,
                        help=f"weight of {name} in the objective")  # fmt: skip
    iv.add_argument("--plot", metavar="FILE", help="draw the feasible region (PNG or SVG)")
    iv.set_defaults(func=cmd_intervals)
    _add_output_commands(sub)
    _add_sweep_commands(sub)
    add_compile_command(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return reporting_errors(args.func)(args)


if __name__ == "__main__":
    sys.exit(main())
