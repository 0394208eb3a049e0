"""The deflation's aggregates: square (cubic) cells of the unknowns, split where particles are
smaller, numbered so that the coarse matrix stays banded.

Cells of side S = ``deflation_cell`` x l0 hold about (S / l0)^d unknowns where the particles
have the scene's spacing l0.  Where they are smaller (variable-size particles: a fine region's
daughters have 1/7 of the area), a cell holds many more, the coarse space is too coarse there
and CG needs more iterations (21.5 a step for the VSP dam break against 12.3 for the uniform
fine run).  So a cell holding ``ratio`` times the uniform count is split into k^d sub-cells,
k = round(ratio^(1/d)) at most :data:`MAX_SPLIT`, and each sub-cell is an aggregate.  The
count, not the unknowns' sizes, sets k: it is what the aggregate's share of the coarse space
depends on, it needs nothing beyond the coordinates, and any mix of sizes in a cell (the rim
of a fine region, coalesced particles of sizes between) gets the k of what it holds.  A
uniform lattice never splits for S > 2 l0: a cell holds at most (S / l0 + 1)^d of its points,
fewer than the 1.5^d (S / l0)^d that k = 2 needs; so single-resolution runs keep exactly the
aggregates (and the results, bit for bit) they had.

The sub-cells live on one fine grid of side S / K (K the largest k); a fine cell of a cell
split k ways belongs to sub-block floor(index k / K) along each axis, and every fine cell of
an unsplit cell to its one aggregate.  Aggregates are numbered in the order the fine cells
are visited, a new number where one is first seen, along the grid's shortest axis first: an
aggregate then couples only with numbers about (reach x the grid's cross-section) away, and
E is banded.  With K = 1 this is the single-level partition exactly.  The loops are written
for d dimensions; in 3-D the cross-section is a plane, so E's band grows as a face of the
grid rather than a side, which the banded factor may not afford (issue 22).
"""

from __future__ import annotations

import numpy as np
from numba import njit

#: the most sub-cells along an axis a cell is split into.  A fine region (1/7 of the area,
#: ratio 7) would get k = 3, sub-cells of 1.5 l0, narrower than its particles' support (1.6
#: l0): on the captured VSP dam-break and obstacle systems k = 2 took as few iterations
#: (15-16 against 15-17) for a narrower band (24-35 against 36-45)
MAX_SPLIT = 2


@njit(cache=True)
def _cells(coords, side):
    """(lowest coordinate per axis, cells per axis, cell index per unknown and axis, storage
    index per unknown) of cells of ``side`` over the unknowns' bounding box."""
    n, d = coords.shape
    lo = np.empty(d)
    shape = np.empty(d, np.int64)
    for a in range(d):
        lo[a] = coords[:, a].min()
        shape[a] = int((coords[:, a].max() - lo[a]) / side) + 1
    cell = np.empty((n, d), np.int64)
    flat = np.zeros(n, np.int64)
    for i in range(n):
        for a in range(d - 1, -1, -1):  # storage order: axis 0 fastest (row by row in 2-D)
            cell[i, a] = int((coords[i, a] - lo[a]) / side)
            flat[i] = flat[i] * shape[a] + cell[i, a]
    return lo, shape, cell, flat


@njit(cache=True)
def split_counts(flat, n_cells, d, expected, max_split):
    """Sub-cells per axis k of every cell (0 where empty) from its count of unknowns against
    ``expected``, the count of a cell at the uniform spacing: k = round(ratio^(1/d)), at most
    ``max_split``."""
    count = np.zeros(n_cells, np.int64)
    for i in range(flat.shape[0]):
        count[flat[i]] += 1
    # k = round(ratio^(1/d)) is the number of thresholds (k - 1/2)^d expected it reaches
    at_least = np.empty(max_split + 1)
    for m in range(2, max_split + 1):
        at_least[m] = (m - 0.5) ** d * expected
    k = np.zeros(n_cells, np.int64)
    for c in range(n_cells):
        if count[c] > 0:
            k[c] = 1
            for m in range(2, max_split + 1):
                k[c] += count[c] >= at_least[m]
    return k


@njit(cache=True)
def _fine_cells(coords, lo, side, shape, cell, flat, k, big):
    """The fine grid (side / ``big``): (its cells per axis, the storage index of each
    unknown's fine cell, each unknown's sub-block in its cell); for ``big`` = 1 the cells
    themselves and sub-block 0."""
    n, d = coords.shape
    block = np.zeros(n, np.int64)
    if big == 1:
        return shape.copy(), flat, block
    fine_shape = shape * big
    fine = np.zeros(n, np.int64)
    width = side / big
    for i in range(n):
        ways = k[flat[i]]
        for a in range(d - 1, -1, -1):
            # the position inside its cell, on the fine grid (clipped: the cell is the truth)
            at = int((coords[i, a] - lo[a] - cell[i, a] * side) / width)
            at = min(big - 1, max(0, at))
            fine[i] = fine[i] * fine_shape[a] + cell[i, a] * big + at
            block[i] = block[i] * ways + at * ways // big
    return fine_shape, fine, block


@njit(cache=True)
def partition(coords, side, expected, max_split):
    """The aggregates of the unknowns.  ``expected`` is the count of a cell of ``side`` at the
    uniform spacing.  Returns (aggregate of each unknown, number of aggregates, cell index
    per unknown and axis, cells per axis, sub-cells per axis k of each cell (0: empty), each
    cell's first sub-block in ``block_aggregate``, the aggregate of each sub-block)."""
    n, d = coords.shape
    lo, shape, cell, flat = _cells(coords, side)
    k = split_counts(flat, np.prod(shape), d, expected, max_split)
    big = k.max()
    fine_shape, fine, block = _fine_cells(coords, lo, side, shape, cell, flat, k, big)
    n_fine = np.prod(fine_shape)
    occupied = np.zeros(n_fine, np.bool_)
    for i in range(n):
        occupied[fine[i]] = True
    first = np.zeros(k.shape[0] + 1, np.int64)  # each cell's first sub-block
    for c in range(k.shape[0]):
        first[c + 1] = first[c] + k[c] ** d
    block_aggregate = np.full(first[-1], -1, np.int64)
    # number along the shortest axis first (ties: the lower axis): the band of E is then
    # about the coupling reach x the grid's cross-section (in 2-D, x that side); the fine
    # cells are visited as an odometer over the axes in that order (no divisions)
    axes = np.argsort(fine_shape, kind="mergesort")
    stride = np.ones(d, np.int64)
    for a in range(1, d):
        stride[a] = stride[a - 1] * fine_shape[a - 1]
    index = np.zeros(d, np.int64)
    nc = 0
    for _ in range(n_fine):
        f = 0
        for a in range(d):
            f += index[a] * stride[a]
        if occupied[f]:
            b = first[f]  # unsplit grid: the fine cells are the cells
            if big > 1:
                c = 0
                for a in range(d - 1, -1, -1):
                    c = c * shape[a] + index[a] // big
                b = first[c] + _block(index, big, k[c])
            if block_aggregate[b] < 0:
                block_aggregate[b] = nc
                nc += 1
        for a in axes:
            index[a] += 1
            if index[a] < fine_shape[a]:
                break
            index[a] = 0
    agg = np.empty(n, np.int64)
    for i in range(n):
        agg[i] = block_aggregate[first[flat[i]] + block[i]]
    return agg, nc, cell, shape, k, first, block_aggregate


@njit(cache=True)
def _block(fine_index, big, k):
    """The sub-block of a fine cell (index per axis on the grid of side S / ``big``) in its
    cell split k ways: floor((index mod big) k / big) along each axis, axis 0 fastest."""
    block = 0
    for a in range(fine_index.shape[0] - 1, -1, -1):
        block = block * k + (fine_index[a] % big) * k // big
    return block
