"""The CI-sized validation at l0 = L/40 (docs/validation.md): `pytest -m validation`.

Deselected from the default suite, run by `.ci/run` on its own line: the L/40 dam break to 1 s
(~75 s on 2 cores, ~2.5 min on one thread) and the L/40 hydrostatic tank to 1 s (~10 s).

Every dam-break bound is issue 2's, set from the experiment and the physics before this code
ran: the front against Martin & Moyce within 15 % raw and 4 % with the stated shift of 0.2 in
T, zero wall penetrations, the nearest fluid pair above 0.4 l0; the still tank's are issue
14's: the interior pressure within 1 % of rho g (H - y), the surface within 0.1 l0 after 1 s.
Measured (docs/validation.md sections 3, 4, 7): 13.0 % and 3.5 % (tight: 4.2 % at L/80), 0,
0.416 l0; 0.47 % and +0.065 l0.  The 0.2 shift was chosen after the fact from the prototype's
best-fit shifts (+0.17 to +0.23, the gate's opening; see tests/test_dam_break.py), so the
shifted bound checks the front's shape and the raw one its timing.
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import CONFIGS, surface_offset

import mpsframe
from mpsframe.reference import front_rms

pytestmark = pytest.mark.validation

L, G, RHO = 0.08, 9.8, 988.0
L0 = 0.002  # both configs: L/40
H_TANK = 0.08


def _validation_run(tmp_path_factory, config_name: str, stem: str):
    """Run a shipped config to its end; yields (result, opened run)."""
    out = tmp_path_factory.mktemp("validation") / f"{stem}.h5"
    result = mpsframe.Simulation(mpsframe.load_config(CONFIGS / config_name), output=out).run()
    run = mpsframe.open_run(out)
    yield result, run
    run.close()


@pytest.fixture(scope="module")
def dam_break(tmp_path_factory):
    yield from _validation_run(tmp_path_factory, "dam_break.yaml", "dam_break_l40")


@pytest.fixture(scope="module")
def hydrostatic(tmp_path_factory):
    yield from _validation_run(tmp_path_factory, "hydrostatic.yaml", "hydrostatic_l40")


def test_dam_break_l40_completes_one_second(dam_break):
    result, run = dam_break
    assert result.status == "completed", result.message
    assert run.status == "completed"
    assert run.diagnostics["time"][-1] >= 1.0


def test_dam_break_l40_has_no_wall_penetration_and_no_clustering(dam_break):
    _, run = dam_break
    d = run.diagnostics
    assert d["wall_penetrations"].max() == 0
    # measured minimum 0.416 l0 (docs/validation.md): the swept collision holds pairs near 0.5 l0
    assert d["nearest_fluid_pair"].min() > 0.4 * L0


def test_dam_break_l40_fluid_volume_is_constant_to_round_off(dam_break):
    """Single resolution: every fluid particle keeps its volume l0^2 bit for bit, so the total
    changes only by the summation's round-off (the particles are re-sorted along a Z-order
    curve every 20 steps, which reorders the sum): at most (n - 1) eps V per sum."""
    _, run = dam_break
    for frame in (run.frame(0), run.frame(-1)):
        assert np.all(frame["volume"][frame.mask("fluid")] == L0 * L0)
    volume, n = run.diagnostics["fluid_volume"], int(run.diagnostics["n_fluid"][0])
    assert np.ptp(volume) <= 2 * (n - 1) * np.finfo(float).eps * volume[0]


def test_dam_break_l40_front_against_martin_moyce(dam_break):
    _, run = dam_break
    d = run.diagnostics
    # measured 13.0 % raw and 3.5 % shifted (docs/validation.md): the shifted bound is tight
    raw = front_rms(d["time"], d["front_position"], L, G)
    shifted = front_rms(d["time"], d["front_position"], L, G, shift=0.2)
    assert raw <= 0.15, raw
    assert shifted <= 0.04, shifted


def _interior(frame, l0: float, width: float):
    """Fluid particles more than 2h = 4.2 l0 from the walls and from the free surface."""
    pos, fluid = frame["position"], frame.mask("fluid")
    top = pos[fluid, 1].max() + l0 / 2
    margin = 2 * 2.1 * l0
    x, y = pos[:, 0], pos[:, 1]
    keep = fluid & (x > margin) & (x < width - margin) & (y > margin) & (y < top - margin)
    return keep


def test_hydrostatic_l40_pressure_within_1_percent_and_surface_level(hydrostatic):
    result, run = hydrostatic
    assert result.status == "completed", result.message
    last = run.frame(-1)
    keep = _interior(last, L0, 0.08)
    assert keep.sum() > 100
    # issue 14's 1 %: measured 0.57 % with the config's extrapolated conceptual pressure
    # (1.68 % with P = 0 conceptual particles: P = 0 sits ~0.65 l0 above the surface)
    y = last["position"][keep, 1]
    err = (last["pressure"][keep] - RHO * G * (H_TANK - y)) / (RHO * G * H_TANK)
    assert np.sqrt(np.mean(err**2)) <= 0.01
    # issue 14: the surface within 0.1 l0 of the initial one after 1 s: the highest
    # particle's median offset over the last 0.5 s, measured +0.025 l0 (+0.039 before the
    # dry-wall correction of the surface)
    assert abs(surface_offset(run)) <= 0.1 * L0


@pytest.fixture(scope="module")
def lobovsky(tmp_path_factory):
    yield from _validation_run(tmp_path_factory, "lobovsky_dam_break.yaml", "lobovsky_h40")


def test_lobovsky_wall_pressure_arrives_and_settles_as_measured(lobovsky):
    """configs/lobovsky_dam_break.yaml (H/40) against the experiment's medians, no time shift
    (docs/validation.md, "Wall pressure against experiment").  The plateau (tau 4-6) within
    issue 14's 0.1 rho g H at sensors 1-3 (measured -0.06, +0.01, +0.01); the arrival within
    0.05 in tau (9 ms; measured +0.006, +0.003, -0.02) and the front against the ETSIN front
    within 3 % (measured 2.3 %) are regression guards: last output plus a margin."""
    from mpsframe.reference import lobovsky_front_rms, pressure_against_experiment

    result, run = lobovsky
    assert result.status == "completed", result.message
    d = run.diagnostics
    time, rho, g = d["time"], 997.0, 9.81
    for sensor in (1, 2, 3):
        c = pressure_against_experiment(time, run.probes[f"S{sensor}"]["values"][:, 0], rho, g,
                                        sensor)  # fmt: skip
        assert abs(c["plateau_sim"] - c["plateau_exp"]) <= 0.1, sensor
        assert abs(c["arrival_sim"] - c["arrival_exp"]) <= 0.05, sensor
    assert lobovsky_front_rms(time, d["front_position"], g) <= 0.03
    assert d["wall_penetrations"].max() == 0
