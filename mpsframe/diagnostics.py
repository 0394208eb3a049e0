"""Per-step diagnostics: conservation, solver effort, stability indicators, the dam-break front."""

from __future__ import annotations

from collections import defaultdict

import numpy as np

from mpsframe.operators import close_fluid_neighbours, nearest_fluid_distance
from mpsframe.state import Kind


class DiagnosticsLog:
    """Rows of diagnostics buffered between flushes to the output file."""

    def __init__(self) -> None:
        self._rows: dict[str, list] = defaultdict(list)

    def record(self, **values) -> None:
        for key, value in values.items():
            self._rows[key].append(value)

    def take(self) -> dict[str, np.ndarray]:
        """Everything recorded since the last call, as arrays."""
        out = {k: np.asarray(v) for k, v in self._rows.items()}
        self._rows.clear()
        return out


def fluid_budget(state, rho: float) -> tuple[float, np.ndarray, float]:
    """(fluid volume, linear momentum (2,), kinetic energy) of the fluid."""
    n = state.n
    fluid = state.kind[:n] == Kind.FLUID
    vol = state.volume[:n][fluid]
    vel = state.velocity[:n][fluid]
    mass = rho * vol
    momentum = (mass[:, None] * vel).sum(axis=0)
    kinetic = 0.5 * float((mass * (vel * vel).sum(axis=1)).sum())
    return float(vol.sum()), momentum, kinetic


def dam_break_front(state, neighbours, l0: float, radius: float, min_neighbours: int):
    """Front = max x of fluid particles with enough close fluid neighbours, + l0/2.

    Column height = max y of such particles in the first column at the left wall, + l0/2.
    Measured from the left wall's inner face (x = 0) and the floor (y = 0).
    """
    n = state.n
    counts = np.empty(n, np.int64)
    close_fluid_neighbours(
        state.position, state.kind, n, neighbours.indptr, neighbours.indices, radius, counts
    )
    ok = (state.kind[:n] == Kind.FLUID) & (counts >= min_neighbours)
    if not ok.any():
        return np.nan, np.nan
    pos = state.position[:n][ok]
    half = 0.5 * state.diameter[:n][ok]
    front = float((pos[:, 0] + half).max())
    column = pos[:, 0] < l0
    height = float((pos[column, 1] + half[column]).max()) if column.any() else 0.0
    return front, height


def nearest_pair(state, neighbours) -> float:
    return float(
        nearest_fluid_distance(
            state.position, state.kind, state.n, neighbours.indptr, neighbours.indices
        )
    )
