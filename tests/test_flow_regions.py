"""Flow-driven refinement regions (plugins/flow_regions.py, mpsframe/region_claims.py): each
criterion marks the particles it should on a constructed state, composition, hold and cap."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import cli, make_component, square_lattice

from mpsframe.interfaces import FlowView, Region
from mpsframe.neighbors import NeighbourList
from mpsframe.refinement import CYCLE, SplitCoalesce
from mpsframe.region_claims import HOLD_COLUMN, claim
from mpsframe.state import Kind, ParticleState

L0 = 0.01


def _view(state: ParticleState, n0: float = 1.0, cutoff: float = 3.0 * L0) -> FlowView:
    nb = NeighbourList.single(cutoff)
    nb.update(state)
    return FlowView(state, nb, lambda: np.full(state.capacity, n0), 0.0, ())


def _column(rows: int = 8, cols: int = 6) -> ParticleState:
    """A lattice block, its top row at n = 0.8 n0 (the free surface), the rest at n0."""
    x, y = np.meshgrid(np.arange(cols) * L0, np.arange(rows) * L0, indexing="ij")
    state = ParticleState.allocate(rows * cols)
    state.add(np.column_stack([x.ravel(), y.ravel()]), Kind.FLUID, L0)
    state.number_density[: state.n] = np.where(y.ravel() > (rows - 1.5) * L0, 0.8, 1.0)
    return state


def test_free_surface_claims_the_rows_within_its_distance():
    state = _column()
    region = make_component("region", "free_surface", l0=L0, distance=1.5 * L0)
    idx = np.arange(state.n)
    margin = region.particle_distance(_view(state), idx)
    depth = 7 * L0 - state.position[idx, 1]  # distance to the top row, straight up
    assert np.allclose(margin, depth - 1.5 * L0, rtol=0, atol=1e-15)
    assert set(np.round(state.position[idx[margin < 0], 1] / L0)) == {6.0, 7.0}


def test_free_surface_of_water_with_no_deficit_claims_nothing():
    state = _column()
    state.number_density[: state.n] = 1.0
    region = make_component("region", "free_surface", l0=L0, distance=0.05)
    assert (region.particle_distance(_view(state), np.arange(state.n)) > 0).all()


def _towards_a_wall(speeds, wall_velocity=0.0) -> ParticleState:
    """Fluid particles 5 l0 right of a vertical wall line at x = 0, moving left at ``speeds``."""
    state = ParticleState.allocate(64)
    wall = np.column_stack([np.zeros(21), (np.arange(21) - 10) * L0])
    state.add(wall, Kind.WALL, L0, velocity=np.tile([wall_velocity, 0.0], (21, 1)))
    m = len(speeds)
    fluid = np.column_stack([np.full(m, 5 * L0), (np.arange(m) - m // 2) * 3 * L0])
    vel = np.column_stack([-np.asarray(speeds, float), np.zeros(m)])
    state.add(fluid, Kind.FLUID, L0, velocity=vel)
    return state


def test_approach_claims_fluid_that_reaches_the_wall_within_the_horizon():
    state = _towards_a_wall([1.0, 0.5, -1.0])
    region = make_component("region", "approach", l0=L0, horizon=0.05)
    fluid = np.flatnonzero(state.kind[: state.n] == Kind.FLUID)
    margin = region.particle_distance(_view(state), fluid)
    gap = 5 * L0 - L0  # centre distance minus the mean diameter
    # straight at the wall at 1 m/s: contact in 0.04 s, within the horizon; 0.5 m/s: 0.08 s;
    # moving away: only the gap
    assert np.allclose(margin, [gap - 0.05, gap - 0.025, gap], rtol=0, atol=1e-15)
    assert (margin < 0).tolist() == [True, False, False]


def test_approach_counts_the_closing_speed_of_a_moving_body():
    state = _towards_a_wall([0.0], wall_velocity=1.0)  # the solid moves at the water
    region = make_component("region", "approach", l0=L0, horizon=0.05)
    margin = region.particle_distance(_view(state), np.array([state.n - 1]))
    assert margin[0] == pytest.approx(4 * L0 - 0.05, abs=1e-15)


def test_approach_to_bodies_only_ignores_the_tank():
    state = _towards_a_wall([1.0])  # the wall line is the tank's (body -1)
    fluid = np.array([state.n - 1])
    bodies = make_component("region", "approach", l0=L0, horizon=0.05, solids="bodies")
    assert bodies.particle_distance(_view(state), fluid)[0] > 1e29  # nothing to reach
    state.body[:21] = 0  # the same line as a body's particles
    assert bodies.particle_distance(_view(state), fluid)[0] == pytest.approx(4 * L0 - 0.05)
    walls = make_component("region", "approach", l0=L0, horizon=0.05, solids="walls")
    assert walls.particle_distance(_view(state), fluid)[0] > 1e29


def test_approach_ignores_closing_speeds_below_min_speed():
    state = _towards_a_wall([0.1])
    region = make_component("region", "approach", l0=L0, horizon=1.0, min_speed=0.2)
    assert region.particle_distance(_view(state), np.array([state.n - 1]))[0] == 4 * L0


def _shear(rate: float) -> ParticleState:
    pos = square_lattice(9, L0)
    state = ParticleState.allocate(len(pos))
    state.add(pos, Kind.FLUID, L0, velocity=np.column_stack([rate * pos[:, 1], 0 * pos[:, 1]]))
    return state


def test_velocity_gradient_indicator_is_the_shear_rate_of_a_shear_flow():
    state = _shear(20.0)
    region = make_component("region", "indicator", l0=L0, field="velocity_gradient",
                            threshold=10.0)  # fmt: skip
    idx = np.arange(state.n)
    assert np.allclose(region.value(_view(state), idx), 20.0, rtol=1e-12, atol=0)
    # margin d (1 - value / threshold) = -l0: the whole-particle rule's -d/2 is passed
    assert np.allclose(region.particle_distance(_view(state), idx), -L0, rtol=1e-12)
    calm = make_component("region", "indicator", l0=L0, field="velocity_gradient", threshold=50.0)
    assert (calm.particle_distance(_view(state), idx) > 0).all()


def test_density_deviation_indicator():
    state = _column()
    region = make_component("region", "indicator", l0=L0, field="density_deviation",
                            threshold=0.1)  # fmt: skip
    idx = np.arange(state.n)
    assert np.allclose(region.value(_view(state), idx), np.abs(state.number_density[idx] - 1))
    claimed = region.particle_distance(_view(state), idx) < 0
    assert np.array_equal(claimed, state.number_density[idx] < 0.9)


def test_combine_any_is_the_union_and_all_the_intersection_with_a_shape():
    state = _towards_a_wall([1.0, 1.0, 1.0])
    fluid = np.flatnonzero(state.kind[: state.n] == Kind.FLUID)
    approach = {"type": "approach", "horizon": 0.05}
    upper = {"type": "static", "shape": {"type": "rectangle", "x": [0, 1], "y": [0, 1]}}
    both = make_component("region", "combine", l0=L0, mode="all", of=[approach, upper])
    either = make_component("region", "combine", l0=L0, mode="any", of=[approach, upper])
    view = _view(state)
    a = make_component("region", "approach", l0=L0, horizon=0.05).particle_distance(view, fluid)
    s = make_component("region", "static", l0=L0, shape=upper["shape"]).signed_distance(
        state.position[fluid]
    )
    assert np.array_equal(both.particle_distance(view, fluid), np.maximum(a, s))
    assert np.array_equal(either.particle_distance(view, fluid), np.minimum(a, s))
    # all three approach; only the one above y = 0 lies inside the rectangle (y = 0 is on it)
    assert (both.particle_distance(view, fluid) < 0).tolist() == [False, False, True]


class _Switch(Region):
    """A test region whose claim the test sets per cycle (margins per particle)."""

    name = "switch"
    summary = "test"

    def __init__(self, hold=0, cap=None, reference=L0**2, volume=(0.0, 10.0 * L0**2)) -> None:
        self.margin = None
        self._hold, self._cap, self._reference, self._volume = hold, cap, reference, volume

    volume = property(lambda self: self._volume)
    reference_volume = property(lambda self: self._reference)
    hold = property(lambda self: self._hold)
    cap = property(lambda self: self._cap)
    flow_driven = property(lambda self: True)

    def signed_distance(self, points):
        raise TypeError

    def particle_distance(self, flow, particles):
        return self.margin[particles]


def _claims(region, margins_per_cycle, n=4):
    state = ParticleState.allocate(n)
    state.add(np.column_stack([np.arange(n) * L0, np.zeros(n)]), Kind.FLUID, L0)
    criterion = make_component("refinement", "center_of_mass", l0=L0)
    view, idx, out = _view(state), np.arange(n), []
    for cycle, margins in enumerate(margins_per_cycle):
        region.margin = np.asarray(margins, float)
        state.region[idx] = claim(criterion, [region], view, idx, cycle)
        out.append(state.region[:n].tolist())
    return out, state


def test_hold_keeps_a_member_for_hold_cycles_after_it_last_qualified():
    gone = [1.0, 1.0, 1.0, 1.0]
    region = _Switch(hold=2)
    history, state = _claims(region, [[-1.0, 1.0, -1.0, 1.0], gone, gone, gone])
    assert history == [[0, -1, 0, -1], [0, -1, 0, -1], [0, -1, 0, -1], [-1, -1, -1, -1]]
    assert state.extra[HOLD_COLUMN][:4].tolist() == [1, 0, 1, 0]
    without, _ = _claims(_Switch(hold=0), [[-1.0, 1.0, -1.0, 1.0], gone])
    assert without[1] == [-1, -1, -1, -1]


def test_cap_releases_the_least_needed_first():
    margins = [-0.4, -0.1, -0.3, -0.2]
    history, _ = _claims(_Switch(cap=2), [margins])
    assert history == [[0, -1, 0, -1]]  # the two most negative margins stay
    # members count by volume: a cap of 7 daughters admits one coarse particle of 7 of them
    history, _ = _claims(_Switch(cap=7, reference=L0**2 / 7), [margins])
    assert history == [[0, -1, -1, -1]]


def test_daughters_inherit_the_cycle_their_mother_qualified_and_stay_the_next_cycle():
    """No split/coalesce loop: daughters born in a cycle are still members in the next even
    when the flow no longer claims them."""
    state = ParticleState.allocate(16)
    state.add(np.array([[0.0, 0.0]]), Kind.FLUID, L0)
    region = _Switch(hold=1, reference=L0**2 / 7, volume=(0.02 * L0**2, 0.3 * L0**2))
    region.margin = np.full(64, -1.0)
    engine = SplitCoalesce(
        make_component("refinement", "whole_particle", l0=L0), [region], (0.25 * L0**2,
        1.75 * L0**2), np.random.default_rng(0), coalescing=make_component("coalescing",
        "target_volume"), background_reference=L0**2,
    )  # fmt: skip
    nb = NeighbourList.single(3.0 * L0)
    ref = lambda: np.ones(state.capacity)  # noqa: E731
    for step in range(CYCLE + 1):
        if step == 1:
            region.margin = np.full(64, 1.0)  # the flow stops claiming anything
        nb.update(state)
        engine.advance(state, step, 0.0, nb, reference_density=ref)
    n = state.n
    assert n == 7 and (state.extra[HOLD_COLUMN][:n] == 1).all()
    assert (state.region[:n] == 0).all() and (state.status[:n] == 0).all()


@pytest.mark.parametrize(
    ("member", "message"),
    [
        ({"type": "nowhere"}, "regions[0]: of[0].type"),
        ({"type": "approach", "horizon": -1.0}, "regions[0]: of[0].horizon"),
        ({"type": "indicator", "field": "vorticity", "threshold": 1.0}, "of[0].field"),
    ],
)
def test_a_bad_member_is_one_line_naming_its_path(tmp_path, capsys, member, message):
    config = tmp_path / "bad.yaml"
    member_yaml = str(member).replace("'", '"')
    config.write_text(
        f"extends: {_configs()}/vsp_dam_break.yaml\n"
        f"regions:\n  - type: combine\n    of:\n      - {member_yaml}\n"
    )
    rc, _, err = cli(capsys, "validate", config)
    assert rc == 2 and message in err and len(err.strip().splitlines()) == 1, err


@pytest.mark.parametrize(
    ("override", "path"),
    [("hold=0", "regions[0].hold"), ("horizon=.nan", "regions[0].horizon"),
     ("cap=0", "regions[0].cap")],
)  # fmt: skip
def test_bad_flow_parameters_are_refused(tmp_path, capsys, override, path):
    config = tmp_path / "bad.yaml"
    config.write_text(
        f"extends: {_configs()}/vsp_dam_break.yaml\n"
        "regions:\n  - {type: approach, horizon: 0.05}\n"
    )
    rc, _, err = cli(capsys, "validate", config, "--set", f"regions.0.{override}")
    assert rc == 2 and path in err and len(err.strip().splitlines()) == 1, err


def _configs() -> str:
    from conftest import CONFIGS

    return str(CONFIGS)


def test_a_flow_driven_run_resumes_as_the_uninterrupted_one(tmp_path, capsys):
    """The hold column travels with the particles through a checkpoint: a run extended from
    its checkpoint repeats the uninterrupted run bit for bit (fixed thread count)."""
    import numba

    import mpsframe

    config = f"{_configs()}/flow_dam_break.yaml"
    sets = ["output.frame_interval=0.02", "output.checkpoint_every=0.2",
            f"--threads={numba.get_num_threads()}"]  # fmt: skip
    args = [a for s in sets[:2] for a in ("--set", s)] + [sets[2], "-q"]
    ref, out = tmp_path / "ref.h5", tmp_path / "run.h5"
    assert cli(capsys, "run", config, "-o", ref, "--set", "time.end=0.3", *args)[0] == 0
    assert cli(capsys, "run", config, "-o", out, "--set", "time.end=0.21", *args)[0] == 0
    from mpsframe.output.checkpoint import checkpoint_path, read_checkpoint

    saved = read_checkpoint(checkpoint_path(out)).state
    assert (saved.view(HOLD_COLUMN) > 0).any()  # members the checkpoint must keep holding
    rc, _, err = cli(capsys, "run", config, "--resume", out, "--set", "time.end=0.3", *args)
    assert rc == 0, err
    a, b = mpsframe.open_run(out), mpsframe.open_run(ref)
    assert b.diagnostics["n_split"].sum() > 0  # the fine region was there before 0.2 s
    np.testing.assert_array_equal(a.times, b.times)
    for key in ("position", "diameter", "velocity", "pressure"):
        np.testing.assert_array_equal(a.frame(-1)[key], b.frame(-1)[key], key)
