"""Thread scaling of the L/40 dam break to 0.3 s: NUMBA_NUM_THREADS = 1 and 2.

    python benchmarks/bench_threads.py                  # 3 repeats of each, alternating

Each run is a separate ``bench_dam_break.py --quick`` process (numba reads the thread count
at import), one after the other, alternating 1, 2, 1, 2, ... so that a slow spell of the
machine hits both.  Reported: the median run of each thread count (particle-steps/s, phase
times) and the speed-up of 2 threads over 1, overall and by phase.  A run during which the
machine had more busy cores than the benchmark process (another job) is flagged.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def run_once(threads: int, workdir: Path, k: int) -> dict:
    out = workdir / f"t{threads}_{k}.json"
    env = {**os.environ, "NUMBA_NUM_THREADS": str(threads)}
    subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "bench_dam_break.py"), "--quick", "-o", out],
        env=env,
        check=True,
        stdout=subprocess.DEVNULL,
    )
    data = json.loads(out.read_text())
    case = data["cases"]["L/40"]
    case["machine"] = data["machine"]
    return case


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("-o", "--output", default=str(ROOT / "benchmarks" / "results" / "threads.json"))
    args = ap.parse_args()
    runs: dict[int, list[dict]] = {1: [], 2: []}
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(args.repeats):
            for threads in (1, 2):
                case = run_once(threads, Path(tmp), k)
                other = case["cpu"]["machine_busy_cores"] - case["cpu"]["process_cores"]
                case["disturbed"] = bool(other > 0.05)
                runs[threads].append(case)
                print(
                    f"threads {threads}: {case['wall_time']:.1f} s, "
                    f"{case['particle_steps_per_s']:.3g} particle-steps/s, "
                    f"process {case['cpu']['process_cores']:.2f} cores, others {other:.2f}",
                    flush=True,
                )
    summary = {}
    for threads, cases in runs.items():
        walls = [c["wall_time"] for c in cases]
        median = cases[int(np.argsort(walls)[len(walls) // 2])]
        summary[threads] = {
            "wall_times": walls,
            "median_wall_time": median["wall_time"],
            "particle_steps_per_s": median["particle_steps_per_s"],
            "fluid_particle_steps_per_s": median["fluid_particle_steps_per_s"],
            "step_ms": median["step_ms"],
            "phase_ms_per_step": median["phase_ms_per_step"],
            "bare_pass_ms": median["bare_pass_ms"],
            "disturbed_runs": sum(c["disturbed"] for c in cases),
        }
    one, two = summary[1], summary[2]
    speedup = {
        "overall": one["median_wall_time"] / two["median_wall_time"],
        "bare_pass": one["bare_pass_ms"] / two["bare_pass_ms"],
        "phases": {
            k: one["phase_ms_per_step"][k] / v
            for k, v in two["phase_ms_per_step"].items()
            if v > 0.05
        },
    }
    result = {"summary": summary, "speedup_2_over_1": speedup, "runs": runs}
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2))
    print(f"speed-up 2 threads / 1: {speedup['overall']:.2f}; wrote {out}")


if __name__ == "__main__":
    main()
