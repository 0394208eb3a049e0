"""Free-surface treatments on a still block: who gets surface terms, and what a treatment
of a third party can change (the PPE's rows and the pressure gradient, not only flags)."""

from __future__ import annotations

import types

import numpy as np
from conftest import CONFIGS
from mpsframe_plugins.surfaces import ClassicDetection

import mpsframe
from mpsframe.config.load import resolve_config_dict
from mpsframe.config.schema import validate_config
from mpsframe.interfaces import SurfaceFlags, SurfaceInputs
from mpsframe.operators import laplacian_of_scalar, pressure_gradient
from mpsframe.registry import build_registry
from mpsframe.state import Kind


def _initial(surface: list[str], l0: float = 0.004):
    config = mpsframe.load_config(CONFIGS / "hydrostatic.yaml", [f"scene.l0={l0}", *surface])
    sim = mpsframe.Simulation(config, output="unused.h5")
    sim.prepare()  # neighbour list and number density of the initial state
    s = sim.state
    flags = SurfaceFlags.empty(s.n)
    n, nd = s.n, s.number_density[: s.n]
    nb = sim.neighbours
    inputs = SurfaceInputs(nd, nd, sim._reference_density()[:n], s.kind[:n], nb.h[:n],
                           sim.method.constants, s.position[:n], s.volume[:n],
                           s.diameter[:n], nb)  # fmt: skip
    sim.method.surface.classify(inputs, flags)
    return sim, s, flags


ZERO = ["method.surface.conceptual_pressure=zero"]
EXTRAPOLATED = ["method.surface.conceptual_pressure=extrapolated"]


def test_nsd_adds_conceptual_particles_only_near_the_free_surface():
    sim, s, flags = _initial(ZERO)
    fluid = s.kind[: s.n] == Kind.FLUID
    y = s.position[: s.n, 1]
    top = y[fluid].max()
    deep = fluid & (y < top - 4.2 * 0.004)
    assert (flags.deficit[deep] == 0).all() and (flags.diagonal[deep] == 0).all()
    top_row = fluid & (y == top)
    assert (flags.deficit[top_row] > 0).all() and (flags.diagonal[top_row] > 0).all()
    # the row's Laplacian weight is the deficit times the Laplacian's constant (P_free = 0)
    assert np.allclose(flags.diagonal[top_row], sim.method.constants.c_lap * flags.deficit[top_row])
    assert not flags.dirichlet.any()
    # dry wall particles above the water get a deficit too (they are unknowns)
    dry_wall = (s.kind[: s.n] == Kind.WALL) & (y > top + 4.2 * 0.004)
    assert (flags.deficit[dry_wall] > 0).all()


def _hydrostatic_gradient(surface: list[str], l0: float = 0.004, depth: float = 0.08):
    """The still tank's initial lattice with P = rho g (H - y) on every particle (0 above the
    water): (sim, state, flags, grad P) with grad P the step's (eq. 9 + the treatment's term)."""
    sim, s, flags = _initial(surface, l0)
    n, m, nb = s.n, sim.method, sim.neighbours
    rho, g = sim.settings.rho, sim.settings.g
    s.pressure[:n] = np.maximum(rho * g * (depth - s.position[:n, 1]), 0.0)
    pv, c, w = nb.values, m.constants, sim.work
    w.ensure(s.capacity)
    pressure_gradient(
        s.position, s.pressure, s.volume, s.kind, nb.fluid_rows, nb.indptr, nb.indices, pv.r,
        pv.w, pv.h, m.gradient.value, m.gradient.geometry, m.gradient.needs_minimum, c.c_grad,
        c.h_ref, c.p_grad, w.grad, w.grad_solid,
    )  # fmt: skip
    m.surface.add_gradient(s, nb, m.gradient, c, flags, w.grad, w.grad_surface)
    return sim, s, flags, w.grad[:n]


def _top_rows_on_hydrostatic_lattice(surface: list[str], rows: int = 3):
    """The still tank's initial lattice with P = rho g (H - y): per row below the surface
    (away from the side walls), mean grad_y P / (rho g) (eq. 9 + the treatment's term) and
    the Laplacian with the treatment's term, lap P l0 / (rho g); exact: -1 and 0."""
    l0 = 0.004
    sim, s, flags, grad = _hydrostatic_gradient(surface, l0)
    n, m, nb = s.n, sim.method, sim.neighbours
    rho, g = sim.settings.rho, sim.settings.g
    x, y = s.position[:n, 0], s.position[:n, 1]
    pv, c = nb.values, m.constants
    lap = np.zeros(n)
    laplacian_of_scalar(
        s.pressure, s.volume, s.kind, nb.rows, nb.indptr, nb.indices, pv.r, pv.w, pv.h,
        m.laplacian.pair_weight, c.c_lap, c.h_ref, c.p_lap, lap,
    )  # fmt: skip
    lap -= flags.diagonal[:n] * s.pressure[:n]  # a_i (P_free - P_i), P_free = 0
    fluid = s.kind[:n] == Kind.FLUID
    top = y[fluid].max()
    middle = fluid & (x > 4.2 * l0) & (x < 0.08 - 4.2 * l0)
    out = []
    for k in range(rows):
        row = middle & np.isclose(y, top - k * l0)
        out.append((grad[row, 1].mean() / (rho * g), lap[row].mean() * l0 / (rho * g)))
    return out


def test_extrapolated_conceptual_pressure_makes_the_still_lattice_an_equilibrium():
    """With the conceptual particles at the pressure extrapolated to 0 on the surface (half a
    spacing above the top row), P = rho g (H - y) on the still lattice has grad P = -rho g
    and lap P = 0 in every row the conceptual particles reach (exact on a lattice)."""
    for grad_y, lap in _top_rows_on_hydrostatic_lattice(EXTRAPOLATED):
        assert abs(grad_y + 1.0) < 1e-9
        assert abs(lap) < 1e-9


def test_extrapolation_beside_a_wall_takes_the_dry_wall_above_the_water_as_air():
    """The side walls rise above the water, and their dry particles fill part of the air in
    the support of the fluid next to them.  Counted as air (the surface's depth and normal,
    and the air's pressure in their place in the gradient), the still lattice's hydrostatic
    field is exact in the corner too: grad P = -rho g to 1e-9 in the top three rows of the
    five columns beside the wall (without the correction the top row had -0.744, -0.887 and
    -0.985 rho g in the first three columns, its depth 0.98 l0 instead of 0.5)."""
    l0 = 0.004
    sim, s, flags, grad = _hydrostatic_gradient(EXTRAPOLATED, l0)
    n = s.n
    x, y = s.position[:n, 0], s.position[:n, 1]
    fluid = s.kind[:n] == Kind.FLUID
    top, left = y[fluid].max(), x[fluid].min()
    grad = grad / (sim.settings.rho * sim.settings.g)
    theta = sim.method.surface.depth[:n]
    for row in range(3):
        for column in range(5):
            i = np.flatnonzero(fluid & np.isclose(y, top - row * l0)
                               & np.isclose(x, left + column * l0))[0]  # fmt: skip
            assert abs(grad[i, 1] + 1.0) < 1e-9 and abs(grad[i, 0]) < 1e-9, (row, column)
            assert abs(theta[i] - (row + 0.5) * l0) < 1e-9 * l0, (row, column)


def test_conceptual_particles_at_zero_pressure_bias_the_still_water():
    """Where the still tank's bias comes from (docs/validation.md, "Still water"): with the
    conceptual particles at P = 0 the hydrostatic field is not an equilibrium of the top
    rows: the top row feels only 0.68 rho g of pressure support (measured 0.681), so it sinks
    until its pressure rises, which puts P = 0 about 0.65 l0 above the surface; the
    Laplacian of the linear field is 0.40 rho g / l0 there, not 0."""
    (grad_0, lap_0), (grad_1, _), (grad_2, _) = _top_rows_on_hydrostatic_lattice(ZERO)
    assert -0.70 < grad_0 < -0.66 and 0.38 < lap_0 < 0.42
    assert grad_0 > grad_1 > grad_2 > -1.0  # the deficit fades with depth


def test_the_depth_table_inverts_the_lattice_deficit():
    """The extrapolated treatment's depth theta from the deficit: exactly (m + 1/2) l0 for
    the rows of the still lattice (the surface half a spacing above the top row)."""
    sim, s, flags = _initial(EXTRAPOLATED)
    n, l0 = s.n, 0.004
    fluid = s.kind[:n] == Kind.FLUID
    x, y = s.position[:n, 0], s.position[:n, 1]
    top = y[fluid].max()
    middle = fluid & (x > 4.2 * l0) & (x < 0.08 - 4.2 * l0)
    theta = sim.method.surface.depth[:n]
    for k in range(3):
        row = middle & np.isclose(y, top - k * l0)
        assert np.allclose(theta[row], (k + 0.5) * l0, rtol=1e-9)
        # the row's weight: C_lap |m_i| / theta_i, above the zero-pressure C_lap deficit
        assert (flags.diagonal[:n][row] > sim.method.constants.c_lap * flags.deficit[:n][row]).all()


def test_classic_detection_marks_one_layer_with_beta_0p8():
    _, s, flags = _initial(["method.surface.type=classic"])
    fluid = s.kind[: s.n] == Kind.FLUID
    y = s.position[: s.n, 1]
    top = y[fluid].max()
    marked_rows = np.unique(np.round(y[fluid & flags.dirichlet[: s.n]], 6))
    inner = fluid & (s.position[: s.n, 0] > 0.02) & (s.position[: s.n, 0] < 0.06)
    assert np.unique(np.round(y[inner & flags.dirichlet[: s.n]], 6)).tolist() == [round(top, 6)]
    assert marked_rows.size >= 1


#: the uniform pressure gradient (Pa/m) the test treatment below adds to every fluid particle
PUSH = np.array([300.0, -200.0])


class PushedDetection(ClassicDetection):
    """Classic detection plus a uniform gradient term: a third-party treatment that adds to
    the pressure gradient through ``add_gradient``."""

    name = "pushed"
    summary = "classic detection and a uniform extra gradient (test treatment)"

    def add_gradient(self, state, neighbours, gradient, constants, flags, grad, grad_surface):
        fluid = neighbours.fluid_rows
        grad_surface[: state.n] = 0.0
        grad_surface[fluid] = PUSH
        grad[fluid] += PUSH


def _one_step(tmp_path, surface: str, registry):
    overrides = ["scene.l0=0.008", "time.end=0.01", f"method.surface.type={surface}"]
    config = validate_config(resolve_config_dict(CONFIGS / "hydrostatic.yaml", overrides),
                             registry)  # fmt: skip
    sim = mpsframe.Simulation(config, output=tmp_path / f"{surface}.h5", registry=registry)
    sim.prepare()
    sim.step()
    return sim


def test_a_treatments_gradient_term_reaches_the_velocity_update(tmp_path):
    """u^{n+1} = u* - dt/rho grad P: the treatment's term changes every fluid velocity by
    exactly -dt/rho PUSH (to round-off) and is what the step records as the surface's part."""
    plugin = types.ModuleType("pushed_surface_plugin")
    plugin.mpsframe_register_components = mpsframe.hookimpl(lambda: [PushedDetection])
    registry = build_registry([plugin])
    plain = _one_step(tmp_path, "classic", registry)
    pushed = _one_step(tmp_path, "pushed", registry)
    assert plain.dt == pushed.dt
    fluid = plain.state.kind[: plain.state.n] == Kind.FLUID
    n = plain.state.n
    du = pushed.state.velocity[:n][fluid] - plain.state.velocity[:n][fluid]
    expected = -plain.dt / plain.settings.rho * PUSH
    assert np.abs(du - expected).max() <= 1e-12 * np.abs(plain.state.velocity).max() + 1e-15
    assert np.array_equal(pushed.work.grad_surface[: plain.state.n][fluid],
                          np.broadcast_to(PUSH, du.shape))  # fmt: skip
