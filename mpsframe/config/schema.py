"""The configuration schema: fixed sections plus component slots built from the registry.

Each component slot (``method.kernel``, ``method.pressure``, ...) is a union of the registered
components' parameter models, discriminated by ``type``.  A plugin that registers a component
therefore extends the schema, the JSON schema and the error messages without touching the core.
"""

from __future__ import annotations

from functools import cache, lru_cache
from typing import Annotated, Any, Literal, Union

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    create_model,
    field_validator,
    model_validator,
)

from mpsframe.config.errors import ConfigError, format_path
from mpsframe.config.probe_checks import check_probes
from mpsframe.config.scene_checks import check_finite, check_scene
from mpsframe.registry import Registry, get_registry, unknown_name_message


class Section(BaseModel):
    model_config = ConfigDict(extra="forbid")


Interval = tuple[float, float]


def _ordered(v: Interval) -> Interval:
    if not v[0] < v[1]:
        raise ValueError(f"needs lower < upper, got [{v[0]}, {v[1]}]")
    return v


class TankSection(Section):
    """A closed rectangular tank; its inner faces are x = 0, x = width, y = 0, y = height."""

    width: float = Field(gt=0, description="inner width (m)")
    height: float = Field(gt=0, description="inner height (m)")
    closed_top: bool = Field(True, description="add a ceiling wall")


class FluidBlock(Section):
    """A rectangle of fluid filled with whole particles on a square lattice of spacing l0."""

    x: Interval = Field(description="[x_min, x_max] (m)")
    y: Interval = Field(description="[y_min, y_max] (m)")
    velocity: tuple[float, float] = (0.0, 0.0)

    _check_x = field_validator("x")(_ordered)
    _check_y = field_validator("y")(_ordered)


class SceneSection(Section):
    """Geometry and resolution."""

    l0: float = Field(gt=0, description="initial (coarse) particle spacing (m)")
    tank: TankSection | None = None
    fluid: list[FluidBlock] = Field(min_length=1)
    wall_layers: int | None = Field(
        None, ge=1, description="solid layers (one solved + dummies); default covers the support"
    )
    domain: tuple[Interval, Interval] | None = Field(
        None, description="[[x0, x1], [y0, y1]] a particle may not leave (default: tank + support)"
    )
    initial_pressure: Literal["hydrostatic", "zero"] = "hydrostatic"


class FluidSection(Section):
    rho: float = Field(1000.0, gt=0, description="density (kg/m^3)")
    nu: float = Field(1.0e-6, ge=0, description="kinematic viscosity (m^2/s)")
    g: float = Field(9.8, ge=0, description="gravity, pointing in -y (m/s^2)")


class PPESection(Section):
    gamma: float = Field(0.008, ge=0, le=1, description="weight of the PND source, eq. 13")
    source_density: Literal["predicted", "previous"] = Field(
        "predicted", description="n in the PND source: at r* (predicted) or at r^n (previous)"
    )
    negative_pressure: Literal["clamp", "keep"] = Field(
        "clamp", description="clamp: P < 0 -> 0 after the solve"
    )
    wall_condition: Literal["zero_gradient", "hydrostatic"] = Field(
        "zero_gradient",
        description="the PPE's condition at walls: zero_gradient leaves the dummy particles "
        "out of the Laplacian (dP/dn = 0 at the rows beside a wall); hydrostatic puts them in "
        "at the row's own pressure extrapolated with the wall's g - a (dP/dn = rho (g - a).n)",
    )
    sound_speed: float | None = Field(
        None,
        gt=0,
        description="c (m/s) of an artificial compressibility alpha = 1/(rho c^2): eq. 13's "
        "left side gains -rho alpha/dt^2 (P - P^n), the compressible continuity "
        "div u = -alpha DP/Dt, with no compression at rest; null: incompressible, eq. 13",
    )


class NeighbourSection(Section):
    skin: float = Field(0.4, ge=0, description="Verlet skin in units of l0")
    reorder: int = Field(
        20,
        ge=0,
        description="every this many steps sort the particles along a Z-order curve (and "
        "rebuild the list), so that neighbours sit close in memory (0: never; ids are kept)",
    )


class TimeSection(Section):
    end: float = Field(gt=0, description="end time (s)")
    cfl: float = Field(0.2, gt=0, le=1, description="dt <= cfl * l_min / max|u|")
    viscous_number: float = Field(0.125, gt=0, description="dt <= this * l_min^2 / nu")
    dt_max: float = Field(1e-3, gt=0)
    dt_min: float = Field(1e-8, gt=0, description="a smaller dt stops the run as diverged")
    dt_growth: float = Field(
        1.1,
        gt=1,
        description="a step at most this times the stable step before it; the first step at "
        "most cfl l_min / sqrt(2 g H), H the fluid's height (its free-fall speed): the start-up "
        "limit that scales with l0 (at L/160 the first steps took dt_max and the toe ran into "
        "the wall, docs/validation.md)",
    )

    @model_validator(mode="after")
    def _bounds(self):
        if self.dt_min > self.dt_max:
            raise ValueError(f"dt_min ({self.dt_min}) exceeds dt_max ({self.dt_max})")
        return self


class OutputSection(Section):
    path: str | None = Field(None, description="HDF5 file; default runs/<config name>.h5")
    frame_interval: float = Field(0.02, gt=0, description="simulated time between frames (s)")
    include_dummies: bool = Field(False, description="write dummy wall particles in frames")
    checkpoint_every: float | str | None = Field(
        None,
        description="write RUN.checkpoint.h5 every this many simulated seconds, or at a "
        "wall-clock interval such as '10min' (resume with mpsframe run --resume RUN.h5)",
    )

    @field_validator("checkpoint_every")
    @classmethod
    def _interval(cls, v):
        from mpsframe.output.checkpoint import parse_interval

        parse_interval(v)
        return v


class ProbeSpec(Section):
    """A point sampled every step: on a tank wall (``wall`` and ``at``) from the first wall
    layer's particles, or in the fluid (``point``) by kernel interpolation."""

    name: str = Field(pattern=r"^[A-Za-z0-9_-]{1,64}$", description="probe name (letters, "
                      "digits, _ and -): /diagnostics/probes/NAME")  # fmt: skip
    wall: Literal["left", "right", "floor", "ceiling"] | None = None
    at: float | None = Field(None, description="along the wall (m): the height on left/right, "
                             "x on floor/ceiling")  # fmt: skip
    point: tuple[float, float] | None = Field(None, description="[x, y] of a fluid probe (m)")
    read: Literal["wall", "fluid", "finest"] = Field(
        "wall",
        description="a wall probe reads the first wall layer (wall), the fluid at the wall's "
        "face by kernel interpolation (fluid), or the fluid where it is finer than the wall's "
        "particles, else the wall layer (finest: variable-size runs)",
    )

    @model_validator(mode="after")
    def _one_place(self):
        if self.point is not None and (self.wall is not None or self.at is not None):
            raise ValueError("give point (a fluid probe) or wall and at (a wall probe), not both")
        if self.point is not None and self.read != "wall":
            raise ValueError("read applies to a wall probe (a fluid probe reads the fluid)")
        if self.point is None and (self.wall is None or self.at is None):
            raise ValueError("needs point: [x, y] (a fluid probe) or wall and at (a wall probe)")
        return self


class DiagnosticsSection(Section):
    dam_break: bool = Field(False, description="record front position and column height")
    front_radius: float = Field(2.0, gt=0, description="neighbour radius for the front (l0)")
    front_neighbours: int = Field(3, ge=0, description="fluid neighbours a front particle needs")
    probes: list[ProbeSpec] = Field(
        default_factory=list, description="pressure and velocity probes (docs/outputs.md)"
    )


class IntervalsSection(Section):
    """Volume intervals of the resolutions, in units of l0^2 (``auto``: the LP of eqs. 20-26)."""

    coarse: Literal["auto"] | Interval = "auto"
    fine: Literal["auto"] | Interval = "auto"
    eq23: Literal["printed", "corrected"] = Field(
        "printed",
        description="eq. 23 as printed ((1+b)/7/7: the paper's point P) or as the "
        "text reads ((1/7+b)/7)",
    )

    @model_validator(mode="before")
    @classmethod
    def _auto(cls, data):
        return {} if data == "auto" else data


class StabilitySection(Section):
    max_velocity: float = Field(50.0, gt=0, description="|u| above this stops the run (m/s)")
    unconverged_solve: Literal["stop", "warn"] = Field(
        "stop",
        description="a pressure solve whose true relative residual misses the solver's tol "
        "after maxiter iterations: stop (exit 3, frames kept; a solve that fails is a broken "
        "matrix or scene, not a precision to trade) or warn (count it per step: "
        "ppe_converged, mpsframe info, the progress line)",
    )


#: Component slots of the ``method`` section and the default component of each.
METHOD_SLOTS: dict[str, str] = {
    "kernel": "cubic_spline",
    "smoothing": "per_particle",
    "gradient": "momentum_conserving",
    "laplacian": "koshizuka",
    "pressure": "cg",
    "surface": "nsd",
    "collision": "pairwise",
    "refinement": "none",
    "coalescing": "target_volume",
    "anti_clustering": "none",
    "shifting": "none",
}


@cache
def component_model(registry: Registry, slot: str, name: str) -> type[BaseModel]:
    """The params model of one component with its ``type`` tag added."""
    cls = registry.get(slot, name)
    return create_model(
        f"{slot}:{name}",
        __base__=cls.Params,
        type=(Literal[name], name),  # type: ignore[valid-type]
    )


def _slot_annotation(registry: Registry, slot: str):
    models = [component_model(registry, slot, name) for name in registry.names(slot)]
    if not models:
        return None
    if len(models) == 1:
        return models[0]
    return Annotated[Union[tuple(models)], Field(discriminator="type")]  # noqa: UP007


@lru_cache(maxsize=4)
def config_model(registry: Registry | None = None) -> type[BaseModel]:
    """The root pydantic model for the current registry."""
    registry = registry or get_registry()
    fields: dict[str, Any] = {}
    for slot, default in METHOD_SLOTS.items():
        ann = _slot_annotation(registry, slot)
        if ann is None:
            raise ConfigError("method", f"no {slot} component is installed")
        if default in registry.names(slot):
            model = component_model(registry, slot, default)
            fields[slot] = (ann, Field(default_factory=model))
        else:
            fields[slot] = (ann, ...)
    fields["ppe"] = (PPESection, Field(default_factory=PPESection))
    fields["normalisation"] = (
        Literal["lattice", "continuous"],
        Field("lattice", description="operator constants from the initial lattice or integrals"),
    )
    fields["neighbours"] = (NeighbourSection, Field(default_factory=NeighbourSection))
    method = create_model("MethodSection", __base__=Section, **fields)

    region_ann = _slot_annotation(registry, "region")
    region_field = (
        (list[region_ann], Field(default_factory=list))
        if region_ann
        else (
            list[Annotated[dict, Field()]],
            Field(default_factory=list, max_length=0, description="no region plugin installed"),
        )
    )
    body_ann = _slot_annotation(registry, "body")
    body_field = (
        (list[body_ann], Field(default_factory=list))
        if body_ann
        else (
            list[Annotated[dict, Field()]],
            Field(
                default_factory=list, max_length=0, description="no moving-body plugin installed"
            ),
        )
    )
    root = create_model(
        "Config",
        __base__=Section,
        name=(str | None, None),
        seed=(int, Field(0, ge=0, description="random seed (splits, perturbations)")),
        scene=(SceneSection, ...),
        fluid=(FluidSection, Field(default_factory=FluidSection)),
        method=(method, Field(default_factory=method)),
        bodies=body_field,
        regions=region_field,
        intervals=(IntervalsSection, Field(default_factory=IntervalsSection)),
        time=(TimeSection, ...),
        output=(OutputSection, Field(default_factory=OutputSection)),
        diagnostics=(DiagnosticsSection, Field(default_factory=DiagnosticsSection)),
        stability=(StabilitySection, Field(default_factory=StabilitySection)),
    )
    return root


# --- error messages -------------------------------------------------------------------------


def _strip_tags(loc: tuple, data: Any) -> tuple:
    """Drop the union tags pydantic inserts into locations (``method.pressure.cg.tol``)."""
    out = []
    node = data
    for part in loc:
        if isinstance(node, dict) and part not in node and node.get("type") == part:
            continue
        out.append(part)
        if isinstance(node, dict):
            node = node.get(part)
        elif isinstance(node, list) and isinstance(part, int) and part < len(node):
            node = node[part]
        else:
            node = None
    return tuple(out)


def _describe(value: Any) -> str:
    return repr(value) if not isinstance(value, dict | list) else type(value).__name__


def error_from_validation(exc: ValidationError, data: Any, model: type[BaseModel]) -> ConfigError:
    """The first pydantic error as a one-line :class:`ConfigError`."""
    err = exc.errors()[0]
    loc = _strip_tags(tuple(err["loc"]), data)
    kind = err["type"]
    ctx = err.get("ctx") or {}
    given = err.get("input")
    if kind == "union_tag_invalid":
        allowed = [t.strip().strip("'") for t in str(ctx.get("expected_tags", "")).split(",")]
        return ConfigError(
            format_path((*loc, "type")), unknown_name_message(ctx.get("tag"), allowed)
        )
    if kind == "union_tag_not_found":
        return ConfigError(format_path(loc), "missing 'type'")
    if kind == "extra_forbidden":
        allowed = _allowed_keys(model, data, loc[:-1])
        hint = f" (allowed: {', '.join(allowed)})" if allowed else ""
        return ConfigError(format_path(loc), f"unknown key{hint}")
    if kind == "missing":
        return ConfigError(format_path(loc), "required key is missing")
    if kind == "literal_error":
        allowed = [
            a.strip().strip("'")
            for a in str(ctx.get("expected", "")).replace(" or ", ",").split(",")
        ]
        allowed = [a for a in allowed if a]
        return ConfigError(format_path(loc), unknown_name_message(given, allowed))
    msg = err["msg"]
    for prefix in ("Value error, ", "Assertion failed, "):
        if msg.startswith(prefix):
            msg = msg[len(prefix) :]
    msg = msg[0].lower() + msg[1:] if msg else msg
    if given is not None and kind not in ("value_error",) and not isinstance(given, dict):
        msg += f" (got {_describe(given)})"
    return ConfigError(format_path(loc), msg)


def _allowed_keys(model: type[BaseModel], data: Any, loc: tuple) -> list[str]:
    """Field names of the model that sits at ``loc`` in the (tag-stripped) data."""
    current: Any = model
    node = data
    for part in loc:
        if isinstance(node, dict):
            node = node.get(part)
        elif isinstance(node, list) and isinstance(part, int):
            node = node[part] if part < len(node) else None
        if isinstance(part, int):
            current = _list_item(current)
            continue
        if not (isinstance(current, type) and issubclass(current, BaseModel)):
            return []
        field = current.model_fields.get(part)
        if field is None:
            return []
        current = _resolve(field.annotation, node)
    current = _resolve(current, node)
    if isinstance(current, type) and issubclass(current, BaseModel):
        return sorted(current.model_fields)
    return []


def _list_item(ann: Any) -> Any:
    args = getattr(ann, "__args__", ())
    return args[0] if args else None


def _resolve(ann: Any, node: Any) -> Any:
    """Pick the model a value corresponds to in an annotation (Optional, unions by tag)."""
    if isinstance(ann, type) and issubclass(ann, BaseModel):
        return ann
    meta = getattr(ann, "__metadata__", None)
    if meta is not None:
        ann = ann.__origin__
    args = getattr(ann, "__args__", ())
    models = [a for a in args if isinstance(a, type) and issubclass(a, BaseModel)]
    if isinstance(node, dict) and "type" in node:
        for m in models:
            if m.model_fields.get("type") and m.model_fields["type"].default == node["type"]:
                return m
    if getattr(ann, "__origin__", None) is list:
        return ann
    return models[0] if len(models) == 1 else ann


# --- validation (the checks across fields: config/scene_checks.py) ---------------------------


def _default_types(data: Any) -> Any:
    """A method slot given without ``type`` (``--set method.smoothing.slope=0`` on a file that
    names no smoothing) means the slot's default component."""
    method = data.get("method") if isinstance(data, dict) else None
    if not isinstance(method, dict):
        return data
    filled = dict(method)
    for slot, default in METHOD_SLOTS.items():
        section = filled.get(slot)
        if isinstance(section, dict) and "type" not in section:
            filled[slot] = {"type": default, **section}
    return {**data, "method": filled}


def validate_config(data: dict[str, Any], registry: Registry | None = None):
    """Validate a merged mapping into the typed Config (ConfigError on the first problem)."""
    model = config_model(registry or get_registry())
    data = _default_types(data)
    check_finite(data)
    try:
        config = model.model_validate(data)
    except ValidationError as exc:
        raise error_from_validation(exc, data, model) from None
    check_finite(config.model_dump())  # values pydantic read from strings ('inf')
    check_scene(config)
    check_probes(config)
    return config
