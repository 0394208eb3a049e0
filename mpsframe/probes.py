"""Pressure and velocity probes: named points sampled every step into the diagnostics.

A wall probe (``wall: right, at: 0.016``) reads the first (solved) layer of the tank wall, the
particles whose pressure the PPE gives and the dummies behind them copy: the pressure and
velocity interpolated linearly along the wall between the two wall particles on either side
of ``at`` (the pressure a transducer flush with the wall would see, at the wall layer's
centre line l0/2 inside the face).  A fluid probe (``point: [x, y]``) is a Shepard
(normalised) kernel interpolation over fluid particles, each at its own smoothing length:
``p = sum_j p_j w_j V_j / sum_j w_j V_j`` with ``w_j = w(|x - x_j|, h_j)``; its ``fill`` is
``sum_j w_j V_j / n0`` (n0 of the reference size: about 1 inside the fluid, 0 where it is dry;
a dry probe reads p = 0 and u = v = NaN).

Each probe writes one row per step to ``/diagnostics/probes/NAME``: (pressure, u, v, fill),
``fill`` NaN for wall probes read from the wall layer; the dataset's attributes hold its kind
and position.  A wall probe may read the fluid instead (``read: fluid``: the Shepard
interpolation above at the point on the wall's face; ``read: finest``: the fluid while the
fluid particles it weighs are finer than the wall's, else the wall layer): a variable-size run
whose fine particles reach a wall of coarse wall particles then reads the pressure at the fine
spacing, where the wall layer's would be interpolated between particles one coarse l0 apart.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numba import njit

from mpsframe.state import Kind

__all__ = ["Probe", "ProbeSampler", "probes_of", "COLUMNS", "WALL_AXES"]

#: the columns of a probe's row
COLUMNS = ("pressure", "u", "v", "fill")
#: wall -> (axis along the wall, axis across it)
WALL_AXES = {"left": (1, 0), "right": (1, 0), "floor": (0, 1), "ceiling": (0, 1)}
_WALL_ = np.int8(Kind.WALL)
_FLUID = np.int8(Kind.FLUID)


@dataclass(frozen=True)
class Probe:
    """One probe: its name, kind (wall | fluid), position (m) and, for a wall probe, the wall."""

    name: str
    kind: str
    position: tuple[float, float]
    wall: str | None = None
    #: what a wall probe reads: wall | fluid | finest
    read: str = "wall"

    @property
    def dataset(self) -> str:
        return f"probes/{self.name}"


def probes_of(config: Any) -> list[Probe]:
    """The configured probes with their positions (checked by :func:`check_probes`)."""
    out = []
    tank = config.scene.tank
    for spec in config.diagnostics.probes:
        if spec.point is not None:
            out.append(Probe(spec.name, "fluid", (float(spec.point[0]), float(spec.point[1]))))
            continue
        face = {"left": 0.0, "right": tank.width if tank else 0.0, "floor": 0.0,
                "ceiling": tank.height if tank else 0.0}[spec.wall]  # fmt: skip
        along, _ = WALL_AXES[spec.wall]
        pos = (float(spec.at), face) if along == 0 else (face, float(spec.at))
        out.append(Probe(spec.name, "wall", pos, spec.wall, spec.read))
    return out


@njit(cache=True)
def _wall_sample(pos, p, vel, kind, body, n, along, across, line, half_gap, at, out):
    """Linear interpolation along a tank wall's first layer (particles within ``half_gap`` of
    its centre line ``line``) at coordinate ``at``; ``out`` = (p, u, v)."""
    lo, hi = -1, -1
    lo_s, hi_s = -np.inf, np.inf
    for i in range(n):
        if kind[i] != _WALL_ or body[i] >= 0 or abs(pos[i, across] - line) > half_gap:
            continue
        s = pos[i, along]
        if at >= s > lo_s:
            lo, lo_s = i, s
        if at <= s < hi_s:
            hi, hi_s = i, s
    if lo < 0 and hi < 0:
        out[:] = np.nan
        return
    if lo < 0:
        lo, lo_s = hi, hi_s
    if hi < 0:
        hi, hi_s = lo, lo_s
    t = 0.0 if hi_s == lo_s else (at - lo_s) / (hi_s - lo_s)
    out[0] = (1.0 - t) * p[lo] + t * p[hi]
    out[1] = (1.0 - t) * vel[lo, 0] + t * vel[hi, 0]
    out[2] = (1.0 - t) * vel[lo, 1] + t * vel[hi, 1]


@njit(cache=True)
def _fluid_sample(pos, p, vel, vol, kind, h, n, x, y, weight, support_ratio, n0, out):
    """Shepard interpolation at (x, y) over fluid particles at their own h; ``out`` = (p, u,
    v, fill); returns the weighted mean diameter of the particles it weighed (0 if none)."""
    s = 0.0
    sp = 0.0
    su = 0.0
    sv = 0.0
    sd = 0.0
    for j in range(n):
        if kind[j] != _FLUID:
            continue
        dx = pos[j, 0] - x
        dy = pos[j, 1] - y
        r = math.sqrt(dx * dx + dy * dy)
        if r >= support_ratio * h[j]:
            continue
        wv = weight(r, h[j]) * vol[j]
        s += wv
        sp += wv * p[j]
        su += wv * vel[j, 0]
        sv += wv * vel[j, 1]
        sd += wv * math.sqrt(vol[j])
    out[3] = s / n0
    if s > 0.0:
        out[0] = sp / s
        out[1] = su / s
        out[2] = sv / s
        return sd / s
    out[0] = 0.0
    out[1] = np.nan
    out[2] = np.nan
    return 0.0


class ProbeSampler:
    """Samples the configured probes from the state; :meth:`row` gives a diagnostics row's
    ``probes/NAME`` columns."""

    def __init__(self, probes: list[Probe], tank, kernel, n0: float) -> None:
        self.probes = probes
        self.kernel = kernel
        self.n0 = float(n0)
        self._walls = {}
        for probe in probes:
            if probe.kind != "wall":
                continue
            along, across = WALL_AXES[probe.wall]
            gap = tank.spacing[across]
            sign = -1.0 if probe.wall in ("left", "floor") else 1.0
            line = probe.position[across] + sign * 0.5 * gap
            self._walls[probe.name] = (along, across, line, 0.25 * gap)
        #: the wall particles' size: a ``finest`` probe reads the fluid where it is finer
        self.wall_diameter = float(min(tank.spacing)) if self._walls else 0.0

    def row(self, state, smoothing_length: np.ndarray) -> dict[str, np.ndarray]:
        """One (pressure, u, v, fill) per probe; ``smoothing_length``: each particle's h."""
        out: dict[str, np.ndarray] = {}
        s, n = state, state.n
        for probe in self.probes:
            values = np.full(len(COLUMNS), np.nan)
            x, y = probe.position
            if probe.kind == "fluid" or probe.read != "wall":
                k = self.kernel
                size = _fluid_sample(s.position, s.pressure, s.velocity, s.volume, s.kind,
                                     smoothing_length, n, x, y, k.weight, k.support_ratio,
                                     self.n0, values)  # fmt: skip
                coarse = probe.read == "finest" and not 0 < size < 0.99 * self.wall_diameter
            if probe.kind == "wall" and (probe.read == "wall" or coarse):
                along, across, line, half_gap = self._walls[probe.name]
                at = probe.position[along]
                values[3] = np.nan
                _wall_sample(s.position, s.pressure, s.velocity, s.kind, s.body, n, along,
                             across, line, half_gap, at, values)  # fmt: skip
            out[probe.dataset] = values
        return out

    def attributes(self) -> dict[str, dict[str, Any]]:
        """Per dataset: the probe's kind, position (m), wall and column names."""
        return {
            p.dataset: {"kind": p.kind, "position": np.asarray(p.position),
                        "wall": p.wall or "", "read": p.read,
                        "columns": ",".join(COLUMNS)}  # fmt: skip
            for p in self.probes
        }
