"""``MPSFRAME_SET``: ``--set`` overrides from the environment for every command that reads a
config, applied before the command line's own; a bad item is one line naming the variable and
the path, exit 2 (mpsframe/cli_env.py, issue 23)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
import yaml
from conftest import CONFIGS, cli

from mpsframe.cli_env import ENV, culprit

DAM = CONFIGS / "dam_break.yaml"


def _resolved(capsys, *argv) -> dict:
    rc, out, err = cli(capsys, "show-config", DAM, *argv)
    assert rc == 0, err
    return yaml.safe_load(out)


def test_the_variable_applies_before_the_command_line(capsys, monkeypatch):
    monkeypatch.setenv(ENV, "time.end=0.25 'output.frame_interval=0.05' time.cfl=0.4")
    config = _resolved(capsys)
    assert config["time"]["end"] == 0.25 and config["output"]["frame_interval"] == 0.05
    assert config["time"]["cfl"] == 0.4
    config = _resolved(capsys, "--set", "time.end=2.0")  # the command line wins
    assert config["time"]["end"] == 2.0 and config["output"]["frame_interval"] == 0.05
    monkeypatch.setenv(ENV, "  ")
    assert _resolved(capsys)["time"]["end"] == 1.0  # blank: nothing


@pytest.mark.parametrize(
    "value, message",
    [
        ("foo", "config error: MPSFRAME_SET: expected path=value, got 'foo'"),
        ("'time.end=1", "config error: MPSFRAME_SET: cannot split"),
        ("time.end=abc", "config error: time.end: input should be a valid number"),
        ("time.nope=1", "config error: time.nope: unknown key (allowed: cfl, dt_growth,"),
        ("scene.fluid.0.x=3", "config error: scene.fluid[0].x: input should be a valid tuple"),
        ("=1", "config error: MPSFRAME_SET: bad path ''"),
    ],
)
@pytest.mark.parametrize("command", ["run", "validate", "show-config", "compile"])
def test_a_bad_item_is_one_line_naming_the_variable_and_the_path(
    capsys, monkeypatch, tmp_path, command, value, message
):
    monkeypatch.setenv(ENV, value)
    extra = ["-o", tmp_path / "x.h5"] if command == "run" else []
    rc, out, err = cli(capsys, command, DAM, *extra)
    assert rc == 2 and out == ""
    (line,) = err.strip().splitlines()
    assert line.startswith(message), line
    assert ENV in line
    if not message.startswith(f"config error: {ENV}"):
        assert line.endswith(f"(from {ENV}: {value})")
    assert not (tmp_path / "x.h5").exists()


def test_a_sweep_takes_it_for_every_point(capsys, monkeypatch, tmp_path):
    monkeypatch.setenv(ENV, "time.end=abc")
    sweep = CONFIGS / "sweeps" / "surface_gradient.yaml"
    rc, out, err = cli(capsys, "sweep", sweep, "-o", tmp_path / "s", "-q")
    assert rc == 2 and not (tmp_path / "s" / "results.csv").exists()
    (line,) = err.strip().splitlines()
    assert line.startswith("config error: time.end: input should be a valid number")
    assert line.endswith(f"(from {ENV}: time.end=abc)")
    monkeypatch.setenv(ENV, "method.surface.type=nsd")  # a swept path cannot be overridden
    rc, out, err = cli(capsys, "sweep", sweep, "-o", tmp_path / "s", "-q")
    assert rc == 2 and "is swept by the axis" in err and f"from {ENV}" in err


def test_an_error_the_command_line_made_says_the_variable_was_applied(capsys, monkeypatch):
    monkeypatch.setenv(ENV, "time.end=abc")
    rc, out, err = cli(capsys, "validate", DAM, "--set", "time.end=xyz")
    assert rc == 2 and "(got 'xyz')" in err and f"{ENV}='time.end=abc'" in err
    assert f"from {ENV}" not in err


def test_the_item_blamed_is_the_last_one_setting_the_path():
    env = ["scene.l0=1", "scene.fluid.0.x=[0, 1]", "scene.l0=2"]
    assert culprit("scene.l0", env, []) == "scene.l0=2"
    assert culprit("scene.fluid[0].x", env, []) == "scene.fluid.0.x=[0, 1]"
    assert culprit("scene", ["scene.l0=3"], []) == "scene.l0=3"  # a key inside the section
    assert culprit("scene.l0", ["scene={l0: 3}"], []) == "scene={l0: 3}"  # the section
    assert culprit("scene.l0", env, ["scene.l0=5"]) is None  # the command line replaced it
    assert culprit("time.end", env, []) is None and culprit("", env, []) is None


def test_the_installed_command_reads_it():
    done = subprocess.run(
        [sys.executable, "-m", "mpsframe", "show-config", str(DAM)],
        capture_output=True, text=True, env={**os.environ, ENV: "time.end=0.125"}, check=False,
    )  # fmt: skip
    assert done.returncode == 0 and yaml.safe_load(done.stdout)["time"]["end"] == 0.125
