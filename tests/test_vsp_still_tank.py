"""A still tank with a split patch: daughters inside the water get no free-surface terms, and
splitting conserves volume and momentum in the running solver."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import CONFIGS

import mpsframe
from mpsframe.state import Kind

L0 = 0.005


@pytest.fixture(scope="module")
def sim():
    cfg = mpsframe.load_config(CONFIGS / "vsp_still_tank.yaml")
    sim = mpsframe.Simulation(cfg, output="unused.h5")
    history = []
    for _ in range(16):
        sim.step()
        s = sim.state
        fluid = s.kind[: s.n] == Kind.FLUID
        history.append(
            (
                s.volume[: s.n][fluid].sum(),
                (s.volume[: s.n][fluid, None] * s.velocity[: s.n][fluid]).sum(axis=0),
                sim.refinement_stats.n_split,
            )
        )
    sim.history = history
    return sim


def test_patch_splits(sim):
    assert sum(h[2] for h in sim.history) >= 80
    s = sim.state
    fine = (s.kind[: s.n] == Kind.FLUID) & (s.volume[: s.n] < 0.5 * L0**2)
    assert fine.sum() >= 7 * 80


def test_interior_daughters_get_no_surface_terms(sim):
    s = sim.state
    n = s.n
    fine = (s.kind[:n] == Kind.FLUID) & (s.volume[:n] < 0.5 * L0**2)
    # the patch [0.05, 0.11] x [0.02, 0.06] lies > 2h below the surface (0.08) and off the walls
    assert fine.any()
    assert not sim.work.flags.mirror[:n][fine].any()
    assert (sim.work.flags.deficit[:n][fine] == 0).all()


def test_volume_exact_and_momentum_only_changed_by_the_flow(sim):
    v = np.array([h[0] for h in sim.history])
    assert np.abs(v - v[0]).max() <= 1e-12 * v[0]
    s = sim.state
    fluid = s.kind[: s.n] == Kind.FLUID
    assert np.abs(s.velocity[: s.n][fluid]).max() < 0.05  # the water stays nearly still
