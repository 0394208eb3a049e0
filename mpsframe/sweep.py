"""Sweeps: one scene run over a grid of settings, every run reduced to a row of metrics.

A sweep file (YAML) names a ``base`` config (relative to the sweep file), ``overrides`` applied
to every point, ``axes`` (dotted config paths with lists of values: the full grid, or paired
with ``zip: true``), optional named ``variants``, a ``repeat`` count and the ``metrics``::

    base: ../dam_break_l20.yaml
    overrides: {time.end: 3.0}
    axes:
      time.cfl: [0.1, 0.2, 0.4]
      method.ppe.gamma: [0.0, 0.008]
    variants:
      default: {}
      classic: {method.gradient.type: classic, method.surface.type: classic}
    metrics: [time_to_divergence, {type: front_rms, shift: 0.2}, cpu_time]

A point's config is the base, then the overrides (the file's, then ``--set``), then its axis
values, then its variant (a variant that sets an axis's path pins it: the points that become
identical are run once).  Every point is validated before anything runs.  Each point is an
independent run, ``DIR/runs/<point_id>.h5``, on a local process pool or a dask cluster; each
finished point appends one row to ``DIR/results.csv`` at once, so ``resume`` loses only the
points that were in flight.  Details: docs/ablation.md.
"""

from __future__ import annotations

import contextlib
import copy
import csv
import hashlib
import itertools
import json
import math
import os
import re
import sys
import time
import types
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from mpsframe.config.errors import ConfigError
from mpsframe.config.load import (
    apply_override,
    load_with_extends,
    parse_override,
    read_yaml_mapping,
)

__all__ = [
    "SweepError",
    "SweepSpec",
    "SweepPlan",
    "Point",
    "Results",
    "load_sweep",
    "sweep",
    "run_point",
    "compute_metrics",
    "read_results",
    "config_hash",
]

#: results.csv: these, the axes (by dotted path), status, message, the metrics, wall_time
LEADING = ("point_id", "config_hash", "repeat", "variant")
MIDDLE = ("status", "message")
TRAILING = ("wall_time",)
STATUSES = ("ok", "diverged", "failed")
RESULTS, SPEC, RUNS = "results.csv", "sweep.yaml", "runs"


class SweepError(ValueError):
    """Bad input to a sweep that is not a config path (a results table in the way, no dask):
    one line, exit code 2."""


class SweepSpec(BaseModel):
    """The sweep file."""

    model_config = ConfigDict(extra="forbid")

    base: str = Field(description="config file of every point, relative to the sweep file")
    overrides: dict[str, Any] = Field(
        default_factory=dict, description="dotted config path -> value, for every point"
    )
    axes: dict[str, list[Any]] = Field(
        default_factory=dict, description="dotted config path -> values (the full grid)"
    )
    zip: bool = Field(False, description="pair the axes (equal lengths) instead of the grid")
    variants: dict[str, dict[str, Any]] = Field(
        default_factory=dict, description="name -> {dotted path: value}, crossed with the axes"
    )
    repeat: int = Field(1, ge=1, description="runs of every point (timing noise)")
    metrics: list[str | dict[str, Any]] = Field(
        default_factory=list,
        description="metric names or {type: name, column: header, ...params}",
    )


@dataclass
class Point:
    """One run of a sweep."""

    variant: str
    #: effective value at each axis path (after the variant), None where the path is unset
    axes: dict[str, Any]
    repeat: int
    #: the merged config mapping (name = point_id, output.path = the run file)
    config: dict[str, Any]
    config_hash: str
    point_id: str
    label: str


@dataclass
class SweepPlan:
    """A validated sweep: its resolved spec, metrics and points."""

    path: Path
    spec: SweepSpec
    base_path: Path
    #: [{"type", "column", "params"}]
    metrics: list[dict[str, Any]]
    points: list[Point] = field(default_factory=list)
    #: points dropped because a variant made them identical to an earlier one
    duplicates: int = 0

    @property
    def axes(self) -> list[str]:
        return list(self.spec.axes)

    @property
    def metric_columns(self) -> list[str]:
        return [m["column"] for m in self.metrics]

    @property
    def columns(self) -> list[str]:
        return [*LEADING, *self.axes, *MIDDLE, *self.metric_columns, *TRAILING]

    def resolved_spec(self) -> dict[str, Any]:
        """The spec as stored in DIR/sweep.yaml: absolute base, ``--set`` merged into the
        overrides, metrics with every parameter and their column."""
        spec = self.spec.model_dump()
        spec["base"] = str(self.base_path)
        spec["metrics"] = [
            {"type": m["type"], "column": m["column"], **m["params"]} for m in self.metrics
        ]
        return spec


# --- reading and expanding ------------------------------------------------------------------


def _parts(key: str, where: str) -> list[str]:
    parts = key.strip().split(".")
    if not key.strip() or any(not p for p in parts):
        raise ConfigError(where, f"bad path {key!r}")
    return parts


def _within(path: list[str], section: list[str]) -> bool:
    """``path`` is ``section`` or lies inside it."""
    return path[: len(section)] == section


def _text(value: Any) -> str:
    """A value as written in labels: strings bare, everything else as compact JSON."""
    if isinstance(value, str):
        return value
    return json.dumps(value, separators=(",", ":"))


def _get(data: Any, parts: list[str]) -> Any:
    node = data
    for part in parts:
        if isinstance(node, dict):
            node = node.get(part)
        elif isinstance(node, list):
            try:
                node = node[int(part)]
            except (ValueError, IndexError):
                return None
        else:
            return None
    return node


def _slug(variant: str, axes: dict[str, Any], fallback: str) -> str:
    words = [variant] if variant else []
    for path, value in axes.items():
        parts = path.split(".")
        key = parts[-2] if parts[-1] == "type" and len(parts) > 1 else parts[-1]
        text = f"{value:.4g}" if isinstance(value, float) else _text(value)
        words.append(f"{key}-{text}")
    text = "_".join(words) or fallback
    text = re.sub(r"[^A-Za-z0-9._+-]+", "-", text).strip("-_.") or "point"
    return text[:60].rstrip("-_.")


def config_hash(config: Any) -> str:
    """sha256 of a validated config as JSON (sorted keys), without ``name`` and
    ``output.path`` (the run file's place does not change the run)."""
    if hasattr(config, "model_dump"):
        data = config.model_dump(mode="json")
    else:
        data = copy.deepcopy(config)
    data.pop("name", None)
    if isinstance(data.get("output"), dict):
        data["output"].pop("path", None)
    text = json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=True)
    return hashlib.sha256(text.encode()).hexdigest()


def _validation_error(exc: ValidationError, data: Any, model: type[BaseModel]) -> ConfigError:
    from mpsframe.config.schema import error_from_validation

    return error_from_validation(exc, data, model)


def _metric_specs(entries: list[str | dict[str, Any]], registry) -> list[dict[str, Any]]:
    """Normalise the metrics list: known names, validated params, distinct column names."""
    from mpsframe.config.errors import format_path
    from mpsframe.config.schema import component_model
    from mpsframe.registry import unknown_name_message

    names = registry.names("metric")
    out = []
    for i, entry in enumerate(entries):
        where = f"metrics[{i}]"
        data = {"type": entry} if isinstance(entry, str) else dict(entry)
        if "type" not in data:
            raise ConfigError(where, "missing 'type' (a metric name)")
        column = data.pop("column", None)
        if column is not None and (not isinstance(column, str) or not column.strip()):
            raise ConfigError(f"{where}.column", f"must be a non-empty string (got {column!r})")
        name = data["type"]
        if name not in names:
            raise ConfigError(f"{where}.type", unknown_name_message(name, names))
        model = component_model(registry, "metric", name)
        try:
            params = model.model_validate(data).model_dump(mode="json", exclude={"type"})
        except ValidationError as exc:
            err = _validation_error(exc, data, model)
            raise ConfigError(format_path((where,)) + "." + err.path, err.message) from None
        defaults = {
            k: f.get_default(call_default_factory=True)
            for k, f in registry.get("metric", name).Params.model_fields.items()
            if not f.is_required()
        }
        out.append({"type": name, "column": column, "params": params, "_defaults": defaults})
    counts: dict[str, int] = {}
    for m in out:
        counts[m["type"]] = counts.get(m["type"], 0) + 1
    for m in out:
        defaults = m.pop("_defaults")
        if m["column"] is None:
            changed = {k: v for k, v in m["params"].items() if defaults.get(k, object()) != v}
            if counts[m["type"]] == 1 or not changed:
                m["column"] = m["type"]
            else:
                inner = ",".join(f"{k}={_text(v)}" for k, v in changed.items())
                m["column"] = f"{m['type']}[{inner}]"
    seen: set[str] = set()
    reserved = {*LEADING, *MIDDLE, *TRAILING}
    for i, m in enumerate(out):
        if m["column"] in seen or m["column"] in reserved:
            raise ConfigError(
                f"metrics[{i}]",
                f"column {m['column']!r} is taken: give this metric its own 'column: NAME'",
            )
        seen.add(m["column"])
    return out


def load_sweep(path: str | Path, overrides: list[str] | None = None, registry=None) -> SweepPlan:
    """Read a sweep file, add ``--set`` overrides, expand and validate every point.

    Raises :class:`ConfigError` (one line, naming the path, and the point for a point's
    config) on the first problem; nothing is written.
    """
    from mpsframe.config.schema import validate_config
    from mpsframe.registry import get_registry

    registry = registry or get_registry()
    path = Path(path)
    data = read_yaml_mapping(path)
    try:
        spec = SweepSpec.model_validate(data)
    except ValidationError as exc:
        raise _validation_error(exc, data, SweepSpec) from None

    # every dotted path, checked once
    axis_parts = {key: _parts(key, f"axes.{key}") for key in spec.axes}
    for key, values in spec.axes.items():
        if not values:
            raise ConfigError(f"axes.{key}", "needs at least one value")
    over: dict[str, Any] = {}
    for key, value in spec.overrides.items():
        over[".".join(_parts(key, f"overrides.{key}"))] = value
    for text in overrides or []:
        parts, value = parse_override(text)
        key = ".".join(parts)
        over.pop(key, None)
        over[key] = value
    for key in over:  # applied before the axes, which would overwrite them
        for axis, parts in axis_parts.items():
            if _within(key.split("."), parts):
                raise ConfigError(
                    key, f"is swept by the axis {axis!r}: give its values in axes, not as override"
                )
    variant_items: dict[str, list[tuple[list[str], Any]]] = {}
    for name, mapping in (spec.variants or {"": {}}).items():
        if name != "" and not re.fullmatch(r"[A-Za-z0-9._+-]+", name):
            raise ConfigError(
                f"variants.{name}", "a variant name may hold letters, digits and . _ + - only"
            )
        variant_items[name] = [(_parts(k, f"variants.{name}.{k}"), v) for k, v in mapping.items()]
    if spec.zip and len({len(v) for v in spec.axes.values()}) > 1:
        sizes = ", ".join(f"{k}: {len(v)}" for k, v in spec.axes.items())
        raise ConfigError("zip", f"zipped axes need lists of equal length ({sizes})")
    spec = spec.model_copy(update={"overrides": over})
    metrics = _metric_specs(spec.metrics, registry)

    base_path = (path.parent / spec.base).resolve()
    if not base_path.is_file():
        raise ConfigError("base", f"file not found: {base_path} (relative to {path})")
    base = load_with_extends(base_path)

    keys = list(spec.axes)
    values = list(zip(*spec.axes.values())) if spec.zip else list(
        itertools.product(*spec.axes.values())
    )
    plan = SweepPlan(path=path, spec=spec, base_path=base_path, metrics=metrics)
    seen: set[str] = set()
    for variant, items in variant_items.items():
        for combo in values:
            label = ", ".join(
                [f"{k}={_text(v)}" for k, v in zip(keys, combo)]
                + ([f"variant={variant}"] if variant else [])
            )
            config = copy.deepcopy(base)
            try:
                for key, value in over.items():
                    apply_override(config, key.split("."), copy.deepcopy(value))
                for key, value in zip(keys, combo):
                    apply_override(config, axis_parts[key], copy.deepcopy(value))
                for parts, value in items:
                    apply_override(config, parts, copy.deepcopy(value))
                validated = validate_config(config, registry)
            except ConfigError as exc:
                where = f"sweep point {label}" if label else "sweep"
                raise ConfigError(exc.path, f"{exc.message} ({where})") from None
            digest = config_hash(validated)
            if digest in seen:
                plan.duplicates += 1
                continue
            seen.add(digest)
            effective = {k: _get(config, axis_parts[k]) for k in keys}
            slug = _slug(variant, effective, base_path.stem)
            for r in range(spec.repeat):
                point_id = f"{slug}-{digest[:10]}" + (f"-r{r}" if spec.repeat > 1 else "")
                plan.points.append(
                    Point(
                        variant=variant,
                        axes=effective,
                        repeat=r,
                        config=config,
                        config_hash=digest,
                        point_id=point_id,
                        label=label + (f", repeat={r}" if spec.repeat > 1 else ""),
                    )
                )
    return plan


# --- the worker -----------------------------------------------------------------------------


def _one_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0]}" if text else type(exc).__name__


def build_metric(spec: dict[str, Any], registry=None):
    """The metric component of one normalised spec ``{"type", "column", "params"}``."""
    from mpsframe.registry import get_registry

    cls = (registry or get_registry()).get("metric", spec["type"])
    return cls(cls.Params.model_validate(spec["params"]))


def compute_metrics(metrics: list[dict[str, Any]], run) -> tuple[dict[str, float], list[str]]:
    """Every metric of an opened run; one that raises is NaN and its error is returned."""
    values: dict[str, float] = {}
    errors: list[str] = []
    for spec in metrics:
        try:
            values[spec["column"]] = float(build_metric(spec).compute(run))
        except Exception as exc:
            values[spec["column"]] = math.nan
            errors.append(f"metric {spec['column']}: {_one_line(exc)}")
    return values, errors


def run_point(
    config: dict[str, Any], output: str, metrics: list[dict[str, Any]], threads: int | None
) -> dict[str, Any]:
    """Run one point and compute its metrics (in a worker process); never raises.

    Returns ``{"status": ok|diverged|failed, "message", "metrics": {column: float},
    "wall_time"}``: a diverged run is a result with the run's message, an exception a
    ``failed`` point with a one-line message.
    """
    start = time.perf_counter()
    status, message, values = "failed", "", {}
    try:
        if threads:
            import numba

            numba.set_num_threads(max(1, min(int(threads), numba.config.NUMBA_NUM_THREADS)))
        from mpsframe.config.schema import validate_config
        from mpsframe.output.reader import open_run
        from mpsframe.simulation import Simulation

        Path(output).parent.mkdir(parents=True, exist_ok=True)
        result = Simulation(validate_config(config), output=output, overwrite=True).run()
        status = "ok" if result.status == "completed" else result.status
        message = result.message
        with open_run(result.path) as run:
            values, errors = compute_metrics(metrics, run)
        message = "; ".join(m for m in (message, *errors) if m)
    except Exception as exc:
        status, message = "failed", _one_line(exc)
    return {
        "status": status,
        "message": message,
        "metrics": {m["column"]: values.get(m["column"], math.nan) for m in metrics},
        "wall_time": time.perf_counter() - start,
    }


def _failed(message: str) -> dict[str, Any]:
    return {"status": "failed", "message": message, "metrics": {}, "wall_time": math.nan}


# --- executors ------------------------------------------------------------------------------


Task = tuple[Point, tuple]
Report = Callable[[Point, dict[str, Any]], None]


def _run_pool(tasks: list[Task], jobs: int, report: Report) -> None:
    """A spawn process pool with at most ``jobs`` points in flight: a worker that dies (out of
    memory, a crash in native code) fails only the points in flight, and a new pool goes on."""
    import multiprocessing
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
    from concurrent.futures.process import BrokenProcessPool

    context = multiprocessing.get_context("spawn")
    queue = list(reversed(tasks))
    pool = None
    inflight: dict = {}
    try:
        while queue or inflight:
            if pool is None:
                pool = ProcessPoolExecutor(max_workers=jobs, mp_context=context)
            while queue and len(inflight) < jobs:
                point, args = queue.pop()
                inflight[pool.submit(run_point, *args)] = point
            done, _ = wait(inflight, return_when=FIRST_COMPLETED)
            broken = False
            for future in done:
                point = inflight.pop(future)
                try:
                    result = future.result()
                except BrokenProcessPool:
                    broken = True
                    result = _failed("worker process died (out of memory or a native crash?)")
                except Exception as exc:
                    result = _failed(_one_line(exc))
                report(point, result)
            if broken:
                for future, point in inflight.items():
                    try:
                        result = future.result()
                    except Exception:
                        result = _failed("worker process died while another point ran")
                    report(point, result)
                inflight.clear()
                pool.shutdown(wait=True, cancel_futures=True)
                pool = None
    except BaseException:  # interrupted: the points in flight are lost, stop their workers
        if pool is not None:
            _terminate_workers(pool)
        raise
    finally:
        if pool is not None:
            pool.shutdown(wait=True, cancel_futures=True)


def _terminate_workers(pool) -> None:
    """Kill a process pool's workers (``terminate_workers`` from Python 3.14 on)."""
    terminate = getattr(pool, "terminate_workers", None)
    if terminate is not None:
        terminate()
        return
    for process in list((getattr(pool, "_processes", None) or {}).values()):
        if process.is_alive():
            process.terminate()


def dask_available() -> bool:
    import importlib.util

    return importlib.util.find_spec("dask") is not None and (
        importlib.util.find_spec("distributed") is not None
    )


@contextlib.contextmanager
def _dask_client(address: str, jobs: int):
    """A dask client: on a local cluster (``jobs`` worker processes of one thread each) or
    connected to the scheduler at ``address``; closed (and the cluster shut down) on exit."""
    import logging

    from dask.distributed import Client, LocalCluster

    with contextlib.ExitStack() as stack:
        if address == "local":
            cluster = stack.enter_context(
                LocalCluster(
                    n_workers=jobs,
                    threads_per_worker=1,
                    processes=True,
                    host="127.0.0.1",
                    dashboard_address="127.0.0.1:0",  # loopback, a free port
                    silence_logs=logging.ERROR,
                )
            )
            client = stack.enter_context(Client(cluster))
        else:
            try:
                client = Client(address, timeout="10s")
            except (OSError, TimeoutError) as exc:
                raise SweepError(
                    f"cannot connect to the dask scheduler {address}: {_one_line(exc)}"
                ) from None
            stack.enter_context(client)
        yield client


def _run_dask(tasks: list[Task], client, report: Report) -> None:
    """The same worker function, submitted to a dask client."""
    import uuid

    from dask.distributed import as_completed

    tag = uuid.uuid4().hex[:8]
    futures = {
        client.submit(run_point, *args, key=f"mpsframe-{point.point_id}-{tag}", pure=False): point
        for point, args in tasks
    }
    try:
        for future in as_completed(futures):
            point = futures[future]
            try:
                result = future.result()
            except Exception as exc:  # a worker killed (KilledWorker), a lost connection
                result = _failed(_one_line(exc))
            report(point, result)
    finally:
        client.cancel(list(futures))


# --- the results table ----------------------------------------------------------------------


def _cell(value: Any) -> str:
    """An axis value in results.csv: JSON, except strings that do not read as JSON."""
    if value is None:
        return ""
    if isinstance(value, str):
        try:
            json.loads(value)
        except ValueError:
            return value
        return json.dumps(value)
    return json.dumps(value, separators=(",", ":"))


def _parse_cell(text: str) -> Any:
    if text == "":
        return None
    try:
        return json.loads(text)
    except ValueError:
        return text


def _number(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        return math.nan


@dataclass
class Results:
    """A sweep's results.csv: which columns are axes and metrics, and the typed rows."""

    path: Path
    axes: list[str]
    metrics: list[str]
    rows: list[dict[str, Any]]


def read_results(path: str | Path) -> Results:
    """Read ``DIR/results.csv`` (or the CSV itself): repeat as int, axis values parsed back,
    metrics and wall_time as floats (NaN when empty)."""
    path = Path(path)
    if path.is_dir():
        path = path / RESULTS
    if not path.is_file():
        raise FileNotFoundError(f"no sweep results: {path}")
    with path.open(newline="") as fh:
        reader = csv.reader(fh)
        header = next(reader, None)
        body = [row for row in reader if row]
    if not header or not all(c in header for c in (*LEADING, *MIDDLE, *TRAILING)):
        raise SweepError(f"{path} is not a sweep results table (header {header})")
    axes = header[header.index("variant") + 1 : header.index("status")]
    metrics = header[header.index("message") + 1 : header.index("wall_time")]
    rows = []
    for raw in body:
        if len(raw) != len(header):
            continue  # a line cut short by a kill
        row: dict[str, Any] = dict(zip(header, raw))
        try:
            row["repeat"] = int(row["repeat"])
        except ValueError:
            continue
        for name in axes:
            row[name] = _parse_cell(row[name])
        for name in (*metrics, "wall_time"):
            row[name] = _number(row[name])
        rows.append(row)
    return Results(path, axes, metrics, rows)


def _row(point: Point, result: dict[str, Any], plan: SweepPlan) -> dict[str, str]:
    row = {
        "point_id": point.point_id,
        "config_hash": point.config_hash,
        "repeat": str(point.repeat),
        "variant": point.variant,
    }
    for name in plan.axes:
        row[name] = _cell(point.axes.get(name))
    row["status"] = result["status"]
    row["message"] = " ".join(str(result["message"]).split())
    for column in plan.metric_columns:
        row[column] = repr(float(result["metrics"].get(column, math.nan)))
    row["wall_time"] = f"{result['wall_time']:.3f}"
    return row


def _trim_partial_line(path: Path) -> None:
    """Drop a last line without its newline (the sweep was killed while writing it)."""
    data = path.read_bytes()
    if data and not data.endswith(b"\n"):
        path.write_bytes(data[: data.rfind(b"\n") + 1])


# --- the sweep ------------------------------------------------------------------------------


def sweep(
    path: str | Path,
    out_dir: str | Path,
    jobs: int = 1,
    dask: str | None = None,
    resume: bool = False,
    overrides: list[str] | None = None,
    *,
    progress: bool = False,
) -> list[dict[str, Any]]:
    """Run a sweep file into ``out_dir``; returns its rows of results.csv (point order).

    ``jobs`` points at once, each with max(1, cpu_count // jobs) numba threads, on a spawn
    process pool, or on dask: ``dask="local"`` (a LocalCluster of ``jobs`` processes) or a
    scheduler address ``tcp://HOST:PORT``.  ``resume`` skips the points whose (config hash,
    repeat) already has a row.  ``overrides``: ``path=value`` strings for every point.
    Bad input raises :class:`ConfigError` or :class:`SweepError` before anything runs.
    """
    if int(jobs) < 1:
        raise SweepError(f"--jobs must be at least 1, not {jobs}")
    jobs = int(jobs)
    if dask is not None:
        if dask != "local" and "://" not in dask:
            raise SweepError(
                f"--dask takes 'local' or a scheduler address tcp://HOST:PORT, not {dask!r}"
            )
        if not dask_available():
            raise SweepError("--dask needs dask.distributed: install mpsframe[distributed]")
    plan = load_sweep(path, overrides)
    for i, spec in enumerate(plan.metrics):
        try:
            build_metric(spec).check()
        except ValueError as exc:
            raise ConfigError(f"metrics[{i}]", str(exc)) from None

    out = Path(out_dir)
    results_path = out / RESULTS
    done: set[tuple[str, int]] = set()
    if results_path.is_file() and results_path.stat().st_size == 0:
        results_path.unlink()  # killed before its header was written
    if results_path.exists():
        if not resume:
            raise SweepError(
                f"{results_path} exists: continue that sweep with --resume, or choose another -o"
            )
        with results_path.open(newline="") as fh:
            header = next(csv.reader(fh), [])
        if header != plan.columns:
            raise SweepError(
                f"{results_path} has other columns than this sweep ({', '.join(header)}): "
                "its axes or metrics changed; choose another -o"
            )
        _trim_partial_line(results_path)
        done = {(r["config_hash"], r["repeat"]) for r in read_results(results_path).rows}
    todo = [p for p in plan.points if (p.config_hash, p.repeat) not in done]
    threads = max(1, (os.cpu_count() or 1) // jobs)
    tasks: list[Task] = []
    for point in todo:
        run_file = (out / RUNS / f"{point.point_id}.h5").resolve()
        config = copy.deepcopy(point.config)
        config["name"] = point.point_id
        config.setdefault("output", {})["path"] = str(run_file)
        tasks.append((point, (config, str(run_file), plan.metrics, threads)))

    with contextlib.ExitStack() as stack:
        # connect (or start the local cluster) before writing anything
        client = stack.enter_context(_dask_client(dask, jobs)) if dask and tasks else None
        try:
            (out / RUNS).mkdir(parents=True, exist_ok=True)
            (out / SPEC).write_text(
                f"# resolved from {plan.path} by mpsframe sweep\n"
                + yaml.safe_dump(plan.resolved_spec(), sort_keys=False)
            )
        except OSError as exc:
            raise SweepError(f"cannot write to {out}: {exc.strerror or exc}") from None
        _run_points(plan, tasks, results_path, jobs, client, progress)
    by_key = {(r["config_hash"], r["repeat"]): r for r in read_results(results_path).rows}
    return [by_key[k] for k in ((p.config_hash, p.repeat) for p in plan.points) if k in by_key]


def _run_points(
    plan: SweepPlan, tasks: list[Task], results_path: Path, jobs: int, client, progress: bool
) -> None:
    """Run the tasks, appending (and flushing) one row to results.csv per finished point."""
    from tqdm import tqdm

    bar = tqdm(total=len(tasks), unit="point", desc="sweep", disable=not progress, file=sys.stderr)
    skipped = len(plan.points) - len(tasks)
    if progress and skipped:
        bar.write(f"note: {skipped} point(s) already in {results_path}", file=sys.stderr)
    if progress and plan.duplicates:
        bar.write(
            f"note: {plan.duplicates} point(s) identical to others (a variant pins an axis), "
            "run once",
            file=sys.stderr,
        )
    new = not results_path.exists()
    with results_path.open("a", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=plan.columns)
        if new:
            writer.writeheader()
            fh.flush()

        def report(point: Point, result: dict[str, Any]) -> None:
            writer.writerow(_row(point, result, plan))
            fh.flush()
            os.fsync(fh.fileno())
            if result["status"] != "ok" and progress:
                bar.write(f"{point.point_id}: {result['status']}: {result['message']}", sys.stderr)
            bar.set_postfix_str(f"{result['status']} {point.point_id}", refresh=False)
            bar.update(1)

        try:
            if not tasks:
                pass
            elif client is None:
                _run_pool(tasks, jobs, report)
            else:
                _run_dask(tasks, client, report)
        finally:
            bar.close()


class _SweepModule(types.ModuleType):
    """``mpsframe.sweep`` names this module and, called, the function :func:`sweep`: once the
    module is imported, the package attribute of that name is the module (Python sets it),
    so the module itself forwards calls."""

    def __call__(self, *args, **kwargs) -> list[dict[str, Any]]:
        return sweep(*args, **kwargs)

    __call__.__doc__ = sweep.__doc__


sys.modules[__name__].__class__ = _SweepModule
