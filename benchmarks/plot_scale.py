"""Cost per particle-step against the particle count (docs/figures/scale.png) from
benchmarks/results/scale.json (``bench_dam_break.py --cases L/20,L/40,L/80,L/160 --end 0.1``).

    python benchmarks/plot_scale.py
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT  # noqa: E402


def main() -> None:
    cases = json.loads((ROOT / "benchmarks/results/scale.json").read_text())["cases"]
    n = [c["particles"] for c in cases.values()]
    us = [1e6 / c["particle_steps_per_s"] for c in cases.values()]
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.loglog(n, us, "o-")
    # a narrow log range: label the decades of n only, and a few plain cost values
    ax.yaxis.set_major_locator(ticker.FixedLocator([1, 1.5, 2, 2.5, 3, 4, 5]))
    ax.yaxis.set_major_formatter(ticker.ScalarFormatter())
    ax.yaxis.set_minor_formatter(ticker.NullFormatter())
    ax.xaxis.set_minor_formatter(ticker.NullFormatter())
    ax.set_ylim(min(us) / 1.5, max(us) * 1.5)
    for label, x, y in zip(cases, n, us):
        ax.annotate(label, (x, y), textcoords="offset points", xytext=(4, 4))
    ax.set_xlabel("particles (all kinds)")
    ax.set_ylabel("us per particle-step (2 threads)")
    ax.set_title("dam break to 0.1 s: cost against size")
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    out = ROOT / "docs/figures/scale.png"
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
