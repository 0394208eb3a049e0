"""Bad input gives one line naming the YAML path, exit code 2, no traceback."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from conftest import CONFIGS, cli

from mpsframe.cli import main
from mpsframe.config import ConfigError, load_config


def _write(tmp_path: Path, text: str, name: str = "c.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def _base(tmp_path: Path) -> Path:
    return _write(tmp_path, f"extends: {CONFIGS / 'dam_break.yaml'}\n", "base.yaml")


def _error(path: Path, overrides=()) -> str:
    with pytest.raises(ConfigError) as info:
        load_config(path, list(overrides))
    return f"config error: {info.value}"


def test_unknown_component_names_the_path_allowed_values_and_a_suggestion(tmp_path):
    msg = _error(_base(tmp_path), ["method.pressure.type=cgg"])
    assert msg == (
        "config error: method.pressure.type: 'cgg' is not one of amg, bicgstab, cg, direct "
        "(did you mean 'cg'?)"
    )


def test_unknown_key_lists_allowed_keys(tmp_path):
    msg = _error(_base(tmp_path), ["method.pressure.tolerance=1e-6"])
    assert msg.startswith("config error: method.pressure.tolerance: unknown key (allowed: ")
    assert "tol" in msg and "maxiter" in msg


def test_unknown_top_level_section(tmp_path):
    msg = _error(_base(tmp_path), ["solver.x=1"])
    assert msg.startswith("config error: solver: unknown key (allowed: ")


def test_wrong_type_and_out_of_range(tmp_path):
    assert "time.cfl" in _error(_base(tmp_path), ["time.cfl=fast"])
    msg = _error(_base(tmp_path), ["time.cfl=-1"])
    assert msg.startswith("config error: time.cfl: input should be greater than 0")


def test_literal_choice_suggests(tmp_path):
    msg = _error(_base(tmp_path), ["method.ppe.negative_pressure=clmp"])
    assert msg == (
        "config error: method.ppe.negative_pressure: 'clmp' is not one of clamp, keep "
        "(did you mean 'clamp'?)"
    )


def test_missing_required_section(tmp_path):
    p = _write(
        tmp_path,
        "scene: {l0: 0.01, fluid: [{x: [0, 0.1], y: [0, 0.1]}], domain: [[0, 1], [0, 1]]}\n",
    )
    assert _error(p) == "config error: time: required key is missing"


def test_fluid_block_outside_the_tank(tmp_path):
    msg = _error(_base(tmp_path), ["scene.fluid=[{x: [0.0, 0.5], y: [0.0, 0.1]}]"])
    assert msg.startswith(
        "config error: scene.fluid[0]: block [0.0, 0.5] x [0.0, 0.1] lies outside"
    )


def test_yaml_syntax_error_names_the_line(tmp_path):
    p = _write(tmp_path, "scene:\n  l0: 0.01\n  tank: {width: 1\n")
    assert "YAML syntax error" in _error(p) and "line" in _error(p)


def test_empty_and_non_mapping_files(tmp_path):
    assert "is empty" in _error(_write(tmp_path, ""))
    assert "must hold a mapping" in _error(_write(tmp_path, "- 1\n- 2\n"))


def test_missing_file_and_missing_or_cyclic_extends(tmp_path):
    assert "file not found" in _error(tmp_path / "nope.yaml")
    assert "extends: file not found" in _error(_write(tmp_path, "extends: other.yaml\n"))
    _write(tmp_path, "extends: b.yaml\n", "a.yaml")
    _write(tmp_path, "extends: a.yaml\n", "b.yaml")
    assert "cyclic extends" in _error(tmp_path / "a.yaml")


def test_extends_and_set_compose(tmp_path):
    child = _write(
        tmp_path, f"extends: {CONFIGS / 'dam_break.yaml'}\nmethod:\n  pressure: {{tol: 1.0e-6}}\n"
    )
    cfg = load_config(child, ["time.end=0.2", "method.surface.type=classic"])
    assert cfg.method.pressure.type == "cg" and cfg.method.pressure.tol == 1e-6
    assert cfg.time.end == 0.2 and cfg.method.surface.type == "classic"
    assert cfg.scene.l0 == 0.002  # inherited


def test_cli_exit_code_2_and_one_line_without_traceback(tmp_path):
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "mpsframe",
            "validate",
            str(CONFIGS / "dam_break.yaml"),
            "--set",
            "method.kernel.type=cubic",
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert lines == [
        "config error: method.kernel.type: 'cubic' is not one of classic, cubic_spline "
        "(did you mean 'cubic_spline'?)"
    ]


def test_existing_output_is_refused_and_left_untouched(tmp_path, capsys):
    out = tmp_path / "run.h5"
    out.write_bytes(b"precious")
    code = main(["run", str(CONFIGS / "dam_break.yaml"), "-o", str(out), "-q"])
    assert code == 2
    assert out.read_bytes() == b"precious"
    assert "output file exists" in capsys.readouterr().err


@pytest.mark.parametrize(
    "config, overrides, path, limit",
    [
        ("dam_break.yaml", ["time.cfl=0.5", "method.collision.swept=false"],
         "method.collision.swept", "0.3"),
        ("dam_break.yaml", ["time.cfl=0.7", "method.collision.passes=1"],
         "method.collision.passes", "0.3"),
        ("ablations/no_collision.yaml", [], "method.collision.type", "pairwise"),
        ("ablations/classic_kernel.yaml", [], "method.kernel.type", "0.2"),
        ("hydrostatic.yaml", ["method.ppe.sound_speed=5"], "method.ppe.sound_speed", "8.85"),
    ],
)  # fmt: skip
def test_settings_outside_the_measured_stable_range_are_warned_in_one_line(
    capsys, config, overrides, path, limit
):
    """Accepted (exit 0) but warned before the run: one line on stderr naming the YAML path and
    the measured limit (issue 11's bad-input rule); the shipped configs get no warning."""
    args = [a for o in overrides for a in ("--set", o)]
    rc, out, err = cli(capsys, "validate", CONFIGS / config, *args)
    assert rc == 0
    (line,) = err.strip().splitlines()
    assert line.startswith("mpsframe: warning: ") and path in line and limit in line
    for name in ("dam_break.yaml", "dam_break_l80.yaml", "vsp_dam_break.yaml",
                 "avsp_obstacle.yaml", "hydrostatic.yaml"):  # fmt: skip
        rc, out, err = cli(capsys, "validate", CONFIGS / name)
        assert rc == 0 and err == "", name


@pytest.mark.parametrize(
    "name", sorted(str(p.relative_to(CONFIGS)) for p in CONFIGS.rglob("*.yaml")
                   if "sweeps" not in p.parts),
)  # fmt: skip
def test_every_shipped_config_validates_and_builds_its_method(capsys, name):
    """``mpsframe validate`` on each shipped config (the cross-component checks included): the
    classic-kernel ablation failed this since per-particle smoothing became the default."""
    rc, out, err = cli(capsys, "validate", CONFIGS / name)
    assert rc == 0, err


def test_an_override_mapping_naming_another_type_replaces_the_component():
    """``--set 'method.collision={type: none}'`` starts the new component from its own defaults
    (as ``method.collision.type=none`` does), where merging kept the old type's params and
    failed on them; a mapping without a new type still merges into the old params."""
    config = load_config(CONFIGS / "dam_break.yaml", ["method.collision={type: none}"])
    assert config.method.collision.type == "none"
    config = load_config(CONFIGS / "dam_break.yaml", {"method.collision": {"passes": 1}})
    assert config.method.collision.type == "pairwise" and config.method.collision.passes == 1
    assert config.method.collision.swept is True  # kept from dam_break.yaml
