"""Deflated conjugate gradients with a geometric coarse space (the ``cg`` solver's option).

Jacobi-preconditioned CG on the PPE needs about L/l0 iterations: the smooth, domain-wide
pressure modes converge last.  Deflation removes them exactly: the unknowns are grouped into
square aggregates of side ``H`` (a few l0; split where the particles are smaller,
:mod:`deflation_partition`) and Z, the piecewise-constant indicator of the aggregates, spans
the deflation space.  With E = Z^T A Z (small, Cholesky-factored each step) and
P = I - A Z E^-1 Z^T, CG solves P A x~ = P b and the solution is
x = x~ + Z E^-1 Z^T (b - A x~) (Tang, Nabben, Vuik & Erlangga, J. Sci. Comput. 39, 2009).
P A = A P^T, so the recursive residual is the true residual of the final x.  The aggregates
are numbered along the shorter side of the grid first, so E is banded (an aggregate couples
only with its neighbours, at most a row of cells away): its Cholesky factor is banded too,
and each iteration costs one SpMV plus O(n) aggregate sums and an O(n_coarse x band)
triangular solve (a dense factor grew as n_coarse^3 per step and n_coarse^2 per iteration,
which is what made L/80 and finer slow).  The rows of A Z (a few aggregates each) are built
once per solve and used by every iteration.
"""

from __future__ import annotations

import numpy as np
from mpsframe_plugins.deflation_partition import MAX_SPLIT, partition
from mpsframe_plugins.solvers_common import (
    cg_direction,
    cg_update,
    diagonal_inverse,
    matvec_dot,
    residual,
)
from numba import get_num_threads, njit, prange


@njit(cache=True)
def _neighbours(cell, i, shape, reach, offset, out):
    """out[s] <- the storage index of the s-th cell within ``reach`` of unknown i's cell, or
    -1 outside the grid; s counts the offsets in storage order (axis 0 fastest), stepped as
    an odometer (``offset``: work array of one per axis; no divisions)."""
    d = len(shape)
    for a in range(d):
        offset[a] = -reach
    for s in range(out.shape[0]):
        c = 0
        inside = True
        for a in range(d - 1, -1, -1):
            at = cell[i, a] + offset[a]
            inside &= (at >= 0) & (at < shape[a])
            c = c * shape[a] + at
        out[s] = c if inside else -1
        a = 0
        while a < d:
            offset[a] += 1
            if offset[a] <= reach:
                break
            offset[a] = -reach
            a += 1


@njit(cache=True, parallel=True)
def _row_slots(indptr, cell, shape, first, reach, blocks, slots, split):
    """slots[i] <- the slots row i of A Z needs: one per cell within ``reach`` of its own (the
    empty ones and those outside the grid too, as before cells were split); a row with a
    split cell among them (``split``) needs at most one per sub-block there and per nonzero."""
    n, d = cell.shape[0], len(shape)
    for blk in prange(blocks):
        offset = np.empty(d, np.int64)
        near = np.empty((2 * reach + 1) ** d, np.int64)
        for i in range(blk * n // blocks, (blk + 1) * n // blocks):
            _neighbours(cell, i, shape, reach, offset, near)
            m = 0
            split[i] = False
            for c in near:
                sub_blocks = first[c + 1] - first[c] if c >= 0 else 0
                split[i] |= sub_blocks > 1
                m += max(1, sub_blocks)
            slots[i] = min(m, indptr[i + 1] - indptr[i]) if split[i] else m


@njit(cache=True, parallel=True)
def _az_rows(
    indptr, indices, data, agg, nc, cell, shape, first, block_aggregate, reach, blocks, split,
    az_len, az_cols, az_vals,
):  # fmt: skip
    """The rows of A Z: per row the aggregates its columns j fall in and the sums of A_ij
    over each, found by an address, not a search.  A row whose neighbourhood is unsplit has
    a slot per cell offset within ``reach`` (in storage order): the (2 reach + 1)^d slots, the
    order and the sums it had before cells were split (empty cells: aggregate 0 with value
    0).  A row beside split cells, which would need k^d slots per split cell and touches a
    few of them, gets one slot per aggregate it meets (``where``: each aggregate's slot, one
    array per block of rows, reset after each row), in the order met; ``az_len`` counts a
    row's slots.  ``shape`` is a tuple: d is known when compiled and the loops over it unroll.
    Returns the largest cell offset met: if it exceeds ``reach`` (cells smaller than the
    coupling distance) the rows are incomplete and the caller repeats with that reach."""
    n, d = cell.shape[0], len(shape)
    cells = (2 * reach + 1) ** d
    far = np.zeros(n, np.int64)
    for blk in prange(blocks):
        offset = np.empty(d, np.int64)
        near = np.empty(cells, np.int64)
        where = np.full(nc, -1, np.int64)
        for i in range(blk * n // blocks, (blk + 1) * n // blocks):
            if split[i]:
                far[i], az_len[i] = _met_row(
                    indptr, indices, data, agg, cell, shape, i, reach, where, az_cols, az_vals
                )
                continue
            _neighbours(cell, i, shape, reach, offset, near)
            for s in range(cells):
                c = near[s]
                filled = c >= 0 and first[c + 1] > first[c]
                az_cols[i, s] = block_aggregate[first[c]] if filled else 0
                az_vals[i, s] = 0.0
            far[i] = _cell_row(indptr, indices, data, cell, shape, i, reach, az_vals)
            az_len[i] = cells
    return far.max() if n > 0 else 0


@njit(cache=True)
def _cell_row(indptr, indices, data, cell, shape, i, reach, az_vals):
    """az_vals[i, s] += A_ij for the slot s of j's cell offset from i's (a row whose
    neighbourhood is unsplit); returns the largest offset met (beyond ``reach`` nothing more
    is added)."""
    width = 2 * reach + 1
    m = 0
    for k in range(indptr[i], indptr[i + 1]):
        j = indices[k]
        s = 0
        for a in range(len(shape) - 1, -1, -1):
            step = cell[j, a] - cell[i, a]
            m = max(m, abs(step))
            s = s * width + step + reach
        if m <= reach:
            az_vals[i, s] += data[k]
    return m


@njit(cache=True)
def _met_row(indptr, indices, data, agg, cell, shape, i, reach, where, az_cols, az_vals):
    """Row i with one slot per aggregate met (within ``reach``), in the order met; returns
    (the largest cell offset met, the row's slots).  ``where`` is -1 again on return."""
    end = 0
    m = 0
    for k in range(indptr[i], indptr[i + 1]):
        j = indices[k]
        for a in range(len(shape)):
            m = max(m, abs(cell[j, a] - cell[i, a]))
        if m <= reach:
            a = agg[j]
            q = where[a]
            if q < 0:
                q = end
                where[a] = q
                az_cols[i, q] = a
                az_vals[i, q] = 0.0
                end += 1
            az_vals[i, q] += data[k]
    for q in range(end):
        where[az_cols[i, q]] = -1
    return m, end


class RowWork:
    """Work arrays of :func:`_az_rows` kept between solves (grown, never shrunk): arrays of a
    few slots per unknown allocated anew each step cost their page faults every time (1.4 ms
    for two of 1.4 MB on the development machine, where the whole A Z costs 1.1 ms)."""

    def __init__(self) -> None:
        self.cols = np.empty(0, np.int64)
        self.vals = np.empty(0)

    def arrays(self, n: int, width: int) -> tuple[np.ndarray, np.ndarray]:
        """(aggregates, values) of n rows of ``width`` slots, views of the work arrays."""
        if self.cols.shape[0] < n * width:
            size = n * width + n * width // 4
            self.cols, self.vals = np.empty(size, np.int64), np.empty(size)
        return self.cols[: n * width].reshape(n, width), self.vals[: n * width].reshape(n, width)


@njit(cache=True)
def _coarse_band(agg, az_len, az_cols, az_vals):
    """The half bandwidth of E = Z^T A Z: the largest aggregate-index distance coupled."""
    band = 0
    for i in range(agg.shape[0]):
        for q in range(az_len[i]):
            if az_vals[i, q] != 0.0:
                band = max(band, abs(agg[i] - az_cols[i, q]))
    return band


@njit(cache=True)
def _coarse_matrix(agg, az_len, az_cols, az_vals, nc, band):
    """E's lower band: e[a, k] = E[a, a - k], k = 0..band."""
    e = np.zeros((nc, band + 1))
    for i in range(agg.shape[0]):
        a = agg[i]
        for q in range(az_len[i]):
            b = az_cols[i, q]
            if b <= a and az_vals[i, q] != 0.0:
                e[a, a - b] += az_vals[i, q]
    return e


@njit(cache=True)
def _band_cholesky(e):
    """The band Cholesky factor L (E = L L^T) in E's lower-band storage, in place; raises if
    E is not positive definite."""
    nc, w = e.shape
    band = w - 1
    for i in range(nc):
        for j in range(max(0, i - band), i + 1):
            s = e[i, i - j]
            for k in range(max(0, i - band), j):
                s -= e[i, i - k] * e[j, j - k]
            if i == j:
                if s <= 0.0:
                    raise ValueError("the deflation's coarse matrix is not positive definite")
                e[i, 0] = np.sqrt(s)
            else:
                e[i, i - j] = s / e[j, 0]
    return e


@njit(cache=True)
def _coarse_solve(chol, e):
    """Solve (L L^T) y = e in place with the band factor L."""
    nc, w = chol.shape
    band = w - 1
    for i in range(nc):
        s = e[i]
        for k in range(max(0, i - band), i):
            s -= chol[i, i - k] * e[k]
        e[i] = s / chol[i, 0]
    for i in range(nc - 1, -1, -1):
        s = e[i]
        for k in range(i + 1, min(nc, i + band + 1)):
            s -= chol[k, k - i] * e[k]
        e[i] = s / chol[i, 0]
    return e


@njit(cache=True)
def _restrict(v, agg, c):
    """c <- Z^T v: the sums of v over each aggregate."""
    c[:] = 0.0
    for i in range(v.shape[0]):
        c[agg[i]] += v[i]
    return c


@njit(cache=True, parallel=True)
def _subtract_az(w, az_len, az_cols, az_vals, e, p):
    """w <- w - (A Z) e; returns p . w (the CG's dot product, in the same pass)."""
    pw = 0.0
    for i in prange(w.shape[0]):
        s = 0.0
        for q in range(az_len[i]):
            s += az_vals[i, q] * e[az_cols[i, q]]
        w[i] -= s
        pw += p[i] * w[i]
    return pw


@njit(cache=True)
def _deflate(w, agg, az_len, az_cols, az_vals, chol, p, c):
    """w <- (I - A Z E^-1 Z^T) w; returns p . w (``c``: a work array of one value per
    aggregate)."""
    e = _coarse_solve(chol, _restrict(w, agg, c))
    return _subtract_az(w, az_len, az_cols, az_vals, e, p)


@njit(cache=True)
def _deflated_cg(
    indptr, indices, data, b, x, tol, maxiter, agg, nc, az_len, az_cols, az_vals, chol
):
    n = b.shape[0]
    bnorm = np.sqrt(np.dot(b, b))
    if bnorm == 0.0:
        x[:] = 0.0
        return 0, 0.0
    dinv = diagonal_inverse(indptr, indices, data, n)
    r = np.empty(n)
    c = np.empty(nc)
    residual(indptr, indices, data, x, b, r)
    rr = _deflate(r, agg, az_len, az_cols, az_vals, chol, r, c)
    it = 0
    if np.sqrt(rr) > tol * bnorm:
        y = r * dinv
        p = y.copy()
        w = np.empty(n)
        ry = np.dot(r, y)
        while it < maxiter:
            matvec_dot(indptr, indices, data, p, w)
            pw = _deflate(w, agg, az_len, az_cols, az_vals, chol, p, c)
            if pw <= 0.0:
                break
            ry_new, rr = cg_update(ry / pw, p, w, x, r, y, dinv)
            it += 1
            if np.sqrt(rr) <= tol * bnorm:
                break
            cg_direction(ry_new / ry, p, y)
            ry = ry_new
    # x <- x + Z E^-1 Z^T (b - A x), with Z^T A x = (A Z)^T x (A is symmetric): the rows of
    # A Z instead of one more SpMV
    _restrict(b, agg, c)
    for i in range(n):
        for q in range(az_len[i]):
            c[az_cols[i, q]] -= az_vals[i, q] * x[i]
    e = _coarse_solve(chol, c)
    for i in range(n):
        x[i] += e[agg[i]]
    return it, np.sqrt(rr) / bnorm


#: rows of A Z are gathered in this many blocks per thread (each with its own work arrays)
_BLOCKS_PER_THREAD = 4


class DeflationSpace:
    """The aggregates and factored coarse matrix of one PPE matrix.

    ``side`` is the cells' side and ``spacing`` the scene's particle spacing: a cell holding
    many more unknowns than (side / spacing)^d is split (:mod:`deflation_partition`);
    ``max_split`` = 1 gives the single-level cells.  ``work`` keeps the rows' arrays between
    solves (they are this space's until the next one is built with it)."""

    def __init__(
        self, indptr, indices, data, coords, side: float, spacing: float,
        max_split: int = MAX_SPLIT, work: RowWork | None = None,
    ) -> None:  # fmt: skip
        n, d = coords.shape
        expected = (side / spacing) ** d
        self.agg, self.nc, cell, shape, k, first, block_aggregate = partition(
            coords, side, expected, max_split
        )
        work = work or RowWork()
        blocks = min(n, _BLOCKS_PER_THREAD * get_num_threads())
        self.az_len = np.empty(n, np.int64)
        slots = np.empty(n, np.int64)
        split = np.zeros(n, np.bool_)
        shape = tuple(shape.tolist())  # d known when compiled
        reach = 1  # cells at least as wide as the coupling distance (the default)
        while True:
            width = (2 * reach + 1) ** d
            if k.max() > 1:
                _row_slots(indptr, cell, shape, first, reach, blocks, slots, split)
                width = int(slots.max())
            self.az_cols, self.az_vals = work.arrays(n, width)
            needed = _az_rows(
                indptr, indices, data, self.agg, self.nc, cell, shape, first, block_aggregate,
                reach, blocks, split, self.az_len, self.az_cols, self.az_vals,
            )  # fmt: skip
            if needed <= reach:
                break
            reach = int(needed)
        rows = (self.az_len, self.az_cols, self.az_vals)
        band = _coarse_band(self.agg, *rows)
        self.chol = _band_cholesky(_coarse_matrix(self.agg, *rows, self.nc, band))

    def solve(self, indptr, indices, data, b, x, tol, maxiter) -> tuple[int, float]:
        """Deflated CG from x in place: (iterations, recursive relative residual)."""
        return _deflated_cg(
            indptr, indices, data, b, x, tol, maxiter, self.agg, self.nc, self.az_len,
            self.az_cols, self.az_vals, self.chol,
        )  # fmt: skip
