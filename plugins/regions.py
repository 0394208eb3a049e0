"""Refinement regions.  ``static``: a fixed shape with its volume interval."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from mpsframe import hookimpl
from mpsframe.geometry import Shape
from mpsframe.interfaces import Params, Region

VolumeSpec = Literal["auto"] | tuple[float, float]


class StaticParams(Params):
    shape: Shape
    volume: VolumeSpec = Field(
        "auto",
        description="[V_min, V_max] inside the region in units of l0^2; auto: the fine interval "
        "of the interval LP (intervals.eq23)",
    )


def resolve_volume(spec: VolumeSpec, context) -> tuple[float, float]:
    """A region's interval in m^2 from its config (``auto`` = the LP's fine interval)."""
    v0 = context.l0**2
    if spec == "auto":
        lo, hi = context.fine_interval
    else:
        lo, hi = spec
    if not 0 <= lo < hi:
        raise ValueError(f"volume interval needs 0 <= V_min < V_max, got [{lo}, {hi}]")
    return (lo * v0, hi * v0)


class StaticRegion(Region):
    """A fixed shape (``rectangle``, ``circle`` or ``polygon``)."""

    name = "static"
    summary = "fixed shape with its volume interval"
    Params = StaticParams

    def __init__(self, params, context) -> None:
        super().__init__(params, context)
        self._volume = resolve_volume(params.volume, context)

    @property
    def volume(self) -> tuple[float, float]:
        return self._volume

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        return self.params.shape.signed_distance(points)


@hookimpl
def mpsframe_register_components():
    return [StaticRegion]
