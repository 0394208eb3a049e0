"""Kernels: the cubic spline of the paper (eqs. 3-5) and the classic MPS kernel."""

from __future__ import annotations

import numpy as np
from pydantic import Field

from mpsframe import hookimpl
from mpsframe.interfaces import Kernel, Params
from mpsframe.jit import pair_function, stable_jit_function

_ALPHA = 15.0 / (7.0 * np.pi)


@pair_function
def cubic_spline_weight(r: float, h: float) -> float:
    """Eq. 3: alpha (2/3 - R^2 + R^3/2) for R <= 1, alpha (2 - R)^3 / 6 for R <= 2, R = r/h.

    Written without branches, as alpha ((2 - R)_+^3 - 4 (1 - R)_+^3) / 6 (the same cubic on
    each piece, zero beyond 2h): the pair loops then compile to selects instead of
    mispredicted jumps, which made the kernel half the cost of the number density.
    """
    inv_h = 1.0 / h
    q = r * inv_h
    a = max(2.0 - q, 0.0)
    b = max(1.0 - q, 0.0)
    return _ALPHA * inv_h * inv_h * (a * a * a - 4.0 * b * b * b) * (1.0 / 6.0)


@pair_function
def classic_mps_weight(r: float, re: float) -> float:
    """Koshizuka's w = re/r - 1 for 0 < r < re (singular at 0: no self term)."""
    if r >= re or r <= 0.0:
        return 0.0
    return re / r - 1.0


class CubicSplineParams(Params):
    h_factor: float = Field(2.1, gt=0, description="h = h_factor * l0 (paper: 2.1)")


class CubicSpline(Kernel):
    """Cubic B-spline, normalised in 2-D, support 2h (the paper's kernel)."""

    name = "cubic_spline"
    summary = "cubic spline, eqs. 3-5, support 2h, h = 2.1 l0"
    Params = CubicSplineParams
    includes_self = True

    @property
    def h(self) -> float:
        return self.params.h_factor * self.context.l0

    @property
    def support(self) -> float:
        return 2.0 * self.h

    @property
    def weight(self):
        return stable_jit_function(cubic_spline_weight)


class ClassicParams(Params):
    re_factor: float = Field(2.1, gt=0, description="effective radius re = re_factor * l0")


class ClassicMPSKernel(Kernel):
    """Classic MPS kernel re/r - 1; n0 and the lambdas come from the initial lattice."""

    name = "classic"
    summary = "classic MPS kernel re/r - 1, re = 2.1 l0, no self term"
    Params = ClassicParams
    includes_self = False

    @property
    def h(self) -> float:
        return self.params.re_factor * self.context.l0

    @property
    def support(self) -> float:
        return self.h

    @property
    def weight(self):
        return stable_jit_function(classic_mps_weight)


@hookimpl
def mpsframe_register_components():
    return [CubicSpline, ClassicMPSKernel]
