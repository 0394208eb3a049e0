"""Per-step diagnostics: conservation, solver effort, stability indicators, the dam-break front."""

from __future__ import annotations

from collections import defaultdict

import numpy as np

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


def dam_break_front(state, close_count: np.ndarray, l0: float, min_neighbours: int):
    """Front = max x + l/2 of fluid particles with at least ``min_neighbours`` close fluid
    neighbours (isolated splashes do not count); column height = max y + l/2 of such particles
    in the first column (x < l0) at the left wall.  From the left wall's inner face (x = 0) and
    the floor (y = 0).
    """
    n = state.n
    ok = (state.kind[:n] == Kind.FLUID) & (close_count[:n] >= min_neighbours)
    if not ok.any():
        return np.nan, np.nan
    pos = state.position[:n][ok]
    half = 0.5 * state.diameter[:n][ok]
    front = float((pos[:, 0] + half).max())
    column = pos[:, 0] < l0
    height = float((pos[column, 1] + half[column]).max()) if column.any() else 0.0
    return front, height
