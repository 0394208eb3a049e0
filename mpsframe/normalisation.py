"""Operator constants n0, C_grad and C_lap from the initial lattice or from integrals.

The paper defines lambda_1, lambda_2 (eqs. 10, 12) by continuous integrals and sets n0 = 1.
On the discrete lattice of spacing l0 those constants leave the gradient of a linear field
1.7 % low (method notes).  The ``lattice`` rule instead takes each constant from the sums over
the initial square lattice, which makes n of an interior particle exactly n0, the gradient of a
linear field and the Laplacian of x^2 exact there:

    n0     = sum_j w_ij V_j (+ self term)
    C_grad = d / sum_{j != i} geometry(r, w, V) r^2        (= d / (lambda_1 n0) for eq. 9)
    C_lap  = 2d / sum_{j != i} pair_weight(r, w, V) r^2    (= 2d / (lambda_2 n0) for eq. 11)

The ``continuous`` rule replaces each sum over V_j by the integral over the plane.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from scipy.integrate import quad

NormalisationRule = Literal["lattice", "continuous"]


@dataclass(frozen=True)
class OperatorConstants:
    """The constants every operator shares, and the lambda's they correspond to."""

    n0: float
    c_grad: float
    c_lap: float
    rule: str

    def lambdas(self, dim: int = 2) -> tuple[float, float]:
        """(lambda_1, lambda_2) implied for eq. 9 / eq. 11: lambda_1 = d/(C n0) etc."""
        return dim / (self.c_grad * self.n0), 2 * dim / (self.c_lap * self.n0)


def square_lattice_offsets(spacing: float, radius: float) -> np.ndarray:
    """Offsets r_j - r_i of a square lattice within ``radius`` of a site (site excluded)."""
    m = int(np.ceil(radius / spacing)) + 1
    g = np.arange(-m, m + 1) * spacing
    xx, yy = np.meshgrid(g, g)
    off = np.column_stack([xx.ravel(), yy.ravel()])
    r = np.hypot(off[:, 0], off[:, 1])
    keep = (r < radius) & (r > 0)
    return off[keep]


def operator_constants(kernel, gradient, laplacian, l0: float, rule: str, dim: int = 2):
    """n0, C_grad, C_lap for the given components, by the lattice or the continuous rule."""
    w, h, support = kernel.weight, kernel.h, kernel.support
    self_w = w(0.0, h) if kernel.includes_self else 0.0
    if rule == "lattice":
        volume = l0**dim
        r = np.hypot(*square_lattice_offsets(l0, support).T)
        wr = np.array([w(x, h) for x in r])
        n0 = float(np.sum(wr) * volume + self_w * volume)
        m_grad = float(sum(gradient.geometry(x, wx, volume) * x * x for x, wx in zip(r, wr)))
        m_lap = float(sum(laplacian.pair_weight(x, wx, volume) * x * x for x, wx in zip(r, wr)))
    elif rule == "continuous":

        def integral(f):
            val, _ = quad(lambda x: f(x) * 2.0 * np.pi * x, 0.0, support, limit=200)
            return val

        n0 = integral(lambda x: w(x, h))
        m_grad = integral(lambda x: gradient.geometry(x, w(x, h), 1.0) * x * x if x > 0 else 0.0)
        m_lap = integral(lambda x: laplacian.pair_weight(x, w(x, h), 1.0) * x * x)
    else:
        raise ValueError(f"unknown normalisation rule {rule!r}")
    return OperatorConstants(n0=n0, c_grad=dim / m_grad, c_lap=2 * dim / m_lap, rule=rule)
