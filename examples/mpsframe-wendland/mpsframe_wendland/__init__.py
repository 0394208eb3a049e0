"""A third-party mpsframe plugin: the Wendland C2 kernel, normalised in 2-D.

    w(r) = 7 / (4 pi h^2) (1 - q/2)^4 (2 q + 1)   for q = r / h <= 2,   0 beyond,

so the support is 2h, like the built-in cubic spline, and the integral of w over the plane is 1.
Select it in a config with ``method: {kernel: {type: wendland_c2}}``.
"""

from __future__ import annotations

import math

from pydantic import Field

import mpsframe
from mpsframe.interfaces import Kernel, Params
from mpsframe.jit import pair_function

__version__ = "0.1.0"
__all__ = ["WendlandC2", "WendlandC2Params", "wendland_c2_weight"]


# A module-level function of its arguments only.  The constants are written inside it: the
# key under which numba caches the core loops specialised on this function is derived from its
# bytecode and literal constants, so editing a literal gives a fresh key, while editing the
# value of a module global (or of a closure variable) would not.
@pair_function
def wendland_c2_weight(r: float, h: float) -> float:
    """w(r, h) in 1/m^2: 7/(4 pi h^2) (1 - q/2)^4 (2q + 1) for q = r/h < 2, else 0."""
    q = r / h
    if q >= 2.0:
        return 0.0
    t = 1.0 - 0.5 * q
    t2 = t * t
    return 7.0 / (4.0 * math.pi * h * h) * t2 * t2 * (2.0 * q + 1.0)


class WendlandC2Params(Params):
    """The YAML section ``method.kernel`` when ``type: wendland_c2`` (unknown keys are errors)."""

    h_factor: float = Field(2.1, gt=0, description="h = h_factor * l0 (support 2h)")


class WendlandC2(Kernel):
    """Wendland C2 kernel, normalised in 2-D, support 2h."""

    name = "wendland_c2"
    summary = "Wendland C2, normalised in 2-D, support 2h, h = 2.1 l0"
    Params = WendlandC2Params
    includes_self = True

    @property
    def h(self) -> float:
        return self.params.h_factor * self.context.l0

    @property
    def support(self) -> float:
        return 2.0 * self.h

    @property
    def weight(self):
        return wendland_c2_weight


@mpsframe.hookimpl
def mpsframe_register_components():
    return [WendlandC2]
