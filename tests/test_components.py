"""Small checks of individual components: collision, anti-clustering weight, body depth."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import make_component, make_context
from mpsframe_plugins.anti_clustering import overlap_weight

from mpsframe.neighbors import NeighbourList
from mpsframe.registry import get_registry
from mpsframe.state import Kind, ParticleState


def test_anti_clustering_weight_follows_eqs_7_and_8():
    l = 1.0
    assert overlap_weight(0.0, l, l, l * l) == 1.0  # full overlap: V_j / V_max
    assert overlap_weight(l, l, l, l * l) == 0.0  # touching discs
    assert overlap_weight(1.5 * l, l, l, l * l) == 0.0
    small = 0.3
    # a small particle inside a big one (r < |l_j - l_i| / 2): V_j / V_max
    assert np.isclose(overlap_weight(0.2, l, small, small**2), small**2 / l**2)
    values = [overlap_weight(r, l, l, l * l) for r in np.linspace(0, l, 50)]
    assert np.all(np.diff(values) <= 0)  # monotone decreasing


def test_collision_conserves_momentum_between_fluid_particles_and_reports_wall_impulse():
    rng = np.random.default_rng(4)
    state = ParticleState.allocate(200)
    pts = rng.uniform(0, 0.1, (150, 2))
    state.add(pts, Kind.FLUID, rng.uniform(0.004, 0.012, 150), velocity=rng.normal(0, 1, (150, 2)))
    state.add(np.column_stack([np.linspace(0, 0.1, 40), np.zeros(40)]), Kind.WALL, 0.005)
    nb = NeighbourList.single(0.02)
    nb.update(state)
    fluid = state.kind[: state.n] == Kind.FLUID
    mass = 1000.0 * state.volume[: state.n][fluid]
    before = (mass[:, None] * state.velocity[: state.n][fluid]).sum(axis=0)
    collision = make_component("collision", "pairwise", l0=0.005)
    stats = collision.apply(state, nb, 1e-4, 1000.0)
    after = (mass[:, None] * state.velocity[: state.n][fluid]).sum(axis=0)
    assert stats.n_collisions > 0
    tol = 1e-12 * np.abs(before).sum()
    np.testing.assert_allclose(after - before, stats.wall_impulse, atol=tol)


def test_eq7_self_weight_scale_is_the_run_kernels_self_term():
    """``scale: self_weight`` makes a full overlap count like the kernel's own w(0) l0^2, taken
    from the build context, so a wider kernel gives a smaller factor."""
    l0 = 0.005
    ac = make_component("anti_clustering", "eq7", l0=l0, scale="self_weight")
    # the default cubic spline, h = 2.1 l0: w(0) l0^2 = 10 / (7 pi 2.1^2) whatever l0
    assert ac.factor == pytest.approx(10.0 / (7.0 * np.pi * 2.1**2), rel=1e-14)
    cls = get_registry().get("anti_clustering", "eq7")
    params = cls.Params(scale="self_weight")
    wide = cls(params, make_context(l0, "cubic_spline", h_factor=3.0))
    assert wide.factor == pytest.approx(10.0 / (7.0 * np.pi * 3.0**2), rel=1e-14)
    assert make_component("anti_clustering", "eq7", l0=l0, scale="paper").factor == 1.0
    assert make_component("anti_clustering", "eq7", l0=l0, scale=0.3).factor == 0.3
    with pytest.raises(ValueError, match="self term"):
        cls(params, make_context(l0, "classic"))  # singular at 0: no self weight to copy


def test_anti_clustering_factor_is_declared_on_the_interface():
    assert make_component("anti_clustering", "none").factor == 1.0


@pytest.mark.parametrize("kernel,layers", [("cubic_spline", 5), ("classic", 3)])
def test_body_solid_depth_covers_the_kernels_support(kernel, layers):
    """A body's dummy layers reach as deep as the kernel's support, like the tank walls."""
    l0 = 0.01
    cls = get_registry().get("body", "rigid")
    params = cls.Params(shape={"type": "rectangle", "x": [0.0, 0.2], "y": [0.0, 0.2]})
    body = cls(params, make_context(l0, kernel))
    pos, kind = body.particles()
    depth = -body.signed_distance(pos, 0.0)
    assert depth.max() == pytest.approx((layers - 0.5) * l0)
    assert (kind[depth < l0] == Kind.WALL).all() and (kind[depth > l0] == Kind.DUMMY).all()
    fixed = cls(cls.Params(shape=params.shape, layers=2), make_context(l0, kernel))
    assert (-fixed.signed_distance(fixed.particles()[0], 0.0)).max() == pytest.approx(1.5 * l0)


def _head_on_pair(offset: float, dt: float, speed: float, l0: float = 0.005):
    """Two fluid particles at r^n = (0, 0) and (l0, offset) moving towards each other along x
    at ``speed`` each, given (as the collision step receives them) at r* = r^n + dt u*."""
    state = ParticleState.allocate(2)
    start = np.array([[0.0, 0.0], [l0, offset]])
    vel = np.array([[speed, 0.0], [-speed, 0.0]])
    state.add(start + dt * vel, Kind.FLUID, l0, velocity=vel)
    nb = NeighbourList.single(4 * l0)
    nb.update(state)
    return state, nb


@pytest.mark.parametrize("swept", [True, False])
def test_swept_collision_stops_a_pair_that_would_cross_within_one_step(swept):
    """dt u = 0.8 l0 each: the pair passes through itself and ends 0.6 l0 apart, beyond the
    0.5 l0 contact distance.  Swept, the contact is found on the way: the velocities reverse
    with restitution e (u = -/+ e v) and the predicted positions move with the change, so the
    pair ends on its own sides at l0 + 2 e dt v; the end-of-step test misses it."""
    l0, dt, v, e = 0.005, 1e-3, 4.0, 0.2
    state, nb = _head_on_pair(0.0, dt, v, l0)
    collision = make_component("collision", "pairwise", l0=l0, swept=swept)
    stats = collision.apply(state, nb, dt, 1000.0)
    x = state.position[:2, 0]
    if not swept:
        assert stats.n_collisions == 0
        assert x[0] > x[1]  # crossed
        return
    assert stats.n_collisions == 2  # one contact seen from each side
    np.testing.assert_allclose(state.velocity[:2, 0], [-e * v, e * v], rtol=1e-12)
    np.testing.assert_allclose(x[1] - x[0], l0 + 2 * e * dt * v, rtol=1e-12)
    assert state.velocity[:2].sum(axis=0) == pytest.approx([0.0, 0.0], abs=1e-15)


def test_swept_collision_leaves_a_pair_that_passes_wide_alone():
    """Lateral offset 0.6 l0 > 0.5 l0: the paths never come within the contact distance."""
    l0, dt, v = 0.005, 1e-3, 4.0
    state, nb = _head_on_pair(0.6 * l0, dt, v, l0)
    before = state.velocity[:2].copy()
    stats = make_component("collision", "pairwise", l0=l0).apply(state, nb, dt, 1000.0)
    assert stats.n_collisions == 0
    np.testing.assert_array_equal(state.velocity[:2], before)


def test_later_collision_passes_visit_only_rows_near_contacts_with_the_same_result():
    """Passes after the first run over the particles hit in the previous pass and their
    neighbours only: the others cannot change.  The result is bit for bit that of every row
    in every pass (the full Jacobi passes written out here), momentum included."""
    from mpsframe_plugins.collisions import _apply, _collision_impulses

    def cloud():
        rng = np.random.default_rng(7)
        state = ParticleState.allocate(400)
        pts = rng.uniform(0, 0.1, (300, 2))
        state.add(pts, Kind.FLUID, 0.005, velocity=rng.normal(0, 2, (300, 2)))
        state.add(np.column_stack([np.linspace(0, 0.1, 40), np.zeros(40)]), Kind.WALL, 0.005)
        nb = NeighbourList.single(0.02)
        nb.update(state)
        return state, nb

    dt, passes = 2e-3, 3
    state, nb = cloud()
    stats = make_component("collision", "pairwise", l0=0.005, passes=passes).apply(
        state, nb, dt, 1000.0
    )
    ref, nb_ref = cloud()
    n = ref.capacity
    dv, dvs, dvb = np.zeros((n, 2)), np.zeros((n, 2)), np.zeros((n, 2))
    hit_body, hits = np.zeros(n, np.int64), np.zeros(n, np.int64)
    rows = nb_ref.fluid_rows
    for _ in range(passes):
        _collision_impulses(
            ref.position, ref.velocity, ref.volume, ref.diameter, ref.kind, ref.body, rows,
            nb_ref.indptr, nb_ref.indices, 0.5, 0.9, 0.2, dt, True, dv, dvs, dvb, hit_body, hits,
        )  # fmt: skip
        _apply(ref.position, ref.velocity, dv, dvs, ref.volume, hits, rows, dt)
    assert stats.n_collisions > 0
    np.testing.assert_array_equal(state.velocity[: state.n], ref.velocity[: ref.n])
    np.testing.assert_array_equal(state.position[: state.n], ref.position[: ref.n])
