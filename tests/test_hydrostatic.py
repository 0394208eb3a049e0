"""Still water stays still and hydrostatic (l0 = L/20, to 1 s).

The pressure bound (interior RMS <= 1 %) and the surface drift (<= 0.1 l0) are issue 14's goals;
the speed bound is a regression guard (see its test).  The shipped config puts NSD's conceptual
particles at the extrapolated pressure (docs/validation.md, "Still water").
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import CONFIGS, surface_offset

import mpsframe

RHO, G, H, L0 = 988.0, 9.8, 0.08, 0.004


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("hydro") / "hydro.h5"
    probes = [{"name": "wall_mid", "wall": "left", "at": 0.04},
              {"name": "centre", "point": [0.04, 0.04]}]  # fmt: skip
    config = mpsframe.load_config(
        CONFIGS / "hydrostatic.yaml", {"scene.l0": 0.004, "diagnostics.probes": probes}
    )
    assert mpsframe.Simulation(config, output=out).run().status == "completed"
    return mpsframe.open_run(out)


def _interior(frame, h):
    pos = frame["position"]
    fluid = frame.mask("fluid")
    top = pos[fluid, 1].max() + L0 / 2
    keep = fluid & (pos[:, 0] > 2 * h) & (pos[:, 0] < 0.08 - 2 * h) & (pos[:, 1] > 2 * h)
    keep &= pos[:, 1] < top - 2 * h
    return keep, top


def test_interior_pressure_is_hydrostatic_within_1_percent(run):
    """Issue 14's goal; measured 0.42 % at L/20 (3.6 % with conceptual particles at P = 0,
    a bias of the surface)."""
    last = run.frame(-1)
    keep, _ = _interior(last, 2.1 * L0)
    y = last["position"][keep, 1]
    err = (last["pressure"][keep] - RHO * G * (H - y)) / (RHO * G * H)
    assert np.sqrt(np.mean(err**2)) < 0.01


def test_water_stays_still_and_level(run):
    """The surface drifts by at most 0.1 l0 in 1 s (issue 14): the highest particle's median
    offset over the last 0.5 s (``surface_offset``), measured +0.041 l0 (+0.119 before the
    dry-wall correction of the surface, though its final frame alone gave +0.070).  The speed
    bound is a regression guard: issue 14's goal is max |u| / sqrt(gH) <= 2 %, not reached;
    measured 4.1 % at L/20 (9.2 % before the dry-wall correction, which took the corner
    particles' kick out), growing along the walls from t = 0.1 s (docs/validation.md
    section 3); the bound is 6 %."""
    d = run.diagnostics
    assert d["max_velocity"].max() / np.sqrt(G * H) < 0.06
    assert abs(surface_offset(run)) <= 0.1 * L0


@pytest.mark.parametrize("probe", ["wall_mid", "centre"])
def test_probes_read_the_hydrostatic_pressure(run, probe):
    """A wall probe (left wall's first layer, 0.04 m up) and a fluid probe (the tank's centre)
    read rho g (H - y) within issue 2's 5 % of rho g H, averaged over the last 0.5 s."""
    info = run.probes[probe]
    y = info["position"][1]
    late = run.diagnostics["time"] > 0.5
    mean = info["values"][late, 0].mean()
    assert abs(mean - RHO * G * (H - y)) < 0.05 * RHO * G * H
    if info["kind"] == "fluid":  # fully wet, still
        assert np.all(np.abs(info["values"][late, 3] - 1) < 0.05)
