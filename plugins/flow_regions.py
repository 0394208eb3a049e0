"""Flow-driven refinement regions: the flow, not a shape, decides which particles are fine.

Each reports, per particle, a signed margin in metres (negative: it needs the fine size) that
the entry criterion reads as it reads a shape's signed distance:

- ``free_surface``: within ``distance`` of the free surface (a fluid particle whose number
  density is below ``surface_ratio`` n0 of its size is a surface particle): the surface, a
  surge's tip and splashes arrive fine;
- ``approach``: fluid that reaches a wall or a body (``solids``: all, walls, bodies) within
  ``horizon`` seconds at its present closing speed (time to contact), so water arrives at a
  wall already fine rather than being refined after the impact: margin = gap - closing speed x
  horizon over the nearest solids;
- ``indicator``: an activity indicator above a threshold, margin d_i (1 - value / threshold):
  with the ``whole_particle`` entry rule a particle enters above 1.5x the threshold and leaves
  below 0.5x (the half diameter the rule adds).  ``velocity_gradient`` (1/s): the largest
  |u_j - u_i| / r_ij over the fluid neighbours within two diameters, where a particle method's
  velocity interpolation error (of order l^2 |grad grad u|, l |grad u| between unequal sizes) is
  largest: impacts, jets, shear layers; ``density_deviation``: |n_i / n0_i - 1|, where the
  particles are compressed or torn apart;
- ``combine``: ``any`` (the union: the smallest margin) or ``all`` (the intersection: the
  largest) of member regions of any type, e.g. ``approach`` within a ``static`` rectangle.

Every flow-driven region holds its members for ``hold`` cycles after they last qualified (at
least one, so daughters never coalesce in the cycle after their split) and may ``cap`` its size
(:mod:`mpsframe.region_claims`).
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from mpsframe_plugins.regions import RegionVolume, VolumeParams
from numba import njit, prange
from pydantic import Field, ValidationError

from mpsframe import hookimpl
from mpsframe.interfaces import Region
from mpsframe.state import Kind

_FLUID = np.int8(Kind.FLUID)
#: solids whose contact time a fluid particle checks (its nearest ones)
_CONTACT_CANDIDATES = 8
#: margin of a particle no surface or solid is near (m): never claimed
_FAR = 1.0e30


def _tree(points: np.ndarray):
    """A k-d tree of ``points`` (scipy's, imported when a flow region first needs one)."""
    from scipy.spatial import cKDTree

    return cKDTree(points)


class FlowParams(VolumeParams):
    hold: int = Field(
        4, ge=1, description="cycles (of five steps) a member stays after it last qualified"
    )
    cap: int | None = Field(
        None, ge=1, description="at most this many particles of the region's reference size "
        "(the least needed leave first); none: no cap",
    )  # fmt: skip
    buffer: float = Field(
        0.0, ge=0, allow_inf_nan=False,
        description="a member leaves only when its margin exceeds this (m)",
    )  # fmt: skip


class FlowRegion(RegionVolume, Region):
    """A region whose members follow the flow: hold, cap and buffer from its params."""

    Params = FlowParams

    def __init__(self, params, context) -> None:
        Region.__init__(self, params, context)
        RegionVolume.__init__(self, params, context)

    @property
    def flow_driven(self) -> bool:
        return True

    @property
    def hold(self) -> int:
        return self.params.hold

    @property
    def cap(self) -> int | None:
        return self.params.cap

    @property
    def buffer(self) -> float:
        return self.params.buffer

    def signed_distance(self, points):
        raise TypeError(f"a {self.name} region has no shape: it claims particles, not points")


class FreeSurfaceParams(FlowParams):
    distance: float = Field(
        gt=0, allow_inf_nan=False, description="fine within this distance of the surface (m)"
    )
    #: the surface's number-density deficit (the classic MPS threshold beta)
    surface_ratio: float = Field(
        0.97, gt=0, lt=1, description="a fluid particle with n < this x n0 is on the surface"
    )


class FreeSurfaceRegion(FlowRegion):
    """Fine within ``distance`` of the free surface."""

    name = "free_surface"
    summary = "within a distance of the free surface (number density deficit)"
    Params = FreeSurfaceParams

    def particle_distance(self, flow, particles):
        s = flow.state
        n = s.n
        n0 = flow.reference_density()[:n]
        deficit = s.number_density[:n] < self.params.surface_ratio * n0
        surface = (s.kind[:n] == Kind.FLUID) & deficit
        if not surface.any():
            return np.full(particles.size, _FAR)
        distance, _ = _tree(s.position[:n][surface]).query(s.position[particles])
        return distance - self.params.distance


class ApproachParams(FlowParams):
    horizon: float = Field(
        gt=0, allow_inf_nan=False, description="fine when contact is within this time (s)"
    )
    clearance: float = Field(
        1.0, gt=0, allow_inf_nan=False,
        description="contact at this x the mean diameter of the fluid and solid particle",
    )  # fmt: skip
    min_speed: float = Field(
        0.0, ge=0, allow_inf_nan=False,
        description="closing speeds below this (m/s) do not count (water resting on a wall)",
    )  # fmt: skip
    solids: Literal["all", "walls", "bodies"] = Field(
        "all", description="what the water may reach: every solid, the tank's walls, the bodies"
    )


class ApproachRegion(FlowRegion):
    """Fine where fluid reaches a wall or a body within ``horizon`` at its closing speed."""

    name = "approach"
    summary = "fluid that reaches a wall or body within a time horizon (time to contact)"
    Params = ApproachParams

    def particle_distance(self, flow, particles):
        s, p = flow.state, self.params
        n = s.n
        solid = s.kind[:n] == Kind.WALL
        if p.solids != "all":
            solid &= (s.body[:n] >= 0) == (p.solids == "bodies")
        solids = np.flatnonzero(solid)
        if solids.size == 0 or particles.size == 0:
            return np.full(particles.size, _FAR)
        k = min(_CONTACT_CANDIDATES, solids.size)
        _, near = _tree(s.position[solids]).query(s.position[particles], k=k)
        j = solids[near.reshape(particles.size, k)]
        i = particles[:, None]
        offset = s.position[j] - s.position[i]  # (m, k, d)
        r = np.sqrt((offset**2).sum(axis=-1))
        unit = offset / np.where(r > 0, r, 1.0)[..., None]
        closing = ((s.velocity[i] - s.velocity[j]) * unit).sum(axis=-1)
        gap = r - p.clearance * 0.5 * (s.diameter[i] + s.diameter[j])
        margin = np.maximum(gap, 0.0) - np.maximum(closing - p.min_speed, 0.0) * p.horizon
        return margin.min(axis=1)


class IndicatorParams(FlowParams):
    field: Literal["velocity_gradient", "density_deviation"] = Field(
        description="velocity_gradient: max |u_j - u_i| / r_ij over fluid neighbours (1/s); "
        "density_deviation: |n / n0 - 1|"
    )
    threshold: float = Field(gt=0, allow_inf_nan=False, description="fine above this value")


@njit(cache=True, parallel=True)
def largest_velocity_jump(pos, vel, diameter, kind, indptr, indices, particles, out):
    """out[q] = max |u_j - u_i| / r_ij over fluid j listed for i = particles[q] within two mean
    diameters (any dimension)."""
    for q in prange(particles.shape[0]):
        i = particles[q]
        best = 0.0
        for m in range(indptr[i], indptr[i + 1]):
            j = indices[m]
            if j == i or kind[j] != _FLUID:
                continue
            r2 = 0.0
            du2 = 0.0
            for a in range(pos.shape[1]):
                r2 += (pos[j, a] - pos[i, a]) ** 2
                du2 += (vel[j, a] - vel[i, a]) ** 2
            reach = diameter[i] + diameter[j]  # two mean diameters
            if 0.0 < r2 < reach * reach:
                best = max(best, np.sqrt(du2 / r2))
        out[q] = best


class IndicatorRegion(FlowRegion):
    """Fine where an activity indicator exceeds its threshold."""

    name = "indicator"
    summary = "an indicator above a threshold (velocity gradient, number-density deviation)"
    Params = IndicatorParams

    def value(self, flow, particles) -> np.ndarray:
        """The indicator of the given particles."""
        s, nb = flow.state, flow.neighbours
        if self.params.field == "density_deviation":
            n0 = flow.reference_density()[particles]
            return np.abs(s.number_density[particles] / n0 - 1.0)
        out = np.zeros(particles.size)
        largest_velocity_jump(
            s.position, s.velocity, s.diameter, s.kind, nb.indptr, nb.indices,
            particles.astype(np.int64), out,
        )  # fmt: skip
        return out

    def particle_distance(self, flow, particles):
        value = self.value(flow, particles)
        return flow.state.diameter[particles] * (1.0 - value / self.params.threshold)


class CombineParams(FlowParams):
    mode: Literal["any", "all"] = Field(
        "any", description="any: fine where a member claims it; all: where every member does"
    )
    of: list[dict] = Field(
        min_length=1, description="member regions (any region type, e.g. a static shape)"
    )


def build_member(spec: dict, k: int, context) -> Region:
    """Member ``k`` of a combined region from its config (a ValueError naming ``of[k]``)."""
    if not isinstance(spec, dict) or "type" not in spec:
        raise ValueError(f"of[{k}]: a member region needs a type")
    try:
        cls = context.registry.get("region", spec["type"])
    except KeyError as exc:
        raise ValueError(f"of[{k}].type: {exc.args[0]}") from None
    try:
        params = cls.Params.model_validate({a: b for a, b in spec.items() if a != "type"})
    except ValidationError as exc:
        error = exc.errors()[0]
        where = ".".join(str(part) for part in error["loc"])
        raise ValueError(f"of[{k}].{where}: {error['msg']}") from None
    return cls(params, context)


class CombinedRegion(FlowRegion):
    """The union (``any``) or intersection (``all``) of member regions."""

    name = "combine"
    summary = "any / all of member regions (flow criteria, shapes)"
    Params = CombineParams

    def __init__(self, params, context) -> None:
        super().__init__(params, context)
        if context.registry is None:
            raise ValueError("a combined region is built through the registry")
        self.members = [build_member(spec, k, context) for k, spec in enumerate(params.of)]

    def update(self, time, bodies) -> None:
        for member in self.members:
            member.update(time, bodies)

    def particle_distance(self, flow, particles):
        distances = np.column_stack([m.particle_distance(flow, particles) for m in self.members])
        return distances.min(axis=1) if self.params.mode == "any" else distances.max(axis=1)


@hookimpl
def mpsframe_register_components():
    return [FreeSurfaceRegion, ApproachRegion, IndicatorRegion, CombinedRegion]
