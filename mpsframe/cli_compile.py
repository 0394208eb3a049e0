"""``mpsframe compile CONFIG...``: compile the numba loops of some configs ahead of their first
run.

The first run after an install compiles its loops (docs/measurements.md#fresh-install) and
numba keeps them in its cache.  This command takes that minute when it suits: after the
install, when building an image, or on each machine of a dask cluster before its workers start
(every worker process of a fresh install would otherwise compile the same loops at the same
time).  It builds each config's scene and takes its first ``--steps`` steps in memory (no run
file); a loop that only a later step reaches (it depends on the flow: the first coalescing,
say) is compiled by the first run that reaches it, which then says so.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from mpsframe.cli_errors import EXIT_OK, positive_integer

__all__ = ["add_compile_command", "cmd_compile", "STEPS"]

#: steps per config: some loops are first called well into a run (the collision's rows of
#: touched pairs after 20-30 steps of the dam breaks, AVSP's first coalescing near step 200)
STEPS = 300


def add_compile_command(sub) -> None:
    """Register ``compile`` with the command line's subparsers."""
    p = sub.add_parser(
        "compile", help="compile the numba loops of configs ahead of their first run"
    )
    p.add_argument("configs", nargs="+", metavar="CONFIG", help="YAML configuration file(s)")
    p.add_argument(
        "--set", action="append", default=[], metavar="PATH=VALUE",
        help="override one setting of every config (repeatable)",
    )  # fmt: skip
    p.add_argument("--steps", type=positive_integer, default=STEPS,
                   help=f"steps taken per config (default: {STEPS})")  # fmt: skip
    p.set_defaults(func=cmd_compile)


def cmd_compile(args) -> int:
    """Every config is checked first (a bad one compiles nothing), then stepped in turn: the
    loops a later config shares with an earlier one come from the cache."""
    from mpsframe.cli_env import blaming_env, with_env
    from mpsframe.compile_notice import CompileNotice
    from mpsframe.config import load_config

    overrides = with_env(args.set)
    with blaming_env(args.set):
        configs = [load_config(path, overrides, argument="--set") for path in args.configs]
    total = CompileNotice(announce=False)
    start = time.perf_counter()
    with total, tempfile.TemporaryDirectory(prefix="mpsframe-compile-") as tmp:
        for path, config in zip(args.configs, configs):
            with CompileNotice(announce=False) as notice:
                _step(config, Path(tmp) / "compile.h5", args.steps)
            done = (f"compiled {notice.loops} numba loops in {notice.seconds:.1f} s"
                    if notice.loops else "nothing to compile (its loops are in numba's cache)")
            print(f"{path}: {done}", flush=True)  # fmt: skip
    if len(configs) > 1:
        done = (f"compiled {total.loops} numba loops in {total.seconds:.1f} s"
                if total.loops else "nothing compiled")
        print(f"{done} ({time.perf_counter() - start:.1f} s in all)")  # fmt: skip
    return EXIT_OK


def _step(config, output: Path, steps: int) -> None:
    """Build the simulation and take ``steps`` steps without writing a file (the writers are
    never started); stops early at ``time.end`` or when the run diverges."""
    import numba

    from mpsframe.guard import Diverged
    from mpsframe.simulation import Simulation

    threads = numba.get_num_threads()
    # one thread: the steps are not the point, and more threads than the cores other processes
    # leave free make numba's parallel loops spin (what `run --threads auto` adapts to)
    sim = Simulation(config, output=output, threads=1)
    try:
        sim.prepare()
        for _ in range(steps):
            if sim.time >= sim.settings.end - 1e-12:
                break
            sim.step()
    except Diverged:  # what the steps so far reached is compiled; `run` reports the rest
        pass
    finally:
        numba.set_num_threads(threads)
