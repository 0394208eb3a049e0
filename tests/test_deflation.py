"""The deflation's aggregates where particle sizes differ (plugins/deflation_partition.py):
cells that hold many more unknowns than a uniform cell are split, uniform scenes keep their
single-level aggregates, and the deflated CG still meets its tolerance."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import CONFIGS, make_component
from mpsframe_plugins.deflation import DeflationSpace
from mpsframe_plugins.deflation_partition import MAX_SPLIT, partition
from scipy.sparse import csr_matrix
from scipy.spatial import cKDTree

import mpsframe

CELL = 4.5  # the default deflation_cell


def _lattice(lo, hi, spacing, d=2):
    axes = [np.arange(lo[a], hi[a] - 1e-9, spacing) for a in range(d)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, d)


def _two_sizes(d=2, ratio=7.0, size=27.0):
    """Unit-spaced particles over [0, size)^d (cells of 4.5) with the upper half of axis 0
    filled instead at 1/ratio of their volume, as a VSP fine region."""
    hi = np.full(d, size)
    coarse = _lattice(np.zeros(d), hi, 1.0, d)
    coarse = coarse[coarse[:, 0] < size / 2]
    start = np.zeros(d)
    start[0] = size / 2
    fine = _lattice(start, hi, ratio ** (-1.0 / d), d)
    return np.concatenate([coarse, fine])


def _aggregates(coords, max_split=MAX_SPLIT, side=CELL):
    d = coords.shape[1]
    agg, nc = partition(coords, side, side**d, max_split)[:2]
    return agg, nc


@pytest.mark.parametrize("d", [2, 3])
def test_the_partition_covers_every_unknown_once(d):
    """Every unknown has one aggregate, every aggregate number is used and holds unknowns."""
    coords = _two_sizes(d)
    agg, nc = _aggregates(coords)
    assert agg.shape == (coords.shape[0],)
    assert agg.min() == 0 and agg.max() == nc - 1
    counts = np.bincount(agg, minlength=nc)
    assert counts.min() > 0 and counts.sum() == coords.shape[0]


@pytest.mark.parametrize("d", [2, 3])
def test_aggregates_of_a_two_size_cloud_hold_counts_within_a_factor_of_each_other(d):
    """The fine half's cells (7x the unknowns) are split 2 ways an axis: every aggregate holds
    between 1/2.5 and 2.5 times the uniform cell's 4.5^d (measured: 16-36 unknowns against
    20.25 in 2-D, 64-125 against 91 in 3-D), where single-level cells hold 16-144 (64-729)."""
    coords = _two_sizes(d)
    counts = np.bincount(_aggregates(coords)[0])
    expected = CELL**d
    assert expected / 2.5 < counts.min() and counts.max() < 2.5 * expected
    single = np.bincount(_aggregates(coords, max_split=1)[0])
    assert single.max() > 5 * single.min()


def _single_level_reference(coords, side):
    """The aggregates before cells were split (plugins/deflation.py at 3af75a8), in numpy:
    square cells of ``side`` numbered in the order visited, row by row, or column by column
    if the columns are shorter."""
    lo = coords.min(axis=0)
    cell = ((coords - lo) / side).astype(np.int64)
    nx, ny = (((coords.max(axis=0) - lo) / side).astype(np.int64) + 1).tolist()
    visited = cell[:, 0] * ny + cell[:, 1] if ny < nx else cell[:, 1] * nx + cell[:, 0]
    numbers, agg = np.unique(visited, return_inverse=True)
    return agg, numbers.shape[0]


@pytest.fixture(scope="module")
def uniform():
    """The PPE of the L/20 dam break after 40 steps (single resolution)."""
    return _capture(mpsframe.load_config(CONFIGS / "dam_break_l20.yaml"), 40)


def _capture(config, steps):
    sim = mpsframe.Simulation(config, output="unused.h5")
    captured = {}
    sim.add_observer("ppe_solve", lambda sim, solve: captured.update(solve=solve))
    for _ in range(steps):
        sim.step()
    return captured["solve"].system, captured["solve"].x0.copy(), config.scene.l0


@pytest.mark.parametrize("cell", [1.0, 2.5, 4.5, 10.0])
def test_a_uniform_scene_keeps_the_single_level_aggregates(uniform, cell):
    """Nothing is split at one particle size (a cell holds at most (S/l0 + 1)^2 of a
    lattice, less than the 2.25 (S/l0)^2 a split needs): the aggregates and their numbers
    are those before the split existed, for any cell size, as are the rows of A Z (the
    former (2 reach + 1)^2 slots each) and hence the solves, bit for bit."""
    system, _, l0 = uniform
    side = cell * l0
    agg, nc = partition(system.coordinates, side, cell**2, MAX_SPLIT)[:2]
    reference, n_reference = _single_level_reference(system.coordinates, side)
    assert nc == n_reference and np.array_equal(agg, reference)
    a = (system.indptr, system.indices, system.data)
    space = DeflationSpace(*a, system.coordinates, side, l0)
    width = np.sqrt(space.az_len[0])
    assert np.all(space.az_len == space.az_len[0]) and width == int(width) and width % 2 == 1


@pytest.fixture(scope="module")
def variable_size():
    """The PPE of the VSP dam break after 20 steps with its static fine region moved over
    the lower column (x < 0.05, y < 0.1 m: 1260 fine unknowns beside 560 coarse ones)."""
    region = ("regions=[{type: static, shape: {type: rectangle, x: [0.0, 0.05], "
              "y: [0.0, 0.1]}, volume: auto}]")  # fmt: skip
    return _capture(mpsframe.load_config(CONFIGS / "vsp_dam_break.yaml", [region]), 20)


def _true_residual(system, x):
    a = csr_matrix((system.data, system.indices, system.indptr), shape=(system.size,) * 2)
    return np.linalg.norm(system.rhs - a @ x) / np.linalg.norm(system.rhs)


def test_the_variable_size_system_has_two_sizes_and_split_cells(variable_size):
    system, _, l0 = variable_size
    k = partition(system.coordinates, CELL * l0, CELL**2, MAX_SPLIT)[4]
    assert (k == 2).sum() >= 5 and (k == 1).sum() >= 5


@pytest.mark.parametrize("tol", [1e-6, 1e-8])
def test_the_deflated_cg_meets_its_tolerance_on_a_variable_size_ppe(variable_size, tol):
    """The true relative residual of the solver's answer meets tol, and the answer is the
    direct solve's to 1e-5 of max abs(P)."""
    system, x0, l0 = variable_size
    result = make_component("pressure", "cg", l0=l0, tol=tol).solve(system, x0, True)
    exact = make_component("pressure", "direct", l0=l0).solve(system, x0, True).x
    assert result.converged and _true_residual(system, result.x) <= tol
    assert np.abs(result.x - exact).max() < 1e-5 * np.abs(exact).max()


def test_split_cells_cut_the_iterations_on_a_variable_size_ppe(variable_size):
    """Regression guard: from the run's warm start to 1e-8, 20 iterations with the split
    cells against 34 with the single-level ones (measured; 21 with k up to 3); the guard asks
    for at most 25 and at least a quarter fewer."""
    system, x0, l0 = variable_size
    a = (system.indptr, system.indices, system.data)

    def iterations(max_split):
        space = DeflationSpace(*a, system.coordinates, CELL * l0, l0, max_split=max_split)
        return space.solve(*a, system.rhs, x0.copy(), 1e-8, 5000)[0]

    split, single = iterations(MAX_SPLIT), iterations(1)
    assert split <= 25 and split <= 0.75 * single


def _graph_laplacian(coords, radius):
    """An SPD matrix of a cloud's pairs within ``radius``: the weighted graph Laplacian plus
    a small diagonal (a PPE's shape: diagonal first in each row, symmetric)."""
    pairs = cKDTree(coords).query_pairs(radius, output_type="ndarray")
    n = coords.shape[0]
    w = 1.0 / np.linalg.norm(coords[pairs[:, 0]] - coords[pairs[:, 1]], axis=1)
    rows = np.concatenate([pairs[:, 0], pairs[:, 1]])
    cols = np.concatenate([pairs[:, 1], pairs[:, 0]])
    off = csr_matrix((-np.concatenate([w, w]), (rows, cols)), shape=(n, n))
    diag = -np.asarray(off.sum(axis=1)).ravel() + 1e-3
    a = (off + csr_matrix((diag, (np.arange(n), np.arange(n))), shape=(n, n))).tocsr()
    a.sort_indices()
    return a


def test_the_deflated_cg_solves_a_three_dimensional_two_size_system():
    """The partition and the rows of A Z are written for d dimensions: on a 3-D cloud of two
    sizes (1/8 of the volume in half of it, 2 x 2 x 2 cells of which 4 split 2 ways an axis,
    nearest-neighbour pairs) the deflated CG reaches 1e-8 (true residual; 44 iterations
    against 55 with the single-level cells)."""
    coords = _two_sizes(3, ratio=8.0, size=9.0)
    a = _graph_laplacian(coords, 1.05)
    b = np.random.default_rng(0).standard_normal(coords.shape[0])
    space = DeflationSpace(a.indptr, a.indices, a.data, coords, CELL, 1.0)
    x = np.zeros_like(b)
    space.solve(a.indptr, a.indices, a.data, b, x, 1e-8, 5000)
    assert np.linalg.norm(b - a @ x) <= 1e-8 * np.linalg.norm(b)
