"""Deflated conjugate gradients with a geometric coarse space (the ``cg`` solver's option).

Jacobi-preconditioned CG on the PPE needs about L/l0 iterations: the smooth, domain-wide
pressure modes converge last.  Deflation removes them exactly: the unknowns are grouped into
square aggregates of side ``H`` (a few l0) and Z, the piecewise-constant indicator of the
aggregates, spans the deflation space.  With E = Z^T A Z (small, dense, Cholesky-factored each
step) and P = I - A Z E^-1 Z^T, CG solves P A x~ = P b and the solution is
x = x~ + Z E^-1 Z^T (b - A x~) (Tang, Nabben, Vuik & Erlangga, J. Sci. Comput. 39, 2009).
P A = A P^T, so the recursive residual is the true residual of the final x.  The aggregates
are numbered row by row of their cells (column by column if the columns are shorter), so E is
banded (an aggregate couples only with its neighbours, at most one row of cells away): its
Cholesky factor is banded too, and each
iteration costs one SpMV plus O(n) aggregate sums and an O(n_coarse x band) triangular solve
(a dense factor grew as n_coarse^3 per step and n_coarse^2 per iteration, which is what made
L/80 and finer slow).
"""

from __future__ import annotations

import numpy as np
from mpsframe_plugins.solvers_common import (
    cg_direction,
    cg_update,
    diagonal_inverse,
    matvec_dot,
    residual,
)
from numba import njit, prange


@njit(cache=True)
def aggregate_of(coords, side):
    """Aggregates of the unknowns (square cells of ``side``), numbered compactly row by row of
    cells, or column by column if that is shorter (so that the coarse matrix has a narrow
    band): (aggregate of each unknown, number of aggregates, cell column and row of each
    unknown, aggregate of each cell or -1, cells per row)."""
    n = coords.shape[0]
    x0 = coords[:, 0].min()
    y0 = coords[:, 1].min()
    nx = int((coords[:, 0].max() - x0) / side) + 1
    ny = int((coords[:, 1].max() - y0) / side) + 1
    cx = np.empty(n, np.int64)
    cy = np.empty(n, np.int64)
    used = np.full(nx * ny, -1, np.int64)
    for i in range(n):
        cx[i] = int((coords[i, 0] - x0) / side)
        cy[i] = int((coords[i, 1] - y0) / side)
        used[cy[i] * nx + cx[i]] = 0
    # number along the shorter side first: the band of E is then about reach x that side
    nc = 0
    columns_first = ny < nx
    for t in range(nx * ny):
        c = (t % ny) * nx + t // ny if columns_first else t
        if used[c] == 0:
            used[c] = nc
            nc += 1
    agg = np.empty(n, np.int64)
    for i in range(n):
        agg[i] = used[cy[i] * nx + cx[i]]
    return agg, nc, cx, cy, used, nx


@njit(cache=True, parallel=True)
def _az_rows(indptr, indices, data, cx, cy, cell_aggregate, nx, reach, az_cols, az_vals):
    """Row i of A Z: the sums of A_ij over each aggregate its columns j fall in, in slot
    (dy + reach) (2 reach + 1) + dx + reach for the cell offset (dx, dy) of j from i: an
    address, not a search (a search over the row's aggregates cost 5 SpMVs).  Slots of cells
    without unknowns hold aggregate 0 with the value 0.  Returns the largest offset met: if it
    exceeds ``reach`` (aggregates smaller than the coupling distance) the rows are incomplete
    and the caller repeats with that reach."""
    width = 2 * reach + 1
    n_cells = cell_aggregate.shape[0]
    n = indptr.shape[0] - 1
    far = np.zeros(n, np.int64)
    for i in prange(n):
        for q in range(width * width):
            az_vals[i, q] = 0.0
            col = cx[i] + q % width - reach
            c = (cy[i] + q // width - reach) * nx + col
            a = cell_aggregate[c] if 0 <= c < n_cells and 0 <= col < nx else -1
            az_cols[i, q] = a if a >= 0 else 0
        m = 0
        for k in range(indptr[i], indptr[i + 1]):
            j = indices[k]
            dx = cx[j] - cx[i]
            dy = cy[j] - cy[i]
            m = max(m, abs(dx), abs(dy))
            if m <= reach:
                az_vals[i, (dy + reach) * width + dx + reach] += data[k]
        far[i] = m
    return far.max() if n > 0 else 0


@njit(cache=True)
def _coarse_band(agg, az_cols, az_vals):
    """The half bandwidth of E = Z^T A Z: the largest aggregate-index distance coupled."""
    band = 0
    for i in range(agg.shape[0]):
        for q in range(az_cols.shape[1]):
            if az_vals[i, q] != 0.0:
                band = max(band, abs(agg[i] - az_cols[i, q]))
    return band


@njit(cache=True)
def _coarse_matrix(agg, az_cols, az_vals, nc, band):
    """E's lower band: e[a, k] = E[a, a - k], k = 0..band."""
    e = np.zeros((nc, band + 1))
    for i in range(agg.shape[0]):
        a = agg[i]
        for q in range(az_cols.shape[1]):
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
def _coarse_solve(chol, c):
    """Solve (L L^T) e = c with the band factor L."""
    nc, w = chol.shape
    band = w - 1
    e = c.copy()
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
def _restrict(v, agg, nc):
    c = np.zeros(nc)
    for i in range(v.shape[0]):
        c[agg[i]] += v[i]
    return c


@njit(cache=True, parallel=True)
def _subtract_az(w, az_cols, az_vals, e, p):
    """w <- w - (A Z) e; returns p . w (the CG's dot product, in the same pass)."""
    pw = 0.0
    for i in prange(w.shape[0]):
        s = 0.0
        for q in range(az_cols.shape[1]):
            s += az_vals[i, q] * e[az_cols[i, q]]
        w[i] -= s
        pw += p[i] * w[i]
    return pw


@njit(cache=True)
def _deflate(w, agg, nc, az_cols, az_vals, chol, p):
    """w <- (I - A Z E^-1 Z^T) w; returns p . w."""
    e = _coarse_solve(chol, _restrict(w, agg, nc))
    return _subtract_az(w, az_cols, az_vals, e, p)


@njit(cache=True)
def _deflated_cg(
    indptr, indices, data, b, x, tol, maxiter, agg, nc, az_cols, az_vals, chol
):
    n = b.shape[0]
    bnorm = np.sqrt(np.dot(b, b))
    if bnorm == 0.0:
        x[:] = 0.0
        return 0, 0.0
    dinv = diagonal_inverse(indptr, indices, data, n)
    r = np.empty(n)
    residual(indptr, indices, data, x, b, r)
    rr = _deflate(r, agg, nc, az_cols, az_vals, chol, r)
    it = 0
    if np.sqrt(rr) > tol * bnorm:
        y = r * dinv
        p = y.copy()
        w = np.empty(n)
        ry = np.dot(r, y)
        while it < maxiter:
            matvec_dot(indptr, indices, data, p, w)
            pw = _deflate(w, agg, nc, az_cols, az_vals, chol, p)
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
    c = _restrict(b, agg, nc)
    for i in range(n):
        for q in range(az_cols.shape[1]):
            c[az_cols[i, q]] -= az_vals[i, q] * x[i]
    e = _coarse_solve(chol, c)
    for i in range(n):
        x[i] += e[agg[i]]
    return it, np.sqrt(rr) / bnorm


class DeflationSpace:
    """The aggregates and factored coarse matrix of one PPE matrix."""

    def __init__(self, indptr, indices, data, coords, side: float) -> None:
        n = coords.shape[0]
        self.agg, self.nc, cx, cy, cell_aggregate, nx = aggregate_of(coords, side)
        reach = 1  # aggregates at least as wide as the coupling distance (the default)
        while True:
            slots = (2 * reach + 1) ** 2
            self.az_cols = np.empty((n, slots), np.int64)
            self.az_vals = np.empty((n, slots))
            needed = _az_rows(
                indptr, indices, data, cx, cy, cell_aggregate, nx, reach, self.az_cols,
                self.az_vals,
            )  # fmt: skip
            if needed <= reach:
                break
            reach = int(needed)
        band = _coarse_band(self.agg, self.az_cols, self.az_vals)
        e = _coarse_matrix(self.agg, self.az_cols, self.az_vals, self.nc, band)
        self.chol = _band_cholesky(e)

    def solve(self, indptr, indices, data, b, x, tol, maxiter):
        return _deflated_cg(
            indptr,
            indices,
            data,
            b,
            x,
            tol,
            maxiter,
            self.agg,
            self.nc,
            self.az_cols,
            self.az_vals,
            self.chol,
        )
