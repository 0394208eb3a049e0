"""Neighbour search: cell lists per size level turned into a CSR Verlet list with a skin.

The list holds, for every non-dummy particle i, every particle j with
``r_ij < (support_ratio + skin_ratio) h_ij``, where ``h_ij = pair_h(h_i, h_j)`` is the pair's
smoothing length (one h for all, or per particle: the smoothing component decides).  So a fine
particle among fine ones lists about as many neighbours as in a uniform fine run, and the list
is symmetric (the pair rule is).  Particles are binned into *levels* of smoothing length (each
level spans a factor 2 in h), each with its own cell grid of the level's largest cutoff; a row
scans, on every level, the cells that can hold a particle within its pair cutoff (PySPH's
stratified search, SPHinXsys' cell lists per resolution).  With one h there is one level and a
3 x 3 stencil.

The list is reused while no particle has moved more than half the smallest skin
(``skin_ratio x min h``) since it was built, and rebuilt after any change of the particle set.
Every operator of a step iterates over this one list.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numba import njit, prange

from mpsframe.jit import pair_function
from mpsframe.state import Kind, ParticleState

_DUMMY = np.int8(Kind.DUMMY)
#: At most this many size levels (a factor 2 in h each).
MAX_LEVELS = 8


@pair_function  # passed to jitted loops: a stable identity keeps numba's disk cache valid
def same_h(h_i, h_j):
    """The pair rule of one smoothing length for all."""
    return h_i


@pair_function
def larger_h(h_i, h_j):
    """max(h_i, h_j): the list cutoff that covers any pair rule and each particle's own h."""
    return h_i if h_i >= h_j else h_j


@njit(cache=True, parallel=True)
def limit_slope(pos, h_own, rows, indptr, indices, slope, out):
    """h_i = max(h_own_i, max_j (h_own_j - slope r_ij)) over i's listed neighbours: no
    particle's h lies more than ``slope`` per unit distance below a neighbour's own."""
    out[:] = h_own
    for q in prange(rows.shape[0]):
        i = rows[q]
        best = h_own[i]
        for k in range(indptr[i], indptr[i + 1]):
            j = indices[k]
            if h_own[j] <= best:
                continue
            dx = pos[j, 0] - pos[i, 0]
            dy = pos[j, 1] - pos[i, 1]
            v = h_own[j] - slope * np.sqrt(dx * dx + dy * dy)
            if v > best:
                best = v
        out[i] = best


@njit(cache=True)
def _levels(h, n, max_levels):
    """Level of each particle (0: the largest h) and each level's largest h."""
    hmax = 0.0
    for i in range(n):
        hmax = max(hmax, h[i])
    level = np.empty(n, np.int64)
    top = np.zeros(max_levels)
    for i in range(n):
        k = int(np.floor(np.log2(hmax / h[i]) + 1e-9))
        k = min(max(k, 0), max_levels - 1)
        level[i] = k
        top[k] = max(top[k], h[i])
    return level, top


@njit(cache=True)
def _bin_particles(pos, n, level, x0, y0, inv_cell, nx, ny, cell_offset):
    """Counting sort of particles into the cells of their level: (cell_start, order, cell)."""
    n_cells = cell_offset[-1]
    cell_of = np.empty(n, np.int64)
    counts = np.zeros(n_cells + 1, np.int64)
    for i in range(n):
        k = level[i]
        cx = min(max(int((pos[i, 0] - x0) * inv_cell[k]), 0), nx[k] - 1)
        cy = min(max(int((pos[i, 1] - y0) * inv_cell[k]), 0), ny[k] - 1)
        c = cell_offset[k] + cy * nx[k] + cx
        cell_of[i] = c
        counts[c + 1] += 1
    for c in range(n_cells):
        counts[c + 1] += counts[c]
    cursor = counts[:-1].copy()
    order = np.empty(n, np.int64)
    for i in range(n):
        c = cell_of[i]
        order[cursor[c]] = i
        cursor[c] += 1
    return counts, order


@njit(cache=True, inline="always")
def _stencil(xi, yi, hi, k, x0, y0, inv_cell, nx, ny, top, factor, pair_h):
    """Cell range (cx0, cx1, cy0, cy1) of level k that holds every pair partner of a particle
    at (xi, yi) with smoothing length hi."""
    reach = factor * pair_h(hi, top[k])
    m = int(np.ceil(reach * inv_cell[k]))
    cx = min(max(int((xi - x0) * inv_cell[k]), 0), nx[k] - 1)
    cy = min(max(int((yi - y0) * inv_cell[k]), 0), ny[k] - 1)
    return max(cx - m, 0), min(cx + m, nx[k] - 1), max(cy - m, 0), min(cy + m, ny[k] - 1)


@njit(cache=True, parallel=True)
def _candidate_bounds(
    pos, h, rows, cell_start, x0, y0, inv_cell, nx, ny, cell_offset, top, factor, pair_h, bounds
):
    """Upper bound of each row's length: the particles in its stencil cells on every level."""
    for q in prange(rows.shape[0]):
        i = rows[q]
        m = 0
        for k in range(top.shape[0]):
            if top[k] == 0.0:
                continue
            cx0, cx1, cy0, cy1 = _stencil(
                pos[i, 0], pos[i, 1], h[i], k, x0, y0, inv_cell, nx, ny, top, factor, pair_h
            )
            for gy in range(cy0, cy1 + 1):
                base = cell_offset[k] + gy * nx[k]
                m += cell_start[base + cx1 + 1] - cell_start[base + cx0]
        bounds[i] = m


@njit(cache=True, parallel=True)
def _gather_neighbours(
    pos, h, sorted_pos, sorted_h, rows, cell_start, order, x0, y0, inv_cell, nx, ny,
    cell_offset, top, factor, pair_h, offsets, buffer, counts,
):  # fmt: skip
    """One distance pass: each row's neighbours into its slot of ``buffer``."""
    f2 = factor * factor
    for q in prange(rows.shape[0]):
        i = rows[q]
        xi = pos[i, 0]
        yi = pos[i, 1]
        hi = h[i]
        p = offsets[i]
        for k in range(top.shape[0]):
            if top[k] == 0.0:
                continue
            cx0, cx1, cy0, cy1 = _stencil(
                xi, yi, hi, k, x0, y0, inv_cell, nx, ny, top, factor, pair_h
            )
            for gy in range(cy0, cy1 + 1):
                # the cells of one stencil row are contiguous in the sorted order
                base = cell_offset[k] + gy * nx[k]
                for s in range(cell_start[base + cx0], cell_start[base + cx1 + 1]):
                    dx = sorted_pos[s, 0] - xi
                    dy = sorted_pos[s, 1] - yi
                    hij = pair_h(hi, sorted_h[s])
                    j = order[s]
                    # branch-free compaction: about half the candidates are accepted, at
                    # random, so a jump would be mispredicted; the slot written for a rejected
                    # candidate is overwritten by the next (p - offsets[i] never exceeds the
                    # candidates seen, so it stays inside the row's range)
                    buffer[p] = j
                    p += (dx * dx + dy * dy < f2 * hij * hij) & (j != i)
        counts[i] = p - offsets[i]


@njit(cache=True, parallel=True)
def _compact(n, offsets, buffer, indptr, indices):
    for i in prange(n):
        src = offsets[i]
        dst = indptr[i]
        for q in range(indptr[i + 1] - indptr[i]):
            indices[dst + q] = buffer[src + q]


@njit(cache=True)
def _spread_bits(v):
    """The bits of a 16-bit integer spread to the even positions (for a Morton code)."""
    v &= 0xFFFF
    v = (v | (v << 8)) & 0x00FF00FF
    v = (v | (v << 4)) & 0x0F0F0F0F
    v = (v | (v << 2)) & 0x33333333
    v = (v | (v << 1)) & 0x55555555
    return v


@njit(cache=True)
def bounding_box(pos, n):
    """(x_min, y_min, x_max, y_max) of the first ``n`` positions (numpy's axis-0 min and max of
    an (n, 2) array took 0.2 ms of every neighbour build)."""
    x0 = x1 = pos[0, 0]
    y0 = y1 = pos[0, 1]
    for i in range(1, n):
        x0 = min(x0, pos[i, 0])
        x1 = max(x1, pos[i, 0])
        y0 = min(y0, pos[i, 1])
        y1 = max(y1, pos[i, 1])
    return x0, y0, x1, y1


@njit(cache=True)
def morton_codes(pos, n, x0, y0, inv_cell):
    """Z-order (Morton) code of each particle's cell: nearby particles get nearby codes."""
    out = np.empty(n, np.int64)
    for i in range(n):
        cx = min(max(int((pos[i, 0] - x0) * inv_cell), 0), 0xFFFF)
        cy = min(max(int((pos[i, 1] - y0) * inv_cell), 0), 0xFFFF)
        out[i] = _spread_bits(cx) | (_spread_bits(cy) << 1)
    return out


def spatial_order(pos: np.ndarray, n: int, cell: float) -> np.ndarray:
    """A permutation of the first ``n`` particles along a Z-order curve of cells of ``cell``
    (stable: particles of one cell keep their order)."""
    if n == 0:
        return np.zeros(0, np.int64)
    x0, y0, _, _ = bounding_box(pos, n)
    codes = morton_codes(pos, n, x0, y0, 1.0 / cell)
    return np.argsort(codes, kind="stable")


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
    pos: np.ndarray,
    kind: np.ndarray,
    n: int,
    h: np.ndarray,
    factor: float,
    pair_h,
    rows: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """CSR (indptr, indices) of all pairs closer than ``factor * pair_h(h_i, h_j)``; dummy
    rows are empty."""
    if n == 0:
        return np.zeros(1, np.int64), np.zeros(0, np.int32)
    x0, y0, x1, y1 = bounding_box(pos, n)
    lo = (x0 - 1e-12, y0 - 1e-12)
    hi = (x1, y1)
    level, top = _levels(h, n, MAX_LEVELS)
    # cells of half the level's largest cutoff: its 5 x 5 stencil holds 6.25 cutoff^2 of
    # candidates, 3 x 3 cells of the full cutoff 9 cutoff^2
    cell = np.where(top > 0, 0.5 * factor * top, 1.0)
    inv_cell = 1.0 / cell
    nx = np.where(top > 0, ((hi[0] - lo[0]) * inv_cell).astype(np.int64) + 1, 0)
    ny = np.where(top > 0, ((hi[1] - lo[1]) * inv_cell).astype(np.int64) + 1, 0)
    cell_offset = np.zeros(MAX_LEVELS + 1, np.int64)
    np.cumsum(nx * ny, out=cell_offset[1:])
    cell_start, order = _bin_particles(pos, n, level, lo[0], lo[1], inv_cell, nx, ny, cell_offset)
    if rows is None:
        rows = np.flatnonzero(kind[:n] != _DUMMY)
    bounds = np.zeros(n, np.int64)
    _candidate_bounds(
        pos, h, rows, cell_start, lo[0], lo[1], inv_cell, nx, ny, cell_offset, top, factor,
        pair_h, bounds,
    )  # fmt: skip
    offsets = np.zeros(n + 1, np.int64)
    np.cumsum(bounds, out=offsets[1:])
    buffer = np.empty(offsets[-1], np.int32)
    counts = np.zeros(n, np.int64)
    _gather_neighbours(
        pos, h, pos[order], h[order], rows, cell_start, order, lo[0], lo[1], inv_cell, nx,
        ny, cell_offset, top, factor, pair_h, offsets, buffer, counts,
    )  # fmt: skip
    indptr = np.zeros(n + 1, np.int64)
    np.cumsum(counts, out=indptr[1:])
    indices = np.empty(indptr[-1], np.int32)
    _compact(n, offsets, buffer, indptr, indices)
    return indptr, indices


class PairValues:
    """Per listed pair, at the positions of the last number-density pass: the distance r_ij
    (-1 beyond the pair's support), w(r_ij, h_ij) and h_ij (arrays aligned with ``indices``).

    One kernel evaluation per pair and step then serves the number density, the PPE and the
    pressure gradient, which all work at the predicted positions.
    """

    def __init__(self) -> None:
        self.r = np.zeros(0)
        self.w = np.zeros(0)
        self.h = np.zeros(0)

    def ensure(self, pairs: int) -> None:
        if self.r.shape[0] < pairs:
            size = int(pairs * 1.2) + 16
            self.r, self.w, self.h = np.zeros(size), np.zeros(size), np.zeros(size)


class NeighbourList:
    """A Verlet neighbour list with per-pair cutoffs, reused while the skin covers the motion.

    ``support_ratio``: kernel support / h; ``skin_ratio``: skin / h (the skin of a pair is
    ``skin_ratio h_ij``, so it scales with the pair's size); ``pair_h``: the smoothing
    component's jitted pair rule; ``smoothing_length``: each particle's own h from its
    diameter; ``slope``: the transition rule (h_i >= h_j - slope r_ij, applied at every
    build); ``own_density``: the number density uses h_i, so the list covers 2 h_i too (its
    cutoff uses max(h_i, h_j)).
    """

    def __init__(
        self,
        support_ratio: float,
        skin_ratio: float,
        pair_h,
        smoothing_length: Callable[[np.ndarray], np.ndarray],
        slope: float = 0.0,
        own_density: bool = False,
    ) -> None:
        if support_ratio <= 0 or skin_ratio < 0 or slope < 0:
            raise ValueError("support_ratio must be > 0, skin_ratio and slope >= 0")
        self.support_ratio = float(support_ratio)
        self.skin_ratio = float(skin_ratio)
        self.pair_h = pair_h
        self.list_pair_h = larger_h if own_density else pair_h
        self.smoothing_length = smoothing_length
        self.slope = float(slope)
        self.own_density = bool(own_density)
        self.h_own = np.zeros(0)
        self.indptr = np.zeros(1, np.int64)
        self.indices = np.zeros(0, np.int32)
        #: smoothing length of every particle at the last build (its pair rule gives h_ij)
        self.h = np.zeros(0)
        self._reference = np.zeros((0, 2))
        self._n = -1
        self._skin_min = 0.0
        self.builds = 0
        #: times the particle set (and so h) changed
        self.set_changes = 0
        #: rows of the list: every non-dummy particle, and the fluid ones.  Parallel loops run
        #: over these (not over 0..n), so each thread gets an equal share of the real work
        #: instead of one thread getting all the empty dummy rows.
        self.rows = np.zeros(0, np.int64)
        self.fluid_rows = np.zeros(0, np.int64)
        #: the pair values the number density stores (read by the PPE and the gradient)
        self.values = PairValues()

    @classmethod
    def single(cls, cutoff: float, skin: float = 0.0) -> NeighbourList:
        """A list of one cutoff for every pair (``cutoff + skin``): for tests and scripts."""
        return cls(1.0, skin / cutoff, same_h, lambda d: np.full(d.shape[0], float(cutoff)))

    def invalidate(self) -> None:
        """Force a rebuild at the next :meth:`update` (the particle set changed)."""
        self._n = -1

    def cell_size(self, state: ParticleState) -> float:
        """The smallest pair cutoff the state's particles can have: a cell that holds a few
        particles (for ordering them in memory; from the state alone, so that a resumed run
        orders them as the uninterrupted one did)."""
        if state.n == 0:
            return 1.0
        return self.factor * float(np.min(self.smoothing_length(state.diameter[: state.n])))

    @property
    def factor(self) -> float:
        """List cutoff / h_ij."""
        return self.support_ratio + self.skin_ratio

    def needs_rebuild(self, state: ParticleState) -> bool:
        if state.n != self._n:
            return True
        return 2.0 * max_displacement(state.position, self._reference, state.n) > self._skin_min

    def update(self, state: ParticleState) -> bool:
        """Rebuild if needed; returns whether it did."""
        if not self.needs_rebuild(state):
            return False
        n = state.n
        kind = state.kind[:n]
        if n != self._n:
            self.h_own = np.ascontiguousarray(self.smoothing_length(state.diameter[:n]), float)
            self.set_changes += 1
        self.rows = np.flatnonzero(kind != Kind.DUMMY)
        self.fluid_rows = np.flatnonzero(kind == Kind.FLUID)
        pos, rule = state.position, self.list_pair_h
        self.indptr, self.indices = build_csr(
            pos, state.kind, n, self.h_own, self.factor, rule, self.rows
        )
        self.h = self.h_own
        if self.slope > 0 and n and self.h_own.min() < self.h_own.max():
            h = np.empty(n)
            limit_slope(pos, self.h_own, self.rows, self.indptr, self.indices, self.slope, h)
            if (h != self.h_own).any():
                self.h = h
                self.indptr, self.indices = build_csr(
                    pos, state.kind, n, h, self.factor, rule, self.rows
                )
        self._skin_min = self.skin_ratio * float(self.h.min()) if n else 0.0
        self.values.ensure(self.n_pairs)
        self._reference = pos[:n].copy()
        self._n = n
        self.builds += 1
        return True

    @property
    def n_pairs(self) -> int:
        return int(self.indptr[-1])
