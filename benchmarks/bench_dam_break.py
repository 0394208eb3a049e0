"""Speed of the single-resolution dam break: particle-steps per second and where time goes.

    python benchmarks/bench_dam_break.py                 # L/40 and L/80, writes JSON + table
    python benchmarks/bench_dam_break.py --quick         # L/40 to 0.3 s only

For each resolution: a short warm-up run in the same process (numba compilation or cache
load, reported as ``jit_time``), then the timed run to ``--end`` seconds with CFL 0.2 and the
PPE solved to 1e-8.  Reported: particle-steps/s over all particles and over fluid only, the
time by phase, PPE iterations per step, and the ratio of the step time to one bare numba pass
over the neighbour list (a floor for any neighbour-based method).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import platform
import tempfile
import time
from pathlib import Path

import numba
import numpy as np
from numba import njit, prange

import mpsframe

ROOT = Path(__file__).resolve().parents[1]


@njit(cache=True, parallel=True)
def _bare_pass(pos, n, indptr, indices, out):
    for i in prange(n):
        acc = 0.0
        for q in range(indptr[i], indptr[i + 1]):
            j = indices[q]
            dx = pos[j, 0] - pos[i, 0]
            dy = pos[j, 1] - pos[i, 1]
            acc += dx * dx + dy * dy
        out[i] = acc


def bare_pass_time(sim, repeats: int = 50) -> float:
    s, nb = sim.state, sim.neighbours
    out = np.zeros(s.n)
    _bare_pass(s.position, s.n, nb.indptr, nb.indices, out)
    best = np.inf
    for _ in range(repeats):
        t = time.perf_counter()
        _bare_pass(s.position, s.n, nb.indptr, nb.indices, out)
        best = min(best, time.perf_counter() - t)
    return best


def measure(config_path: Path, end: float, overrides: list[str], workdir: Path) -> dict:
    t0 = time.perf_counter()
    warm = mpsframe.load_config(config_path, [*overrides, "time.end=0.002"])
    mpsframe.Simulation(warm, output=workdir / "warm.h5", overwrite=True).run()
    jit_time = time.perf_counter() - t0

    config = mpsframe.load_config(config_path, [*overrides, f"time.end={end}"])
    sim = mpsframe.Simulation(config, output=workdir / "run.h5", overwrite=True)
    result = sim.run()
    run = mpsframe.open_run(result.path)
    d = run.diagnostics
    steps = result.steps
    n_all = float(np.mean(d["n_particles"]))
    n_fluid = float(np.mean(d["n_fluid"]))
    phases = dict(sorted(sim.clock.totals.items(), key=lambda kv: -kv[1]))
    step_time = result.wall_time / steps
    return {
        "config": str(config_path.relative_to(ROOT)),
        "overrides": overrides,
        "end_time": result.time,
        "status": result.status,
        "steps": steps,
        "particles": n_all,
        "fluid_particles": n_fluid,
        "wall_time": result.wall_time,
        "jit_time": jit_time,
        "step_ms": 1e3 * step_time,
        "particle_steps_per_s": n_all * steps / result.wall_time,
        "fluid_particle_steps_per_s": n_fluid * steps / result.wall_time,
        "ppe_iterations_mean": float(np.mean(d["ppe_iterations"])),
        "neighbour_builds": int(d["neighbour_builds"][-1]),
        "phase_ms_per_step": {k: 1e3 * v / steps for k, v in phases.items()},
        "bare_pass_ms": 1e3 * bare_pass_time(sim),
        "step_over_bare_pass": step_time / bare_pass_time(sim),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="L/40 to 0.3 s only")
    ap.add_argument("--end", type=float, default=1.0)
    ap.add_argument("--set", action="append", default=[], help="config override for every case")
    ap.add_argument(
        "-o", "--output", default=str(ROOT / "benchmarks" / "results" / "dam_break.json")
    )
    args = ap.parse_args()
    cases = [("L/40", ROOT / "configs" / "dam_break.yaml")]
    if not args.quick:
        cases.append(("L/80", ROOT / "configs" / "dam_break_l80.yaml"))
    end = 0.3 if args.quick else args.end
    results = {
        "machine": {
            "platform": platform.platform(),
            "processor": platform.processor(),
            "numba_threads": numba.get_num_threads(),
            "threading_layer": None,
        },
        "cases": {},
    }
    with tempfile.TemporaryDirectory() as tmp:
        for label, path in cases:
            res = measure(path, end, args.set, Path(tmp))
            results["cases"][label] = res
            print(
                f"{label}: {res['particles']:.0f} particles, {res['steps']} steps in "
                f"{res['wall_time']:.1f} s: {res['particle_steps_per_s']:.3g} particle-steps/s "
                f"({res['step_ms']:.1f} ms/step, {res['ppe_iterations_mean']:.1f} PPE it/step, "
                f"JIT {res['jit_time']:.1f} s)"
            )
            for k, v in res["phase_ms_per_step"].items():
                print(f"    {k:<16} {v:7.2f} ms/step")
    with contextlib.suppress(ValueError):
        results["machine"]["threading_layer"] = numba.threading_layer()
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(results, indent=2))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
