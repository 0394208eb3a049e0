"""Does the dam-break front converge?  L/20 to L/160 against each other and Martin & Moyce.

Usage (from the repository root; the runs are the shipped configs to 1 s)::

    mpsframe run configs/dam_break_l20.yaml -o DIR/dam_break_l20.h5
    mpsframe run configs/dam_break.yaml -o DIR/dam_break.h5
    mpsframe run configs/dam_break_l80.yaml -o DIR/dam_break_l80.h5
    python docs/scripts/front_convergence.py DIR/dam_break_l20.h5 DIR/dam_break.h5 \
        DIR/dam_break_l80.h5 [DIR/dam_break_l160.h5]

The runs halve l0 from one to the next.  The fronts Z(T) are compared on 0 < T <= 2.5 (before
the far wall): the RMS of the differences between successive resolutions, the observed order
p = log2(e_coarse / e_fine) of each consecutive triple, the Richardson-extrapolated front
Z_f + (Z_f - Z_c) / (2^p - 1) from the two finest, and each one's RMS against the experiment,
raw and at its best shift in T.
"""

from __future__ import annotations

import argparse
import math

import numpy as np

import mpsframe
from mpsframe.reference import front_curve, martin_moyce_front

T_MAX = 2.5


def front_of(path: str) -> tuple[str, float, np.ndarray, np.ndarray, float]:
    """(name, l0, T, Z, L) of a run (T from 0, with the initial front Z = 1; L the column's
    width)."""
    with mpsframe.open_run(path) as run:
        d, cfg = run.diagnostics, run.config
    width = float(cfg["scene"]["fluid"][0]["x"][1]) - float(cfg["scene"]["fluid"][0]["x"][0])
    g = float(cfg["fluid"]["g"])
    t, z = front_curve(d["time"], d["front_position"], width, g)
    return str(cfg.get("name", path)), float(cfg["scene"]["l0"]), t, z, width


def rms_against_experiment(t: np.ndarray, z: np.ndarray, shift: float = 0.0) -> float:
    ref = martin_moyce_front()
    sel = (ref[:, 0] > 0) & (ref[:, 0] <= T_MAX)
    zs = np.interp(ref[sel, 0] - shift, t, z)
    return float(np.sqrt(np.mean(((zs - ref[sel, 1]) / ref[sel, 1]) ** 2)))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", help="three or more run files, coarse to fine, l0 halving")
    args = ap.parse_args(argv)
    if len(args.runs) < 3:
        ap.error("needs at least three resolutions (an order takes two differences)")
    fronts = [front_of(p) for p in args.runs]
    grid = np.linspace(0.05, T_MAX, 246)
    z = [np.interp(grid, t, f) for _, _, t, f, _ in fronts]
    names = [f"L/{round(width / l0)}" for _, l0, _, _, width in fronts]
    diffs = [float(np.sqrt(np.mean(((a - b) / b) ** 2))) for a, b in zip(z, z[1:])]
    for k, e in enumerate(diffs):
        print(f"RMS of Z({names[k]}) - Z({names[k + 1]}): {100 * e:.2f} %")
    orders = [math.log2(a / b) if b > 0 else math.inf for a, b in zip(diffs, diffs[1:])]
    for k, p in enumerate(orders):
        print(f"observed order from {names[k]}, {names[k + 1]}, {names[k + 2]}: {p:.2f}")
    order = orders[-1]
    rows = [(name, l0, t, f) for name, l0, t, f, _ in fronts]
    if order > 0.2:
        extrapolated = z[-1] + (z[-1] - z[-2]) / (2**order - 1)
        rows.append((f"Richardson ({names[-2]}, {names[-1]})", float("nan"), grid, extrapolated))
    print("| front | l0 (m) | RMS vs Martin & Moyce, raw | best shift in T | RMS at it |")
    print("| --- | --- | --- | --- | --- |")
    for name, l0, t, f in rows:
        raw = rms_against_experiment(t, f)
        shifts = np.linspace(0.0, 0.5, 101)
        errors = [rms_against_experiment(t, f, s) for s in shifts]
        k = int(np.argmin(errors))
        print(f"| {name} | {l0:.4g} | {100 * raw:.1f} % | {shifts[k]:.3f} | "
              f"{100 * errors[k]:.1f} % |")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
