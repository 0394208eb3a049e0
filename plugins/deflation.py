"""Deflated conjugate gradients with a geometric coarse space (the ``cg`` solver's option).

Jacobi-preconditioned CG on the PPE needs about L/l0 iterations: the smooth, domain-wide
pressure modes converge last.  Deflation removes them exactly: the unknowns are grouped into
square aggregates of side ``H`` (a few l0) and Z, the piecewise-constant indicator of the
aggregates, spans the deflation space.  With E = Z^T A Z (small, dense, Cholesky-factored each
step) and P = I - A Z E^-1 Z^T, CG solves P A x~ = P b and the solution is
x = x~ + Z E^-1 Z^T (b - A x~) (Tang, Nabben, Vuik & Erlangga, J. Sci. Comput. 39, 2009).
P A = A P^T, so the recursive residual is the true residual of the final x.  Each iteration
costs one SpMV plus O(n) aggregate sums and an (n_coarse^2) triangular solve.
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

#: An aggregate side of at least the kernel support keeps each row within 3 x 3 aggregates.
MAX_AGGREGATES_PER_ROW = 16


@njit(cache=True)
def aggregate_of(coords, side):
    """Aggregate index of every unknown (square cells of ``side``), compactly numbered."""
    n = coords.shape[0]
    x0 = coords[:, 0].min()
    y0 = coords[:, 1].min()
    nx = int((coords[:, 0].max() - x0) / side) + 1
    ny = int((coords[:, 1].max() - y0) / side) + 1
    cell_id = np.full(nx * ny, -1, np.int64)
    agg = np.empty(n, np.int64)
    nc = 0
    for i in range(n):
        c = int((coords[i, 1] - y0) / side) * nx + int((coords[i, 0] - x0) / side)
        if cell_id[c] < 0:
            cell_id[c] = nc
            nc += 1
        agg[i] = cell_id[c]
    return agg, nc


@njit(cache=True, parallel=True)
def _az_rows(indptr, indices, data, agg, az_cols, az_vals, az_len):
    """Row i of A Z: the sums of A_ij over each aggregate its columns j fall in."""
    for i in prange(indptr.shape[0] - 1):
        m = 0
        for k in range(indptr[i], indptr[i + 1]):
            a = agg[indices[k]]
            q = 0
            while q < m and az_cols[i, q] != a:
                q += 1
            if q == m:
                if m == az_cols.shape[1]:
                    m = -1
                    break
                az_cols[i, m] = a
                az_vals[i, m] = 0.0
                m += 1
            az_vals[i, q] += data[k]
        az_len[i] = m


@njit(cache=True)
def _coarse_matrix(agg, az_cols, az_vals, az_len, nc):
    e = np.zeros((nc, nc))
    for i in range(agg.shape[0]):
        a = agg[i]
        for q in range(az_len[i]):
            e[a, az_cols[i, q]] += az_vals[i, q]
    return e


@njit(cache=True)
def _coarse_solve(chol, c):
    """Solve (L L^T) e = c in place of a copy."""
    nc = c.shape[0]
    e = c.copy()
    for i in range(nc):
        s = e[i]
        for k in range(i):
            s -= chol[i, k] * e[k]
        e[i] = s / chol[i, i]
    for i in range(nc - 1, -1, -1):
        s = e[i]
        for k in range(i + 1, nc):
            s -= chol[k, i] * e[k]
        e[i] = s / chol[i, i]
    return e


@njit(cache=True)
def _restrict(v, agg, nc):
    c = np.zeros(nc)
    for i in range(v.shape[0]):
        c[agg[i]] += v[i]
    return c


@njit(cache=True, parallel=True)
def _subtract_az(w, az_cols, az_vals, az_len, e):
    for i in prange(w.shape[0]):
        s = 0.0
        for q in range(az_len[i]):
            s += az_vals[i, q] * e[az_cols[i, q]]
        w[i] -= s


@njit(cache=True)
def _deflate(w, agg, nc, az_cols, az_vals, az_len, chol):
    """w <- (I - A Z E^-1 Z^T) w."""
    e = _coarse_solve(chol, _restrict(w, agg, nc))
    _subtract_az(w, az_cols, az_vals, az_len, e)


@njit(cache=True)
def _deflated_cg(
    indptr, indices, data, b, x, tol, maxiter, agg, nc, az_cols, az_vals, az_len, chol
):
    n = b.shape[0]
    bnorm = np.sqrt(np.dot(b, b))
    if bnorm == 0.0:
        x[:] = 0.0
        return 0, 0.0
    dinv = diagonal_inverse(indptr, indices, data, n)
    r = np.empty(n)
    residual(indptr, indices, data, x, b, r)
    _deflate(r, agg, nc, az_cols, az_vals, az_len, chol)
    rr = np.dot(r, r)
    it = 0
    if np.sqrt(rr) > tol * bnorm:
        y = r * dinv
        p = y.copy()
        w = np.empty(n)
        ry = np.dot(r, y)
        while it < maxiter:
            matvec_dot(indptr, indices, data, p, w)
            _deflate(w, agg, nc, az_cols, az_vals, az_len, chol)
            pw = np.dot(p, w)
            if pw <= 0.0:
                break
            ry_new, rr = cg_update(ry / pw, p, w, x, r, y, dinv)
            it += 1
            if np.sqrt(rr) <= tol * bnorm:
                break
            cg_direction(ry_new / ry, p, y)
            ry = ry_new
    # x <- x + Z E^-1 Z^T (b - A x)
    t = np.empty(n)
    residual(indptr, indices, data, x, b, t)
    e = _coarse_solve(chol, _restrict(t, agg, nc))
    for i in range(n):
        x[i] += e[agg[i]]
    return it, np.sqrt(rr) / bnorm


class DeflationSpace:
    """The aggregates and factored coarse matrix of one PPE matrix."""

    def __init__(self, indptr, indices, data, coords, side: float) -> None:
        n = coords.shape[0]
        self.agg, self.nc = aggregate_of(coords, side)
        self.az_cols = np.empty((n, MAX_AGGREGATES_PER_ROW), np.int64)
        self.az_vals = np.empty((n, MAX_AGGREGATES_PER_ROW))
        self.az_len = np.empty(n, np.int64)
        _az_rows(indptr, indices, data, self.agg, self.az_cols, self.az_vals, self.az_len)
        if (self.az_len < 0).any():
            raise ValueError(
                f"deflation aggregates of side {side:g} m are smaller than the kernel support: "
                "a PPE row touches more than 16 of them; raise method.pressure.deflation_cell"
            )
        e = _coarse_matrix(self.agg, self.az_cols, self.az_vals, self.az_len, self.nc)
        self.chol = np.linalg.cholesky(e)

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
            self.az_len,
            self.chol,
        )
