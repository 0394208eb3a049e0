"""Non-penetration: the pairwise collision step of MPS-Basic, scaled by particle size.

After the explicit prediction, a fluid particle closer to another than
``c (l_i + l_j) / 2`` (c = 0.5 fluid-fluid, 0.9 fluid-solid) that approaches it loses (1 + e)
of the approaching normal velocity, shared by volume with a fluid partner and fully against a
solid one; its predicted position moves with the velocity change.  Every change is computed from
the velocities before the step (Jacobi), so fluid-fluid impulses cancel in pairs and momentum
changes only by the wall impulse, which is reported.

``swept`` (default) tests the whole step, not only its end: whether the pair comes within the
distance along the straight paths from r^n = r* - dt u* to r*, with the normal at first
contact.  The end-of-step test of MPS-Basic (``swept: false``) misses pairs that pass through
each other within one step (they are close, but separating, at r*), which is what limited the
Courant number.  ``passes`` (default 3) repeats the Jacobi pass on the velocities the previous
one left, over the particles it hit and their neighbours: one pass pushes a particle out of
one contact into another.  Both measured in docs/benchmarks.md.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange
from pydantic import Field

from mpsframe import hookimpl
from mpsframe.interfaces import Collision, CollisionStats, Params
from mpsframe.operators import FLUID


@njit(cache=True, inline="always")
def _contact(dx, dy, ux, uy, dt, lim, swept):
    """Whether a pair touches (comes within ``lim``) during the step, and the unit normal
    (i -> j) at first contact: r_ij = (dx, dy) at r*, u_ij = (ux, uy).  ``swept``: along the
    straight relative path from r_ij - dt u_ij (at r^n) to r_ij; otherwise at r* only."""
    if not swept:
        d2 = dx * dx + dy * dy
        if d2 >= lim * lim or d2 == 0.0:
            return False, 0.0, 0.0
        d = np.sqrt(d2)
        return True, dx / d, dy / d
    sx = dx - dt * ux
    sy = dy - dt * uy
    s2 = sx * sx + sy * sy
    su = sx * ux + sy * uy
    if s2 < lim * lim:  # already in contact at r^n
        if s2 == 0.0:
            return False, 0.0, 0.0
        s = np.sqrt(s2)
        return True, sx / s, sy / s
    uu = ux * ux + uy * uy
    disc = su * su - uu * (s2 - lim * lim)
    if su >= 0.0 or disc < 0.0:  # separating, or passing wide
        return False, 0.0, 0.0
    t = (-su - np.sqrt(disc)) / uu  # first time at distance lim
    if t > dt:
        return False, 0.0, 0.0
    cx = sx + t * ux
    cy = sy + t * uy
    c = np.sqrt(cx * cx + cy * cy)
    return True, cx / c, cy / c


@njit(cache=True, parallel=True)
def _collision_impulses(
    pos, vel, vol, diam, kind, body, rows, indptr, indices, c_ff, c_fs, e, dt, swept, dv,
    dv_solid, dv_body, hit_body, hits,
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
            ux = vel[j, 0] - vel[i, 0]
            uy = vel[j, 1] - vel[i, 1]
            r2 = dx * dx + dy * dy
            # reach of the pair within the step: cheap rejection of the far ones
            reach = lim + (dt * np.sqrt(ux * ux + uy * uy) if swept else 0.0)
            if r2 >= reach * reach:
                continue
            touches, nx, ny = _contact(dx, dy, ux, uy, dt, lim, swept)
            if not touches:
                continue
            vn = -(ux * nx + uy * ny)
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


@njit(cache=True, parallel=True)
def _touched_rows(rows, indptr, indices, hits, out):
    """Mark the rows a pass after this one must see: particles that were hit, and their
    neighbours (a contact between an unchanged pair was already found not approaching, and
    both sides of a pair must be processed for its impulses to cancel)."""
    for q in prange(rows.shape[0]):
        i = rows[q]
        touched = hits[i] > 0
        for k in range(indptr[i], indptr[i + 1]):
            touched |= hits[indices[k]] > 0
        out[q] = touched


class PairwiseParams(Params):
    fluid_fluid: float = Field(0.5, gt=0, description="distance factor c for fluid pairs")
    fluid_wall: float = Field(0.9, gt=0, description="distance factor c for fluid-solid pairs")
    restitution: float = Field(0.2, ge=0, le=1, description="coefficient of restitution e")
    passes: int = Field(
        3,
        ge=1,
        le=20,
        description="collision passes per step: each pass sees the velocities the previous "
        "one left (a particle pushed by one contact into another is caught by the next pass); "
        "stops early when a pass finds no contact",
    )
    swept: bool = Field(
        True,
        description="test each pair's closest approach during the step (true) or only its "
        "distance at the end, as MPS-Basic does (false: pairs that cross within a step are "
        "missed)",
    )


class PairwiseCollision(Collision):
    """MPS-Basic-style collision with distances c (l_i + l_j)/2."""

    name = "pairwise"
    summary = "pairwise collision, 0.5 / 0.9 (l_i + l_j)/2, restitution 0.2, swept over the step"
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
        fluid_rows = rows = neighbours.fluid_rows
        n_bodies = int(state.body[: state.n].max()) + 1 if state.n else 0
        impulse = np.zeros(2)
        on_bodies = np.zeros((max(n_bodies, 0), 2))
        first_hits = 0
        self._hits[: state.n] = 0
        for k in range(p.passes):
            if k > 0:  # only rows at or next to the previous pass's contacts can change
                touched = np.empty(fluid_rows.shape[0], np.bool_)
                _touched_rows(
                    fluid_rows, neighbours.indptr, neighbours.indices, self._hits, touched
                )
                rows = fluid_rows[touched]
            _collision_impulses(
                state.position, state.velocity, state.volume, state.diameter, state.kind,
                state.body, rows, neighbours.indptr, neighbours.indices, p.fluid_fluid,
                p.fluid_wall, p.restitution, dt, p.swept, self._dv, self._dv_solid,
                self._dv_body, self._hit_body, self._hits,
            )  # fmt: skip
            sx, sy, n_hits = _apply(
                state.position, state.velocity, self._dv, self._dv_solid, state.volume,
                self._hits, rows, dt,
            )  # fmt: skip
            impulse += rho * np.array([sx, sy])
            self._book_bodies(state, rows, rho, on_bodies)
            first_hits = first_hits if k else int(n_hits)
            if n_hits == 0:
                break
        return CollisionStats(first_hits, impulse, on_bodies)

    def _book_bodies(self, state, rows, rho, on_bodies) -> None:
        """Add to each body minus the fluid's impulse on it in this pass (a particle touching
        two bodies at once is booked to the last one)."""
        if on_bodies.shape[0] == 0:
            return
        hit = self._hit_body[rows]
        if (hit >= 0).any():
            mass = rho * state.volume[rows]
            np.add.at(on_bodies, hit[hit >= 0], -(mass[:, None] * self._dv_body[rows])[hit >= 0])


class NoCollision(Collision):
    """No non-penetration step (ablation)."""

    name = "none"
    summary = "no collision step"

    def apply(self, state, neighbours, dt, rho):
        return CollisionStats(0, np.zeros(2))


@hookimpl
def mpsframe_register_components():
    return [PairwiseCollision, NoCollision]
