"""Sweeps: validation before anything runs, the process pool and dask give the same table,
resume, diverged and failed points as results, the shipped sweep files, metrics and charts."""

from __future__ import annotations

import csv
import math
import shutil
from pathlib import Path

import pytest
import yaml
from conftest import CONFIGS, png_facts, results_table, svg_facts
from conftest import SWEEP_METRICS as METRICS
from conftest import cli as _cli
from conftest import write_sweep as _write_sweep

import mpsframe
from mpsframe.config import ConfigError, load_config
from mpsframe.sweep import config_hash, load_sweep, read_results

SWEEPS = CONFIGS / "sweeps"


# --- running ----------------------------------------------------------------------------------


def test_process_pool_writes_one_row_and_one_run_per_point(tiny):
    assert len(tiny.rows) == 4
    assert {r["status"] for r in tiny.rows} == {"ok"}
    assert {(r["time.cfl"], r["method.ppe.gamma"]) for r in tiny.rows} == {
        (0.1, 0.0), (0.1, 0.008), (0.2, 0.0), (0.2, 0.008)
    }  # fmt: skip
    with (tiny.out / "results.csv").open(newline="") as fh:
        header = next(csv.reader(fh))
    assert header == [
        "point_id", "config_hash", "repeat", "variant", "time.cfl", "method.ppe.gamma",
        "status", "message", *METRICS, "wall_time", "cpu_time",
    ]  # fmt: skip
    for row in tiny.rows:
        assert row["point_id"].endswith("-" + row["config_hash"][:10])
        assert len(row["config_hash"]) == 64 and row["repeat"] == 0 and row["variant"] == ""
        assert all(math.isfinite(row[m]) for m in METRICS)
        run_file = tiny.out / "runs" / f"{row['point_id']}.h5"
        with mpsframe.open_run(run_file) as run:
            assert run.status == "completed"
            assert run.config["time"]["cfl"] == row["time.cfl"]
            assert run.config["method"]["ppe"]["gamma"] == row["method.ppe.gamma"]
            d = run.diagnostics  # the row of the initial state (step 0) is no step's work
            assert row["particle_steps"] == d["n_particles"][d["step"] > 0].sum()
            assert row["run_wall_time"] == run.attrs["wall_time"]
            # the point's process CPU seconds: one numba thread per point (two jobs), so at
            # most its elapsed time (plus what other threads of the process did)
            assert 0 < row["cpu_time"] <= 1.2 * row["wall_time"] + 0.5
            assert row["run_wall_time"] < row["wall_time"]


def test_config_hash_ignores_name_and_output_path_only(tiny):
    row = next(r for r in tiny.rows if r["time.cfl"] == 0.2 and r["method.ppe.gamma"] == 0.008)
    base = ["time.end=0.02", "output.frame_interval=0.01"]
    base.append("time.cfl=0.2")  # the point's axis value (gamma 0.008 is the default)
    config = load_config(CONFIGS / "dam_break_l20.yaml", base)
    assert config_hash(config) == row["config_hash"]
    renamed = load_config(CONFIGS / "dam_break_l20.yaml", [*base, "name=x", "output.path=y.h5"])
    assert config_hash(renamed) == row["config_hash"]
    changed = load_config(CONFIGS / "dam_break_l20.yaml", [*base, "seed=1"])
    assert config_hash(changed) != row["config_hash"]


def test_stored_spec_is_resolved_and_expands_to_the_same_points(tiny):
    stored = yaml.safe_load((tiny.out / "sweep.yaml").read_text())
    assert Path(stored["base"]).is_absolute()
    assert [m["column"] for m in stored["metrics"]] == METRICS
    again = load_sweep(tiny.out / "sweep.yaml")
    assert sorted(p.point_id for p in again.points) == sorted(r["point_id"] for r in tiny.rows)


def test_dask_local_cluster_gives_the_same_table(tiny, capsys):
    pytest.importorskip("distributed")
    out = tiny.tmp / "dask"
    rc, stdout, err = _cli(
        capsys, "sweep", tiny.path, "-o", out, "--jobs", 2, "--dask", "local", "-q"
    )
    assert rc == 0, err
    assert "4 points (4 ok, 0 diverged, 0 failed)" in stdout
    assert results_table(out) == results_table(tiny.out)


def test_resume_reruns_only_the_points_without_a_row(tiny, capsys):
    out = tiny.tmp / "resume"
    shutil.copytree(tiny.out, out)
    before = results_table(out)
    lines = (out / "results.csv").read_text().splitlines(keepends=True)
    dropped = [line.split(",")[0] for line in lines[2:4]]
    (out / "results.csv").write_text("".join(lines[:2] + lines[4:]))
    mtimes = {p.name: p.stat().st_mtime_ns for p in (out / "runs").glob("*.h5")}

    # two jobs: one numba thread per point, as in the first sweep (bit-identical rows)
    rc, _, err = _cli(capsys, "sweep", tiny.path, "-o", out, "--resume", "--jobs", 2, "-q")
    assert rc == 0, err
    runs = list((out / "runs").glob("*.h5"))
    changed = {p.name for p in runs if p.stat().st_mtime_ns != mtimes[p.name]}
    assert changed == {f"{point_id}.h5" for point_id in dropped}
    assert results_table(out) == before

    # nothing left to do: a second resume runs nothing
    mtimes = {p.name: p.stat().st_mtime_ns for p in (out / "runs").glob("*.h5")}
    assert len(mpsframe.sweep(tiny.path, out, jobs=2, resume=True)) == 4
    assert {p.name: p.stat().st_mtime_ns for p in (out / "runs").glob("*.h5")} == mtimes


def test_existing_results_need_resume(tiny, capsys):
    rc, _, err = _cli(capsys, "sweep", tiny.path, "-o", tiny.out, "-q")
    assert rc == 2
    assert err.count("\n") == 1 and "--resume" in err


def test_diverged_and_failed_points_are_results_and_the_sweep_finishes(tmp_path):
    variants = {
        "sane": {},
        # Courant number 1 with dt up to 0.05 s: |u| passes 1 m/s at the second step
        "absurd": {
            "time.cfl": 1.0, "time.dt_max": 0.05, "stability.max_velocity": 1.0, "time.end": 0.5
        },
        # validates, but its run file cannot be written (a directory is in the way)
        "broken": {"time.end": 0.019},
    }  # fmt: skip
    path = _write_sweep(
        tmp_path, axes={}, variants=variants, metrics=["time_to_divergence", "max_velocity"]
    )
    (broken_id,) = [p.point_id for p in load_sweep(path).points if p.variant == "broken"]
    (tmp_path / "out" / "runs" / f"{broken_id}.h5").mkdir(parents=True)
    rows = {r["variant"]: r for r in mpsframe.sweep(path, tmp_path / "out")}
    assert rows["sane"]["status"] == "ok" and rows["sane"]["message"] == ""
    assert math.isnan(rows["sane"]["time_to_divergence"])
    absurd = rows["absurd"]
    assert absurd["status"] == "diverged"
    assert absurd["message"].startswith("diverged at step") and "max_velocity" in absurd["message"]
    assert 0 < absurd["time_to_divergence"] < 0.5 and absurd["max_velocity"] > 1.0
    broken = rows["broken"]
    assert broken["status"] == "failed"
    assert broken["message"].startswith("OutputPathError: ")
    assert "is a directory" in broken["message"]
    assert math.isnan(broken["time_to_divergence"])


# --- bad input: nothing runs -------------------------------------------------------------------


def test_bad_axis_path_fails_before_any_point_runs(tmp_path, capsys):
    path = _write_sweep(tmp_path, axes={"time.cfll": [0.1, 0.2], "method.ppe.gamma": [0.0]})
    out = tmp_path / "out"
    rc, _, err = _cli(capsys, "sweep", path, "-o", out, "-q")
    assert rc == 2
    assert err.count("\n") == 1
    assert err.startswith("config error: time.cfll: unknown key (allowed: cfl, ")
    assert "(sweep point time.cfll=0.1, method.ppe.gamma=0.0)" in err
    assert not (out / "runs").exists()


def test_bad_axis_value_names_the_point(tmp_path, capsys):
    path = _write_sweep(tmp_path, axes={"time.cfl": [0.2, 1.5]}, variants={"a": {}, "b": {}})
    rc, _, err = _cli(capsys, "sweep", path, "-o", tmp_path / "out", "-q")
    assert rc == 2 and err.count("\n") == 1
    assert err.startswith("config error: time.cfl: input should be less than or equal to 1")
    assert err.rstrip().endswith("(sweep point time.cfl=1.5, variant=a)")
    assert not (tmp_path / "out").exists()


def test_components_that_do_not_fit_together_fail_before_any_point_runs(tmp_path, capsys):
    """The checks across components (here: per-particle smoothing needs a normalised kernel)
    run for every point when the sweep is read, as ``mpsframe validate`` runs them."""
    path = _write_sweep(tmp_path, axes={"method.kernel.type": ["cubic_spline", "classic"]})
    rc, _, err = _cli(capsys, "sweep", path, "-o", tmp_path / "out", "-q")
    assert rc == 2 and err.count("\n") == 1, err
    assert err.startswith("config error: method.") and "classic" in err
    assert err.rstrip().endswith("(sweep point method.kernel.type=classic)")
    assert not (tmp_path / "out").exists()


def test_unknown_metric_fails_with_a_suggestion(tmp_path, capsys):
    path = _write_sweep(tmp_path, metrics=["front_rms", "particle_step"])
    rc, _, err = _cli(capsys, "sweep", path, "-o", tmp_path / "out", "-q")
    assert rc == 2 and err.count("\n") == 1
    assert err.startswith("config error: metrics[1].type: 'particle_step' is not one of ")
    assert "(did you mean 'particle_steps'?)" in err
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ({"repeat": 0}, "repeat: input should be greater than or equal to 1"),
        ({"zip": True, "axes": {"time.cfl": [0.1], "seed": [0, 1]}}, "zip: zipped axes need"),
        ({"metrics": [{"type": "front_rms", "shift": "x"}]}, "metrics[0].shift: input should"),
        ({"metrics": [{"type": "front_rms", "bogus": 1}]}, "metrics[0].bogus: unknown key"),
        ({"metrics": ["max_velocity", "max_velocity"]}, "metrics[1]: column 'max_velocity' is"),
        ({"metrics": [{"type": "max_velocity", "column": "cpu_time"}]}, "metrics[0]: column 'cpu"),
        ({"metrics": ["cpu_time"]}, "metrics[0].type: cpu_time is now a column of every sweep"),
        ({"overrides": {"time.cfl": 0.3}}, "time.cfl: is swept by the axis 'time.cfl'"),
        ({"axes": {"bodies.0.motion": [{}]}}, "bodies: input should be a valid list (sweep "),
        (
            {"overrides": {"bodies": []}, "axes": {"bodies.0.motion": [{}]}},
            "bodies.0: index out of range (list of 0) (sweep point bodies.0.motion={})",
        ),
        ({"base": "nowhere.yaml"}, "base: file not found"),
        ({"colour": "red"}, "colour: unknown key (allowed: axes, base, metrics, "),
    ],
)
def test_sweep_file_errors(tmp_path, spec, message):
    path = _write_sweep(tmp_path, **spec)
    with pytest.raises(ConfigError) as info:
        load_sweep(path)
    assert str(info.value).startswith(message), str(info.value)


def test_set_overrides_every_point_and_may_not_touch_an_axis(tmp_path):
    path = _write_sweep(tmp_path)
    plan = load_sweep(path, ["time.end=0.01", "seed=3"])
    assert {p.config["time"]["end"] for p in plan.points} == {0.01}
    assert {p.config["seed"] for p in plan.points} == {3}
    assert plan.resolved_spec()["overrides"]["time.end"] == 0.01
    with pytest.raises(ConfigError, match="is swept by the axis 'method.ppe.gamma'"):
        load_sweep(path, ["method.ppe.gamma=0.1"])
    # a section above an axis may be set: the axis then sets its own value inside it
    plan = load_sweep(path, ["method.ppe={gamma: 0.5, source_density: previous}"])
    assert {p.config["method"]["ppe"]["source_density"] for p in plan.points} == {"previous"}
    assert {p.axes["method.ppe.gamma"] for p in plan.points} == {0.0, 0.008}


def test_zip_repeat_and_a_variant_that_pins_an_axis(tmp_path):
    path = _write_sweep(
        tmp_path,
        axes={"time.cfl": [0.1, 0.2, 0.3], "method.ppe.gamma": [0.0, 0.004, 0.008]},
        zip=True,
        variants={"free": {}, "pinned": {"time.cfl": 0.5}},
        repeat=2,
    )
    plan = load_sweep(path)
    free = [p for p in plan.points if p.variant == "free"]
    assert [(p.axes["time.cfl"], p.axes["method.ppe.gamma"], p.repeat) for p in free] == [
        (0.1, 0.0, 0), (0.1, 0.0, 1), (0.2, 0.004, 0), (0.2, 0.004, 1), (0.3, 0.008, 0),
        (0.3, 0.008, 1),
    ]  # fmt: skip
    pinned = [p for p in plan.points if p.variant == "pinned"]
    assert {p.axes["time.cfl"] for p in pinned} == {0.5}  # the value the point really has
    assert len({p.point_id for p in plan.points}) == len(plan.points) == 12
    assert plan.duplicates == 0
    assert all(p.point_id.endswith(f"-r{p.repeat}") for p in plan.points)

    path = _write_sweep(tmp_path, variants={"free": {}, "pinned": {"time.cfl": 0.5}})
    plan = load_sweep(path)
    assert len(plan.points) == 6 and plan.duplicates == 2  # pinned: one point per gamma


def test_dask_missing_is_an_input_error(tmp_path, capsys, monkeypatch):
    import mpsframe.sweep.execute as execute

    monkeypatch.setattr(execute, "dask_available", lambda: False)
    path = _write_sweep(tmp_path)
    rc, _, err = _cli(capsys, "sweep", path, "-o", tmp_path / "out", "--dask", "local", "-q")
    assert rc == 2 and err.count("\n") == 1 and "install mpsframe[distributed]" in err
    rc, _, err = _cli(capsys, "sweep", path, "-o", tmp_path / "out", "--dask", "somewhere")
    assert rc == 2 and "tcp://HOST:PORT" in err


# --- the shipped sweep files ---------------------------------------------------------------------


@pytest.mark.parametrize("name", sorted(p.name for p in SWEEPS.glob("*.yaml")))
def test_shipped_sweep_files_validate(name):
    plan = load_sweep(SWEEPS / name)
    assert plan.points and plan.metrics
    assert len({p.point_id for p in plan.points}) == len(plan.points)
    for point in plan.points:
        # what a worker receives validates to the same config
        assert config_hash(mpsframe.config.validate_config(point.config)) == point.config_hash


def test_shipped_sweeps_have_the_intended_points():
    names = {p.name for p in SWEEPS.glob("*.yaml")}
    assert names == {
        "vsp_vs_avsp.yaml", "entry_criterion.yaml", "surface_gradient.yaml", "stability.yaml",
        "avsp_region.yaml", "time_step.yaml", "time_step_scenes.yaml",
        "time_step_obstacle.yaml", "time_step_l80.yaml", "ppe_tolerance.yaml",
        "wall_pressure_noise.yaml", "collision_swept.yaml", "lobovsky_pressure.yaml",
        "shifting.yaml", "lobovsky_ensemble.yaml", "core_step_obstacle.yaml",
        "core_step_vsp_dam_break.yaml", "adaptivity_lobovsky.yaml", "adaptivity_obstacle.yaml",
    }  # fmt: skip
    chart = load_sweep(SWEEPS / "adaptivity_lobovsky.yaml")  # the speed-accuracy chart's points
    assert [p.variant for p in chart.points] == ["h20", "h40", "h60", "h80", "fine", "vsp", "flow"]
    (h40,) = [p for p in chart.points if p.variant == "h40"]
    assert h40.config_hash == config_hash(load_config(CONFIGS / "lobovsky_dam_break.yaml"))
    chart = load_sweep(SWEEPS / "adaptivity_obstacle.yaml")
    (avsp,) = [p for p in chart.points if p.variant == "avsp"]
    assert avsp.config_hash == config_hash(load_config(CONFIGS / "avsp_obstacle.yaml"))
    assert len(chart.points) == 7
    stability = load_sweep(SWEEPS / "stability.yaml")
    assert len(stability.points) == 7 * 5 * 3
    lobovsky = load_sweep(SWEEPS / "lobovsky_pressure.yaml")
    (default,) = [p for p in lobovsky.points if p.variant == "default"]
    assert default.config_hash == config_hash(load_config(CONFIGS / "lobovsky_dam_break.yaml"))
    ensemble = load_sweep(SWEEPS / "lobovsky_ensemble.yaml")  # realizations: g 1e-13 apart
    assert ensemble.points[0].config_hash == default.config_hash
    assert len({p.config_hash for p in ensemble.points}) == len(ensemble.points) == 8
    assert {p.variant for p in stability.points} == {"default", "classic", "no_collision"}
    obstacle = load_sweep(SWEEPS / "vsp_vs_avsp.yaml")
    assert len(obstacle.points) == 6
    # every point is one of the shipped configs exactly: single (the reference run's config),
    # coarse, and VSP / AVSP with the size-aware method and with the paper's
    expected = {
        ("single", "per_particle"): "mps_obstacle.yaml",
        ("coarse", "per_particle"): "mps_obstacle_coarse.yaml",
        ("avsp", "per_particle"): "avsp_obstacle.yaml",
        ("avsp", "fixed"): "avsp_obstacle_paper.yaml",
        ("vsp", "per_particle"): "vsp_obstacle.yaml",
        ("vsp", "fixed"): "vsp_obstacle_paper.yaml",
    }
    for p in obstacle.points:
        name = expected[(p.variant, p.config["method"]["smoothing"]["type"])]
        assert p.config_hash == config_hash(load_config(CONFIGS / name)), name
    region = load_sweep(SWEEPS / "avsp_region.yaml")
    for variant, name in (("size_aware", "avsp_obstacle.yaml"),
                          ("paper", "avsp_obstacle_paper.yaml")):  # fmt: skip
        (base,) = [p for p in region.points
                   if p.variant == variant and p.axes["regions.0.distance"] == 0.02]  # fmt: skip
        # its d = 0.02 m points are the shipped configs, the same runs as vsp_vs_avsp's
        assert base.config_hash == config_hash(load_config(CONFIGS / name)), name
    assert len(region.points) == 6
    assert len(load_sweep(SWEEPS / "time_step.yaml").points) == 12
    assert len(load_sweep(SWEEPS / "ppe_tolerance.yaml").points) == 6
    collision = load_sweep(SWEEPS / "collision_swept.yaml")
    assert {(p.config["method"]["collision"]["swept"], p.config["method"]["collision"]["passes"],
             p.axes["time.cfl"]) for p in collision.points} == {
        (swept, passes, cfl) for swept, passes in ((True, 1), (False, 1), (True, 3))
        for cfl in (0.2, 0.5, 0.7, 1.0)
    }  # fmt: skip
    entry = load_sweep(SWEEPS / "entry_criterion.yaml")
    assert [m["column"] for m in entry.metrics] == [
        "front_rms", "front_rms[shift=0.2]", "n_diameters_final", "run_wall_time",
        "mean_particles",
    ]  # fmt: skip
    surface = load_sweep(SWEEPS / "surface_gradient.yaml")
    assert {(p.config["method"]["surface"]["type"], p.config["method"]["gradient"]["type"])
            for p in surface.points} == {
        ("nsd", "momentum_conserving"), ("nsd", "classic"), ("classic", "momentum_conserving"),
        ("classic", "classic"),
    }  # fmt: skip


def test_plot_sweep_charts(tiny, capsys, tmp_path):
    rc, out, err = _cli(capsys, "plot-sweep", tiny.out)
    assert rc == 0, err
    assert "accuracy axis: front_rms" in out and "cost axis: cpu_time" in out
    size, ink, _ = png_facts(tiny.out / "speed_accuracy.png")
    assert size == (1125, 780) and ink > 0.03, (size, ink)  # 7.5 x 5.2 in at 150 dpi
    svg = tmp_path / "atlas.svg"
    rc, _, err = _cli(capsys, "plot-sweep", tiny.out, "--atlas", "cfl", "gamma", "-o", svg)
    assert rc == 0, err
    axes, texts = svg_facts(svg)
    assert axes >= 1 and {"time.cfl", "method.ppe.gamma"} <= texts, (axes, texts)
    rc, _, err = _cli(capsys, "plot-sweep", tiny.out, "--cost", "particle_steps", "-o", svg)
    assert rc == 0, err
    assert svg_facts(svg)[0] == 1 and "particle_steps" in svg_facts(svg)[1]

    rc, _, err = _cli(capsys, "plot-sweep", tiny.out, "--error", "front_rmss")
    assert rc == 2 and "did you mean 'front_rms'" in err
    rc, _, err = _cli(capsys, "plot-sweep", tiny.out, "--atlas", "cfl", "gama")
    assert rc == 2 and "did you mean 'method.ppe.gamma'" in err
    rc, _, err = _cli(capsys, "plot-sweep", tmp_path / "nothing")
    assert rc == 2 and "no sweep results" in err
    rc, _, err = _cli(capsys, "plot-sweep", tiny.out, "-o", tmp_path / "chart.pdf")
    assert rc == 2 and "unsupported format" in err


def test_read_results_types(tiny):
    results = read_results(tiny.out)
    assert results.axes == ["time.cfl", "method.ppe.gamma"]
    assert results.metrics == METRICS
    assert all(isinstance(r["repeat"], int) and isinstance(r["wall_time"], float)
               for r in results.rows)  # fmt: skip


def _without(out: Path, tmp_path: Path, drop: set[str]) -> Path:
    """A copy of a results table without some columns."""
    with (out / "results.csv").open(newline="") as fh:
        rows = list(csv.reader(fh))
    keep = [i for i, name in enumerate(rows[0]) if name not in drop]
    copy = tmp_path / "results.csv"
    with copy.open("w", newline="") as fh:
        csv.writer(fh).writerows([[row[i] for i in keep] for row in rows])
    return copy


def test_plot_sweep_chooses_an_accuracy_metric_the_sweep_has(tiny, capsys, tmp_path):
    no_front = _without(tiny.out, tmp_path, {"front_rms"})
    rc, out, err = _cli(capsys, "plot-sweep", no_front, "-o", tmp_path / "a.png")
    assert rc == 2 and err.count("\n") == 1
    assert "no accuracy metric with a value to plot (metrics: run_wall_time, particle_steps" in err
    assert "give --error METRIC" in err
    # with an accuracy metric other than front_rms, that one is chosen, and said
    path = _write_sweep(tmp_path / "spec", metrics=["momentum_budget_error", "run_wall_time"],
                        axes={"time.cfl": [0.1, 0.2]})  # fmt: skip
    mpsframe.sweep(path, tmp_path / "momentum", jobs=2)
    rc, out, err = _cli(capsys, "plot-sweep", tmp_path / "momentum")
    assert rc == 0, err
    assert out.splitlines()[0].startswith("accuracy axis: momentum_budget_error (chosen")
    size, ink, _ = png_facts(tmp_path / "momentum" / "speed_accuracy.png")
    assert size == (1125, 780) and ink > 0.03, (size, ink)


def test_tables_from_before_cpu_time_read_as_they_were(tiny, tmp_path):
    """An old table: no cpu_time column after wall_time, and a metric column cpu_time that
    held the run's wall time; it reads back as run_wall_time and plots by it."""
    old = _without(tiny.out, tmp_path, {"cpu_time"})
    text = old.read_text().replace("run_wall_time", "cpu_time", 1)
    old.write_text(text)
    results = read_results(old)
    assert results.metrics == ["front_rms", "run_wall_time", "particle_steps"]
    assert results.timings == ["wall_time"]
    from mpsframe.plots.sweep import choose_cost

    assert choose_cost(results) == "run_wall_time"
    new = read_results(tiny.out)
    by_id = {r["point_id"]: r for r in new.rows}
    for row in results.rows:
        assert row["run_wall_time"] == by_id[row["point_id"]]["run_wall_time"]
