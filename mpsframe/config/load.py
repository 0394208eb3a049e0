"""Reading configuration files: YAML, ``extends:`` composition and ``--set`` overrides."""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from mpsframe.config.errors import ConfigError
from mpsframe.config.read import check_tree, kind_name, parse_yaml, read_text

#: what a config file's overrides may be: ``["path=value", ...]`` or ``{"path": value}``
Overrides = Sequence[str] | Mapping[str, Any] | None


def read_yaml_mapping(path: Path) -> dict[str, Any]:
    """Parse one YAML file that must hold a mapping (errors name the file and line)."""
    data = parse_yaml(read_text(path), str(path))
    if data is None:
        raise ConfigError("", f"{path} is empty")
    if not isinstance(data, dict):
        raise ConfigError(
            "", f"{path} must hold a mapping of sections (name: value), not a {kind_name(data)}"
        )
    return data


def deep_merge(base: dict[str, Any], override: dict[str, Any]) -> dict[str, Any]:
    """Mappings merge key by key; anything else in ``override`` replaces ``base``.

    A component slot whose ``type`` changes is replaced whole, so the parameters of the old
    type do not leak into the new one.
    """
    out = copy.deepcopy(base)
    for key, value in override.items():
        old = out.get(key)
        if (
            isinstance(old, dict)
            and isinstance(value, dict)
            and not ("type" in value and value.get("type") != old.get("type"))
        ):
            out[key] = deep_merge(old, value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def load_with_extends(path: Path, _chain: tuple[Path, ...] = ()) -> dict[str, Any]:
    """Read ``path`` and the files it ``extends`` (relative to it), child keys winning."""
    try:
        path = path.resolve()
    except (OSError, ValueError, RuntimeError) as exc:  # a NUL in the name, a symlink loop
        raise ConfigError("extends" if _chain else "", f"cannot read {path}: {exc}") from None
    if path in _chain:
        cycle = " -> ".join(p.name for p in (*_chain, path))
        raise ConfigError("extends", f"cyclic extends: {cycle}")
    data = read_yaml_mapping(path)
    parents = data.pop("extends", None)
    if parents is None:
        return data
    if isinstance(parents, str):
        parents = [parents]
    if not isinstance(parents, list) or not all(isinstance(p, str) for p in parents):
        raise ConfigError("extends", "must be a file name or a list of file names")
    merged: dict[str, Any] = {}
    for parent in parents:
        parent_path = path.parent / parent
        if not parent_path.exists():
            raise ConfigError("extends", f"file not found: {parent_path} (extended by {path.name})")
        merged = deep_merge(merged, load_with_extends(parent_path, (*_chain, path)))
    return deep_merge(merged, data)


def parse_override(text: str, where: str = "--set") -> tuple[list[str], Any]:
    """``method.pressure.tol=1e-6`` -> (['method', 'pressure', 'tol'], 1e-6); the value is read
    as YAML (a plain string when it is not YAML).  ``where`` names the argument in errors."""
    if not isinstance(text, str):
        raise ConfigError(where, f"expected a 'path=value' string, got {type(text).__name__}")
    if "=" not in text:
        raise ConfigError(where, f"expected path=value, got {text!r}")
    key, raw = text.split("=", 1)
    parts = dotted_path(key, where)
    try:
        value = parse_yaml(raw, f"{where} {key.strip()}") if raw.strip() else None
    except ConfigError as exc:
        if not exc.message.startswith("YAML syntax error"):
            raise
        value = raw
    return parts, value


def dotted_path(key: Any, where: str) -> list[str]:
    """``'time.end'`` -> ``['time', 'end']``; anything else is an error naming ``where``."""
    if not isinstance(key, str):
        raise ConfigError(where, f"a path must be a dotted string like 'time.end', not {key!r}")
    parts = key.strip().split(".")
    if not key.strip() or any(not p for p in parts):
        raise ConfigError(where, f"bad path {key!r}")
    return parts


def override_items(overrides: Overrides, where: str = "overrides") -> list[tuple[list[str], Any]]:
    """(path parts, value) of every override, in order.

    ``overrides`` is a list (or tuple) of ``path=value`` strings whose values are read as YAML,
    as ``--set`` takes them, or a mapping of dotted paths to Python values, taken as they are.
    Errors name ``where``: ``overrides`` for the Python API, ``--set`` for the command line.
    """
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        items = []
        for key, value in overrides.items():
            at = f"{where}[{key!r}]"
            check_tree(value, at)
            items.append((dotted_path(key, at), value))
        return items
    if isinstance(overrides, str | bytes) or not isinstance(overrides, Sequence):
        raise ConfigError(
            where,
            "expected a mapping of dotted paths to values ({'time.end': 0.5}) or a list of "
            f"'path=value' strings (['time.end=0.5']), got {type(overrides).__name__}",
        )
    return [parse_override(text, f"{where}[{i}]" if where != "--set" else where)
            for i, text in enumerate(overrides)]  # fmt: skip


def apply_override(data: dict[str, Any], parts: list[str], value: Any) -> None:
    """Set a dotted path in nested dicts/lists, creating mappings on the way."""
    node: Any = data
    for depth, part in enumerate(parts[:-1]):
        if isinstance(node, list):
            node = node[_index(parts, depth, len(node))]
            continue
        nxt = node.get(part)
        if nxt is None:
            nxt = node[part] = {}
        elif not isinstance(nxt, dict | list):
            raise ConfigError(".".join(parts[: depth + 1]), "is a value, not a section")
        node = nxt
    last = parts[-1]
    if isinstance(node, list):
        node[_index(parts, len(parts) - 1, len(node))] = value
    elif isinstance(value, dict) and isinstance(node.get(last), dict):
        # merged as ``extends`` merges a section: a mapping naming another component type
        # replaces the old one (its params would not fit), any other mapping merges
        node[last] = deep_merge({last: node[last]}, {last: value})[last]
    elif last == "type" and node.get("type") not in (None, value):
        # a new component type starts from its own defaults, not the old type's params
        node.clear()
        node["type"] = value
    else:
        node[last] = value


def _index(parts: list[str], depth: int, length: int) -> int:
    try:
        i = int(parts[depth])
    except ValueError:
        raise ConfigError(".".join(parts[:depth]), "is a list: use an index") from None
    if not -length <= i < length:
        raise ConfigError(".".join(parts[: depth + 1]), f"index out of range (list of {length})")
    return i


def resolve_config_dict(
    path: str | Path, overrides: Overrides = None, where: str = "overrides"
) -> dict[str, Any]:
    """The merged, overridden mapping of a config file, before validation."""
    items = override_items(overrides, where)
    data = load_with_extends(config_path(path))
    for parts, value in items:
        apply_override(data, parts, copy.deepcopy(value))
    return data


def config_path(path: Any) -> Path:
    """``path`` as a Path; anything but a string or path-like object is an error."""
    if isinstance(path, bytes):
        path = path.decode(errors="surrogateescape")
    try:
        return Path(path)
    except TypeError:
        raise ConfigError(
            "path", f"expected a file name (str or os.PathLike), got {type(path).__name__}"
        ) from None
