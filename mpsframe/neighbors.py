"""Neighbour search: a cell-linked list turned into a CSR Verlet list with a skin.

The list holds, for every non-dummy particle, all particles within ``cutoff + skin``.  It is
reused while no particle has moved more than ``skin / 2`` since it was built (two particles then
cannot have come closer than ``cutoff`` unseen) and rebuilt after any change of the particle
set.  Every operator of a step iterates over this one list.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from mpsframe.state import Kind, ParticleState

_DUMMY = np.int8(Kind.DUMMY)


@njit(cache=True)
def _bin_particles(pos, n, x0, y0, inv_cell, nx, ny):
    """Counting sort of particles into cells: (cell_start, order)."""
    cell_of = np.empty(n, np.int64)
    counts = np.zeros(nx * ny + 1, np.int64)
    for i in range(n):
        cx = min(max(int((pos[i, 0] - x0) * inv_cell), 0), nx - 1)
        cy = min(max(int((pos[i, 1] - y0) * inv_cell), 0), ny - 1)
        c = cy * nx + cx
        cell_of[i] = c
        counts[c + 1] += 1
    for c in range(nx * ny):
        counts[c + 1] += counts[c]
    cursor = counts[:-1].copy()
    order = np.empty(n, np.int64)
    for i in range(n):
        c = cell_of[i]
        order[cursor[c]] = i
        cursor[c] += 1
    return counts, order, cell_of


@njit(cache=True, parallel=True)
def _candidate_bounds(kind, n, cell_start, cell_of, nx, ny, bounds):
    """Upper bound of each row's length: the particles in its 3 x 3 cells."""
    for i in prange(n):
        if kind[i] == _DUMMY:
            bounds[i] = 0
            continue
        c = cell_of[i]
        cx = c % nx
        cy = c // nx
        m = 0
        for gy in range(max(cy - 1, 0), min(cy + 2, ny)):
            x0 = gy * nx + max(cx - 1, 0)
            x1 = gy * nx + min(cx + 1, nx - 1)
            m += cell_start[x1 + 1] - cell_start[x0]
        bounds[i] = m


@njit(cache=True, parallel=True)
def _gather_neighbours(
    pos, sorted_pos, rows, cell_start, order, cell_of, nx, ny, cutoff2, offsets, buffer, counts
):
    """One distance pass: each row's neighbours into its slot of ``buffer``."""
    for q in prange(rows.shape[0]):
        i = rows[q]
        c = cell_of[i]
        cx = c % nx
        cy = c // nx
        xi = pos[i, 0]
        yi = pos[i, 1]
        p = offsets[i]
        for gy in range(max(cy - 1, 0), min(cy + 2, ny)):
            # the three cells of a row of the stencil are contiguous in the sorted order
            k0 = cell_start[gy * nx + max(cx - 1, 0)]
            k1 = cell_start[gy * nx + min(cx + 1, nx - 1) + 1]
            for k in range(k0, k1):
                dx = sorted_pos[k, 0] - xi
                dy = sorted_pos[k, 1] - yi
                if dx * dx + dy * dy < cutoff2:
                    j = order[k]
                    if j != i:
                        buffer[p] = j
                        p += 1
        counts[i] = p - offsets[i]


@njit(cache=True, parallel=True)
def _compact(n, offsets, buffer, indptr, indices):
    for i in prange(n):
        src = offsets[i]
        dst = indptr[i]
        for q in range(indptr[i + 1] - indptr[i]):
            indices[dst + q] = buffer[src + q]


@njit(cache=True, parallel=True)
def max_displacement(pos, ref, n):
    """Largest distance any of the first ``n`` particles moved from ``ref``."""
    out = np.zeros(n)
    for i in prange(n):
        dx = pos[i, 0] - ref[i, 0]
        dy = pos[i, 1] - ref[i, 1]
        out[i] = dx * dx + dy * dy
    return np.sqrt(out.max()) if n > 0 else 0.0


def build_csr(
    pos: np.ndarray, kind: np.ndarray, n: int, cutoff: float, rows: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """CSR (indptr, indices) of all pairs closer than ``cutoff``; dummy rows are empty."""
    if n == 0:
        return np.zeros(1, np.int64), np.zeros(0, np.int32)
    p = pos[:n]
    lo = p.min(axis=0) - 1e-12
    hi = p.max(axis=0)
    inv_cell = 1.0 / cutoff
    nx = max(int((hi[0] - lo[0]) * inv_cell) + 1, 1)
    ny = max(int((hi[1] - lo[1]) * inv_cell) + 1, 1)
    cell_start, order, cell_of = _bin_particles(pos, n, lo[0], lo[1], inv_cell, nx, ny)
    bounds = np.empty(n, np.int64)
    _candidate_bounds(kind, n, cell_start, cell_of, nx, ny, bounds)
    offsets = np.zeros(n + 1, np.int64)
    np.cumsum(bounds, out=offsets[1:])
    buffer = np.empty(offsets[-1], np.int32)
    counts = np.zeros(n, np.int64)
    sorted_pos = pos[order]
    if rows is None:
        rows = np.flatnonzero(kind[:n] != _DUMMY)
    _gather_neighbours(
        pos,
        sorted_pos,
        rows,
        cell_start,
        order,
        cell_of,
        nx,
        ny,
        cutoff * cutoff,
        offsets,
        buffer,
        counts,
    )
    indptr = np.zeros(n + 1, np.int64)
    np.cumsum(counts, out=indptr[1:])
    indices = np.empty(indptr[-1], np.int32)
    _compact(n, offsets, buffer, indptr, indices)
    return indptr, indices


class NeighbourList:
    """A Verlet neighbour list reused across steps while the skin covers the motion."""

    def __init__(self, cutoff: float, skin: float) -> None:
        if cutoff <= 0 or skin < 0:
            raise ValueError("cutoff must be > 0 and skin >= 0")
        self.cutoff = float(cutoff)
        self.skin = float(skin)
        self.indptr = np.zeros(1, np.int64)
        self.indices = np.zeros(0, np.int32)
        self._reference = np.zeros((0, 2))
        self._n = -1
        self.builds = 0
        #: rows of the list: every non-dummy particle, and the fluid ones.  Parallel loops run
        #: over these (not over 0..n), so each thread gets an equal share of the real work
        #: instead of one thread getting all the empty dummy rows.
        self.rows = np.zeros(0, np.int64)
        self.fluid_rows = np.zeros(0, np.int64)

    def invalidate(self) -> None:
        """Force a rebuild at the next :meth:`update` (the particle set changed)."""
        self._n = -1

    def needs_rebuild(self, state: ParticleState) -> bool:
        if state.n != self._n:
            return True
        return 2.0 * max_displacement(state.position, self._reference, state.n) > self.skin

    def update(self, state: ParticleState) -> bool:
        """Rebuild if needed; returns whether it did."""
        if not self.needs_rebuild(state):
            return False
        kind = state.kind[: state.n]
        self.rows = np.flatnonzero(kind != Kind.DUMMY)
        self.fluid_rows = np.flatnonzero(kind == Kind.FLUID)
        self.indptr, self.indices = build_csr(
            state.position, state.kind, state.n, self.cutoff + self.skin, self.rows
        )
        self._reference = state.position[: state.n].copy()
        self._n = state.n
        self.builds += 1
        return True

    @property
    def n_pairs(self) -> int:
        return int(self.indptr[-1])
