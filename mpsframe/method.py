"""A run's numerical method: the components chosen in ``method`` plus the constants they share."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from mpsframe.config.errors import ConfigError
from mpsframe.config.probe_checks import check_probes_outside_bodies
from mpsframe.config.schema import METHOD_SLOTS
from mpsframe.footprint import check_footprint
from mpsframe.interfaces import (
    AntiClustering,
    BuildContext,
    CoalescingRule,
    Collision,
    Component,
    GradientModel,
    Kernel,
    LaplacianModel,
    MovingBody,
    ParticleShifting,
    PressureSolver,
    RefinementCriterion,
    Region,
    SmoothingLength,
    SurfaceTreatment,
)
from mpsframe.jit import stable_jit_function
from mpsframe.normalisation import OperatorConstants, operator_constants
from mpsframe.registry import Registry, get_registry

if TYPE_CHECKING:
    from mpsframe.refinement import SplitCoalesce


@dataclass
class Method:
    """Every component of the ``method`` section, built, with the operator constants."""

    kernel: Kernel
    smoothing: SmoothingLength
    gradient: GradientModel
    laplacian: LaplacianModel
    pressure: PressureSolver
    surface: SurfaceTreatment
    collision: Collision
    refinement: RefinementCriterion
    coalescing: CoalescingRule
    anti_clustering: AntiClustering
    shifting: ParticleShifting
    regions: list[Region]
    bodies: list[MovingBody]
    #: the split/coalesce engine the refinement criterion built (None: single resolution)
    refiner: SplitCoalesce | None
    constants: OperatorConstants
    #: radius the walls' dummy layers must cover: the support of the largest particle a run
    #: can hold (m)
    largest_support: float
    gamma: float
    #: alpha (1/Pa) of the compressible continuity in the PPE (0: incompressible)
    compressibility: float
    #: the dummies enter the PPE's Laplacian at the hydrostatic extrapolation (else: left out)
    hydrostatic_wall: bool
    source_density: str
    clamp_negative_pressure: bool
    skin: float
    #: sort the particles along a Z-order curve every this many steps (0: never)
    reorder_every: int = 0
    #: order of the least-squares fits the gradient or Laplacian uses (0: none) and their
    #: ``@njit`` sample weight
    fit_order: int = 0
    fit_weight: object = None

    def components(self) -> dict[str, Component]:
        return {
            "kernel": self.kernel,
            "smoothing": self.smoothing,
            "gradient": self.gradient,
            "laplacian": self.laplacian,
            "pressure": self.pressure,
            "surface": self.surface,
            "collision": self.collision,
            "refinement": self.refinement,
            "coalescing": self.coalescing,
            "anti_clustering": self.anti_clustering,
            "shifting": self.shifting,
        }


def lattice_neighbours(support: float, l0: float, dim: int) -> int:
    """Neighbours (self excluded) of a particle of the square lattice of spacing ``l0``
    closer than ``support``."""
    m = int(np.floor(support / l0))
    axis = np.arange(-m, m + 1) * l0
    grids = np.meshgrid(*([axis] * dim), indexing="ij")
    r2 = sum(g * g for g in grids)
    return int(np.count_nonzero((r2 > 0) & (r2 < support * support)))


def fitted_operators(parts: dict, m, ctx: BuildContext, support: float) -> tuple[int, object]:
    """(order, sample weight) of the least-squares fits the gradient and Laplacian need
    (0, None: none); ConfigError for combinations that cannot work (module rules)."""
    from mpsframe.jit import jit_function_key
    from mpsframe.reconstruction import basis_size

    grad, lap = parts["gradient"], parts["laplacian"]
    users = [(slot, c) for slot, c in (("gradient", grad), ("laplacian", lap)) if c.reconstruction]
    if not users:
        return 0, None
    keys = {jit_function_key(stable_jit_function(c.sample_weight)) for _, c in users}
    if len(keys) > 1:
        raise ConfigError(
            "method.laplacian.type",
            f"{m.laplacian.type} and gradient {m.gradient.type} fit with different sample "
            "weights; one fit serves both, so their sample_weight must be the same function",
        )
    order = max(c.reconstruction for _, c in users)
    need = basis_size(ctx.dim, order)
    have = lattice_neighbours(support, ctx.l0, ctx.dim)
    if have < 2 * need:
        raise ConfigError(
            "method.kernel",
            f"a least-squares fit of order {order} has {need} unknowns but the kernel's support "
            f"({support / ctx.l0:.3g} l0) holds only {have} lattice neighbours (need at least "
            f"{2 * need}: a larger h_factor, or the pair-form operators)",
        )
    if lap.reconstruction:
        if parts["pressure"].symmetric_only:
            raise ConfigError(
                "method.pressure.type",
                f"{m.pressure.type} needs a symmetric matrix, but the least-squares Laplacian's "
                "PPE is not symmetric (allowed: a solver for general matrices, e.g. bicgstab "
                "or direct)",
            )
        if m.ppe.wall_condition != "zero_gradient":
            raise ConfigError(
                "method.ppe.wall_condition",
                f"{m.ppe.wall_condition}: a pair-form Laplacian's wall condition; the "
                "least-squares Laplacian takes the walls as Neumann points of its fit (allowed "
                "with it: zero_gradient, the default, which it ignores)",
            )
    return order, stable_jit_function(users[0][1].sample_weight)


def check_pair_rule(smoothing: SmoothingLength) -> None:
    """ConfigError unless the pair rule is symmetric, idempotent and between its arguments,
    which the symmetric matrix and the neighbour search rely on."""
    if not smoothing.per_particle:  # one h for all: the rule only ever sees equal values
        return
    rule = smoothing.pair_h
    rng = np.random.default_rng(1)
    for a, b in rng.uniform(1e-4, 1e-1, (64, 2)):
        ab, ba = rule(a, b), rule(b, a)
        problem = None
        if ab != ba:
            problem = f"not symmetric: h({a:.4g}, {b:.4g}) = {ab:.17g} but h(b, a) = {ba:.17g}"
        elif not min(a, b) <= ab <= max(a, b):
            problem = f"h({a:.4g}, {b:.4g}) = {ab:.4g} lies outside [min, max] of its arguments"
        elif rule(a, a) != a:
            problem = f"h(a, a) = {rule(a, a):.17g} differs from a = {a:.17g}"
        if problem:
            raise ConfigError(
                "method.smoothing.type", f"pair rule of {smoothing.name!r} is {problem}"
            )


@dataclass(frozen=True)
class Level:
    """One resolution level: the background or a region, its interval and reference (m^2)."""

    path: str  #: where its interval comes from in the YAML
    vmin: float
    vmax: float
    ref: float


def resolution_levels(ctx: BuildContext, regions: list[Region]) -> list[Level]:
    """The background (``intervals.coarse``, reference l0^2) and every region."""
    v0 = ctx.l0**2
    lo, hi = ctx.coarse_interval
    levels = [Level("intervals.coarse", lo * v0, hi * v0, v0)]
    for k, region in enumerate(regions):
        rlo, rhi = region.volume
        levels.append(Level(f"regions[{k}].volume", rlo, rhi, region.reference_volume))
    return levels


def check_levels(levels: list[Level], rule: CoalescingRule, l0: float) -> None:
    """ConfigError when an interval makes particles split and coalesce without end: a level
    that cannot hold its own reference size, or a particle of another level's size whose
    split (into 7, as often as needed) leaves daughters that coalesce again at once."""
    v0 = l0**2
    for lv in levels:
        ref = np.array([lv.ref])
        if not lv.vmin <= lv.ref <= lv.vmax or rule.seeking(ref, lv.vmin, ref)[0]:
            raise ConfigError(
                lv.path,
                f"[{lv.vmin / v0:.4g}, {lv.vmax / v0:.4g}] l0^2 cannot hold its own reference "
                f"size {lv.ref / v0:.4g} l0^2 (it would split or coalesce it again and again)",
            )
        for other in levels:
            volume, splits = other.ref, 0
            while volume > lv.vmax and splits < 8:
                volume, splits = volume / 7.0, splits + 1
            vol = np.array([volume])
            if splits and rule.seeking(vol, lv.vmin, np.array([lv.ref]))[0]:
                raise ConfigError(
                    lv.path,
                    f"[{lv.vmin / v0:.4g}, {lv.vmax / v0:.4g}] l0^2 splits a particle of "
                    f"{other.ref / v0:.4g} l0^2 ({other.path}) into daughters of "
                    f"{volume / v0:.4g} l0^2 that would coalesce again at once (allowed: a "
                    f"V_min below {volume / v0:.4g} and a V_max the daughters fit under)",
                )


def largest_size(parts: dict, levels: list[Level], ctx: BuildContext) -> float:
    """The largest particle's diameter over l0 a run can hold (merges may build particles up
    to the coalescing rule's cap), as a factor on the kernel's support: 1 with one h for all.
    Checks the levels first (:func:`check_levels`)."""
    if not parts["refinement"].active:
        return 1.0
    rule = parts["coalescing"]
    check_levels(levels, rule, ctx.l0)
    if not parts["smoothing"].per_particle:
        return 1.0
    caps = [float(min(rule.merge_cap(lv.ref, lv.vmax), lv.vmax)) for lv in levels]
    return float(np.sqrt(max(1.0, max(caps) / ctx.l0**2)))


def check_kernel_reach(kernel: Kernel, l0: float) -> None:
    """ConfigError unless the kernel's support reaches past the nearest lattice neighbour (at
    l0): a support within l0 holds no neighbour, and the operator constants divide by zero."""
    if kernel.support > l0 * (1.0 + 1e-9):
        return
    ratio = kernel.support / kernel.h
    raise ConfigError(
        "method.kernel",
        f"{kernel.name}'s support {kernel.support / l0:.3g} l0 (h = {kernel.h / l0:.3g} l0) "
        f"reaches no neighbour at the spacing l0; allowed: h > {1.0 / ratio:.3g} l0 (a support "
        "beyond l0; the shipped configs use h = 2.1 l0)",
    )


def check_regions_find_their_bodies(regions: list[Region], bodies: list[MovingBody]) -> None:
    """Place every region at t = 0 with the bodies: a region that needs a body which does not
    exist (an ``adaptive`` region without ``bodies``) is a ConfigError here, not at the first
    split/coalesce check."""
    for k, region in enumerate(regions):
        try:
            region.update(0.0, bodies)
        except (ValueError, IndexError) as exc:
            raise ConfigError(f"regions[{k}]", str(exc)) from None


def build_component(
    registry: Registry, slot: str, section, context: BuildContext, path: str | None = None
) -> Component:
    """Instantiate the component a config slot names, with its validated params; a
    ValueError of its constructor is a ConfigError at ``path`` (the section's YAML path)."""
    cls = registry.get(slot, section.type)
    params = cls.Params.model_validate(section.model_dump(exclude={"type"}))
    try:
        return cls(params, context)
    except ValueError as exc:
        raise ConfigError(path or slot, str(exc)) from None


def resolve_intervals(section) -> tuple[tuple[float, float], tuple[float, float]]:
    """(coarse, fine) volume intervals in units of l0^2, from the LP where ``auto``."""
    from mpsframe.intervals import solve_intervals

    lp = solve_intervals(section.eq23)
    coarse = lp.coarse if section.coarse == "auto" else tuple(section.coarse)
    fine = lp.fine if section.fine == "auto" else tuple(section.fine)
    return coarse, fine


def build_context(config) -> BuildContext:
    """The scene's scales and the fluid of ``config`` (without the kernel's numbers)."""
    coarse, fine = resolve_intervals(config.intervals)
    return BuildContext(
        l0=config.scene.l0,
        rho=config.fluid.rho,
        nu=config.fluid.nu,
        gravity=(0.0, -config.fluid.g),
        seed=config.seed,
        coarse_interval=coarse,
        fine_interval=fine,
    )


def build_method(config, registry: Registry | None = None) -> Method:
    """Build the components of ``config.method``, the regions, the bodies and the refinement
    engine, and compute n0, C_grad, C_lap.

    The kernel is built first; every other component's context carries its h, support and
    self weight (:meth:`BuildContext.with_kernel`).
    """
    registry = registry or get_registry()
    m = config.method
    base = replace(build_context(config), registry=registry)
    kernel = build_component(registry, "kernel", m.kernel, base, "method.kernel")
    check_kernel_reach(kernel, base.l0)
    check_footprint(config, kernel.support)  # before the lattice sums and the scene allocate
    stable_jit_function(kernel.weight)  # before the context evaluates it (numba's disk cache)
    ctx = base.with_kernel(kernel)
    parts = {
        slot: kernel
        if slot == "kernel"
        else build_component(registry, slot, getattr(m, slot), ctx, f"method.{slot}")
        for slot in METHOD_SLOTS
    }
    # the loops receive these as arguments: give each a stable key for numba's disk cache
    for fn in (
        parts["smoothing"].pair_h,
        parts["gradient"].value,
        parts["gradient"].fallback_value,
        parts["gradient"].geometry,
        parts["laplacian"].pair_weight,
        parts["coalescing"].score,
    ):
        stable_jit_function(fn)
    check_pair_rule(parts["smoothing"])
    fit_order, fit_weight = fitted_operators(parts, m, ctx, kernel.support)
    try:
        constants = operator_constants(
            kernel, parts["gradient"], parts["laplacian"], ctx.l0, m.normalisation, ctx.dim,
            per_particle=parts["smoothing"].per_particle,
        )  # fmt: skip
    except ValueError as exc:
        raise ConfigError(
            "method.smoothing.type", f"{m.smoothing.type} with kernel {m.kernel.type}: {exc}"
        ) from None
    regions = [
        build_component(registry, "region", r, ctx, f"regions[{k}]")
        for k, r in enumerate(config.regions)
    ]
    largest_support = kernel.support * largest_size(parts, resolution_levels(ctx, regions), ctx)
    # bodies, like the tank's walls, cover the support of the largest particle present
    solid_ctx = replace(ctx, support=largest_support)
    bodies = [
        build_component(registry, "body", b, solid_ctx, f"bodies[{k}]")
        for k, b in enumerate(config.bodies)
    ]
    check_probes_outside_bodies(config, bodies)
    check_regions_find_their_bodies(regions, bodies)
    v0 = ctx.l0**2
    lo, hi = ctx.coarse_interval
    refiner = parts["refinement"].build_engine(
        regions, (lo * v0, hi * v0), np.random.default_rng(config.seed),
        coalescing=parts["coalescing"], background_reference=v0,
    )  # fmt: skip
    return Method(
        **parts,
        regions=regions,
        bodies=bodies,
        refiner=refiner,
        constants=constants,
        largest_support=largest_support,
        gamma=m.ppe.gamma,
        compressibility=(
            0.0 if m.ppe.sound_speed is None else 1.0 / (config.fluid.rho * m.ppe.sound_speed**2)
        ),
        hydrostatic_wall=m.ppe.wall_condition == "hydrostatic",
        source_density=m.ppe.source_density,
        clamp_negative_pressure=m.ppe.negative_pressure == "clamp",
        skin=m.neighbours.skin * ctx.l0,
        reorder_every=m.neighbours.reorder,
        fit_order=fit_order,
        fit_weight=fit_weight,
    )
