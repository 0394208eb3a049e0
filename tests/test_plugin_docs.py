"""Every example in docs/plugins.md is a working plugin: registered, then run all at once.

Each ``python`` block of the page is written to a module of its own and imported (as a user
would save it), the modules are registered in a throwaway registry next to the built-ins, and
one short dam break selects every documented component: kernel, smoothing rule, gradient,
Laplacian, solver, surface treatment, collision, refinement criterion, coalescing rule and
region, anti-clustering weight and a moving body; the documented metric is computed from its
run file.
"""

from __future__ import annotations

import importlib.util
import math
import re
import sys

import pytest
from conftest import CONFIGS, ROOT

import mpsframe
from mpsframe.config.load import resolve_config_dict
from mpsframe.config.schema import validate_config
from mpsframe.interfaces import INTERFACES
from mpsframe.registry import build_registry

DOC = ROOT / "docs" / "plugins.md"
BLOCK = re.compile(r"^```python\n(.*?)^```", re.S | re.M)

#: the documented components, selected together on the L/20 dam break at l0 = 8 mm
SETTINGS = [
    "scene.l0=0.008",
    "time.end=0.015",
    "output.frame_interval=0.005",
    "method.kernel.type=wendland_c2",
    "method.smoothing.type=harmonic",
    "method.gradient.type=difference",
    "method.laplacian.type=inverse_square",
    "method.pressure.type=scipy_cg",
    "method.surface.type=threshold",
    "method.collision.type=pair_damping",
    "method.refinement.type=inside_only",
    "method.coalescing.type=largest_merge",
    "method.anti_clustering.type=gaussian_overlap",
    "method.shifting.type=centroid",
    "regions=[{type: band, y: [0.0, 0.05]}]",
    "bodies=[{type: sliding_box, x: [0.2, 0.24], y: [0.02, 0.06], velocity: [-0.1, 0.0]}]",
]


def _blocks() -> list[str]:
    return BLOCK.findall(DOC.read_text())


@pytest.fixture(scope="module")
def documented(tmp_path_factory):
    """(modules, registry): every block imported from its own file, and registered."""
    folder = tmp_path_factory.mktemp("plugins_md")
    modules = []
    for k, source in enumerate(_blocks()):
        name = f"plugins_md_example_{k}"
        path = folder / f"{name}.py"
        path.write_text(source)
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
        modules.append(module)
    yield modules, build_registry(modules)
    for module in modules:
        sys.modules.pop(module.__name__, None)


def test_every_python_block_is_a_plugin_module_and_every_slot_has_one(documented):
    modules, registry = documented
    slots = []
    for module in modules:
        assert hasattr(module, "mpsframe_register_components"), module.__doc__
        for cls in module.mpsframe_register_components():
            assert registry.get(cls.slot, cls.name) is cls
            assert cls.summary and cls.__module__ == module.__name__
            slots.append(cls.slot)
    assert sorted(set(slots)) == sorted(INTERFACES)  # every slot has an example (region: two)


def test_the_documented_components_run_together(documented, tmp_path):
    _, registry = documented
    data = resolve_config_dict(CONFIGS / "dam_break_l20.yaml", SETTINGS)
    config = validate_config(data, registry)
    sim = mpsframe.Simulation(config, output=tmp_path / "docs.h5", registry=registry)
    kernel = sim.method.kernel
    assert sim.method.anti_clustering.factor == pytest.approx(
        7.0 / (4.0 * math.pi * kernel.h**2) * config.scene.l0**2
    )  # the Wendland kernel's own self term, from the build context
    result = sim.run()
    assert result.status == "completed", result.message
    metric_cls = registry.get("metric", "max_speed")
    with mpsframe.open_run(result.path) as run:
        d = run.diagnostics
        assert d["n_split"].sum() > 0  # the band refined the bottom of the column
        assert (d["ppe_residual"] <= 1e-7).all()
        assert "body_force" in d and d["wall_penetrations"].max() == 0
        speed = metric_cls(metric_cls.Params()).compute(run)
    assert speed == pytest.approx(d["max_velocity"].max()) and 0.0 < speed < 1.0
