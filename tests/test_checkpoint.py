"""Checkpoint and restart: a killed run resumes and repeats an uninterrupted one exactly."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from conftest import CONFIGS

import mpsframe
from mpsframe.output.checkpoint import checkpoint_path

SETTINGS = [
    "time.end=0.3",
    "output.frame_interval=0.02",
    "output.checkpoint_every=0.05",
]


def _cli(*args, env=None):
    return subprocess.run(
        [sys.executable, "-m", "mpsframe", *args], capture_output=True, text=True, env=env
    )


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    out = tmp_path_factory.mktemp("ref") / "ref.h5"
    cfg = mpsframe.load_config(CONFIGS / "dam_break_l20.yaml", SETTINGS)
    assert mpsframe.Simulation(cfg, output=out).run().status == "completed"
    return mpsframe.open_run(out)


def _sets(extra=()):
    out = []
    for s in (*SETTINGS, *extra):
        out += ["--set", s]
    return out


def test_killed_run_resumes_and_matches_an_uninterrupted_run(tmp_path, reference):
    out = tmp_path / "run.h5"
    cmd = [sys.executable, "-m", "mpsframe", "run", str(CONFIGS / "dam_break_l20.yaml"),
           "-o", str(out), "-q", *_sets()]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    cp = checkpoint_path(out)
    deadline = time.time() + 300
    while time.time() < deadline and proc.poll() is None:
        if cp.exists():
            with mpsframe.open_run(cp) as _:
                pass
            time.sleep(0.5)  # let it run on past the first checkpoint
            break
        time.sleep(0.05)
    assert proc.poll() is None, "the run ended before it could be killed"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    resumed = _cli("run", str(CONFIGS / "dam_break_l20.yaml"), "--resume", str(out), "-q",
                   *_sets())
    assert resumed.returncode == 0, resumed.stderr
    run = mpsframe.open_run(out)
    assert run.status == "completed"
    assert len(run) == len(reference)
    np.testing.assert_allclose(run.times, reference.times, rtol=0, atol=1e-12)
    a, b = run.frame(-1), reference.frame(-1)
    np.testing.assert_array_equal(a["id"], b["id"])
    np.testing.assert_allclose(a["position"], b["position"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(a["pressure"], b["pressure"], rtol=1e-9, atol=1e-9)
    d, e = run.diagnostics, reference.diagnostics
    assert d["time"].shape == e["time"].shape
    np.testing.assert_allclose(d["momentum"], e["momentum"], rtol=1e-10, atol=1e-12)


def test_resume_with_changed_physics_is_refused(tmp_path, reference):
    out = tmp_path / "copy.h5"
    out.write_bytes(reference.path.read_bytes())
    checkpoint_path(out).write_bytes(checkpoint_path(reference.path).read_bytes())
    before = out.read_bytes()
    proc = _cli("run", str(CONFIGS / "dam_break_l20.yaml"), "--resume", str(out), "-q",
                *_sets(["fluid.nu=2e-6"]))
    assert proc.returncode == 2
    assert proc.stderr.strip().startswith("config error: fluid.nu: differs from the run")
    assert out.read_bytes() == before


def test_resume_with_a_longer_end_time_continues(tmp_path, reference):
    out = tmp_path / "longer.h5"
    out.write_bytes(reference.path.read_bytes())
    checkpoint_path(out).write_bytes(checkpoint_path(reference.path).read_bytes())
    proc = _cli("run", str(CONFIGS / "dam_break_l20.yaml"), "--resume", str(out), "-q",
                *_sets(["time.end=0.4"]))
    assert proc.returncode == 0, proc.stderr
    run = mpsframe.open_run(out)
    assert run.times[-1] >= 0.4 - 1e-9
    assert run.status == "completed"
    t = run.diagnostics["time"]
    assert np.all(np.diff(t) > 0)  # diagnostics continue without a gap or a repeat
    np.testing.assert_allclose(run.times[: len(reference)], reference.times, atol=1e-12)
