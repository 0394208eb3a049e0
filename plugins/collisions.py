"""Non-penetration: the pairwise collision step of MPS-Basic, scaled by particle size.

After the explicit prediction, a fluid particle closer to another than
``c (l_i + l_j) / 2`` (c = 0.5 fluid-fluid, 0.9 fluid-solid) that approaches it loses (1 + e)
of the approaching normal velocity, shared by volume with a fluid partner and fully against a
solid one; its predicted position moves with the velocity change.  Every change is computed from
the velocities before the step (Jacobi), so fluid-fluid impulses cancel in pairs and momentum
changes only by the wall impulse, which is reported.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange
from pydantic import Field

from mpsframe import hookimpl
from mpsframe.interfaces import Collision, CollisionStats, Params
from mpsframe.operators import FLUID


@njit(cache=True, parallel=True)
def _collision_impulses(
    pos, vel, vol, diam, kind, body, rows, indptr, indices, c_ff, c_fs, e, dv, dv_solid,
    dv_body, hit_body, hits,
):
    for q in prange(rows.shape[0]):
        i = rows[q]
        dv[i, 0] = 0.0
        dv[i, 1] = 0.0
        dv_solid[i, 0] = 0.0
        dv_solid[i, 1] = 0.0
        dv_body[i, 0] = 0.0
        dv_body[i, 1] = 0.0
        hit_body[i] = -1
        hits[i] = 0
        if kind[i] != FLUID:
            continue
        ax = 0.0
        ay = 0.0
        sx = 0.0
        sy = 0.0
        m = 0
        for k in range(indptr[i], indptr[i + 1]):
            j = indices[k]
            fluid_j = kind[j] == FLUID
            c = c_ff if fluid_j else c_fs
            lim = c * 0.5 * (diam[i] + diam[j])
            dx = pos[j, 0] - pos[i, 0]
            dy = pos[j, 1] - pos[i, 1]
            r2 = dx * dx + dy * dy
            if r2 >= lim * lim or r2 == 0.0:
                continue
            r = np.sqrt(r2)
            nx = dx / r
            ny = dy / r
            vn = (vel[i, 0] - vel[j, 0]) * nx + (vel[i, 1] - vel[j, 1]) * ny
            if vn <= 0.0:
                continue
            share = vol[j] / (vol[i] + vol[j]) if fluid_j else 1.0
            imp = (1.0 + e) * share * vn
            ax -= imp * nx
            ay -= imp * ny
            if not fluid_j:
                sx -= imp * nx
                sy -= imp * ny
                if body[j] >= 0:
                    dv_body[i, 0] -= imp * nx
                    dv_body[i, 1] -= imp * ny
                    hit_body[i] = body[j]
            m += 1
        dv[i, 0] = ax
        dv[i, 1] = ay
        dv_solid[i, 0] = sx
        dv_solid[i, 1] = sy
        hits[i] = m


@njit(cache=True, parallel=True)
def _apply(pos, vel, dv, dv_solid, vol, hits, rows, dt):
    """Apply the velocity changes; returns (sum V dv_solid (x, y), colliding pairs)."""
    sx = 0.0
    sy = 0.0
    m = 0
    for q in prange(rows.shape[0]):
        i = rows[q]
        vel[i, 0] += dv[i, 0]
        vel[i, 1] += dv[i, 1]
        pos[i, 0] += dt * dv[i, 0]
        pos[i, 1] += dt * dv[i, 1]
        sx += vol[i] * dv_solid[i, 0]
        sy += vol[i] * dv_solid[i, 1]
        m += hits[i]
    return sx, sy, m


class PairwiseParams(Params):
    fluid_fluid: float = Field(0.5, gt=0, description="distance factor c for fluid pairs")
    fluid_wall: float = Field(0.9, gt=0, description="distance factor c for fluid-solid pairs")
    restitution: float = Field(0.2, ge=0, le=1, description="coefficient of restitution e")


class PairwiseCollision(Collision):
    """MPS-Basic-style collision with distances c (l_i + l_j)/2."""

    name = "pairwise"
    summary = "pairwise collision, 0.5 / 0.9 (l_i + l_j)/2, restitution 0.2"
    Params = PairwiseParams

    def __init__(self, params, context) -> None:
        super().__init__(params, context)
        self._dv = np.zeros((0, 2))
        self._dv_solid = np.zeros((0, 2))
        self._dv_body = np.zeros((0, 2))
        self._hit_body = np.zeros(0, np.int64)
        self._hits = np.zeros(0, np.int64)

    def apply(self, state, neighbours, dt, rho):
        n = state.n
        if self._dv.shape[0] < n:
            self._dv = np.zeros((state.capacity, 2))
            self._dv_solid = np.zeros((state.capacity, 2))
            self._dv_body = np.zeros((state.capacity, 2))
            self._hit_body = np.zeros(state.capacity, np.int64)
            self._hits = np.zeros(state.capacity, np.int64)
        p = self.params
        rows = neighbours.fluid_rows
        _collision_impulses(
            state.position, state.velocity, state.volume, state.diameter, state.kind,
            state.body, rows, neighbours.indptr, neighbours.indices, p.fluid_fluid,
            p.fluid_wall, p.restitution, self._dv, self._dv_solid, self._dv_body,
            self._hit_body, self._hits,
        )  # fmt: skip
        sx, sy, n_hits = _apply(
            state.position, state.velocity, self._dv, self._dv_solid, state.volume, self._hits,
            rows, dt,
        )  # fmt: skip
        impulse = rho * np.array([sx, sy])
        n_bodies = int(state.body[: state.n].max()) + 1 if state.n else 0
        on_bodies = np.zeros((max(n_bodies, 0), 2))
        if n_bodies > 0:
            hit = self._hit_body[rows]
            if (hit >= 0).any():
                # the body receives minus the fluid's impulse (a particle touching two bodies
                # at once is booked to the last one)
                mass = rho * state.volume[rows]
                np.add.at(
                    on_bodies, hit[hit >= 0], -(mass[:, None] * self._dv_body[rows])[hit >= 0]
                )
        return CollisionStats(int(n_hits), impulse, on_bodies)


class NoCollision(Collision):
    """No non-penetration step (ablation)."""

    name = "none"
    summary = "no collision step"

    def apply(self, state, neighbours, dt, rho):
        return CollisionStats(0, np.zeros(2))


@hookimpl
def mpsframe_register_components():
    return [PairwiseCollision, NoCollision]
