"""Checkpoint and restart: a killed run resumes and repeats an uninterrupted one exactly."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import numba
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


# (config, settings): the single-resolution dam break checkpointed at 0.25 s; the VSP dam break
# checkpointed at 0.1101 s (step 113), while its first daughters spread (splits start at
# 0.105 s, the first merge at 0.28 s); the AVSP obstacle (moving body, adaptive region)
# checkpointed at 0.1692 s (step 198), at step 3 of a five-step cycle with pairs half drawn
# together and daughters spreading (steps 197-199 of that cycle all hold both).  Each run
# writes one checkpoint (the next would come after its end), so the one resumed from is known.
KILL_SCENES = {
    "dam_break_l20": (
        "dam_break_l20.yaml",
        ["time.end=0.49", "output.frame_interval=0.02", "output.checkpoint_every=0.25"],
    ),
    "vsp_dam_break": (
        "vsp_dam_break.yaml",
        ["time.end=0.215", "output.frame_interval=0.025", "output.checkpoint_every=0.11"],
    ),
    "avsp_obstacle": (
        "avsp_obstacle.yaml",
        ["time.end=0.3", "output.frame_interval=0.025", "output.checkpoint_every=0.169"],
    ),
}
#: what each scene's checkpoint must hold: daughters spreading (a split under way), pairs half
#: drawn together (a merge under way)
UNDER_WAY = {"vsp_dam_break": ("split",), "avsp_obstacle": ("split", "merge")}


def _under_way(state, l0: float) -> set[str]:
    """The processes a checkpointed state holds in the middle of their five steps."""
    n = state.n
    fluid = state.kind[:n] == 0
    status, partner = state.status[:n], state.partner[:n]
    found = set()
    if (fluid & (state.diameter[:n] < 0.99 * l0) & (status > 0) & (partner < 0)).any():
        found.add("split")
    if (fluid & (partner >= 0) & (status > 1) & (status < 5)).any():
        found.add("merge")
    return found


def _run_and_kill(cmd, out) -> None:
    """Start ``cmd``, SIGKILL it a little after its first checkpoint appears."""
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    cp = checkpoint_path(out)
    deadline = time.time() + 600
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


@pytest.mark.parametrize("scene", list(KILL_SCENES))
def test_killed_run_resumes_and_matches_an_uninterrupted_run(tmp_path, scene):
    from mpsframe.output.checkpoint import read_checkpoint

    name, settings = KILL_SCENES[scene]
    ref_path = tmp_path / "ref.h5"
    cfg = mpsframe.load_config(CONFIGS / name, settings)
    assert mpsframe.Simulation(cfg, output=ref_path).run().status == "completed"
    reference = mpsframe.open_run(ref_path)
    out = tmp_path / "run.h5"
    # the reference's thread count: parallel sums (the CG's dot products) round differently
    # with another count, and --threads auto would follow the machine's load
    sets = [a for s in settings for a in ("--set", s)] + ["--threads", str(numba.get_num_threads())]
    _run_and_kill([sys.executable, "-m", "mpsframe", "run", str(CONFIGS / name), "-o", str(out),
                   "-q", *sets], out)  # fmt: skip
    # the checkpoint holds the state the uninterrupted run had at that step, field by field,
    # and (VSP, AVSP) the processes it has to carry across the kill
    saved = read_checkpoint(checkpoint_path(out))
    expected = read_checkpoint(checkpoint_path(ref_path))
    assert (saved.step, saved.time) == (expected.step, expected.time)
    for field, values in expected.state._arrays().items():
        np.testing.assert_array_equal(saved.state.view(field), values[: expected.state.n], field)
    assert set(UNDER_WAY.get(scene, ())) <= _under_way(saved.state, cfg.scene.l0)
    resumed = _cli("run", str(CONFIGS / name), "--resume", str(out), "-q", *sets)
    assert resumed.returncode == 0, resumed.stderr
    run = mpsframe.open_run(out)
    assert run.status == "completed"
    assert len(run) == len(reference)
    np.testing.assert_array_equal(run.times, reference.times)
    for index in range(len(reference)):  # every frame bit for bit, before and after the kill
        a, b = run.frame(index), reference.frame(index)
        for key in b.data:
            np.testing.assert_array_equal(a[key], b[key], f"frame {index}: {key}")
    d, e = run.diagnostics, reference.diagnostics
    assert d.keys() == e.keys()
    for key in ("time", "momentum", "n_particles", "n_split", "n_merge", "body_force"):
        if key in e:
            np.testing.assert_array_equal(d[key], e[key], key)
    if scene == "vsp_dam_break":
        assert e["n_split"].max() > 0, "the kill test should cover splitting"
    if scene == "avsp_obstacle":
        assert e["n_merge"].max() > 0, "the kill test should cover merging"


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


# --- a run file and its checkpoint belong together ---------------------------------------------

FRAMES = ["--set", "output.frame_interval=0.01"]
EVERY = ["--set", "output.checkpoint_every=0.05"]


def _run(capsys, *args):
    from conftest import cli

    return cli(capsys, "run", CONFIGS / "dam_break_l20.yaml", "-q", *FRAMES, *args)


def test_overwrite_removes_the_old_checkpoint_and_a_stale_one_is_refused(tmp_path, capsys):
    """Issue 24: 0.1 s with checkpoints, --overwrite to 0.02 s, --resume to 0.14 s was
    'completed' with frames [0, .01, .02, .11, .12, .13, .14]."""
    out, cp = tmp_path / "r.h5", checkpoint_path(tmp_path / "r.h5")
    assert _run(capsys, "-o", out, "--set", "time.end=0.1", *EVERY)[0] == 0
    stale = cp.read_bytes()
    assert _run(capsys, "-o", out, "--overwrite", "--set", "time.end=0.02")[0] == 0
    assert not cp.exists()
    rc, _, err = _run(capsys, "--resume", out, "--set", "time.end=0.14", *EVERY)
    assert rc == 2 and err.count("\n") == 1 and "no checkpoint next to" in err
    cp.write_bytes(stale)  # the old checkpoint comes back (a backup, a copy)
    before = out.read_bytes()
    rc, _, err = _run(capsys, "--resume", out, "--set", "time.end=0.14", *EVERY)
    assert rc == 2 and err.count("\n") == 1
    assert err.startswith(f"error: cannot resume {out} from {cp}: the checkpoint belongs to "
                          "another run")  # fmt: skip
    assert out.read_bytes() == before
    run = mpsframe.open_run(out)
    np.testing.assert_allclose(run.times, [0.0, 0.01, 0.02], atol=1e-12)


def test_a_checkpoint_with_more_frames_than_the_run_file_is_refused(tmp_path, capsys):
    from dataclasses import replace

    from mpsframe.output.checkpoint import read_checkpoint, write_checkpoint

    out, cp_path = tmp_path / "r.h5", checkpoint_path(tmp_path / "r.h5")
    assert _run(capsys, "-o", out, "--set", "time.end=0.05", *EVERY)[0] == 0
    cp = read_checkpoint(cp_path)
    assert cp.run_id == mpsframe.open_run(out).attrs["run_id"]
    write_checkpoint(cp_path, replace(cp, frames_written=cp.frames_written + 3))
    rc, _, err = _run(capsys, "--resume", out, "--set", "time.end=0.1", *EVERY)
    assert rc == 2 and err.count("\n") == 1
    assert f"from {cp_path}: the checkpoint was taken after {cp.frames_written + 3} frames" in err
    assert f"r.h5 holds {cp.frames_written} and" in err


def test_a_resume_says_the_checkpoint_it_starts_from(tmp_path, capsys):
    """Issue 23: a resumed run names the time and step of its checkpoint, which the
    README walkthrough checks to see that a resume really resumed."""
    from mpsframe.output.checkpoint import checkpoint_position, read_checkpoint

    out = tmp_path / "r.h5"
    assert checkpoint_position(out) is None
    assert _run(capsys, "-o", out, "--set", "time.end=0.07", *EVERY)[0] == 0
    cp = read_checkpoint(checkpoint_path(out))
    assert checkpoint_position(out) == (cp.time, cp.step) and 0.05 <= cp.time < 0.07
    rc, stdout, _ = _run(capsys, "--resume", out, "--set", "time.end=0.1", *EVERY)
    assert rc == 0
    assert stdout.splitlines()[0] == (f"resuming {out} from its checkpoint at "
                                      f"t = {cp.time:.4g} s (step {cp.step})")  # fmt: skip
    assert "to t = 0.1 s" in stdout.splitlines()[1]
