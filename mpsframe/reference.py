"""Reference data vendored with the package, and the comparisons made against it.

Martin & Moyce (1952), collapse of a water column of width a and height 2a (n^2 = 2):
front position Z = x/a against T = t sqrt(2 g / a), residual column height H = h/(2a) against
tau = t sqrt(g / a).  Copied from the project's shared data (``shared/data``); the files keep
their source header.
"""

from __future__ import annotations

from importlib import resources

import numpy as np


def _table(name: str) -> np.ndarray:
    with resources.files("mpsframe").joinpath("data", name).open() as fh:
        rows = [line for line in fh if line.strip() and not line.startswith("#")]
    return np.loadtxt(rows[1:], delimiter=",")


def martin_moyce_front() -> np.ndarray:
    """(k, 2) array of (T, Z)."""
    return _table("martin_moyce_1952_front.csv")


def martin_moyce_residual_height() -> np.ndarray:
    """(k, 2) array of (tau, H)."""
    return _table("martin_moyce_1952_residual_height.csv")


def front_curve(time: np.ndarray, front: np.ndarray, width: float, g: float):
    """Non-dimensional (T, Z) of a simulated front."""
    return time * np.sqrt(2 * g / width), front / width


def front_rms(
    time: np.ndarray,
    front: np.ndarray,
    width: float,
    g: float,
    shift: float = 0.0,
    t_max: float = 2.5,
) -> float:
    """Relative RMS of Z_sim(T - shift) against the experiment for 0 < T <= t_max.

    A positive ``shift`` delays the simulation (the experiment's gate took time to open).
    """
    t_sim, z_sim = front_curve(time, front, width, g)
    ref = martin_moyce_front()
    sel = (ref[:, 0] > 0) & (ref[:, 0] <= t_max) & (ref[:, 0] - shift >= t_sim[0])
    z = np.interp(ref[sel, 0] - shift, t_sim, z_sim)
    return float(np.sqrt(np.mean(((z - ref[sel, 1]) / ref[sel, 1]) ** 2)))


def best_front_shift(time, front, width, g, t_max: float = 2.5) -> tuple[float, float]:
    """The shift in T (0 to 0.5) that minimises :func:`front_rms`, and that RMS."""
    shifts = np.linspace(0.0, 0.5, 101)
    errors = [front_rms(time, front, width, g, s, t_max) for s in shifts]
    k = int(np.argmin(errors))
    return float(shifts[k]), float(errors[k])


def residual_height_rms(time, height, width, g, tau_max: float = 4.2) -> float:
    """Relative RMS of the residual column height H = h/(2a) against the experiment."""
    tau = time * np.sqrt(g / width)
    ref = martin_moyce_residual_height()
    sel = (ref[:, 0] > 0) & (ref[:, 0] <= min(tau_max, tau[-1]))
    h = np.interp(ref[sel, 0], tau, height / (2 * width))
    return float(np.sqrt(np.mean(((h - ref[sel, 1]) / ref[sel, 1]) ** 2)))
