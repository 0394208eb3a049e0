"""Shared fixtures: the registry, lattice clouds and small configs."""

from __future__ import annotations

import os
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import yaml

import mpsframe
from mpsframe.cli import main
from mpsframe.interfaces import BuildContext
from mpsframe.method import build_component
from mpsframe.neighbors import NeighbourList
from mpsframe.registry import get_registry
from mpsframe.state import Kind, ParticleState

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = ROOT / "configs"
# the tests run the configs as written: overrides a shell exported (mpsframe/cli_env.py) would
# change what every command of the suite reads; the tests of the variable set it themselves
os.environ.pop("MPSFRAME_SET", None)


def load_script(name: str, path: Path):
    """A tool of docs/scripts/ (not a package) imported as module ``name``."""
    import importlib.util
    import sys

    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="session")
def registry():
    return get_registry()


def make_context(
    l0: float = 1.0, kernel: str | None = "cubic_spline", **kernel_params
) -> BuildContext:
    """A build context at spacing ``l0``; with ``kernel`` (and its params), carrying that
    kernel's h, support and self weight, as every component after the kernel gets it in a run."""
    ctx = BuildContext(
        l0=l0, rho=1000.0, nu=1e-6, gravity=(0.0, -9.8), seed=0, registry=get_registry()
    )
    if kernel is None:
        return ctx
    cls = get_registry().get("kernel", kernel)
    return ctx.with_kernel(cls(cls.Params.model_validate(kernel_params), ctx))


def make_component(slot: str, name: str, l0: float = 1.0, **params):
    """Build one registered component with the given params (the context of a run with the
    default kernel)."""
    cls = get_registry().get(slot, name)
    ctx = make_context(l0, kernel=None if slot == "kernel" else "cubic_spline")
    return cls(cls.Params.model_validate(params), ctx)


def cloud_state(points: np.ndarray, diameter: float | np.ndarray) -> ParticleState:
    """A state of fluid particles at ``points``."""
    state = ParticleState.allocate(len(points))
    state.add(points, Kind.FLUID, diameter)
    return state


def square_lattice(n: int, l0: float = 1.0) -> np.ndarray:
    g = (np.arange(n) - (n - 1) / 2) * l0
    xx, yy = np.meshgrid(g, g, indexing="ij")
    return np.column_stack([xx.ravel(), yy.ravel()])


def hex_lattice(n: int, l0: float = 1.0) -> np.ndarray:
    """Hexagonal lattice with the same area per particle (l0^2) as the square one."""
    a = l0 * np.sqrt(2 / np.sqrt(3))
    pts = []
    for j in range(n):
        for i in range(n):
            pts.append(((i + 0.5 * (j % 2)) * a, j * a * np.sqrt(3) / 2))
    pts = np.array(pts)
    return pts - pts.mean(axis=0)


#: results.csv columns that measure time, which differ from run to run
TIMING = {"wall_time", "cpu_time", "run_wall_time"}


def results_table(out: Path) -> dict[str, dict[str, str]]:
    """A sweep's results.csv by point id, the timing columns left out."""
    import csv

    with (out / "results.csv").open(newline="") as fh:
        rows = list(csv.DictReader(fh))
    return {r["point_id"]: {k: v for k, v in r.items() if k not in TIMING} for r in rows}


def neighbours_of(state: ParticleState, support: float) -> NeighbourList:
    """One cutoff for every pair (no skin)."""
    nb = NeighbourList.single(support)
    nb.update(state)
    return nb


def pair_list(state: ParticleState, kernel, smoothing, l0: float = 1.0) -> NeighbourList:
    """The list a run builds: per-pair cutoffs from the kernel and the smoothing rule."""
    nb = NeighbourList(
        kernel.support_ratio,
        0.0,
        smoothing.pair_h,
        lambda d: smoothing.particle_h(d, kernel.h, l0),
        slope=smoothing.slope,
        own_density=smoothing.own_density,
    )
    nb.update(state)
    return nb


__all__ = [
    "build_component",
    "make_context",
    "make_component",
    "cloud_state",
    "square_lattice",
    "hex_lattice",
    "neighbours_of",
    "pair_list",
]


# --- sweeps: test_sweep.py and test_sweep_metrics.py -------------------------------------------

SWEEP_METRICS = ["front_rms", "run_wall_time", "particle_steps"]


def write_sweep(directory: Path, name: str = "tiny.yaml", **spec) -> Path:
    """A sweep file on dam_break_l20 to 0.02 s, its base given relative to the file."""
    data = {
        "base": os.path.relpath(CONFIGS / "dam_break_l20.yaml", directory),
        "overrides": {"time.end": 0.02, "output.frame_interval": 0.01},
        "axes": {"time.cfl": [0.1, 0.2], "method.ppe.gamma": [0.0, 0.008]},
        "metrics": SWEEP_METRICS,
    }
    data.update(spec)
    path = directory / name
    directory.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def cli(capsys, *argv):
    """``mpsframe ARGV`` in this process: (exit code, stdout, stderr)."""
    rc = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


@pytest.fixture(scope="session")
def tiny(tmp_path_factory):
    """The 2 x 2 sweep run on the process pool with two jobs (through the Python API)."""
    tmp = tmp_path_factory.mktemp("sweep")
    path = write_sweep(tmp / "spec")
    out = tmp / "pool"
    rows = mpsframe.sweep(path, out, jobs=2)
    return SimpleNamespace(path=path, out=out, rows=rows, tmp=tmp)


def surface_offset(run, window: float = 0.5) -> float:
    """Median, over the frames of the run's last ``window`` seconds, of how far the highest
    fluid particle sits above its initial height (m).  One frame's highest particle is one
    particle's excursion: the still tank's jumps by 0.1 l0 from frame to frame (L/20: 0.07 to
    0.17 l0 over the last 0.5 s), so a single final frame passes or fails by chance."""
    first = run.frame(0)
    top0 = first["position"][first.mask("fluid"), 1].max()
    end = run.frame(-1).time
    offsets = [
        frame["position"][frame.mask("fluid"), 1].max() - top0
        for frame in run
        if frame.time >= end - window - 1e-9
    ]
    return float(np.median(offsets))


# --- figures: read back what a plot command wrote ----------------------------------------------


def png_facts(path: Path) -> tuple[tuple[int, int], float, int]:
    """(width, height) of a PNG, the share of its pixels that are not white (ink), and how many
    colours it holds (in steps of 16 per channel): a blank, clipped or monochrome figure fails
    the caller's bounds where a non-empty file would pass."""
    from PIL import Image

    with Image.open(path) as image:
        assert image.format == "PNG", image.format
        pixels = np.asarray(image.convert("RGB"))
        size = image.size
    ink = float((pixels.min(axis=2) < 250).mean())
    colours = len(np.unique(pixels.reshape(-1, 3) // 16, axis=0))
    return size, ink, colours


def svg_facts(path: Path) -> tuple[int, set[str]]:
    """The number of axes of a matplotlib SVG and its texts (matplotlib draws each text as
    glyphs and writes it beside them as a comment)."""
    import re

    text = path.read_text()
    assert text.lstrip().startswith("<?xml") and "<svg" in text[:2000]
    axes = len(re.findall(r'<g id="axes_\d+"', text))
    return axes, {t.replace("&amp;", "&") for t in re.findall(r"<!-- (.*?) -->", text)}
