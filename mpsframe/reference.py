"""Reference data vendored with the package, the comparisons made against it, and analytic
reference solutions (the pressure of a column at the instant it is released).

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


def released_column_pressure(
    x: np.ndarray, y: np.ndarray, width: float, height: float, rho: float, g: float,
    terms: int = 400,
) -> np.ndarray:  # fmt: skip
    """Pressure (Pa) in a column of water at rest the instant its right face is released
    (t = 0+, potential flow): the column [0, width] x [0, height] against a wall at x = 0 and
    a floor at y = 0, free at y = height and x = width.

    With a = 0 at t = 0+ the pressure is harmonic, p = 0 on the free faces, dp/dx = 0 on the
    wall and dp/dy = -rho g on the floor.  Writing p = rho g (H - y) + q, q is a sine series in
    s = H - y with k_n = (2n - 1) pi / (2H):
    p = rho g [s - (2/H) sum_n (-1)^(n+1) sin(k_n s) cosh(k_n x) / (k_n^2 cosh(k_n a))].
    The series converges like 1/n^2 (``terms`` 400: ~1e-5 rho g H).
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    s = height - y
    n = np.arange(1, terms + 1)[:, None]
    k = (2 * n - 1) * np.pi / (2 * height)
    # cosh(k x) / cosh(k a) without overflow: exp(k (x - a)) (1 + e^{-2kx}) / (1 + e^{-2ka})
    ratio = np.exp(k * (x - width)) * (1 + np.exp(-2 * k * x)) / (1 + np.exp(-2 * k * width))
    series = ((-1.0) ** (n + 1) * np.sin(k * s) * ratio / (k * k)).sum(axis=0)
    return rho * g * (s - 2 / height * series)


def released_column_error(
    position: np.ndarray, pressure: np.ndarray, width: float, height: float, l0: float,
    rho: float, g: float,
) -> tuple[float, float]:  # fmt: skip
    """(RMS, mean) of (p - p_released) / (rho g H) over the fluid particles given (positions
    (N, 2), pressures (N,)) that lie more than one smoothing length (2.1 l0) from the free
    faces, where a particle method's surface treatment does not blur the comparison."""
    x, y = position[:, 0], position[:, 1]
    exact = released_column_pressure(x, y, width, height, rho, g)
    inner = (x < width - 2.1 * l0) & (y < height - 2.1 * l0)
    err = (pressure - exact)[inner] / (rho * g * height)
    return float(np.sqrt(np.mean(err**2))), float(err.mean())


# --- Lobovsky et al. (2014): pressure on the downstream wall of a dam break -------------------

#: sensor -> height (m) of its centre above the floor, on the downstream wall (H = 300 mm)
LOBOVSKY_SENSORS = {1: 0.003, 2: 0.015, 3: 0.030, 4: 0.080}
#: the experiment's column: height H and width a (m); tank 1.61 m long
LOBOVSKY_HEIGHT, LOBOVSKY_WIDTH = 0.3, 0.6


def lobovsky_pressure(sensor: int) -> np.ndarray:
    """(k, 4) array of (tau, 2.5 % percentile, median, 97.5 % percentile) of p / (rho g H),
    tau = t sqrt(g / H), for sensor 1-4 of Lobovsky et al. (2014), H = 300 mm (file headers:
    source and sampling).  Sensor 3 has the median only (NaN percentiles)."""
    if sensor not in LOBOVSKY_SENSORS:
        raise ValueError(f"sensor must be one of {sorted(LOBOVSKY_SENSORS)}, not {sensor!r}")
    return _table(f"lobovsky_2014_h300_sensor{sensor}.csv")


def centred_moving_average(time: np.ndarray, values: np.ndarray, window: float):
    """(mean, ok): the trapezoidal mean of ``values`` over [t - window/2, t + window/2] at
    each sample (clipped at the ends), and where that interval is not empty."""
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (values[1:] + values[:-1]) * np.diff(time))])
    half = 0.5 * window
    a = np.clip(time - half, time[0], time[-1])
    b = np.clip(time + half, time[0], time[-1])
    span = b - a
    ok = span > 0
    mean = np.zeros_like(values, dtype=float)
    mean[ok] = (np.interp(b, time, cum) - np.interp(a, time, cum))[ok] / span[ok]
    return mean, ok


def ensemble_median(times, values, step: float) -> tuple[np.ndarray, np.ndarray]:
    """(t, median): the point-by-point median of several runs' signals (``times[k]``,
    ``values[k]``, each on its own time steps), interpolated on a common grid of ``step``
    over the time they all cover; what an experiment's median over repetitions is to one
    run of it."""
    start = max(float(t[0]) for t in times)
    end = min(float(t[-1]) for t in times)
    grid = np.arange(start, end + 0.5 * step, step)
    grid = grid[grid <= end]
    stacked = np.array([np.interp(grid, t, v) for t, v in zip(times, values, strict=True)])
    return grid, np.median(stacked, axis=0)


def pressure_against_experiment(
    time: np.ndarray,
    pressure: np.ndarray,
    rho: float,
    g: float,
    sensor: int,
    tau_range: tuple[float, float] = (2.0, 7.0),
    window: float = 0.025,
) -> dict[str, float]:
    """A wall probe's pressure against Lobovsky's sensor, in tau = t sqrt(g/H) and
    p / (rho g H), H = 0.3 m, with no time shift: RMS against the median over ``tau_range``,
    the share of those samples inside the 2.5-97.5 % band, the arrival (first tau with
    p > 0.1), the impact's peak (largest p within 0.5 of the arrival) and its tau, the rise
    (arrival to peak), the plateau (mean over tau 4-6), each for the simulation and the
    median; the noise (RMS of p minus its ``window`` moving average after the arrival, and
    ``noise_late`` from tau 3.5 on, after the impact); ``rms_mean``: the RMS of the two
    curves' ``window`` moving averages' difference (the error of the mean, without the
    noise)."""
    h = LOBOVSKY_HEIGHT
    ref = lobovsky_pressure(sensor)
    tau = time * np.sqrt(g / h)
    p = pressure / (rho * g * h)
    sel = (ref[:, 0] >= tau_range[0]) & (ref[:, 0] <= min(tau_range[1], tau[-1]))
    sim_on_ref = np.interp(ref[sel, 0], tau, p)
    out = {"rms": float(np.sqrt(np.mean((sim_on_ref - ref[sel, 2]) ** 2)))}
    ref_t = ref[:, 0] * np.sqrt(h / g)
    mean_sim, ok_sim = centred_moving_average(time, p, window)
    mean_ref, _ = centred_moving_average(ref_t, ref[:, 2], window)
    smooth = np.interp(ref[sel, 0], tau[ok_sim], mean_sim[ok_sim])
    out["rms_mean"] = float(np.sqrt(np.mean((smooth - mean_ref[sel]) ** 2)))
    band = ~np.isnan(ref[sel, 1])
    inside = (sim_on_ref >= ref[sel, 1]) & (sim_on_ref <= ref[sel, 3])
    out["in_band"] = float(inside[band].mean()) if band.any() else float("nan")
    for name, t, v in (("sim", tau, p), ("exp", ref[:, 0], ref[:, 2])):
        wet = np.flatnonzero(v > 0.1)
        arrival = float(t[wet[0]]) if wet.size else float("nan")
        impact = (t >= arrival) & (t <= arrival + 0.5)
        k = int(np.argmax(np.where(impact, v, -np.inf))) if wet.size else 0
        out[f"arrival_{name}"] = arrival
        out[f"peak_{name}"] = float(v[k]) if wet.size else float("nan")
        out[f"peak_tau_{name}"] = float(t[k]) if wet.size else float("nan")
        out[f"rise_{name}"] = out[f"peak_tau_{name}"] - arrival
        plateau = (t >= 4.0) & (t <= 6.0)
        out[f"plateau_{name}"] = float(v[plateau].mean()) if plateau.any() else float("nan")
        mean, ok = centred_moving_average(t * np.sqrt(h / g), v, window)
        for key, start in (("noise", arrival), ("noise_late", 3.5)):
            after = ok & (t >= start)
            out[f"{key}_{name}"] = float(np.sqrt(np.mean((v[after] - mean[after]) ** 2)))
    return out


def lobovsky_front() -> np.ndarray:
    """(k, 2) array of (tau, X) of the surge front in Lobovsky et al.'s (2014) ETSIN
    experiment, H = 300 mm, a = 600 mm: tau = t sqrt(g/H), X = (x - a)/H."""
    return _table("lobovsky_2014_h300_front.csv")


def lobovsky_front_rms(time: np.ndarray, front: np.ndarray, g: float, shift: float = 0.0):
    """Relative RMS of x_sim / x_exp (x from the upstream wall) against the ETSIN front for
    tau > 0.3 until it reaches the wall; a positive ``shift`` (in tau) delays the simulation."""
    h, a = LOBOVSKY_HEIGHT, LOBOVSKY_WIDTH
    ref = lobovsky_front()
    tau = time * np.sqrt(g / h)
    sel = (ref[:, 0] > 0.3) & (ref[:, 1] < 3.3) & (ref[:, 0] - shift <= tau[-1])
    x = np.interp(ref[sel, 0] - shift, tau, front)
    return float(np.sqrt(np.mean((x / (ref[sel, 1] * h + a) - 1.0) ** 2)))
