"""Refinement regions.  ``static``: a fixed shape with its volume interval."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from mpsframe import hookimpl
from mpsframe.geometry import Shape
from mpsframe.interfaces import Params, Region
from mpsframe.motion import Fixed, Motion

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


class MovingParams(StaticParams):
    motion: Motion = Field(default_factory=Fixed, description="prescribed translation")
    follow: int | None = Field(
        None, ge=0, description="index of a body in `bodies` whose displacement it copies"
    )


class MovingRegion(StaticRegion):
    """A shape translated by a prescribed motion, or carried along with a body."""

    name = "moving"
    summary = "shape translated by a motion or attached to a body"
    Params = MovingParams

    def __init__(self, params, context) -> None:
        super().__init__(params, context)
        self._offset = np.zeros(2)

    def update(self, time: float, bodies) -> None:
        if self.params.follow is not None:
            if self.params.follow >= len(bodies):
                raise ValueError(
                    f"region follows body {self.params.follow}, but there are {len(bodies)}"
                )
            self._offset = np.asarray(bodies[self.params.follow].displacement(time))
        else:
            self._offset = np.asarray(self.params.motion.displacement(time))

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        return self.params.shape.signed_distance(points, offset=tuple(self._offset))


class AdaptiveParams(Params):
    body: int = Field(0, ge=0, description="index of the body in `bodies`")
    distance: float = Field(gt=0, description="fine within this distance of the body (m)")
    buffer: float = Field(
        0.0, ge=0, description="a fine particle leaves only this much farther out (m)"
    )
    volume: VolumeSpec = "auto"


class AdaptiveRegion(Region):
    """AVSP-MPS: fine wherever a particle lies within ``distance`` of a body's surface."""

    name = "adaptive"
    summary = "within a distance of a moving body (signed distance), with a buffer band"
    Params = AdaptiveParams

    def __init__(self, params, context) -> None:
        super().__init__(params, context)
        self._volume = resolve_volume(params.volume, context)
        self._body = None
        self._time = 0.0

    @property
    def volume(self) -> tuple[float, float]:
        return self._volume

    @property
    def buffer(self) -> float:
        return self.params.buffer

    def update(self, time: float, bodies) -> None:
        if self.params.body >= len(bodies):
            raise ValueError(
                f"adaptive region needs body {self.params.body}; there are {len(bodies)}"
            )
        self._body = bodies[self.params.body]
        self._time = time

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        if self._body is None:
            raise RuntimeError("adaptive region used before update()")
        return self._body.signed_distance(points, self._time) - self.params.distance


@hookimpl
def mpsframe_register_components():
    return [StaticRegion, MovingRegion, AdaptiveRegion]
