"""The PPE's artificial compressibility (``method.ppe.sound_speed``): the term
-rho alpha/dt^2 (P - P^n) adds exactly V_i rho alpha/dt^2 to the diagonal, leaves a pressure
that already solves eq. 13 unchanged (no compression bias at rest), and relaxes a new
pressure towards eq. 13's instead of jumping to it."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import CONFIGS, cloud_state, make_component, pair_list
from scipy.sparse.linalg import spsolve
from test_operators import apply_density

import mpsframe
from mpsframe.config import ConfigError
from mpsframe.interfaces import SurfaceFlags
from mpsframe.method import build_method
from mpsframe.normalisation import operator_constants
from mpsframe.ppe import assemble_ppe

RHO, DT = 1000.0, 1e-3


@pytest.fixture(scope="module")
def cloud():
    """A jittered lattice with random velocities, and a surface term a_i > 0 so that eq. 13
    has one solution."""
    kernel = make_component("kernel", "cubic_spline")
    smooth = make_component("smoothing", "per_particle")
    grad = make_component("gradient", "momentum_conserving")
    lap = make_component("laplacian", "koshizuka")
    c = operator_constants(kernel, grad, lap, 1.0, "lattice", per_particle=True)
    rng = np.random.default_rng(7)
    g = np.arange(20.0)
    pts = np.stack(np.meshgrid(g, g), -1).reshape(-1, 2) + rng.normal(0, 0.05, (400, 2))
    state = cloud_state(pts, 1.0)
    state.velocity[: state.n] = rng.normal(0, 0.1, (state.n, 2))
    nb = pair_list(state, kernel, smooth)
    flags = SurfaceFlags.empty(state.n)
    flags.diagonal[:] = rng.uniform(0.1, 1.0, state.n)
    flags.source_density[:] = apply_density(state, nb, kernel)
    return state, nb, lap, grad, c, flags


def _assemble(cloud, alpha):
    state, nb, lap, grad, c, flags = cloud
    n = state.n
    return assemble_ppe(
        state, nb, lap, grad, c, flags, np.full(n, c.n0), 0.01, RHO, DT, np.zeros(n), alpha
    )


def test_the_term_adds_v_rho_alpha_over_dt2_to_the_diagonal_only(cloud):
    state = cloud[0]
    state.pressure[: state.n] = 0.0
    alpha = 1.0 / (RHO * 10.0**2)
    plain, compressible = _assemble(cloud, 0.0), _assemble(cloud, alpha)
    diff = (compressible.to_scipy() - plain.to_scipy()).tocoo()
    assert (diff.row == diff.col).all()
    expected = state.volume[plain.particle_of] * RHO * alpha / DT**2
    np.testing.assert_allclose(diff.diagonal(), expected, rtol=1e-12)
    np.testing.assert_array_equal(compressible.rhs, plain.rhs)  # P^n = 0: no memory term


def test_a_pressure_that_solves_eq_13_is_left_unchanged(cloud):
    """At rest (P^n already eq. 13's solution) the compressible PPE gives P^n back: no bias."""
    state = cloud[0]
    state.pressure[: state.n] = 0.0
    plain = _assemble(cloud, 0.0)
    exact = spsolve(plain.to_scipy().tocsc(), plain.rhs)
    state.pressure[plain.particle_of] = exact
    for c in (1.0, 10.0, 100.0):
        system = _assemble(cloud, 1.0 / (RHO * c**2))
        x = spsolve(system.to_scipy().tocsc(), system.rhs)
        np.testing.assert_allclose(x, exact, rtol=0, atol=1e-9 * np.abs(exact).max())


def test_from_rest_the_pressure_relaxes_towards_eq_13s(cloud):
    """From P^n = 0 the compressible pressure lies between 0 and eq. 13's: the slower the
    sound, the smaller; a fast sound gives eq. 13 back."""
    state = cloud[0]
    state.pressure[: state.n] = 0.0
    plain = _assemble(cloud, 0.0)
    exact = spsolve(plain.to_scipy().tocsc(), plain.rhs)
    norms = []
    for c in (1e7, 10.0, 1.0):
        system = _assemble(cloud, 1.0 / (RHO * c**2))
        norms.append(np.linalg.norm(spsolve(system.to_scipy().tocsc(), system.rhs)))
    assert norms[0] == pytest.approx(np.linalg.norm(exact), rel=1e-6)
    assert np.linalg.norm(exact) > norms[1] > norms[2] > 0


def test_sound_speed_sets_alpha_and_a_bad_one_is_a_config_error():
    config = mpsframe.load_config(CONFIGS / "dam_break_l20.yaml", ["method.ppe.sound_speed=20"])
    alpha = 1.0 / (config.fluid.rho * 400.0)
    assert build_method(config).compressibility == pytest.approx(alpha, rel=1e-15)
    assert build_method(mpsframe.load_config(CONFIGS / "dam_break_l20.yaml")).compressibility == 0
    with pytest.raises(ConfigError, match=r"method\.ppe\.sound_speed"):
        mpsframe.load_config(CONFIGS / "dam_break_l20.yaml", ["method.ppe.sound_speed=-1"])
