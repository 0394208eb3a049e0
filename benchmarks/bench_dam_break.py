"""Speed of the single-resolution dam break: particle-steps per second and where time goes.

    python benchmarks/bench_dam_break.py                 # L/40 and L/80 to 1 s, writes JSON
    python benchmarks/bench_dam_break.py --quick         # L/40 to 0.3 s only
    python benchmarks/bench_dam_break.py --cases L/20 -o benchmarks/results/dam_break_l20.json
    python benchmarks/bench_dam_break.py --cases L/20,L/40,L/80,L/160 --end 0.1 \
        -o benchmarks/results/scale.json                # cost against size
    NUMBA_CACHE_DIR=$(mktemp -d) python benchmarks/bench_dam_break.py --quick   # cold JIT

For each resolution: a short warm-up run in the same process (numba compilation, or loading
the on-disk cache, reported as ``jit_time``), then the timed run to ``--end`` seconds with
the config's Courant number and the PPE solved to 1e-8 (``--tol``; the dam-break configs
solve to 1e-6).  Reported: particle-steps/s over all particles and over fluid only, the time
by phase (the rest of the wall time is output: frames, diagnostics, XDMF), the peak memory,
PPE iterations per step, neighbour-list builds, and the ratio of the step time to one bare
numba pass over the neighbour list (a floor for
any neighbour-based method).  The bare pass is timed (best of 30) every 0.05 s of simulated
time during the run, since the list shrinks as the column collapses; that probe time is
excluded from the reported wall time.  ``cpu`` records how many cores the process kept busy,
how many the whole machine did (another job shows as machine > process) and the hypervisor's
steal time during the run.  The front
error against Martin & Moyce (relative RMS for T <= 2.5, raw and with the 0.2 shift of
docs/validation.md) is recorded too, for the speed-accuracy chart.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT, bare_pass_time, cpu_counters, cpu_usage, machine_info  # noqa: E402

import mpsframe  # noqa: E402
from mpsframe.reference import best_front_shift, front_rms  # noqa: E402
from mpsframe.schedules import TimeInterval  # noqa: E402

CASES = {
    "L/20": "dam_break_l20.yaml",
    "L/40": "dam_break.yaml",
    "L/80": "dam_break_l80.yaml",
    "L/160": "dam_break_l160.yaml",
}


def front_errors(d: dict, width: float, g: float) -> dict:
    """Front RMS against Martin & Moyce as in docs/validation.md (initial state prepended)."""
    t = np.concatenate([[0.0], d["time"]])
    x = np.concatenate([[width], d["front_position"]])
    t_max = min(2.5, t[-1] * np.sqrt(2 * g / width))
    shift, best = best_front_shift(t, x, width, g, t_max=t_max)
    return {
        "front_rms_raw": front_rms(t, x, width, g, t_max=t_max),
        "front_rms_shift_0.2": front_rms(t, x, width, g, shift=0.2, t_max=t_max),
        "front_best_shift": shift,
        "front_rms_best_shift": best,
    }


class BarePassProbe:
    """Callback: times the bare neighbour pass on the current list; records its own cost."""

    def __init__(self) -> None:
        self.samples: list[tuple[float, float, int]] = []  # (t, seconds, stored pairs)
        self.cost = 0.0

    def __call__(self, sim) -> None:
        t0 = time.perf_counter()
        self.samples.append(
            (sim.time, bare_pass_time(sim.state, sim.neighbours), sim.neighbours.n_pairs)
        )
        self.cost += time.perf_counter() - t0


def measure(config_path: Path, end: float, overrides: list[str], workdir: Path) -> dict:
    t0 = time.perf_counter()
    warm = mpsframe.load_config(config_path, [*overrides, "time.end=0.002"])
    warm_result = mpsframe.Simulation(warm, output=workdir / "warm.h5", overwrite=True).run()
    jit_time = time.perf_counter() - t0

    config = mpsframe.load_config(config_path, [*overrides, f"time.end={end}"])
    sim = mpsframe.Simulation(config, output=workdir / "run.h5", overwrite=True)
    probe = BarePassProbe()
    sim.add_callback(probe, TimeInterval(0.05))
    before = cpu_counters()
    result = sim.run()
    usage = cpu_usage(before, cpu_counters(), result.wall_time)
    with mpsframe.open_run(result.path) as run:
        d = {k: v[run.diagnostics["step"] > 0] for k, v in run.diagnostics.items()}  # steps
    steps = result.steps
    wall = result.wall_time - probe.cost
    n_all = float(np.mean(d["n_particles"]))
    n_fluid = float(np.mean(d["n_fluid"]))
    phases = dict(sorted(sim.clock.totals.items(), key=lambda kv: -kv[1]))
    phases["output (frames, diagnostics)"] = wall - sum(phases.values())
    step_time = wall / steps
    bare = np.array([s[1] for s in probe.samples])
    width = config.scene.fluid[0].x[1] - config.scene.fluid[0].x[0]  # L, the column width
    pairs = np.array([s[2] for s in probe.samples])
    return {
        "config": str(config_path.relative_to(ROOT)),
        "overrides": overrides,
        "end_time": result.time,
        "status": result.status,
        "steps": steps,
        "particles": n_all,
        "fluid_particles": n_fluid,
        "wall_time": wall,
        "jit_time": jit_time,
        "warmup_steps": warm_result.steps,
        "step_ms": 1e3 * step_time,
        "particle_steps_per_s": n_all * steps / wall,
        "fluid_particle_steps_per_s": n_fluid * steps / wall,
        "ppe_iterations_mean": float(np.mean(d["ppe_iterations"])),
        "ppe_iterations_max": int(np.max(d["ppe_iterations"])),
        "ppe_residual_max": float(np.max(d["ppe_residual"])),
        "neighbour_builds": int(d["neighbour_builds"][-1]),
        "phase_ms_per_step": {k: 1e3 * v / steps for k, v in phases.items()},
        "neighbour_pairs_mean": float(pairs.mean()),
        "bare_pass_ms": 1e3 * float(bare.mean()),
        "bare_pass_ms_range": [1e3 * float(bare.min()), 1e3 * float(bare.max())],
        "bare_pass_samples": len(bare),
        "step_over_bare_pass": step_time / float(bare.mean()),
        **front_errors(d, width, config.fluid.g),
        "cpu": usage,
        # peak resident memory of this process so far (the largest case run last shows its own)
        "peak_memory_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="L/40 to 0.3 s only")
    ap.add_argument("--cases", default="L/40,L/80", help="comma-separated: L/20, L/40, L/80, L/160")
    ap.add_argument("--end", type=float, default=1.0)
    ap.add_argument("--set", action="append", default=[], help="config override for every case")
    ap.add_argument(
        "--tol",
        default="1e-8",
        help="PPE tolerance of the timed runs (issue 11 quotes speeds at 1e-8; 'config': the "
        "config's own, which is what a user's run solves to)",
    )
    ap.add_argument(
        "-o", "--output", default=str(ROOT / "benchmarks" / "results" / "dam_break.json")
    )
    args = ap.parse_args()
    labels = ["L/40"] if args.quick else args.cases.split(",")
    cases = [(label, ROOT / "configs" / CASES[label]) for label in labels]
    end = 0.3 if args.quick else args.end
    results = {"machine": {}, "load_average_at_start": os.getloadavg(), "cases": {}}
    with tempfile.TemporaryDirectory() as tmp:
        for label, path in cases:
            tol = [] if args.tol == "config" else [f"method.pressure.tol={args.tol}"]
            res = measure(path, end, [*tol, *args.set], Path(tmp))
            results["cases"][label] = res
            print(
                f"{label}: {res['particles']:.0f} particles ({res['fluid_particles']:.0f} fluid), "
                f"{res['steps']} steps in {res['wall_time']:.1f} s: "
                f"{res['particle_steps_per_s']:.3g} particle-steps/s "
                f"({res['fluid_particle_steps_per_s']:.3g} fluid), {res['step_ms']:.2f} ms/step, "
                f"{res['ppe_iterations_mean']:.1f} PPE it/step, "
                f"{res['neighbour_builds']} neighbour builds, JIT/warm-up {res['jit_time']:.1f} s, "
                f"step = {res['step_over_bare_pass']:.0f} bare passes "
                f"({res['bare_pass_ms']:.3f} ms)",
                flush=True,
            )
            for k, v in res["phase_ms_per_step"].items():
                print(f"    {k:<30} {v:7.2f} ms/step")
    results["machine"] = machine_info()
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(results, indent=2))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
