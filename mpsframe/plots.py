"""Figures of a run, read through :func:`mpsframe.open_run`: front, diagnostics, snapshot, compare.

Every function draws on a matplotlib :class:`~matplotlib.figure.Figure` with an Agg canvas of
its own (pyplot and the global backend are left alone), so they work headless and in scripts::

    from mpsframe import open_run, plots

    with open_run("runs/dam_break.h5") as run:
        plots.save(plots.front(run), "front.png")

The ``*_file`` functions are what the command line calls: they check the input, open the run,
draw and save, and raise :class:`~mpsframe.output.summary.OutputError` with a one-line message
on bad input.
"""

from __future__ import annotations

import difflib
import shutil
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import EllipseCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure

from mpsframe.output.reader import Frame, Run
from mpsframe.output.summary import OutputError, column_scale, open_checked
from mpsframe.reference import front_curve, martin_moyce_front, martin_moyce_residual_height

KINDS = ("front", "diagnostics", "snapshot")
COLORS = {"pressure": "p (Pa)", "diameter": "diameter (m)", "velocity": "|u| (m/s)"}
FORMATS = (".png", ".svg")
WALL_GREY, DUMMY_GREY = "0.55", "0.82"


# --- figures --------------------------------------------------------------------------------


def new_figure(nrows: int = 1, ncols: int = 1, size=(6.4, 4.8)):
    """A figure on its own Agg canvas and its axes array."""
    fig = Figure(figsize=size, layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(nrows, ncols, squeeze=False)
    return fig, axes


def label_of(run: Run) -> str:
    """A run's legend label: its file stem, with the config name when that differs."""
    name = str(run.attrs.get("name") or "")
    stem = run.path.stem
    return stem if not name or name == stem else f"{stem} ({name})"


def front(run: Run, ax=None) -> Figure:
    """Front Z = x/L against T = t sqrt(2g/L), and residual height H = h/(2L) against
    tau = t sqrt(g/L), with Martin & Moyce (1952).  ``ax``: a pair of axes, or None."""
    diag = run.diagnostics
    if "front_position" not in diag:
        raise OutputError(
            f"{run.path} has no front_position diagnostic (run it with diagnostics.dam_break: true)"
        )
    width, g = column_scale(run)
    fig, (ax_front, ax_height) = _axes(ax, 1, 2, (10.0, 4.2))
    t = diag["time"]
    mm = martin_moyce_front()
    ax_front.plot(mm[:, 0], mm[:, 1], "o", mfc="none", color="k", label="Martin & Moyce (1952)")
    T, Z = front_curve(t, diag["front_position"], width, g)
    ax_front.plot(T, Z, "-", label=label_of(run))
    ax_front.set(xlabel=r"$T = t\sqrt{2g/L}$", ylabel=r"$Z = x/L$", title="surge front")
    mh = martin_moyce_residual_height()
    ax_height.plot(mh[:, 0], mh[:, 1], "o", mfc="none", color="k", label="Martin & Moyce (1952)")
    if "column_height" in diag:
        tau = t * np.sqrt(g / width)
        ax_height.plot(tau, diag["column_height"] / (2 * width), "-", label=label_of(run))
    ax_height.set(xlabel=r"$\tau = t\sqrt{g/L}$", ylabel=r"$H = h/(2L)$", title="residual column")
    for a in (ax_front, ax_height):
        a.grid(alpha=0.3)
        a.legend()
    fig.suptitle(f"{label_of(run)}: dam break, L = {width:g} m")
    return fig


def diagnostics(run: Run, ax=None) -> Figure:
    """Particle count, dt, PPE iterations, fluid volume drift, momentum, kinetic energy."""
    diag = _diagnostics(run)
    fig, axes = _axes(ax, 3, 2, (10.0, 8.5))
    a = list(np.ravel(axes))
    t = diag["time"]
    a[0].plot(t, diag["n_particles"], label="all")
    if "n_fluid" in diag:
        a[0].plot(t, diag["n_fluid"], label="fluid")
        a[0].legend()
    a[0].set(ylabel="particles")
    a[1].semilogy(t, diag["dt"])
    a[1].set(ylabel="dt (s)")
    a[2].plot(t, diag["ppe_iterations"])
    a[2].set(ylabel="PPE iterations")
    volume = diag["fluid_volume"]
    v0 = float(run.attrs.get("fluid_area") or volume[0])
    a[3].plot(t, (volume - v0) / v0)
    a[3].set(ylabel="fluid volume drift (V - V0)/V0")
    momentum = diag["momentum"]
    a[4].plot(t, momentum[:, 0], label="x")
    a[4].plot(t, momentum[:, 1], label="y")
    a[4].legend()
    a[4].set(ylabel="momentum (kg m/s per m)")
    a[5].plot(t, diag["kinetic_energy"])
    a[5].set(ylabel="kinetic energy (J per m)")
    for axis in a:
        axis.grid(alpha=0.3)
        axis.set_xlabel("t (s)")
    fig.suptitle(f"{label_of(run)}: diagnostics ({run.status})")
    return fig


def snapshot(
    run: Run, time: float | Sequence[float] | None = None, color: str = "pressure", ax=None
) -> Figure:
    """The frame nearest ``time`` (default: the last), particles to scale, fluid coloured.

    Several times give panels (two per row, in time order) on one colour scale."""
    color = check_color(color)
    times = list(time) if isinstance(time, Sequence) else [time]
    frames = [frame_near(run, t) for t in times]
    ncols = min(len(frames), 2)
    nrows = -(-len(frames) // ncols)
    fig, axes = _axes(ax, nrows, ncols, (7.0 * ncols + 1.0, 4.2 * nrows + 0.4))
    for extra in axes[len(frames):]:
        extra.set_visible(False)
    norm = None
    if len(frames) > 1:
        values = [color_values(f, color)[f.mask("fluid")] for f in frames]
        norm = Normalize(*_limits(np.concatenate(values)))
    for axis, frame in zip(axes, frames, strict=False):
        mappable = draw_particles(axis, frame, color, norm)
        axis.set_title(f"{label_of(run)}: t = {frame.time:.4g} s (step {frame.step})")
    fig.colorbar(mappable, ax=axes[: len(frames)], label=COLORS[color], shrink=0.8)
    return fig


COMPARE_CURVES = ("n_fluid", "wall_time", "front")
FRONT_RANGE = 1.3  # compare's front panel spans this times the experiment's last T
CURVE_LABELS = {
    "n_fluid": "fluid particles",
    "n_particles": "particles (fluid, walls, dummies)",
    "wall_time": "cumulative wall time (s)",
    "n_diameters": "distinct fluid diameters",
    "n_diameters_interface": "distinct diameters near a region boundary",
    "ppe_iterations": "PPE iterations",
}


def compare(runs: Sequence[Run], ax=None, curves: Sequence[str] = COMPARE_CURVES) -> Figure:
    """Curves of several runs against time, one panel per curve: any per-step diagnostic
    (``NAME`` for a scalar, ``NAME.x`` / ``NAME.y`` for a vector, e.g. ``body_force.x``) or
    ``front`` (against Martin & Moyce).  A run without a curve's diagnostic is left out of
    that panel; ``n_fluid`` falls back to ``n_particles`` for old files."""
    curves = check_curves(runs, curves)
    fig, a = _axes(ax, 1, len(curves), (5.0 * len(curves), 4.2))
    for axis, curve in zip(a, curves, strict=True):
        if curve == "front":
            _front_panel(axis, runs)
            continue
        for run in runs:
            values = _curve(run, curve)
            if values is not None:
                axis.plot(run.diagnostics["time"], values, label=label_of(run))
        axis.set(xlabel="t (s)", ylabel=CURVE_LABELS.get(curve, curve), title=curve)
    for axis in a:
        axis.grid(alpha=0.3)
        axis.legend(fontsize="small")
    return fig


def _front_panel(axis, runs: Sequence[Run]) -> None:
    mm = martin_moyce_front()
    axis.plot(mm[:, 0], mm[:, 1], "o", mfc="none", color="k", label="Martin & Moyce (1952)")
    for run in runs:
        if "front_position" not in run.diagnostics:
            continue
        width, g = column_scale(run)
        diag = run.diagnostics
        T, Z = front_curve(diag["time"], diag["front_position"], width, g)
        axis.plot(T, Z, label=label_of(run))
    # the surge ends at the far wall: show the experiment's range, not the sloshing after it
    axis.set_xlim(0.0, FRONT_RANGE * float(mm[:, 0].max()))
    axis.set(xlabel=r"$T = t\sqrt{2g/L}$", ylabel=r"$Z = x/L$", title="surge front")


def _curve(run: Run, curve: str) -> np.ndarray | None:
    """The values of ``curve`` per step, or None when the run does not record it."""
    diag = run.diagnostics
    name, _, part = curve.partition(".")
    if name == "n_fluid" and name not in diag:
        name = "n_particles"
    if name not in diag:
        return None
    values = np.asarray(diag[name], dtype=float)
    if part:
        return values.reshape(len(values), -1)[:, "xy".index(part)]
    return values if values.ndim == 1 else np.linalg.norm(values.reshape(len(values), -1), axis=1)


def check_curves(runs: Sequence[Run], curves: Sequence[str]) -> list[str]:
    """Every curve is ``front`` or a diagnostic of at least one run (vector parts .x/.y)."""
    known = {"front"}
    for run in runs:
        _diagnostics(run)
        for key, values in run.diagnostics.items():
            known.add(key)
            if np.ndim(values) == 2 and np.shape(values)[1] == 2:
                known.update({f"{key}.x", f"{key}.y"})
    known.add("n_fluid")
    curves = [c.strip() for c in curves if c.strip()]
    if not curves:
        raise OutputError("--curves is empty (give diagnostic names, e.g. n_fluid,wall_time,front)")
    for curve in curves:
        if curve not in known:
            close = difflib.get_close_matches(curve, sorted(known), n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise OutputError(
                f"unknown curve {curve!r} (choose front or a diagnostic: "
                f"{', '.join(sorted(known - {'front'}))}){hint}"
            )
    return curves


def draw_particles(ax, frame: Frame, color: str, norm: Normalize | None = None, cmap="viridis"):
    """Fluid coloured by ``color`` (circles of the particle diameter), walls grey, dummies
    light grey when the frame holds them; equal aspect.  Returns the fluid collection."""
    pos, diam = frame["position"], frame["diameter"]
    for kind, grey in (("dummy", DUMMY_GREY), ("wall", WALL_GREY)):
        if kind in frame.kinds and frame.mask(kind).any():
            m = frame.mask(kind)
            ax.add_collection(_circles(ax, pos[m], diam[m], facecolors=grey, edgecolors="none"))
    fluid = frame.mask("fluid")
    values = color_values(frame, color)[fluid]
    if norm is None:
        norm = Normalize(*_limits(values))
    coll = _circles(ax, pos[fluid], diam[fluid], cmap=cmap, norm=norm, edgecolors="none")
    coll.set_array(values)
    ax.add_collection(coll)
    if len(pos):
        pad = float(diam.max())
        ax.set_xlim(pos[:, 0].min() - pad, pos[:, 0].max() + pad)
        ax.set_ylim(pos[:, 1].min() - pad, pos[:, 1].max() + pad)
    ax.set_aspect("equal")
    ax.set(xlabel="x (m)", ylabel="y (m)")
    return coll


def color_values(frame: Frame, color: str) -> np.ndarray:
    if color == "velocity":
        return np.hypot(frame["velocity"][:, 0], frame["velocity"][:, 1])
    return np.asarray(frame[color], dtype=float)


def save(fig: Figure, path: str | Path) -> Path:
    """Save as PNG or SVG (by extension), creating the folder."""
    path = Path(path)
    check_format(path, FORMATS)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=150)
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {exc.strerror or exc}") from None
    return path


# --- animation ------------------------------------------------------------------------------


def animate(run: Run, path: str | Path, color: str = "pressure", fps: int = 10) -> Path:
    """Every frame as an animation: ``.gif`` (Pillow) or ``.mp4`` (needs ffmpeg)."""
    from matplotlib.animation import FFMpegWriter, FuncAnimation, PillowWriter

    path = Path(path)
    check_movie(path, fps)
    writer = PillowWriter(fps=fps) if path.suffix.lower() == ".gif" else FFMpegWriter(fps=fps)
    color = check_color(color)
    if len(run) == 0:
        raise OutputError(f"{run.path} has no frames")
    lo, hi = np.inf, -np.inf
    for frame in run:
        v = color_values(frame, color)[frame.mask("fluid")]
        if v.size:
            lo, hi = min(lo, float(v.min())), max(hi, float(v.max()))
    norm = Normalize(*_limits(np.array([lo, hi]) if np.isfinite(lo) else np.zeros(1)))
    fig, axes = new_figure(1, 1, (8.0, 5.0))
    axis = axes[0, 0]
    first = run.frame(0)
    fig.colorbar(draw_particles(axis, first, color, norm), ax=axis, label=COLORS[color])
    limits = _run_limits(run)

    def show(index: int):
        frame = run.frame(index)
        for coll in list(axis.collections):
            coll.remove()
        draw_particles(axis, frame, color, norm)
        axis.set_xlim(*limits[0])
        axis.set_ylim(*limits[1])
        axis.set_title(f"{label_of(run)}: t = {frame.time:.4g} s")
        return axis.collections

    movie = FuncAnimation(fig, show, frames=len(run), blit=False, repeat=False)
    path.parent.mkdir(parents=True, exist_ok=True)
    movie.save(path, writer=writer, dpi=100)
    return path


def check_movie(path: Path, fps: int) -> None:
    """A .gif, or an .mp4 with ffmpeg installed; a positive frame rate."""
    check_format(path, (".gif", ".mp4"))
    if fps <= 0:
        raise OutputError(f"--fps must be positive, not {fps}")
    if path.suffix.lower() == ".mp4" and shutil.which("ffmpeg") is None:
        raise OutputError(
            f"writing {path.name} needs ffmpeg, which is not installed; write a .gif instead"
        )


def _run_limits(run: Run) -> tuple[tuple[float, float], tuple[float, float]]:
    """Axis limits holding every frame (the tank does not move, the splash does)."""
    lo, hi = np.full(2, np.inf), np.full(2, -np.inf)
    for frame in run:
        pos, diam = frame["position"], frame["diameter"]
        if len(pos):
            pad = float(diam.max())
            lo = np.minimum(lo, pos.min(axis=0) - pad)
            hi = np.maximum(hi, pos.max(axis=0) + pad)
    return (float(lo[0]), float(hi[0])), (float(lo[1]), float(hi[1]))


# --- what the command line calls -------------------------------------------------------------


def plot_file(
    run_path: str | Path,
    kind: str,
    output: str | Path | None = None,
    time: float | Sequence[float] | None = None,
    color: str = "pressure",
) -> Path:
    """``mpsframe plot``: one figure of one run, saved to ``output`` (default RUN_KIND.png)."""
    if kind not in KINDS:
        raise OutputError(f"unknown plot kind {kind!r} (choose {', '.join(KINDS)})")
    check_color(color)
    out = Path(output) if output else Path(run_path).with_name(f"{Path(run_path).stem}_{kind}.png")
    check_format(out, FORMATS)
    with open_checked(run_path) as run:
        if kind == "front":
            fig = front(run)
        elif kind == "diagnostics":
            fig = diagnostics(run)
        else:
            fig = snapshot(run, time, color)
        return save(fig, out)


def compare_file(
    run_paths: Sequence[str | Path],
    output: str | Path | None = None,
    curves: Sequence[str] = COMPARE_CURVES,
) -> Path:
    """``mpsframe compare``: the curves of several runs on one figure."""
    first = Path(run_paths[0])
    out = Path(output) if output else first.with_name(f"{first.stem}_compare.png")
    check_format(out, FORMATS)
    runs = []
    try:
        for p in run_paths:
            runs.append(open_checked(p))
        return save(compare(runs, curves=curves), out)
    finally:
        for run in runs:
            run.close()


def animate_file(
    run_path: str | Path, output: str | Path | None = None, color: str = "pressure", fps: int = 10
) -> Path:
    """``mpsframe animate``: every frame to a GIF or MP4 (default RUN.gif)."""
    out = Path(output) if output else Path(run_path).with_suffix(".gif")
    check_movie(out, fps)  # before reading any frame
    with open_checked(run_path) as run:
        return animate(run, out, color, fps)


# --- checks and helpers ---------------------------------------------------------------------


def check_color(color: str) -> str:
    if color not in COLORS:
        raise OutputError(f"unknown --color {color!r} (choose {', '.join(COLORS)})")
    return color


def check_format(path: Path, formats: Sequence[str]) -> None:
    if Path(path).suffix.lower() not in formats:
        raise OutputError(
            f"cannot write {path}: unsupported format (use {' or '.join(formats)})"
        )


def frame_near(run: Run, time: float | None) -> Frame:
    """The frame nearest ``time`` (the last if None); a time outside the run is an error."""
    times = run.times
    if len(times) == 0:
        raise OutputError(f"{run.path} has no frames")
    if time is None:
        return run.frame(len(times) - 1)
    tol = 1e-9 * max(1.0, abs(float(times[-1])))
    if not (times[0] - tol <= time <= times[-1] + tol):
        raise OutputError(
            f"time {time:g} s is outside the run's frames ({times[0]:.4g} to {times[-1]:.4g} s)"
        )
    return run.frame_at(time)


def _diagnostics(run: Run) -> dict[str, np.ndarray]:
    diag = run.diagnostics
    if "time" not in diag or diag["time"].size == 0:
        raise OutputError(f"{run.path} has no diagnostics (no step was completed)")
    return diag


def _axes(ax, nrows: int, ncols: int, size):
    """(figure, axes) from the given axes (any nesting), or a new figure."""
    if ax is None:
        fig, axes = new_figure(nrows, ncols, size)
        return fig, list(axes.ravel())
    flat = list(np.ravel(np.asarray(ax, dtype=object)))
    if len(flat) != nrows * ncols:
        raise ValueError(f"need {nrows * ncols} axes, got {len(flat)}")
    return flat[0].figure, flat


def _circles(ax, centres: np.ndarray, diameters: np.ndarray, **kwargs) -> EllipseCollection:
    """Circles with diameters in data units (equal aspect keeps them round)."""
    return EllipseCollection(
        diameters,
        diameters,
        np.zeros(len(diameters)),
        units="xy",
        offsets=centres,
        offset_transform=ax.transData,
        **kwargs,
    )


def _limits(values: np.ndarray) -> tuple[float, float]:
    if values.size == 0:
        return 0.0, 1.0
    lo, hi = float(values.min()), float(values.max())
    if hi <= lo:  # a constant field (e.g. one diameter): a visible, centred range
        pad = abs(lo) * 0.05 or 1.0
        return lo - pad, hi + pad
    return lo, hi


# --- sweeps ---------------------------------------------------------------------------------

SWEEP_ERROR, SWEEP_COST = "front_rms", "cpu_time"
#: cell colours of the stability atlas
ATLAS_STATES = {
    "not run": "white",
    "stable": "#9fd49f",
    "diverged": "#e8747c",
    "mixed": "#f3b562",
    "failed": "0.65",
}


def _sweep_groups(results) -> list[dict]:
    """Rows merged over repeats: one entry per (variant, config hash), metrics as medians of
    their finite values, status diverged if any repeat diverged, failed if all failed."""
    groups: dict[tuple[str, str], list[dict]] = {}
    for row in results.rows:
        groups.setdefault((row["variant"], row["config_hash"]), []).append(row)
    out = []
    for (variant, _), rows in groups.items():
        statuses = {r["status"] for r in rows}
        ran = [r for r in rows if r["status"] != "failed"]
        if not ran:
            status = "failed"
        elif "diverged" in statuses:
            status = "diverged"
        else:
            status = "ok"
        entry = {"variant": variant, "status": status, "rows": rows}
        for name in (*results.metrics, "wall_time"):
            values = np.array([r[name] for r in ran], float)
            values = values[np.isfinite(values)]
            entry[name] = float(np.median(values)) if values.size else np.nan
        for name in results.axes:
            entry[name] = rows[0][name]
        out.append(entry)
    return out


def _check_metric(name: str, results, option: str) -> str:
    from mpsframe.registry import unknown_name_message

    if name not in results.metrics:
        raise OutputError(
            f"unknown {option} {name!r}: {unknown_name_message(name, results.metrics)} "
            f"(the metric columns of {results.path})"
        )
    return name


def _check_axis(name: str, results) -> str:
    """An axis by its dotted path or by a unique tail of it (``cfl`` for ``time.cfl``)."""
    from mpsframe.registry import unknown_name_message

    if name in results.axes:
        return name
    tails = [a for a in results.axes if a.endswith("." + name)]
    if len(tails) == 1:
        return tails[0]
    if not results.axes:
        raise OutputError(f"{results.path} has no axes: the atlas needs two")
    message = unknown_name_message(name, results.axes)
    if "did you mean" not in message:  # try the last parts of the paths (gama -> gamma)
        by_tail = {a.rsplit(".", 1)[-1]: a for a in results.axes}
        close = difflib.get_close_matches(name, list(by_tail), n=1)
        if close:
            message += f" (did you mean {by_tail[close[0]]!r}?)"
    raise OutputError(f"unknown axis {name!r}: {message}")


def _short(path: str) -> str:
    parts = path.split(".")
    return parts[-2] if parts[-1] == "type" and len(parts) > 1 else parts[-1]


def _axis_text(value) -> str:
    if isinstance(value, float):
        return f"{value:g}"
    return "-" if value is None else str(value)


def _pareto(points: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """The lower-left envelope: points no other point beats in both coordinates, by x."""
    front: list[tuple[float, float]] = []
    for x, y in sorted(points):
        if not front or y < front[-1][1]:
            front.append((x, y))
    return front


def speed_accuracy(results, error: str = SWEEP_ERROR, cost: str = SWEEP_COST, ax=None) -> Figure:
    """Cost (log y) against error of every point of a sweep (repeats merged by median),
    coloured by variant; diverged points as x; the Pareto front of the stable ones as a step
    line.  ``results``: :func:`mpsframe.sweep.read_results`."""
    error = _check_metric(error, results, "--error")
    cost = _check_metric(cost, results, "--cost")
    groups = _sweep_groups(results)
    fig, (axis,) = _axes(ax, 1, 1, (7.5, 5.2))
    variants = list(dict.fromkeys(g["variant"] for g in groups))
    colours = {v: f"C{i % 10}" for i, v in enumerate(variants)}
    stable, left_out = [], 0
    annotate = len(groups) <= 40 and results.axes
    for variant in variants:
        members = [g for g in groups if g["variant"] == variant]
        for status, marker in (("ok", "o"), ("diverged", "x")):
            sel = [
                g
                for g in members
                if g["status"] == status and np.isfinite(g[error]) and g[cost] > 0
            ]
            if not sel:
                continue
            label = (variant or "points") + (" (diverged)" if status == "diverged" else "")
            axis.scatter(
                [g[error] for g in sel],
                [g[cost] for g in sel],
                marker=marker,
                color=colours[variant],
                label=label,
                zorder=3,
            )
            if status == "ok":
                stable += [(g[error], g[cost]) for g in sel]
            if annotate:
                for g in sel:
                    text = ", ".join(f"{_short(a)}={_axis_text(g[a])}" for a in results.axes)
                    axis.annotate(
                        text, (g[error], g[cost]), textcoords="offset points", xytext=(4, 3),
                        fontsize=6, color=colours[variant],
                    )  # fmt: skip
        left_out += sum(
            1
            for g in members
            if g["status"] == "failed" or not (np.isfinite(g[error]) and g[cost] > 0)
        )
    if not stable and not any(np.isfinite(g[error]) for g in groups):
        raise OutputError(f"{results.path}: no point has a finite {error} to plot")
    front = _pareto(stable)
    if front:
        # the boundary of what the front dominates: down from the top at the most accurate
        # point, then a step at every point, out to the least accurate one
        shown = [g[error] for g in groups if np.isfinite(g[error]) and g[cost] > 0]
        xs = [front[0][0], *(x for x, _ in front), max(shown)]
        ys = [max(g[cost] for g in groups if np.isfinite(g[cost])), *(y for _, y in front)]
        ys.append(ys[-1])
        axis.step(xs, ys, where="post", color="k", lw=1.0, zorder=2, label="Pareto front")
    axis.set_yscale("log")
    finite = np.array([g[error] for g in groups if np.isfinite(g[error])], float)
    if finite.size and finite.min() > 0 and finite.max() / finite.min() > 20:
        axis.set_xscale("log")
    axis.set(xlabel=error, ylabel=cost + (" (s)" if cost in ("cpu_time", "wall_time") else ""))
    axis.grid(alpha=0.3, which="both")
    axis.legend(fontsize=8)
    title = f"{results.path.resolve().parent.name}: {cost} against {error}"
    if left_out:
        title += f"\n({left_out} point(s) failed or without a finite value, not shown)"
    axis.set_title(title, fontsize=10)
    return fig


def _ordered_values(values: list) -> list:
    unique = list(dict.fromkeys(_json_key(v) for v in values))
    originals = {_json_key(v): v for v in values}
    items = [originals[k] for k in unique]
    if all(isinstance(v, int | float) and not isinstance(v, bool) for v in items):
        items.sort()
    return items


def _json_key(value) -> str:
    import json

    return json.dumps(value, sort_keys=True)


def stability_atlas(results, axis_x: str, axis_y: str, ax=None) -> Figure:
    """Stable and diverged points over two axes, one panel per variant; diverged cells show
    the time of divergence (``time_to_divergence``, when the sweep computed it).  A cell that
    holds several points (other axes, repeats) is ``mixed`` when they disagree."""
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.patches import Patch

    axis_x, axis_y = _check_axis(axis_x, results), _check_axis(axis_y, results)
    if axis_x == axis_y:
        raise OutputError(f"the atlas needs two different axes (got {axis_x} twice)")
    rows = results.rows
    if not rows:
        raise OutputError(f"{results.path} has no rows")
    xs = _ordered_values([r[axis_x] for r in rows])
    ys = _ordered_values([r[axis_y] for r in rows])
    variants = list(dict.fromkeys(r["variant"] for r in rows))
    fig, axes = _axes(ax, 1, len(variants), (1.2 + 3.6 * len(variants), 4.2))
    states = list(ATLAS_STATES)
    cmap = ListedColormap(list(ATLAS_STATES.values()))
    norm = BoundaryNorm(np.arange(len(states) + 1) - 0.5, cmap.N)
    has_time = "time_to_divergence" in results.metrics
    seen: set[str] = set()
    ix = {_json_key(v): i for i, v in enumerate(xs)}
    iy = {_json_key(v): i for i, v in enumerate(ys)}
    for axis, variant in zip(axes, variants):
        cells: dict[tuple[int, int], list[dict]] = {}
        for r in rows:
            if r["variant"] == variant:
                cells.setdefault((iy[_json_key(r[axis_y])], ix[_json_key(r[axis_x])]), []).append(r)
        grid = np.zeros((len(ys), len(xs)), int)
        for (j, i), members in cells.items():
            status = {m["status"] for m in members}
            if status == {"ok"}:
                state = "stable"
            elif status == {"diverged"}:
                state = "diverged"
            elif status == {"failed"}:
                state = "failed"
            else:
                state = "mixed"
            grid[j, i] = states.index(state)
            seen.add(state)
            if "diverged" in status:
                times = [m["time_to_divergence"] for m in members if has_time]
                times = [t for t in times if np.isfinite(t)]
                text = f"{min(times):.3g} s" if times else "div."
                axis.text(i, j, text, ha="center", va="center", fontsize=7)
        axis.imshow(grid, cmap=cmap, norm=norm, origin="lower", aspect="auto")
        axis.set_xticks(range(len(xs)), [_axis_text(v) for v in xs], fontsize=8)
        axis.set_yticks(range(len(ys)), [_axis_text(v) for v in ys], fontsize=8)
        axis.set_xticks(np.arange(len(xs) + 1) - 0.5, minor=True)
        axis.set_yticks(np.arange(len(ys) + 1) - 0.5, minor=True)
        axis.grid(which="minor", color="white", lw=1.5)
        axis.tick_params(which="minor", length=0)
        axis.set(xlabel=axis_x, ylabel=axis_y, title=variant or "all points")
    used = [s for s in states if s in seen]
    fig.legend(
        handles=[Patch(facecolor=ATLAS_STATES[s], edgecolor="0.4", label=s) for s in used],
        loc="outside lower center",
        ncol=len(used),
        fontsize=8,
    )
    fig.suptitle(
        f"{results.path.resolve().parent.name}: stability"
        + (" (diverged cells: time of divergence)" if has_time else ""),
        fontsize=10,
    )
    return fig


def plot_sweep_file(
    directory: str | Path,
    output: str | Path | None = None,
    error: str | None = None,
    cost: str | None = None,
    atlas: Sequence[str] | None = None,
) -> Path:
    """``mpsframe plot-sweep``: the speed-accuracy chart of DIR/results.csv, or with
    ``atlas=(AXIS1, AXIS2)`` the stability atlas; default files next to results.csv."""
    from mpsframe.sweep import RESULTS, SweepError, read_results

    directory = Path(directory)
    csv_path = directory if directory.suffix == ".csv" else directory / RESULTS
    default = "stability_atlas.png" if atlas else "speed_accuracy.png"
    out = Path(output) if output else csv_path.with_name(default)
    check_format(out, FORMATS)
    if not csv_path.is_file():
        raise OutputError(f"no sweep results: {csv_path} (run mpsframe sweep first)")
    try:
        results = read_results(csv_path)
    except SweepError as exc:
        raise OutputError(str(exc)) from None
    if atlas:
        fig = stability_atlas(results, atlas[0], atlas[1])
    else:
        fig = speed_accuracy(results, error or SWEEP_ERROR, cost or SWEEP_COST)
    return save(fig, out)
