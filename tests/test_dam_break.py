"""The dam break at l0 = L/20 to 1 s: stability, conservation, and the front against experiment.

Where the bounds come from:

- zero wall penetrations and the nearest fluid pair above 0.4 l0: issue 2 (the dam break's
  stability criteria);
- volume exact and the momentum budget to 1e-12 of max abs(p): round-off (docs/validation.md
  section 2 measured 2.2e-15 at L/20);
- the front and residual height against Martin & Moyce: **regression guards**.  Issue 2 sets the
  experimental bounds at L/40 (raw <= 15 %, shifted <= 4 %, checked by tests/test_validation.py)
  and asks this CI test at L/20 to assert the values measured there plus a margin: raw front RMS
  9.4 % (bound 11 %), 3.3 % shifted (bound 4.5 %), residual height 8.5 % for tau <= 4.2
  (bound 10 %).

The shift is 0.2 in T = t sqrt(2g/L), the simulation delayed against the experiment.  It was
not measured from the experiment: it was chosen after the fact, from the prototype's best-fit
shifts of +0.17 to +0.23 in the method notes, which put the lag down to the gate's opening
(Martin & Moyce give no opening time).  So the shifted error checks the front's shape, the raw
error its timing; the best shift of this code is 0.175 at L/20 and 0.235 at L/40.
"""

from __future__ import annotations

import h5py
import numpy as np
import pytest
from conftest import CONFIGS

import mpsframe
from mpsframe.reference import front_rms, residual_height_rms

L, G = 0.08, 9.8


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("dam") / "dam_l20.h5"
    config = mpsframe.load_config(CONFIGS / "dam_break_l20.yaml", ["output.frame_interval=0.1"])
    result = mpsframe.Simulation(config, output=out).run()
    assert result.status == "completed", result.message
    return mpsframe.open_run(out)


def test_reaches_one_second_without_wall_penetration(run):
    d = run.diagnostics
    assert d["time"][-1] >= 1.0
    assert d["wall_penetrations"].max() == 0
    assert d["nearest_fluid_pair"].min() > 0.4 * 0.004


def test_fluid_volume_is_exact_and_momentum_budget_closes_to_round_off(run):
    """Every particle keeps its volume, so the total changes only by the round-off of summing
    800 of them in the memory order of the step (the particles are re-sorted along a Z-order
    curve every 20 steps): at most n eps = 800 x 1.1e-16 ~ 1e-13 relative (measured 7.6e-15)."""
    d = run.diagnostics
    assert np.ptp(d["fluid_volume"]) <= 1e-13 * d["fluid_volume"][0]
    mass = 988.0 * d["fluid_volume"]
    gravity = (d["dt"] * mass)[:, None] * np.array([0.0, -G])
    predicted = d["momentum"][:-1] + (gravity + d["wall_impulse"] + d["surface_impulse"])[1:]
    assert np.abs(predicted - d["momentum"][1:]).max() < 1e-12 * np.abs(d["momentum"]).max()


def test_front_and_residual_height_against_martin_moyce(run):
    """Regression guards: measured 9.4 % raw, 3.3 % shifted by 0.2, 8.5 % residual height
    (docs/validation.md section 4); the experimental bounds are the L/40 ones."""
    d = run.diagnostics
    assert front_rms(d["time"], d["front_position"], L, G) < 0.11
    assert front_rms(d["time"], d["front_position"], L, G, shift=0.2) < 0.045
    assert residual_height_rms(d["time"], d["column_height"], L, G) < 0.10


def test_every_ppe_solve_reached_the_tolerance(run):
    """The solver's own tolerance (``method.pressure.tol``, 1e-6 in the dam-break configs)."""
    tol = run.config["method"]["pressure"]["tol"]
    assert tol == 1e-6
    assert run.diagnostics["ppe_residual"].max() <= tol


def test_hdf5_layout_is_the_documented_contract(run):
    with h5py.File(run.path, locking=False) as f:
        for key in (
            "format_version",
            "mpsframe_version",
            "config",
            "seed",
            "status",
            "status_message",
        ):
            assert key in f.attrs
        assert f.attrs["status"] == "completed"
        diag = f["diagnostics"]
        names = (
            "time",
            "step",
            "dt",
            "n_particles",
            "n_fluid",
            "wall_time",
            "fluid_volume",
            "momentum",
            "kinetic_energy",
            "ppe_iterations",
            "ppe_residual",
            "wall_penetrations",
            "front_position",
            "column_height",
        )
        lengths = {diag[n].shape[0] for n in names}
        assert len(lengths) == 1 and diag["momentum"].shape[1] == 2
        frames = sorted(f["frames"])
        assert len(frames) == 11
        first = f["frames"][frames[0]]
        assert set(first) == {
            "position", "velocity", "pressure", "number_density", "volume", "diameter", "kind",
            "id", "status", "region",
        }
        assert first["kind"].dtype == np.int8 and "kinds" in first["kind"].attrs
        assert first.attrs["time"] == 0.0 and first.attrs["step"] == 0
