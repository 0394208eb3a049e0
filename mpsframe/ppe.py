"""Assembly of the pressure Poisson equation (paper eq. 13) directly in CSR.

Eq. 13:  lap P_i = (1 - gamma) rho/dt div(u*)_i + gamma rho/dt^2 (n0 - n_i)/n0,
with the Laplacian of the LaplacianModel (eq. 11) plus the free-surface treatment's term
a_i (P_free - P_i) (``SurfaceFlags.diagonal``; NSD: conceptual particles at P_free = 0); n0 is
each particle's reference number density.  A pair uses its smoothing length h_ij and the
constants at h_ij (see ``operators``).  Each row is multiplied by -V_i, which makes the matrix
symmetric positive definite for any mix of volumes and sizes (entries -C(h_ij) w(r, h_ij)
V_i V_j), so CG and AMG apply.  Unknowns are the fluid and wall particles that are not
Dirichlet.

Dummies are no unknowns.  By default they enter the divergence only, and the rows beside a
wall, missing their part of the Laplacian, impose dP/dn = 0 there.  With ``dummy_accel``
(``method.ppe.wall_condition: hydrostatic``) each enters the Laplacian at
P_d = P_i + rho (g - a) . (r_d - r_i), the row's own pressure extrapolated with the wall's
effective gravity: a known term on the right-hand side, so that dP/dn = rho (g - a) . n and a
hydrostatic field solves the PPE at a floor too, with the matrix unchanged.

With a compressibility alpha (``method.ppe.sound_speed``) the left side gains
-rho alpha/dt^2 (P_i - P_i^n): the velocity part is then the compressible continuity
div u = -alpha DP/Dt, and since the PND part gets the same memory, the fluid at rest keeps
n = n0 (no compression bias, unlike Koshizuka's form -rho alpha/dt^2 P_i without P^n, where
the rest density is n0 (1 + alpha P)).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from mpsframe.operators import DUMMY, pair_constant


@dataclass
class PPESystem:
    """One step's PPE: CSR arrays, right-hand side and the particle <-> unknown maps."""

    indptr: np.ndarray
    indices: np.ndarray
    data: np.ndarray
    rhs: np.ndarray
    unknown_of: np.ndarray  #: particle -> unknown index or -1
    particle_of: np.ndarray  #: unknown -> particle index
    coordinates: np.ndarray  #: (size, 2) positions of the unknowns

    @property
    def size(self) -> int:
        return self.rhs.shape[0]

    def to_scipy(self):
        """The matrix as ``scipy.sparse.csr_matrix`` (no copy)."""
        from scipy.sparse import csr_matrix

        return csr_matrix((self.data, self.indices, self.indptr), shape=(self.size, self.size))


@njit(cache=True, parallel=True)
def _row_lengths(pair_r, particle_of, unknown_of, indptr, indices, counts):
    for k in prange(particle_of.shape[0]):
        i = particle_of[k]
        m = 1
        for q in range(indptr[i], indptr[i + 1]):
            if pair_r[q] >= 0.0 and unknown_of[indices[q]] >= 0:
                m += 1
        counts[k] = m


@njit(cache=True, parallel=True)
def _fill_rows(
    pos,
    vel,
    vol,
    kind,
    particle_of,
    unknown_of,
    indptr,
    indices,
    pair_r,
    pair_w,
    pair_h,
    lap_weight,
    c_lap,
    p_lap,
    grad_geometry,
    c_grad,
    p_grad,
    h_ref,
    surface_diagonal,
    source_density,
    n0,
    gamma,
    rho,
    dt,
    compressibility,
    pressure,
    body,
    dummy_accel,
    dummy_terms,
    row_ptr,
    cols,
    data,
    rhs,
    divergence,
):
    for k in prange(particle_of.shape[0]):
        i = particle_of[k]
        p = row_ptr[k] + 1
        diag = 0.0
        div = 0.0
        known = 0.0  # the dummies' part of the Laplacian, moved to the right-hand side
        for q in range(indptr[i], indptr[i + 1]):
            r = pair_r[q]
            # beyond the pair's support (r = -1): no term, by selects rather than a jump (a
            # skin pair comes at random); r = 1 keeps the geometry finite there
            inside = r >= 0.0
            r = r if inside else 1.0
            j = indices[q]
            dx = pos[j, 0] - pos[i, 0]
            dy = pos[j, 1] - pos[i, 1]
            w = pair_w[q]
            hij = pair_h[q]
            cg = pair_constant(c_grad, h_ref, hij, p_grad)
            du = (vel[j, 0] - vel[i, 0]) * dx + (vel[j, 1] - vel[i, 1]) * dy
            g = grad_geometry(r, w, vol[j])
            div += cg * du * g if inside else 0.0
            if not inside or (kind[j] == DUMMY and not dummy_terms):
                continue
            a = pair_constant(c_lap, h_ref, hij, p_lap) * lap_weight(r, w, vol[j])
            if kind[j] == DUMMY:  # P_d - P_i = rho (g - a_solid) . (r_d - r_i): known
                b = body[j] + 1
                known += a * rho * (dummy_accel[b, 0] * dx + dummy_accel[b, 1] * dy)
                continue
            diag += a
            kj = unknown_of[j]
            if kj >= 0:
                cols[p] = kj
                data[p] = -a * vol[i]
                p += 1
        diag += surface_diagonal[i]  # the free-surface treatment's a_i (P_free - P_i)
        stiffness = rho * compressibility / (dt * dt)  # 0 when incompressible
        diag += stiffness
        cols[row_ptr[k]] = k
        data[row_ptr[k]] = vol[i] * diag
        divergence[i] = div
        source = (1.0 - gamma) * rho / dt * div + gamma * rho / (dt * dt) * (
            n0[i] - source_density[i]
        ) / n0[i]
        source -= stiffness * pressure[i]
        rhs[k] = -vol[i] * (source - known)


def assemble_ppe(
    state,
    neighbours,
    laplacian,
    gradient,
    constants,
    flags,
    n0: np.ndarray,
    gamma: float,
    rho: float,
    dt: float,
    divergence_out: np.ndarray,
    compressibility: float = 0.0,
    dummy_accel: np.ndarray | None = None,
) -> PPESystem:
    """Build the symmetric PPE of the current (predicted) state; ``constants`` are the
    :class:`~mpsframe.normalisation.OperatorConstants`, ``n0`` the reference densities; the
    pair values are those the number density stored at these positions
    (``neighbours.values``); ``compressibility`` alpha (1/Pa) uses ``state.pressure`` as
    P^n; ``dummy_accel`` ((1 + bodies, 2), g - a of the tank and of each body) puts the
    dummies in the Laplacian at the row's own pressure extrapolated hydrostatically (None:
    dummies left out)."""
    n = state.n
    kind = state.kind[:n]
    solved = (kind != DUMMY) & ~flags.dirichlet[:n]
    unknown_of = np.full(n, -1, np.int64)
    particle_of = np.flatnonzero(solved)
    unknown_of[particle_of] = np.arange(particle_of.size)
    counts = np.zeros(particle_of.size, np.int64)
    nb, c = neighbours, constants
    pv = nb.values
    _row_lengths(pv.r, particle_of, unknown_of, nb.indptr, nb.indices, counts)
    row_ptr = np.zeros(particle_of.size + 1, np.int32)
    np.cumsum(counts, out=row_ptr[1:])
    cols = np.empty(row_ptr[-1], np.int32)
    data = np.empty(row_ptr[-1])
    rhs = np.empty(particle_of.size)
    accel = np.zeros((1, 2)) if dummy_accel is None else np.ascontiguousarray(dummy_accel, float)
    _fill_rows(
        state.position, state.velocity, state.volume, state.kind, particle_of, unknown_of,
        nb.indptr, nb.indices, pv.r, pv.w, pv.h,
        laplacian.pair_weight, c.c_lap, c.p_lap, gradient.geometry, c.c_grad, c.p_grad,
        c.h_ref, flags.diagonal, flags.source_density, n0, gamma, rho, dt, compressibility,
        state.pressure, state.body, accel, dummy_accel is not None, row_ptr, cols, data, rhs,
        divergence_out,
    )  # fmt: skip
    coordinates = state.position[particle_of]
    return PPESystem(row_ptr, cols, data, rhs, unknown_of, particle_of, coordinates)
