"""Wall pressure of the Lobovsky et al. (2014) dam break against the experiment.

Usage (from the repository root)::

    python docs/scripts/lobovsky_pressure.py RUN.h5 [RUN.h5 ...] [--labels A B ...] [-o FILE]

For every run (configs/lobovsky_dam_break.yaml or a variant of it) and probe S1-S4, prints the
comparison of :func:`mpsframe.reference.pressure_against_experiment` as a markdown row: RMS
against the median (tau = t sqrt(g/H) 2-7, p / (rho g H), H = 0.3 m, no time shift), share
inside the 2.5-97.5 % band, arrival, peak and its tau, plateau (tau 4-6) and noise, with the
median's own values beside them.  Draws the four sensors (median and band) with the runs'
probes over them to docs/figures/lobovsky_pressure.png unless ``-o`` says otherwise.

With ``--ensemble`` the runs are realizations of one setting (configs/sweeps/
lobovsky_ensemble.yaml): it adds the rows of their point-by-point median over the first 1, 2,
4, ... runs and all of them (:func:`mpsframe.reference.ensemble_median`, on the data's 0.5 ms
grid), the experiment's own kind of curve, and draws that median over the runs.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import mpsframe
from mpsframe.reference import (
    LOBOVSKY_HEIGHT,
    LOBOVSKY_SENSORS,
    ensemble_median,
    lobovsky_pressure,
    pressure_against_experiment,
)

STEP = 0.0005  # the vendored data's sampling (s)

FIGURE = Path(__file__).resolve().parents[1] / "figures" / "lobovsky_pressure.png"


def probes(path: Path) -> tuple[np.ndarray, dict[int, np.ndarray], float, float, str]:
    """Time, each sensor's probe pressure (Pa), rho, g and status of one run file."""
    with mpsframe.open_run(path) as run:
        time = np.asarray(run.diagnostics["time"])
        out = {s: np.asarray(run.probes[f"S{s}"]["values"][:, 0]) for s in LOBOVSKY_SENSORS}
        fluid = run.config["fluid"]
        return time, out, float(fluid["rho"]), float(fluid["g"]), run.status


def row(label: str, sensor: int, c: dict[str, float]) -> str:
    def both(key: str) -> str:
        return f"{c[key + '_sim']:.2f} ({c[key + '_exp']:.2f})"

    band = "-" if np.isnan(c["in_band"]) else f"{100 * c['in_band']:.0f} %"
    cells = [label, f"S{sensor}", f"{c['rms']:.3f}", f"{c['rms_mean']:.3f}", band,
             both("arrival"), both("peak"), both("peak_tau"), both("plateau"), both("noise"),
             both("noise_late")]  # fmt: skip
    return "| " + " | ".join(cells) + " |"


def ensemble_rows(paths: list[Path], curves: list) -> list:
    """Print the median-over-realizations rows; return the curves to draw: the median of all
    runs first, then the single runs."""
    runs = [probes(path) for path in paths]
    rho, g = runs[0][2], runs[0][3]
    sizes = sorted({*(2**k for k in range(len(runs).bit_length()) if 2**k < len(runs)),
                    len(runs)})  # fmt: skip
    median = {}
    for size in sizes:
        for sensor in LOBOVSKY_SENSORS:
            t, m = ensemble_median([r[0] for r in runs[:size]],
                                   [r[1][sensor] for r in runs[:size]], STEP)  # fmt: skip
            median[sensor] = m
            c = pressure_against_experiment(t, m, rho, g, sensor)
            print(row(f"median of {size}", sensor, c))
    tau = t * np.sqrt(g / LOBOVSKY_HEIGHT)
    return [(f"median of {len(runs)} runs", tau, median, rho * g * LOBOVSKY_HEIGHT)] + curves


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--labels", nargs="*")
    parser.add_argument("-o", "--output", type=Path, default=FIGURE)
    parser.add_argument("--ensemble", action="store_true", help="the runs are realizations")
    args = parser.parse_args(argv)
    labels = args.labels or [p.stem for p in args.runs]
    header = ["run", "sensor", "RMS vs median", "RMS of 25 ms means", "in band", "arrival tau",
              "peak", "peak tau", "plateau", "noise", "noise tau > 3.5"]  # fmt: skip
    print("| " + " | ".join(header) + " |")
    print("|" + " --- |" * len(header))
    curves = []
    for label, path in zip(labels, args.runs, strict=True):
        time, p, rho, g, status = probes(path)
        curves.append((label, time * np.sqrt(g / LOBOVSKY_HEIGHT), p, rho * g * LOBOVSKY_HEIGHT))
        for sensor in LOBOVSKY_SENSORS:
            c = pressure_against_experiment(time, p[sensor], rho, g, sensor)
            print(row(label if status == "completed" else f"{label} ({status})", sensor, c))
    if args.ensemble:
        curves = ensemble_rows(args.runs, curves)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(LOBOVSKY_SENSORS), 1, figsize=(8, 10), sharex=True)
    for ax, sensor in zip(axes, LOBOVSKY_SENSORS, strict=True):
        ref = lobovsky_pressure(sensor)
        if not np.isnan(ref[:, 1]).all():
            ax.fill_between(ref[:, 0], ref[:, 1], ref[:, 3], color="0.85", label="2.5-97.5 %")
        ax.plot(ref[:, 0], ref[:, 2], color="k", lw=1.2, label="experiment, median")
        for k, (label, tau, p, scale) in enumerate(curves):
            single = args.ensemble and k > 0  # a realization: drawn light, labelled once
            ax.plot(tau, p[sensor] / scale, lw=0.6 if single else (0.8 if k else 1.0),
                    color="tab:orange" if single else None, alpha=0.35 if single else 1.0,
                    zorder=2 if single else 3,
                    label=("single runs" if k == 1 else None) if single else label)  # fmt: skip
        height = 1000 * LOBOVSKY_SENSORS[sensor]
        ax.set_ylabel(f"S{sensor} ({height:.0f} mm)\np / (rho g H)")
        ax.set_xlim(2.0, 7.2)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, ncol=2)
    axes[-1].set_xlabel("tau = t sqrt(g/H)")
    fig.suptitle("Lobovsky et al. (2014), H = 300 mm: downstream-wall pressure")
    fig.tight_layout()
    args.output.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.output, dpi=110)
    print(f"figure -> {args.output}")


if __name__ == "__main__":
    main()
