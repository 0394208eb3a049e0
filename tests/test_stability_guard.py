"""A run that becomes unphysical stops with one line, keeps its frames and exits 3."""

from __future__ import annotations

import subprocess
import sys

import h5py
from conftest import CONFIGS


def test_velocity_limit_stops_the_run_with_exit_code_3_and_keeps_frames(tmp_path):
    out = tmp_path / "run.h5"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "mpsframe",
            "run",
            str(CONFIGS / "dam_break_l20.yaml"),
            "-o",
            str(out),
            "-q",
            "--set",
            "stability.max_velocity=0.5",
            "--set",
            "output.frame_interval=0.01",
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 3
    errors = proc.stderr.strip().splitlines()
    assert len(errors) == 1 and "Traceback" not in proc.stderr
    assert "diverged at step" in errors[0] and "exceeds stability.max_velocity = 0.5" in errors[0]
    with h5py.File(out) as f:
        assert f.attrs["status"] == "diverged"
        assert "max |u|" in f.attrs["status_message"]
        assert len(f["frames"]) >= 2
        assert f["diagnostics/time"][-1] > 0.01
        assert f["diagnostics/max_velocity"][-1] > 0.5


def test_time_step_floor_is_reported_as_divergence(tmp_path):
    import mpsframe

    config = mpsframe.load_config(
        CONFIGS / "dam_break_l20.yaml",
        ["time.cfl=0.05", "time.dt_min=3e-4", "time.dt_max=5e-4", "time.end=0.3"],
    )
    result = mpsframe.Simulation(config, output=tmp_path / "r.h5").run()
    assert result.status == "diverged"
    assert "fell below dt_min" in result.message
