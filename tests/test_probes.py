"""Pressure probes: exact on a known field, written where docs/outputs.md says, plotted, and
refused with one line when misplaced."""

from __future__ import annotations

import subprocess
import sys

import h5py
import numpy as np
import pytest
import yaml
from conftest import CONFIGS, png_facts, svg_facts

import mpsframe
from mpsframe.state import Kind

RHO, G = 988.0, 9.8
PROBES = [
    {"name": "P1", "wall": "right", "at": 0.02},
    {"name": "deep", "point": [0.041, 0.021]},  # a particle's centre at l0 = 0.002
    {"name": "dry", "point": [0.04, 0.11]},
]


def _sim(tmp_path, probes=PROBES, end=0.004):
    config = mpsframe.load_config(
        CONFIGS / "hydrostatic.yaml", {"diagnostics.probes": probes, "time.end": end}
    )
    return mpsframe.Simulation(config, output=tmp_path / "probes.h5")


def test_a_fluid_probe_on_a_particle_reads_the_initial_field_exactly(tmp_path):
    """At t = 0 the fluid holds p = rho g (H - y) on a uniform lattice: at a particle's centre,
    far from the walls and the surface, the Shepard sum of a linear field is exact (the lattice
    is symmetric about the point) and the fill is n / n0 = 1."""
    sim = _sim(tmp_path)
    sim.prepare()
    row = sim.diagnostics.probes.row(sim.state, sim.neighbours.h)
    p, u, v, fill = row["probes/deep"]
    assert p == pytest.approx(RHO * G * (0.08 - 0.021), rel=1e-12)
    assert (u, v) == (0.0, 0.0) and fill == pytest.approx(1.0, abs=1e-12)
    p, u, v, fill = row["probes/dry"]  # above the water: dry
    assert p == 0.0 and np.isnan(u) and np.isnan(v) and fill == 0.0


def test_a_wall_probe_interpolates_the_wall_layer_between_its_particles(tmp_path):
    """Between the two first-layer particles of the right wall that bracket it, linearly."""
    sim = _sim(tmp_path)
    sim.prepare()
    sim.step()
    s = sim.state
    n = s.n
    wall = (s.kind[:n] == Kind.WALL) & (np.abs(s.position[:n, 0] - (0.08 + 0.001)) < 1e-9)
    y, p = s.position[:n, 1][wall], s.pressure[:n][wall]
    order = np.argsort(y)
    expected = np.interp(0.02, y[order], p[order])
    value = sim.diagnostics.probes.row(s, sim.neighbours.h)["probes/P1"][0]
    assert value == pytest.approx(expected, rel=1e-12) and value > 0


def test_a_wall_probe_reads_the_fluid_at_the_face_and_the_finest_where_it_is_finer(tmp_path):
    """``read: fluid`` is the Shepard interpolation of the fluid at the point on the face (the
    same sum as a fluid probe placed there); ``read: finest`` reads it only where the fluid it
    weighs is finer than the wall's particles, else the wall layer."""
    probes = [
        {"name": "W", "wall": "right", "at": 0.02},
        {"name": "F", "wall": "right", "at": 0.02, "read": "fluid"},
        {"name": "B", "wall": "right", "at": 0.02, "read": "finest"},
        {"name": "P", "point": [0.08, 0.02]},
    ]
    sim = _sim(tmp_path, probes)
    sim.prepare()
    s = sim.state
    row = sim.diagnostics.probes.row(s, sim.neighbours.h)
    np.testing.assert_array_equal(row["probes/F"], row["probes/P"])
    # the linear field, weighed symmetrically about the probe's height: exact
    assert row["probes/F"][0] == pytest.approx(RHO * G * (0.08 - 0.02), rel=1e-12)
    np.testing.assert_array_equal(row["probes/B"], row["probes/W"])  # same size: the wall
    fluid = s.kind[: s.n] == Kind.FLUID
    s.volume[: s.n][fluid] /= 7.0  # the fluid as daughters (a probe weighs volumes)
    row = sim.diagnostics.probes.row(s, sim.neighbours.h)
    np.testing.assert_array_equal(row["probes/B"], row["probes/F"])


def test_read_belongs_to_wall_probes(capsys):
    from conftest import cli

    config = CONFIGS / "hydrostatic.yaml"
    fluid = "diagnostics.probes=[{name: P, point: [0.04, 0.02], read: fluid}]"
    rc, _, err = cli(capsys, "validate", config, "--set", fluid)
    assert rc == 2 and "diagnostics.probes" in err and "read applies to a wall probe" in err
    wall = "diagnostics.probes=[{name: P, wall: right, at: 0.02, read: fine}]"
    rc, _, err = cli(capsys, "validate", config, "--set", wall)
    assert rc == 2 and "wall, fluid, finest" in err.replace("'", ""), err


def test_probes_are_written_with_their_positions_and_plotted(tmp_path):
    sim = _sim(tmp_path)
    result = sim.run()
    assert result.status == "completed"
    with mpsframe.open_run(result.path) as run:
        d, probes = run.diagnostics, run.probes
        assert set(probes) == {"P1", "deep", "dry"}
        assert d["probes/P1"].shape == (len(d["time"]), 4)  # a row per step and t = 0
        assert probes["P1"]["kind"] == "wall" and probes["P1"]["wall"] == "right"
        assert np.allclose(probes["P1"]["position"], [0.08, 0.02])
        assert np.allclose(probes["deep"]["position"], [0.041, 0.021])
    with h5py.File(result.path, "r", locking=False) as f:
        assert f["diagnostics/probes/deep"].attrs["columns"] == "pressure,u,v,fill"
    figures = (  # (arguments, PNG size at 150 dpi, panels, a text each must show)
        (["plot", str(result.path), "probes"], (1125, 630), 1, "p (Pa)"),
        (["compare", str(result.path), "--curves", "probe:P1,probe:deep"], (1500, 630), 2,
         "probe:deep"),
    )  # fmt: skip
    for args, size, panels, text in figures:
        for name in ("fig.png", "fig.svg"):
            cmd = [sys.executable, "-m", "mpsframe", *args, "-o", str(tmp_path / name)]
            done = subprocess.run(cmd, capture_output=True, text=True)
            assert done.returncode == 0, done.stderr
        got, ink, _ = png_facts(tmp_path / "fig.png")
        assert got == size and ink > 0.03, (got, ink)
        axes, texts = svg_facts(tmp_path / "fig.svg")
        assert axes == panels and text in texts, (axes, texts)


BAD = {
    "duplicate name": (
        [{"name": "a", "point": [0.04, 0.04]}, {"name": "a", "point": [0.02, 0.02]}],
        "config error: diagnostics.probes[1].name: duplicate probe name 'a' (also "
        "diagnostics.probes[0])",
    ),
    "outside the tank": (
        [{"name": "a", "point": [0.1, 0.04]}],
        "config error: diagnostics.probes[0].point: [0.1, 0.04] lies outside the tank "
        "[0.0, 0.08] x [0.0, inf]",
    ),
    "off the wall": (
        [{"name": "a", "wall": "left", "at": 0.2}],
        "config error: diagnostics.probes[0].at: 0.2 lies outside the left wall [0, 0.12]",
    ),
    "no ceiling": (
        [{"name": "a", "wall": "ceiling", "at": 0.04}],
        "config error: diagnostics.probes[0].wall: the tank has no ceiling (closed_top: false)",
    ),
    "an unknown wall": ([{"name": "a", "wall": "roof", "at": 0.04}], "diagnostics.probes[0].wall"),
    "both places": (
        [{"name": "a", "wall": "left", "at": 0.04, "point": [0.04, 0.04]}],
        "give point (a fluid probe) or wall and at (a wall probe), not both",
    ),
    "no place": ([{"name": "a"}], "needs point: [x, y] (a fluid probe) or wall and at"),
    "a bad name": ([{"name": "a/b", "point": [0.04, 0.04]}], "diagnostics.probes[0].name"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_a_misplaced_probe_is_one_line_and_exit_2(case):
    probes, message = BAD[case]
    value = yaml.safe_dump(probes, default_flow_style=True).strip()
    done = subprocess.run(
        [sys.executable, "-m", "mpsframe", "validate", str(CONFIGS / "hydrostatic.yaml"),
         "--set", f"diagnostics.probes={value}"],
        capture_output=True, text=True,
    )  # fmt: skip
    assert done.returncode == 2
    assert len(done.stderr.strip().splitlines()) == 1 and "Traceback" not in done.stderr
    assert message in done.stderr


def test_a_probe_inside_a_body_is_refused():
    """The AVSP obstacle's body is the rectangle [0.24, 0.28] x [0.03, 0.07] at t = 0."""
    done = subprocess.run(
        [sys.executable, "-m", "mpsframe", "validate", str(CONFIGS / "avsp_obstacle.yaml"),
         "--set", "diagnostics.probes=[{name: in_body, point: [0.26, 0.05]}]"],
        capture_output=True, text=True,
    )  # fmt: skip
    assert done.returncode == 2, done.stderr
    assert done.stderr.startswith("config error: diagnostics.probes[0].point: ")
    assert "inside body 0" in done.stderr
