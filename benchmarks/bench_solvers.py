"""Pressure-solver study on the L/40 dam break: captured PPE systems, then whole runs.

    python benchmarks/bench_solvers.py                  # captured systems + whole runs to 0.3 s
    python benchmarks/bench_solvers.py --no-runs        # captured systems only
    python benchmarks/bench_solvers.py --no-runs --config configs/dam_break_l80.yaml --times 0.1 \
        -o benchmarks/results/solvers_l80.json          # one L/80 system

Part 1: the simulation (default method) runs to t = 0.6 s with an observer on its ``ppe_solve``
phase, and keeps the PPE of the first step starting at or after t = 0.1, 0.3 and 0.6 s, with
the warm start the simulation gives the solver (the previous step's pressure) and the system of
ten steps earlier. Every solver configuration then solves each system (best of 5 wall times;
the ``cg`` time includes building the deflation space, as every step does; ``amg, fresh``
builds its hierarchy in the timed call, ``amg, 10 steps old`` is timed with a hierarchy built
on the system of ten steps earlier, as ``reuse_steps: 10`` does at the end of a reuse cycle).
The true relative residual ||b - Ax|| / ||b|| and the deviation from the direct solution are
computed afterwards with scipy.

Part 2: the whole L/40 dam break to 0.3 s with the default config and each of
configs/ablations/solver_*.yaml, one after the other in this process (after a 0.002 s warm-up
run of the same config): wall time, iterations per step, time in the solve.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from collections import deque
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT, cpu_counters, cpu_usage, machine_info  # noqa: E402

import mpsframe  # noqa: E402
from mpsframe.method import build_context  # noqa: E402
from mpsframe.registry import get_registry  # noqa: E402

CONFIG = ROOT / "configs" / "dam_break.yaml"
TOL = 1e-8
LAG = 10  # steps between the AMG hierarchy's system and the solved one

#: (label, registered solver, params, how the timed call is made)
SOLVERS = [
    ("cg, deflation 4.5 l0 (default)", "cg", {"tol": TOL, "deflation_cell": 4.5}, "plain"),
    ("cg, deflation 5 l0", "cg", {"tol": TOL, "deflation_cell": 5.0}, "plain"),
    ("cg, deflation 6 l0", "cg", {"tol": TOL, "deflation_cell": 6.0}, "plain"),
    ("cg, deflation 8 l0", "cg", {"tol": TOL, "deflation_cell": 8.0}, "plain"),
    ("cg, deflation 10 l0", "cg", {"tol": TOL, "deflation_cell": 10.0}, "plain"),
    ("cg, deflation 4.5 l0, cold start (x0 = 0)", "cg", {"tol": TOL, "warm_start": False}, "plain"),
    ("cg, deflation 4.5 l0, tol 1e-6", "cg", {"tol": 1e-6}, "plain"),
    ("cg, Jacobi only (deflation: false)", "cg", {"tol": TOL, "deflation": False}, "plain"),
    ("bicgstab (scipy, Jacobi)", "bicgstab", {"tol": TOL}, "plain"),
    ("amg, fresh hierarchy", "amg", {"tol": TOL}, "plain"),
    (f"amg, hierarchy {LAG} steps old", "amg", {"tol": TOL, "reuse_steps": LAG}, "reuse"),
    ("direct (SuperLU)", "direct", {}, "plain"),
]

RUNS = [
    ("default (cg + deflation 4.5 l0)", CONFIG),
    ("solver_cg_jacobi", ROOT / "configs" / "ablations" / "solver_cg_jacobi.yaml"),
    ("solver_bicgstab", ROOT / "configs" / "ablations" / "solver_bicgstab.yaml"),
    ("solver_amg", ROOT / "configs" / "ablations" / "solver_amg.yaml"),
    ("solver_direct", ROOT / "configs" / "ablations" / "solver_direct.yaml"),
]


def capture(config_path: Path, targets: list[float]) -> tuple[list[dict], object]:
    """PPE systems (with warm start and the system LAG steps earlier) at the target times."""
    config = mpsframe.load_config(config_path, [f"time.end={max(targets) + 0.01}"])
    sim = mpsframe.Simulation(config, output=Path(tempfile.gettempdir()) / "unused.h5")
    history: deque = deque(maxlen=LAG + 1)

    def keep(sim, solve) -> None:  # x0: the warm start the solver got (the previous P)
        history.append((sim.step_index, sim.time, solve.system, solve.x0))

    sim.add_observer("ppe_solve", keep)
    snapshots = []
    for target in targets:
        while sim.time < target:
            sim.step()
        sim.step()  # the first step that starts at t >= target
        step, t, system, x0 = history[-1]
        old_step, _, old_system, old_x0 = history[0]
        assert step - old_step == LAG
        snapshots.append(
            {"target": target, "step": step, "time": t, "system": system, "x0": x0,
             "old_system": old_system, "old_x0": old_x0,
             "sim_iterations": sim.last_solve.iterations}
        )  # fmt: skip
    return snapshots, build_context(config)


def make_solver(name: str, params: dict, context):
    cls = get_registry().get("pressure", name)
    return cls(cls.Params.model_validate(params), context)


def timed_solve(name, params, mode, snap, context, repeats):
    best, result = np.inf, None
    for _ in range(repeats):
        solver = make_solver(name, params, context)
        if mode == "reuse":
            solver.solve(snap["old_system"], snap["old_x0"], True)  # builds the hierarchy
        t0 = time.perf_counter()
        res = solver.solve(snap["system"], snap["x0"], mode != "reuse")
        dt = time.perf_counter() - t0
        if dt < best:
            best, result = dt, res
        if mode == "reuse":
            assert solver.setups == 1
    return best, result


def _best(fn, repeats):
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        value = fn()
        best = min(best, time.perf_counter() - t0)
    return 1e3 * best, value


def _deflation_costs(s, side: float, l0: float, q: np.ndarray, repeats: int) -> dict:
    """The deflation space's set-up by part, and its cost per CG iteration."""
    from mpsframe_plugins import deflation as dfl
    from mpsframe_plugins import deflation_partition as part

    work = dfl.RowWork()
    t_total, space = _best(
        lambda: dfl.DeflationSpace(s.indptr, s.indices, s.data, s.coordinates, side, l0,
                                   work=work),
        repeats,
    )  # fmt: skip
    nc, agg, rows = space.nc, space.agg, (space.az_len, space.az_cols, space.az_vals)
    d = s.coordinates.shape[1]
    args = (s.coordinates, side, (side / l0) ** d, part.MAX_SPLIT)
    t_agg, grid = _best(lambda: part.partition(*args), repeats)
    _, _, cell, shape, k, first, block_aggregate = grid
    # the rows as the space built them (no split cell: every row unsplit, reach 1)
    split = np.zeros(s.size, np.bool_)
    if k.max() > 1:
        slots = np.empty(s.size, np.int64)
        dfl._row_slots(s.indptr, cell, tuple(shape.tolist()), first, 1, 1, slots, split)
    t_az = _best(
        lambda: dfl._az_rows(
            s.indptr, s.indices, s.data, agg, nc, cell, tuple(shape.tolist()), first,
            block_aggregate, 1, 1, split, *rows,
        ),
        repeats,
    )  # fmt: skip
    band = space.chol.shape[1] - 1
    t_e, e = _best(lambda: dfl._coarse_matrix(agg, *rows, nc, band), repeats)
    t_chol = _best(lambda: dfl._band_cholesky(e.copy()), repeats)[0]
    w, c = q.copy(), np.empty(nc)
    t_deflate = _best(lambda: dfl._deflate(w, agg, *rows, space.chol, q, c), 20)[0]
    t_coarse = _best(lambda: dfl._coarse_solve(space.chol, np.ones(nc)), 20)[0]
    return {
        "aggregates": int(nc),
        "setup_ms": t_total,
        "aggregate_of_ms": t_agg,
        "az_rows_ms": t_az[0],
        "coarse_matrix_ms": t_e,
        "cholesky_ms": t_chol,
        "deflate_per_iteration_ms": t_deflate,
        "coarse_solve_per_iteration_ms": t_coarse,
    }


def setup_costs(snap, context, repeats) -> dict:
    """Pieces of the solvers' cost: deflation set-up (by part), coarse solve, SpMV, AMG set-up."""
    import pyamg
    from mpsframe_plugins.solvers_common import matvec_dot

    s = snap["system"]
    n = s.size
    p, q = np.random.default_rng(0).standard_normal(n), np.empty(n)
    matvec_dot(s.indptr, s.indices, s.data, p, q)
    out = {"spmv_ms": _best(lambda: matvec_dot(s.indptr, s.indices, s.data, p, q), 20)[0]}
    for cell in (4.5, 5.0, 6.0, 8.0, 10.0):
        side = cell * context.l0
        out[f"deflation {cell:g} l0"] = _deflation_costs(s, side, context.l0, q, repeats)
    t_amg, ml = _best(
        lambda: pyamg.smoothed_aggregation_solver(s.to_scipy(), symmetry="symmetric"), repeats
    )
    out["amg hierarchy"] = {"setup_ms": t_amg, "levels": len(ml.levels)}
    return out


def solver_study(config_path: Path, targets: list[float], repeats: int) -> dict:
    t0 = time.perf_counter()
    snapshots, context = capture(config_path, targets)
    print(f"captured {len(snapshots)} systems in {time.perf_counter() - t0:.0f} s", flush=True)
    # warm-up: numba compilation / cache load, imports
    for _, name, params, mode in SOLVERS:
        timed_solve(name, params, mode, snapshots[0], context, 1)
    out = {"snapshots": [], "setup": {}}
    for snap in snapshots:
        s = snap["system"]
        a = s.to_scipy()
        bn = np.linalg.norm(s.rhs)
        exact = make_solver("direct", {}, context).solve(s, snap["x0"], True).x
        scale = np.abs(exact).max()
        info = dict(
            target=snap["target"],
            time=snap["time"],
            step=snap["step"],
            unknowns=s.size,
            nonzeros=int(s.indptr[-1]),
            sim_iterations=snap["sim_iterations"],
            warm_start_residual=float(np.linalg.norm(s.rhs - a @ snap["x0"]) / bn),
            solvers={},
        )
        for label, name, params, mode in SOLVERS:
            best, res = timed_solve(name, params, mode, snap, context, repeats)
            true = float(np.linalg.norm(s.rhs - a @ res.x) / bn)
            info["solvers"][label] = dict(
                ms=1e3 * best,
                iterations=res.iterations,
                reported_residual=res.residual,
                true_residual=true,
                converged=bool(res.converged),
                max_dev_from_direct=float(np.abs(res.x - exact).max() / scale),
            )
            print(
                f"t = {snap['time']:.3f} s  {label:<36} {1e3 * best:8.2f} ms  "
                f"{res.iterations:5d} it  true res {true:.2e}",
                flush=True,
            )
        out["snapshots"].append(info)
        out["setup"][f"{snap['time']:.3f}"] = setup_costs(snap, context, repeats)
    return out


def whole_runs(end: float, workdir: Path) -> dict:
    out = {}
    reference_front = None
    for label, path in RUNS:
        warm = mpsframe.load_config(path, ["time.end=0.002"])
        mpsframe.Simulation(warm, output=workdir / "warm.h5", overwrite=True).run()
        config = mpsframe.load_config(path, [f"time.end={end}"])
        sim = mpsframe.Simulation(config, output=workdir / "run.h5", overwrite=True)
        before = cpu_counters()
        result = sim.run()
        usage = cpu_usage(before, cpu_counters(), result.wall_time)
        with mpsframe.open_run(result.path) as run:
            d = run.diagnostics
        d = {k: v[d["step"] > 0] for k, v in d.items()}  # rows of steps (not the t = 0 row)
        steps = result.steps
        front = float(d["front_position"][-1])
        if reference_front is None:
            reference_front = front
        res = dict(
            config=str(path.relative_to(ROOT)),
            status=result.status,
            steps=steps,
            end_time=result.time,
            wall_time=result.wall_time,
            particle_steps_per_s=float(np.mean(d["n_particles"])) * steps / result.wall_time,
            ppe_iterations_mean=float(np.mean(d["ppe_iterations"])),
            ppe_iterations_max=int(np.max(d["ppe_iterations"])),
            ppe_residual_max=float(np.max(d["ppe_residual"])),
            ppe_solve_ms_per_step=1e3 * sim.clock.totals["ppe_solve"] / steps,
            other_ms_per_step=1e3 * (result.wall_time - sim.clock.totals["ppe_solve"]) / steps,
            front_final=front,
            front_diff_vs_default_l0=(front - reference_front) / config.scene.l0,
            max_pressure=float(np.max(d["max_pressure"])),
            amg_setups=getattr(sim.method.pressure, "setups", None),
            cpu=usage,
        )
        out[label] = res
        print(
            f"{label:<32} {res['wall_time']:7.1f} s  {steps} steps  "
            f"{res['ppe_iterations_mean']:.1f} it/step  solve {res['ppe_solve_ms_per_step']:.2f}"
            f" ms/step  front {front:.4f} m",
            flush=True,
        )
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--no-runs",
        action="store_true",
        help="skip the whole runs (keeping those already in the output file, if any)",
    )
    ap.add_argument("--end", type=float, default=0.3, help="end time of the whole runs")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--config", default=str(CONFIG), help="scene of the captured systems")
    ap.add_argument("--times", default="0.1,0.3,0.6", help="capture times [s], comma-separated")
    ap.add_argument("-o", "--output", default=str(ROOT / "benchmarks" / "results" / "solvers.json"))
    args = ap.parse_args()
    targets = [float(t) for t in args.times.split(",")]
    config_path = Path(args.config).resolve()
    results = {
        "captured_config": str(config_path.relative_to(ROOT)),
        "captured": solver_study(config_path, targets, args.repeats),
    }
    out = Path(args.output)
    if not args.no_runs:
        with tempfile.TemporaryDirectory() as tmp:
            results["runs"] = whole_runs(args.end, Path(tmp))
            results["runs_machine"] = machine_info()
    elif out.exists():
        previous = json.loads(out.read_text())
        for key in ("runs", "runs_machine"):
            if key in previous:
                results[key] = previous[key]
    results["machine"] = machine_info()
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(results, indent=2))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
