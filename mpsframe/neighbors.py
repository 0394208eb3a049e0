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
def _count_neighbours(pos, kind, n, cell_start, order, cell_of, nx, ny, cutoff2, counts):
    for i in prange(n):
        if kind[i] == _DUMMY:
            counts[i] = 0
            continue
        c = cell_of[i]
        cx = c % nx
        cy = c // nx
        m = 0
        for gy in range(max(cy - 1, 0), min(cy + 2, ny)):
            for gx in range(max(cx - 1, 0), min(cx + 2, nx)):
                g = gy * nx + gx
                for k in range(cell_start[g], cell_start[g + 1]):
                    j = order[k]
                    if j == i:
                        continue
                    dx = pos[j, 0] - pos[i, 0]
                    dy = pos[j, 1] - pos[i, 1]
                    if dx * dx + dy * dy < cutoff2:
                        m += 1
        counts[i] = m


@njit(cache=True, parallel=True)
def _fill_neighbours(pos, kind, n, cell_start, order, cell_of, nx, ny, cutoff2, indptr, indices):
    for i in prange(n):
        if kind[i] == _DUMMY:
            continue
        c = cell_of[i]
        cx = c % nx
        cy = c // nx
        p = indptr[i]
        for gy in range(max(cy - 1, 0), min(cy + 2, ny)):
            for gx in range(max(cx - 1, 0), min(cx + 2, nx)):
                g = gy * nx + gx
                for k in range(cell_start[g], cell_start[g + 1]):
                    j = order[k]
                    if j == i:
                        continue
                    dx = pos[j, 0] - pos[i, 0]
                    dy = pos[j, 1] - pos[i, 1]
                    if dx * dx + dy * dy < cutoff2:
                        indices[p] = j
                        p += 1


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
    pos: np.ndarray, kind: np.ndarray, n: int, cutoff: float
) -> tuple[np.ndarray, np.ndarray]:
    """CSR (indptr, indices) of all pairs closer than ``cutoff``; dummy rows are empty."""
    if n == 0:
        return np.zeros(1, np.int64), np.zeros(0, np.int64)
    p = pos[:n]
    lo = p.min(axis=0) - 1e-12
    hi = p.max(axis=0)
    inv_cell = 1.0 / cutoff
    nx = max(int((hi[0] - lo[0]) * inv_cell) + 1, 1)
    ny = max(int((hi[1] - lo[1]) * inv_cell) + 1, 1)
    cell_start, order, cell_of = _bin_particles(pos, n, lo[0], lo[1], inv_cell, nx, ny)
    counts = np.empty(n, np.int64)
    c2 = cutoff * cutoff
    _count_neighbours(pos, kind, n, cell_start, order, cell_of, nx, ny, c2, counts)
    indptr = np.zeros(n + 1, np.int64)
    np.cumsum(counts, out=indptr[1:])
    indices = np.empty(indptr[-1], np.int64)
    _fill_neighbours(pos, kind, n, cell_start, order, cell_of, nx, ny, c2, indptr, indices)
    return indptr, indices


class NeighbourList:
    """A Verlet neighbour list reused across steps while the skin covers the motion."""

    def __init__(self, cutoff: float, skin: float) -> None:
        if cutoff <= 0 or skin < 0:
            raise ValueError("cutoff must be > 0 and skin >= 0")
        self.cutoff = float(cutoff)
        self.skin = float(skin)
        self.indptr = np.zeros(1, np.int64)
        self.indices = np.zeros(0, np.int64)
        self._reference = np.zeros((0, 2))
        self._n = -1
        self.builds = 0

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
        self.indptr, self.indices = build_csr(
            state.position, state.kind, state.n, self.cutoff + self.skin
        )
        self._reference = state.position[: state.n].copy()
        self._n = state.n
        self.builds += 1
        return True

    @property
    def n_pairs(self) -> int:
        return int(self.indptr[-1])
