"""Pressure solvers for the PPE (symmetric positive definite unless the Laplacian is fitted).

Every solver reports the true relative residual ||b - A x|| / ||b|| of the x it returns, and
converged when that is at most its ``tol`` (``solvers_common.solve_to_tolerance``: an
iteration whose recursive residual drifted restarts from x until the true one meets it or
``maxiter`` is spent).

``cg``: Jacobi-preconditioned conjugate gradients in numba (parallel SpMV and dot products fused
per iteration; the same algorithm as scipy's ``cg`` with ``M = diag(A)^-1``, without the Python
overhead per iteration).  ``bicgstab`` and ``direct`` use scipy, ``amg`` uses pyamg's smoothed
aggregation as a CG preconditioner whose hierarchy is reused over several steps.
"""

from __future__ import annotations

import numpy as np
from mpsframe_plugins.deflation import DeflationSpace, RowWork
from mpsframe_plugins.solvers_common import (
    cg_direction,
    cg_update,
    diagonal_inverse,
    matvec_dot,
    residual,
    solve_to_tolerance,
)
from numba import njit
from pydantic import Field

from mpsframe import hookimpl
from mpsframe.interfaces import Params, PressureSolver, SolveResult


class IterativeParams(Params):
    tol: float = Field(1e-8, gt=0, lt=1, description="relative residual ||b - Ax|| / ||b||")
    maxiter: int = Field(5000, gt=0, description="iteration limit per solve")
    warm_start: bool = Field(True, description="start from the previous step's pressure")


@njit(cache=True)
def jacobi_pcg(indptr, indices, data, b, x, tol, maxiter):
    """Solve A x = b in place (A SPD in CSR) by Jacobi-preconditioned CG.

    Returns (iterations, relative residual ||b - Ax|| / ||b||) of the recursive residual.
    """
    n = b.shape[0]
    bnorm = np.sqrt(np.dot(b, b))
    if bnorm == 0.0:
        x[:] = 0.0
        return 0, 0.0
    dinv = diagonal_inverse(indptr, indices, data, n)
    r = np.empty(n)
    rr = residual(indptr, indices, data, x, b, r)
    if np.sqrt(rr) <= tol * bnorm:
        return 0, np.sqrt(rr) / bnorm
    z = r * dinv
    p = z.copy()
    q = np.empty(n)
    rz = np.dot(r, z)
    it = 0
    while it < maxiter:
        pq = matvec_dot(indptr, indices, data, p, q)
        if pq <= 0.0:
            break
        alpha = rz / pq
        rz_new, rr = cg_update(alpha, p, q, x, r, z, dinv)
        it += 1
        if np.sqrt(rr) <= tol * bnorm:
            break
        cg_direction(rz_new / rz, p, z)
        rz = rz_new
    return it, np.sqrt(rr) / bnorm


def _start(x0: np.ndarray, n: int, warm: bool) -> np.ndarray:
    return np.array(x0, dtype=float) if warm and x0.shape[0] == n else np.zeros(n)


def _relative_residual(a, x, b) -> float:
    bn = float(np.linalg.norm(b))
    return float(np.linalg.norm(b - a @ x)) / bn if bn > 0 else 0.0


class CGParams(IterativeParams):
    deflation: bool = Field(
        True,
        description="deflate the smooth modes with a geometric coarse space (fewer iterations)",
    )
    deflation_cell: float = Field(
        4.5,
        ge=1.0,
        description="side of the deflation aggregates, in units of l0 (4.5: fewest "
        "milliseconds on the captured L/40 and L/160 systems, docs/benchmarks.md)",
    )


class ConjugateGradient(PressureSolver):
    """Jacobi-preconditioned CG in numba, deflated by aggregates of the unknowns (default)."""

    name = "cg"
    summary = "conjugate gradients + Jacobi (numba), deflated coarse space, warm start"
    Params = CGParams

    def __init__(self, params, context) -> None:
        super().__init__(params, context)
        self._work = RowWork()

    def solve(self, system, x0, structure_changed):
        p = self.params
        b, a = system.rhs, (system.indptr, system.indices, system.data)
        x = _start(x0, b.shape[0], p.warm_start)
        if p.deflation and b.shape[0] > 0:
            l0 = self.context.l0
            space = DeflationSpace(
                *a, system.coordinates, p.deflation_cell * l0, l0, work=self._work
            )
            run = lambda x, tol, left: space.solve(*a, b, x, tol, left)[0]  # noqa: E731
        else:
            run = lambda x, tol, left: jacobi_pcg(*a, b, x, tol, left)[0]  # noqa: E731
        it, res = solve_to_tolerance(run, system, x, p.tol, p.maxiter)
        return SolveResult(x, it, res, res <= p.tol)


def _csr(indptr, indices, data, n):
    from scipy.sparse import csr_matrix

    return csr_matrix((data, indices, indptr), shape=(n, n))


class _Counter:
    def __init__(self) -> None:
        self.n = 0

    def __call__(self, *_args) -> None:
        self.n += 1


def _scipy_solve(method, a, preconditioner, system, x0, params) -> SolveResult:
    """One of scipy's Krylov ``method`` s from the warm start, restarted until the true
    relative residual meets ``params.tol`` (``solve_to_tolerance``)."""
    b = system.rhs
    x = _start(x0, b.shape[0], params.warm_start)

    def run(x, tol, left):
        counter = _Counter()
        x[:] = method(a, b, x0=x, rtol=tol, atol=0.0, maxiter=left, M=preconditioner,
                      callback=counter)[0]  # fmt: skip
        return max(counter.n, 1)

    it, res = solve_to_tolerance(run, system, x, params.tol, params.maxiter)
    return SolveResult(x, it, res, res <= params.tol)


class BiCGStab(PressureSolver):
    """scipy's BiCGSTAB with a Jacobi preconditioner."""

    name = "bicgstab"
    summary = "scipy BiCGSTAB + Jacobi, warm start"
    Params = IterativeParams
    symmetric_only = False

    def solve(self, system, x0, structure_changed):
        indptr, indices, data, b = system.indptr, system.indices, system.data, system.rhs
        from scipy.sparse import diags
        from scipy.sparse.linalg import bicgstab

        a = _csr(indptr, indices, data, b.shape[0])
        return _scipy_solve(bicgstab, a, diags(1.0 / a.diagonal()), system, x0, self.params)


class AMGParams(IterativeParams):
    reuse_steps: int = Field(
        10, ge=1, description="steps a hierarchy is reused as preconditioner before a rebuild"
    )


class AlgebraicMultigrid(PressureSolver):
    """pyamg smoothed aggregation as a preconditioner of CG, hierarchy reused across steps."""

    name = "amg"
    summary = "CG preconditioned by pyamg smoothed aggregation (hierarchy reused)"
    Params = AMGParams

    def __init__(self, params, context) -> None:
        super().__init__(params, context)
        self._hierarchy = None
        self._age = 0
        self.setups = 0

    def solve(self, system, x0, structure_changed):
        indptr, indices, data, b = system.indptr, system.indices, system.data, system.rhs
        import pyamg
        from scipy.sparse.linalg import cg

        n = b.shape[0]
        a = _csr(indptr, indices, data, n)
        stale = self._hierarchy is None or structure_changed or self._age >= self.params.reuse_steps
        if stale or self._hierarchy.levels[0].A.shape[0] != n:
            self._hierarchy = pyamg.smoothed_aggregation_solver(a, symmetry="symmetric")
            self._age = 0
            self.setups += 1
        self._age += 1
        preconditioner = self._hierarchy.aspreconditioner(cycle="V")
        return _scipy_solve(cg, a, preconditioner, system, x0, self.params)


class DirectParams(Params):
    pass


#: a direct solve counts as converged at this relative residual (a singular matrix: far above)
DIRECT_TOLERANCE = 1e-8


class Direct(PressureSolver):
    """Sparse LU (scipy's spsolve): exact up to round-off; a reference, not fast."""

    name = "direct"
    summary = "scipy sparse direct solve (SuperLU)"
    Params = DirectParams
    symmetric_only = False

    def solve(self, system, x0, structure_changed):
        indptr, indices, data, b = system.indptr, system.indices, system.data, system.rhs
        from scipy.sparse.linalg import spsolve

        n = b.shape[0]
        a = _csr(indptr, indices, data, n)
        x = np.asarray(spsolve(a.tocsc(), b))
        res = _relative_residual(a, x, b)
        return SolveResult(x, 1, res, res <= DIRECT_TOLERANCE)


@hookimpl
def mpsframe_register_components():
    return [ConjugateGradient, BiCGStab, AlgebraicMultigrid, Direct]
