"""Which region holds each idle fluid particle at a cycle start.

The entry criterion decides from every region's particle distances (a shape's signed distance,
or a flow-driven region's margin, :meth:`Region.particle_distance`); then two rules a region may
ask for act on its decision:

- **hold**: a member stays for ``hold`` cycles after it last qualified (its distance was
  negative), so a flow criterion that stops holding for a moment (a surge slowing, a gradient
  relaxing) does not send daughters back to coalesce in the next cycle and split again after;
  the cycle a particle last qualified is a state column (``state.extra``), so daughters inherit
  it, checkpoints keep it and a resumed run holds as the uninterrupted one does;
- **cap**: at most ``cap`` particles of the region's reference size (members count by
  volume, so a coarse particle about to split counts as its daughters); beyond it the members
  with the largest distance, the least needed, go back to the background first.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from mpsframe.interfaces import FlowView, RefinementCriterion, Region

#: ``state.extra`` column: 1 + the cycle in which a particle last qualified for its region
#: (0: never); created when a region holds its members.
HOLD_COLUMN = "region_cycle"


def particle_distances(regions: Sequence[Region], flow: FlowView, idx: np.ndarray) -> np.ndarray:
    """(len(idx), R) signed distances of the particles ``idx`` to every region."""
    if not regions:
        return np.zeros((idx.size, 0))
    return np.column_stack([r.particle_distance(flow, idx) for r in regions])


def claim(
    criterion: RefinementCriterion,
    regions: Sequence[Region],
    flow: FlowView,
    idx: np.ndarray,
    cycle: int,
) -> np.ndarray:
    """New region index (-1: background) of the particles ``idx``."""
    state = flow.state
    sd = particle_distances(regions, flow, idx)
    current = state.region[idx]
    buffer = np.array([r.buffer for r in regions])
    new = criterion.assign(sd, state.diameter[idx], current, buffer)
    if any(r.hold for r in regions):
        _hold(regions, state, idx, sd, current, new, cycle)
    for k, region in enumerate(regions):
        if region.cap is not None:
            _cap(k, region, state, idx, sd[:, k], new)
    return new


def _hold(regions, state, idx, sd, current, new, cycle: int) -> None:
    if HOLD_COLUMN not in state.extra:
        state.extra[HOLD_COLUMN] = np.zeros(state.capacity, np.int64)
    last = state.extra[HOLD_COLUMN]
    for k, region in enumerate(regions):
        if region.hold == 0:
            continue
        qualified = (new == k) & (sd[:, k] < 0.0)
        last[idx[qualified]] = cycle + 1
        since = cycle + 1 - last[idx]
        held = (current == k) & (new == -1) & (last[idx] > 0) & (since <= region.hold)
        new[held] = k


def _cap(k: int, region: Region, state, idx, distance, new) -> None:
    """Release the least needed members of region ``k`` until its volume is within the cap."""
    n = state.n
    busy = np.ones(n, bool)
    busy[idx] = False  # particles inside a split or merge keep their region this cycle
    held_volume = state.volume[:n][busy & (state.region[:n] == k)].sum()
    members = np.flatnonzero(new == k)
    volume = state.volume[idx[members]]
    allowed = region.cap * region.reference_volume - held_volume
    order = np.argsort(distance[members], kind="stable")  # most needed first
    kept = np.cumsum(volume[order]) <= allowed * (1.0 + 1e-12)
    new[members[order[~kept]]] = -1
