"""The split/coalesce engine and its five-step cycle (paper §2.4, Fig. 4b).

Every ``CYCLE`` = 5 steps the entry criterion assigns each idle fluid particle to a region and
each particle whose volume lies outside its region's [V_min, V_max] starts a five-step process:

- **split** (V > V_max): the mother becomes 7 daughters of V/7 (eqs. after Chen et al. 2016):
  one at its centre, six on a regular hexagon at a random angle (the config seed), all with the
  mother's velocity and pressure.  The hexagon starts at radius ``r_start`` l (small overlap)
  and grows to ``r_end`` l over the five steps by kinematic shifts symmetric about the centre
  (mass, momentum and angular momentum unchanged).  A mother whose daughters would come closer
  to a solid particle than the fluid-wall collision distance waits for a later cycle.
- **coalesce**: the coalescing rule (a component) says which particles look for a partner (the
  paper: V < V_min), how large a merge may be (at most the region's V_max) and scores each
  candidate partner (an idle fluid particle within ``reach`` (l_i + l_j)/2); pairs are taken in
  order of score so that no particle is in two pairs (the paper's rule scores by distance, so
  mutual nearest pairs first).  Over the five steps the pair is drawn towards its centre
  r_M (eq. 15) and moves rigidly with the angular velocity of eq. 17 recomputed after each draw,
  so volume, momentum and angular momentum are kept; at the next cycle eqs. 14-16 make one
  particle (its angular momentum is dropped, as the paper says).

Nothing new starts inside a cycle.  References between particles are ids, so they survive the
compaction that follows a merge; the neighbour list is invalidated after any change.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from mpsframe.interfaces import FlowView
from mpsframe.region_claims import claim
from mpsframe.state import Kind, ParticleState

CYCLE = 5
N_DAUGHTERS = 7


@dataclass
class RefinementStats:
    """What one call changed."""

    n_split: int = 0
    n_merge: int = 0
    n_split_waits: int = 0
    changed: bool = False


@njit(cache=True)
def _daughters_clear_of_solids(pos, diam, kind, indptr, indices, mothers, offsets, c_wall):
    """For each mother, whether all its daughters keep the collision distance to solids."""
    ok = np.ones(mothers.shape[0], np.bool_)
    for q in range(mothers.shape[0]):
        i = mothers[q]
        ld = diam[i] / np.sqrt(7.0)
        for k in range(indptr[i], indptr[i + 1]):
            j = indices[k]
            if kind[j] == 0:
                continue
            lim = c_wall * 0.5 * (ld + diam[j])
            for d in range(offsets.shape[1]):
                dx = pos[i, 0] + offsets[q, d, 0] - pos[j, 0]
                dy = pos[i, 1] + offsets[q, d, 1] - pos[j, 1]
                if dx * dx + dy * dy < lim * lim:
                    ok[q] = False
                    break
            if not ok[q]:
                break
    return ok


@njit(cache=True)
def _candidate_pairs(
    pos, vol, diam, kind, status, indptr, indices, wanting, cap, vref, reach, score
):
    """(i, j, score) of possible coalescing pairs: i wants to merge, j is an idle fluid
    neighbour within ``reach`` (l_i + l_j)/2 and V_i + V_j <= cap[i]."""
    count = 0
    for i in wanting:
        count += indptr[i + 1] - indptr[i]
    out_i = np.empty(count, np.int64)
    out_j = np.empty(count, np.int64)
    out_s = np.empty(count)
    m = 0
    for i in wanting:
        for k in range(indptr[i], indptr[i + 1]):
            j = indices[k]
            if kind[j] != 0 or status[j] != 0 or vol[i] + vol[j] > cap[i]:
                continue
            dx = pos[j, 0] - pos[i, 0]
            dy = pos[j, 1] - pos[i, 1]
            d = np.sqrt(dx * dx + dy * dy)
            lim = reach * 0.5 * (diam[i] + diam[j])
            if d <= lim:
                out_i[m] = i
                out_j[m] = j
                out_s[m] = score(d, lim, vol[i], vol[j], vref[i])
                m += 1
    return out_i[:m], out_j[:m], out_s[:m]


@njit(cache=True)
def _greedy_matching(pi, pj, score, n):
    """Accept pairs in order of score unless either particle is already taken."""
    order = np.argsort(score, kind="mergesort")
    taken = np.zeros(n, np.bool_)
    first = np.empty(pi.shape[0], np.int64)
    second = np.empty(pi.shape[0], np.int64)
    m = 0
    for q in order:
        i = pi[q]
        j = pj[q]
        if taken[i] or taken[j] or i == j:
            continue
        taken[i] = True
        taken[j] = True
        first[m] = i
        second[m] = j
        m += 1
    return first[:m], second[:m]


def rigid_pair_velocities(ri, rj, vi, vj, wi, wj):
    """Eqs. 15-19 for arrays of pairs: centre, centre velocity and the rigid velocities.

    Returns (r_M, v_M, omega, v_i, v_j); ``omega`` is the angular velocity (z component).
    """
    wm = wi + wj
    rm = (wi[:, None] * ri + wj[:, None] * rj) / wm[:, None]
    vm = (wi[:, None] * vi + wj[:, None] * vj) / wm[:, None]
    di, dj = ri - rm, rj - rm
    ui, uj = vi - vm, vj - vm
    ang = wi * (di[:, 0] * ui[:, 1] - di[:, 1] * ui[:, 0]) + wj * (
        dj[:, 0] * uj[:, 1] - dj[:, 1] * uj[:, 0]
    )
    inertia = wi * (di * di).sum(axis=1) + wj * (dj * dj).sum(axis=1)
    omega = np.where(inertia > 0, ang / np.where(inertia > 0, inertia, 1.0), 0.0)
    return rm, vm, omega, ang, inertia


class SplitCoalesce:
    """Runs the five-step cycle on a state; the criterion and regions come from plugins."""

    def __init__(
        self,
        criterion,
        regions: list,
        background: tuple[float, float],
        rng: np.random.Generator,
        r_start: float = 0.25,
        r_end: float = 0.38,
        wall_factor: float = 0.9,
        reach: float = 2.0,
        *,
        coalescing,
        background_reference: float | None = None,
    ) -> None:
        """``background``: [V_min, V_max] (m^2) outside every region and
        ``background_reference`` the volume it is meant to hold (l0^2; default the middle of
        the interval); ``coalescing``: the partner rule (a CoalescingRule component)."""
        self.criterion = criterion
        self.regions = regions
        self.background = background
        self.background_reference = (
            background_reference
            if background_reference is not None
            else 0.5 * (background[0] + background[1])
        )
        self.coalescing = coalescing
        self.rng = rng
        self.r_start, self.r_end = r_start, r_end
        self.wall_factor = wall_factor
        self.reach = reach
        self.region_time: float | None = None  # time of the regions' last update

    def state_dict(self) -> dict:
        """What a checkpoint needs beyond the particle arrays and the random generator: when
        the regions were last updated (a resumed run may start inside a cycle)."""
        return {"region_time": self.region_time}

    def load_state_dict(self, state: dict, bodies=()) -> None:
        """Restore :meth:`state_dict`, putting the regions back where they were."""
        self.region_time = state.get("region_time")
        if self.region_time is not None:
            for region in self.regions:
                region.update(self.region_time, bodies)

    # --- the cycle ----------------------------------------------------------------------

    def advance(
        self, state: ParticleState, step: int, time: float, neighbours, bodies=(),
        reference_density=None,
    ):  # fmt: skip
        """Progress running processes; at a cycle start finish them and start new ones.
        ``reference_density``: n0 of every particle's own size (a callable, for flow-driven
        regions)."""
        stats = RefinementStats()
        if step % CYCLE == 0:
            stats.n_merge = self._finish(state)
            self.update_regions(time, bodies)
            neighbours.update(state)
            flow = FlowView(state, neighbours, reference_density, time, tuple(bodies))
            self.assign_regions(state, flow, step // CYCLE)
            n_split, waits = self._start_splits(state, neighbours)
            neighbours.update(state)
            self._start_pairs(state, neighbours)
            stats.n_split, stats.n_split_waits = n_split, waits
        else:
            self._progress(state)
        stats.changed = stats.n_merge > 0 or stats.n_split > 0
        if stats.changed:
            neighbours.invalidate()
        return stats

    def update_regions(self, time: float, bodies=()) -> None:
        """Move every region to ``time`` (a cycle start, or the initial state's diagnostics)."""
        for region in self.regions:
            region.update(time, bodies)
        self.region_time = time

    def signed_distances(self, positions: np.ndarray) -> np.ndarray:
        """Signed distances of points to the regions that are shapes (flow-driven regions
        have no boundary: their columns are left out)."""
        shapes = [r for r in self.regions if not r.flow_driven]
        if not shapes:
            return np.zeros((positions.shape[0], 0))
        return np.column_stack([r.signed_distance(positions) for r in shapes])

    def assign_regions(self, state: ParticleState, flow: FlowView, cycle: int = 0) -> None:
        """Region of every idle fluid particle: the entry criterion, each region's hold and
        cap (:mod:`mpsframe.region_claims`)."""
        n = state.n
        idle = (state.kind[:n] == Kind.FLUID) & (state.status[:n] == 0)
        idx = np.flatnonzero(idle)
        if idx.size == 0:
            return
        state.region[idx] = claim(self.criterion, self.regions, flow, idx, cycle)

    def intervals(self, region: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Per-particle (V_min, V_max) for region indices (-1: background)."""
        lo, hi, _ = self.levels(region)
        return lo, hi

    def levels(self, region: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per-particle (V_min, V_max, reference volume) for region indices (-1: background)."""
        lo = np.full(region.shape[0], self.background[0])
        hi = np.full(region.shape[0], self.background[1])
        ref = np.full(region.shape[0], self.background_reference)
        for k, r in enumerate(self.regions):
            inside = region == k
            lo[inside], hi[inside] = r.volume
            ref[inside] = r.reference_volume
        return lo, hi, ref

    # --- splitting ----------------------------------------------------------------------

    def _start_splits(self, state: ParticleState, neighbours) -> tuple[int, int]:
        n = state.n
        idle_fluid = (state.kind[:n] == Kind.FLUID) & (state.status[:n] == 0)
        _, vmax = self.intervals(state.region[:n])
        mothers = np.flatnonzero(idle_fluid & (state.volume[:n] > vmax))
        if mothers.size == 0:
            return 0, 0
        angles = self.rng.uniform(0.0, np.pi / 3, mothers.size)
        k = np.arange(6) * np.pi / 3
        unit = np.stack(
            [np.cos(angles[:, None] + k), np.sin(angles[:, None] + k)], axis=-1
        )  # (m, 6, 2)
        l_m = state.diameter[mothers]
        start = self.r_start * l_m[:, None, None] * unit
        final = self.r_end * l_m[:, None, None] * unit
        offsets = np.concatenate([np.zeros((mothers.size, 1, 2)), final], axis=1)
        ok = _daughters_clear_of_solids(
            state.position,
            state.diameter,
            state.kind,
            neighbours.indptr,
            neighbours.indices,
            mothers,
            offsets,
            self.wall_factor,
        )
        waits = int((~ok).sum())
        mothers, start, final, unit = mothers[ok], start[ok], final[ok], unit[ok]
        m = mothers.size
        if m == 0:
            return 0, waits
        centre = state.position[mothers].copy()
        vel = state.velocity[mothers].copy()
        vol = state.volume[mothers] / N_DAUGHTERS
        diam = np.sqrt(vol)
        pressure = state.pressure[mothers].copy()
        region = state.region[mothers].copy()
        parent = state.id[mothers].copy()
        per_step = (final - start) / (CYCLE - 1)
        # the centre daughter takes the mother's slot, with a new id
        state.id[mothers] = state.new_ids(m)
        state.volume[mothers] = vol
        state.diameter[mothers] = diam
        state.parent[mothers] = parent
        state.status[mothers] = 1
        state.shift[mothers] = 0.0
        outer = (centre[:, None, :] + start).reshape(-1, 2)
        s = state.add(outer, Kind.FLUID, np.repeat(diam, 6), velocity=np.repeat(vel, 6, axis=0))
        state.volume[s] = np.repeat(vol, 6)
        state.pressure[s] = np.repeat(pressure, 6)
        state.region[s] = np.repeat(region, 6)
        state.parent[s] = np.repeat(parent, 6)
        state.status[s] = 1
        state.shift[s] = per_step.reshape(-1, 2)
        for column in state.extra.values():  # the daughters inherit what else the mother holds
            column[s] = np.repeat(column[mothers], 6, axis=0)
        return m, waits

    # --- coalescing ---------------------------------------------------------------------

    def _start_pairs(self, state: ParticleState, neighbours) -> int:
        n = state.n
        fluid = state.kind[:n] == Kind.FLUID
        idle = fluid & (state.status[:n] == 0)
        vmin, vmax, vref = self.levels(state.region[:n])
        rule = self.coalescing
        seeking = rule.seeking(state.volume[:n], vmin, vref)
        wanting = np.flatnonzero(idle & seeking)
        if wanting.size == 0:
            return 0
        cap = np.minimum(rule.merge_cap(vref, vmax), vmax)
        pi, pj, score = _candidate_pairs(
            state.position, state.volume, state.diameter, state.kind, state.status,
            neighbours.indptr, neighbours.indices, wanting, cap, vref, self.reach, rule.score,
        )  # fmt: skip
        first, second = _greedy_matching(pi, pj, score, n)
        if first.size == 0:
            return 0
        state.partner[first] = state.id[second]
        state.partner[second] = state.id[first]
        state.status[first] = 1
        state.status[second] = 1
        self._draw_pairs(state, first, second, 1)
        return int(first.size)

    def _pairs(self, state: ParticleState, status: int | None = None):
        """Index arrays (first, second) of coalescing pairs (first has the smaller index)."""
        n = state.n
        mask = (state.partner[:n] >= 0) & (state.status[:n] > 0)
        if status is not None:
            mask &= state.status[:n] == status
        idx = np.flatnonzero(mask)
        other = state.index_of(state.partner[idx])
        keep = other > idx
        return idx[keep], other[keep]

    def _draw_pairs(self, state: ParticleState, first, second, k: int) -> None:
        """Draw pairs towards r_M (separation x (6-k)/(7-k)) and make them move rigidly with
        their angular momentum kept (eqs. 17-19, omega = L / I after the draw)."""
        ri, rj = state.position[first], state.position[second]
        vi, vj = state.velocity[first], state.velocity[second]
        wi, wj = state.volume[first], state.volume[second]
        rm, vm, _, ang, _ = rigid_pair_velocities(ri, rj, vi, vj, wi, wj)
        factor = (6.0 - k) / (7.0 - k)
        ri = rm + factor * (ri - rm)
        rj = rm + factor * (rj - rm)
        di, dj = ri - rm, rj - rm
        inertia = wi * (di * di).sum(axis=1) + wj * (dj * dj).sum(axis=1)
        omega = np.where(inertia > 0, ang / np.where(inertia > 0, inertia, 1.0), 0.0)
        state.position[first], state.position[second] = ri, rj
        state.velocity[first] = vm + omega[:, None] * np.column_stack([-di[:, 1], di[:, 0]])
        state.velocity[second] = vm + omega[:, None] * np.column_stack([-dj[:, 1], dj[:, 0]])

    # --- progress and completion --------------------------------------------------------

    def _progress(self, state: ParticleState) -> None:
        n = state.n
        running = (state.status[:n] > 0) & (state.status[:n] < CYCLE)
        if not running.any():
            return
        state.status[:n][running] += 1
        daughters = running & (state.partner[:n] < 0)
        state.position[:n][daughters] += state.shift[:n][daughters]
        for k in range(2, CYCLE + 1):
            first, second = self._pairs(state, k)
            if first.size:
                self._draw_pairs(state, first, second, k)

    def _finish(self, state: ParticleState) -> int:
        """Complete the processes of the cycle that ends now; returns the number of merges."""
        n = state.n
        done = state.status[:n] == CYCLE
        first, second = self._pairs(state, CYCLE)
        if first.size:
            wi, wj = state.volume[first], state.volume[second]
            wm = wi + wj
            state.position[first] = (
                wi[:, None] * state.position[first] + wj[:, None] * state.position[second]
            ) / wm[:, None]
            state.velocity[first] = (
                wi[:, None] * state.velocity[first] + wj[:, None] * state.velocity[second]
            ) / wm[:, None]
            state.pressure[first] = (wi * state.pressure[first] + wj * state.pressure[second]) / wm
            state.volume[first] = wm
            state.diameter[first] = np.sqrt(wm)
            state.id[first] = state.new_ids(first.size)
            state.parent[first] = -1
            state.partner[first] = -1
        state.status[:n][done] = 0
        state.shift[:n][done] = 0.0
        if first.size:
            removed = np.zeros(n, bool)
            removed[second] = True
            state.remove(removed)
        return int(first.size)
