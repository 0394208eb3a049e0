"""Speed against accuracy of the dam break at L/20, L/40 and L/80 (docs/figures/speed_accuracy.png).

    python benchmarks/plot_speed_accuracy.py

Reads the cases of benchmarks/results/dam_break.json (L/40, L/80) and dam_break_l20.json
(L/20), all from ``bench_dam_break.py`` runs to t = 1 s with 2 numba threads: wall time of the
run (log axis) against the front error against Martin & Moyce (relative RMS, T <= 2.5), raw
and with the simulation delayed by 0.2 in T.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"


def load_cases() -> dict:
    cases = {}
    for name in ("dam_break_l20.json", "dam_break.json"):
        path = RESULTS / name
        if path.exists():
            cases.update(json.loads(path.read_text())["cases"])
    return dict(sorted(cases.items(), key=lambda kv: kv[1]["particles"]))


def main() -> None:
    cases = load_cases()
    fig, ax = plt.subplots(figsize=(6.0, 4.0), constrained_layout=True)
    wall = [c["wall_time"] for c in cases.values()]
    for key, label, marker in (
        ("front_rms_raw", "front RMS, raw", "o"),
        ("front_rms_shift_0.2", "front RMS, shifted 0.2 in T", "s"),
    ):
        err = [100 * c[key] for c in cases.values()]
        ax.plot(wall, err, marker=marker, label=label)
        for (name, c), x, y in zip(cases.items(), wall, err, strict=True):
            ax.annotate(
                f"{name}\n{c['fluid_particles']:.0f} fluid",
                (x, y),
                textcoords="offset points",
                xytext=(6, 4),
                fontsize=8,
            )
    ax.set_xscale("log")
    ax.set_xlabel("wall time to t = 1 s [s] (2 numba threads)")
    ax.set_ylabel("front error vs Martin & Moyce, T <= 2.5 [%]")
    ax.set_ylim(0, None)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="center right")
    ax.set_title("Dam break: cost against front accuracy")
    out = ROOT / "docs" / "figures" / "speed_accuracy.png"
    fig.savefig(out, dpi=150)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
