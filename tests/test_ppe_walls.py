"""The PPE's condition at walls (``method.ppe.wall_condition``) on the still tank's lattice with
P = rho g (H - y) imposed and the water at rest: is the hydrostatic field a solution?"""

from __future__ import annotations

import numpy as np
import pytest
from test_surface import EXTRAPOLATED, _initial

from mpsframe.ppe import assemble_ppe
from mpsframe.state import Kind

L0, DEPTH = 0.004, 0.08


def _residual(condition: str):
    """(y, kind, residual) per PPE row away from the side walls, in units of the row's
    diagonal times rho g l0 (a pressure error in metres of head over l0)."""
    sim, s, flags = _initial([*EXTRAPOLATED, f"method.ppe.wall_condition={condition}"], L0)
    n = s.n
    rho, g = sim.settings.rho, sim.settings.g
    x, y = s.position[:n, 0], s.position[:n, 1]
    exact = rho * g * (DEPTH - y)
    s.pressure[:n] = np.maximum(exact, 0.0)
    s.velocity[:n] = 0.0
    accel = sim.coupling.dummy_accelerations(g, 0.0) if condition == "hydrostatic" else None
    m = sim.method
    system = assemble_ppe(
        s, sim.neighbours, m.laplacian, m.gradient, m.constants, flags,
        sim._reference_density(), m.gamma, rho, 1e-3, np.zeros(n), 0.0, accel,
    )  # fmt: skip
    a, rows = system.to_scipy(), system.particle_of
    residual = (a @ exact[rows] - system.rhs) / (a.diagonal() * rho * g * L0)
    middle = (x[rows] > 5 * L0) & (x[rows] < DEPTH - 5 * L0) & (y[rows] < DEPTH - 5 * L0)
    return y[rows][middle], s.kind[rows][middle], residual[middle]


def test_with_the_dummies_left_out_a_floor_is_not_hydrostatic():
    """The default: the dummy layers under the floor are missing from the Laplacian of the
    rows beside it, which then impose dP/dn = 0 there; the hydrostatic field leaves a residual
    of 0.80 rho g l0 in the wall row and 0.27, 0.04 in the first two fluid rows (measured),
    which the PND source can only balance by compressing the water near the floor."""
    y, kind, r = _residual("zero_gradient")
    wall_row = kind == Kind.WALL
    first = (kind == Kind.FLUID) & np.isclose(y, 0.5 * L0)
    assert r[wall_row].mean() == pytest.approx(0.80, abs=0.01)
    assert r[first].mean() == pytest.approx(0.27, abs=0.01)
    assert np.abs(r[y > 4.5 * L0]).max() < 1e-12  # beyond the dummies' reach: exact


def test_hydrostatic_wall_condition_makes_the_hydrostatic_field_a_solution():
    """With the dummies at the row's own pressure extrapolated with g, every row solves
    exactly (to round-off), the wall row included."""
    _, _, r = _residual("hydrostatic")
    assert np.abs(r).max() < 1e-12
