"""Refinement criteria.  ``none``: single resolution, the split/coalesce cycle never runs."""

from __future__ import annotations

import numpy as np

from mpsframe import hookimpl
from mpsframe.interfaces import RefinementCriterion


class NoRefinement(RefinementCriterion):
    """Single resolution: every particle keeps its size."""

    name = "none"
    summary = "single resolution (no split or coalesce)"

    @property
    def active(self) -> bool:
        return False

    def target_intervals(self, state, time):
        v = state.volume[: state.n]
        return np.column_stack([np.zeros_like(v), np.full_like(v, np.inf)])


@hookimpl
def mpsframe_register_components():
    return [NoRefinement]
