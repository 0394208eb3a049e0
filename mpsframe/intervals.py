"""Resolution intervals by linear programming (paper §3.1, eqs. 20-26).

Volumes are in units of V0 = l0^2.  The coarse region keeps particles in [1 - a, 1 + a], the
fine region in [1/7 - b, 1/7 + b].  The constraints make every split or merge land inside the
interval of the region it happens in, so a particle splits or merges once and then stays:

    (20) 1 - a <= (1/7 + b + 1 + a) / 7 <= 1 + a
    (21) 1 - a <= (1 + a) / 7          <= 1 + a
    (22) 1/7 - b <= (1 + a) / 7        <= 1/7 + b
    (23) 1/7 - b <= X / 7              <= 1/7 + b,  X = (1 + b)/7 as printed,
                                                     X = 1/7 + b as the text reads
    (24) 1 - a <= 1/7 + b
    (25) 1 - a >= 0        (26) 1/7 - b >= 0

and a + b (or w_a a + w_b b) is minimised.  Eq. 23 as printed gives the paper's point P
(a = 3/4, b = 6/50); the reading "the largest fine particle splits once and stays" gives
b = 3/28.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from scipy.optimize import linprog

Eq23 = Literal["printed", "corrected"]


def constraints(eq23: Eq23 = "printed") -> tuple[np.ndarray, np.ndarray]:
    """(A, c) with A @ [a, b] <= c for eqs. 20-26."""
    rows: list[tuple[float, float, float]] = []

    def between(lo, mid, hi):
        """lo <= mid <= hi for affine forms given as (coef_a, coef_b, const)."""
        rows.append((lo[0] - mid[0], lo[1] - mid[1], mid[2] - lo[2]))
        rows.append((mid[0] - hi[0], mid[1] - hi[1], hi[2] - mid[2]))

    coarse_lo, coarse_hi = (-1.0, 0.0, 1.0), (1.0, 0.0, 1.0)
    fine_lo, fine_hi = (0.0, -1.0, 1 / 7), (0.0, 1.0, 1 / 7)
    between(coarse_lo, (1 / 7, 1 / 7, (1 / 7 + 1) / 7), coarse_hi)  # (20)
    between(coarse_lo, (1 / 7, 0.0, 1 / 7), coarse_hi)  # (21)
    between(fine_lo, (1 / 7, 0.0, 1 / 7), fine_hi)  # (22)
    # ((1 + b) / 7) / 7 as printed, (1/7 + b) / 7 as the text reads
    x = (0.0, 1 / 49, 1 / 49) if eq23 == "printed" else (0.0, 1 / 7, 1 / 49)
    between(fine_lo, x, fine_hi)  # (23)
    rows.append((-1.0, -1.0, 1 / 7 - 1.0))  # (24): 1 - a <= 1/7 + b
    rows.append((1.0, 0.0, 1.0))  # (25): a <= 1
    rows.append((0.0, 1.0, 1 / 7))  # (26): b <= 1/7
    arr = np.array(rows)
    return arr[:, :2], arr[:, 2]


@dataclass(frozen=True)
class Intervals:
    """The optimal a, b and the volume intervals they give (units of l0^2)."""

    a: float
    b: float
    unique: bool
    eq23: str
    weights: tuple[float, float]

    @property
    def coarse(self) -> tuple[float, float]:
        return (1 - self.a, 1 + self.a)

    @property
    def fine(self) -> tuple[float, float]:
        return (1 / 7 - self.b, 1 / 7 + self.b)

    def table(self) -> dict[str, float]:
        return {
            "a": self.a,
            "b": self.b,
            "Vmax1": self.coarse[1],
            "Vmin1": self.coarse[0],
            "Vmax2": self.fine[1],
            "Vmin2": self.fine[0],
        }


def solve_intervals(eq23: Eq23 = "printed", weights: tuple[float, float] = (1.0, 1.0)):
    """Minimise w_a a + w_b b over eqs. 20-26 with scipy's linprog (HiGHS)."""
    a_ub, b_ub = constraints(eq23)
    res = linprog(weights, A_ub=a_ub, b_ub=b_ub, bounds=[(0, None), (0, None)], method="highs")
    if not res.success:
        raise ValueError(f"the interval LP has no solution: {res.message}")
    a, b = res.x
    return Intervals(
        float(a), float(b), _is_unique(a_ub, b_ub, weights, res.fun), eq23, tuple(weights)
    )


def _is_unique(a_ub, b_ub, weights, best: float, tol: float = 1e-9) -> bool:
    """The optimum is unique when a and b are pinned on the optimal face."""
    a_eq = np.array([weights])
    spans = []
    for k in range(2):
        for sign in (1.0, -1.0):
            c = np.zeros(2)
            c[k] = sign
            r = linprog(
                c,
                A_ub=a_ub,
                b_ub=b_ub,
                A_eq=a_eq,
                b_eq=[best + tol],
                bounds=[(0, None), (0, None)],
                method="highs",
            )
            spans.append(sign * r.fun)
    return abs(spans[0] - spans[1]) < 1e-6 and abs(spans[2] - spans[3]) < 1e-6


def weight_dependence(eq23: Eq23 = "printed", ratios=(0.1, 0.33, 1.0, 3.0, 10.0)):
    """The optimum for several weight ratios w_a / w_b."""
    return [solve_intervals(eq23, (r, 1.0)) for r in ratios]


def plot_feasible_region(eq23: Eq23, path: str) -> None:
    """Fig. 6: the feasible (a, b) region and the optimum."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    a_ub, b_ub = constraints(eq23)
    aa, bb = np.meshgrid(np.linspace(0, 1, 501), np.linspace(0, 1 / 7, 501))
    pts = np.column_stack([aa.ravel(), bb.ravel()])
    ok = (pts @ a_ub.T <= b_ub + 1e-12).all(axis=1).reshape(aa.shape)
    opt = solve_intervals(eq23)
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.contourf(aa, bb, ok, levels=[0.5, 1.5], colors=["#9ecae1"])
    ax.plot(opt.a, opt.b, "ro")
    ax.annotate(
        f"P (a={opt.a:.3f}, b={opt.b:.4f})",
        (opt.a, opt.b),
        textcoords="offset points",
        xytext=(-120, 10),
    )
    ax.set_xlabel("a (coarse half-width, l0^2)")
    ax.set_ylabel("b (fine half-width, l0^2)")
    ax.set_title(f"feasible intervals, eq. 23 {eq23}")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
