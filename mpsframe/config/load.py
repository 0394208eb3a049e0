"""Reading configuration files: YAML, ``extends:`` composition and ``--set`` overrides."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import yaml

from mpsframe.config.errors import ConfigError


def read_yaml_mapping(path: Path) -> dict[str, Any]:
    """Parse one YAML file that must hold a mapping (errors name the file and line)."""
    if not path.is_file():
        raise ConfigError("", f"file not found: {path}")
    try:
        text = path.read_text()
    except OSError as exc:
        raise ConfigError("", f"cannot read {path}: {exc.strerror}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ConfigError("", f"YAML syntax error in {path}{where}: {problem}") from None
    if data is None:
        raise ConfigError("", f"{path} is empty")
    if not isinstance(data, dict):
        raise ConfigError(
            "", f"{path} must hold a mapping of sections, not a {type(data).__name__}"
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
    path = path.resolve()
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
        if not parent_path.is_file():
            raise ConfigError("extends", f"file not found: {parent_path} (extended by {path.name})")
        merged = deep_merge(merged, load_with_extends(parent_path, (*_chain, path)))
    return deep_merge(merged, data)


def parse_override(text: str) -> tuple[list[str], Any]:
    """``method.pressure.tol=1e-6`` -> (['method', 'pressure', 'tol'], 1e-6)."""
    if "=" not in text:
        raise ConfigError("--set", f"expected path=value, got {text!r}")
    key, raw = text.split("=", 1)
    parts = [p for p in key.strip().split(".")]
    if not key.strip() or any(not p for p in parts):
        raise ConfigError("--set", f"bad path {key!r}")
    try:
        value = yaml.safe_load(raw) if raw.strip() else None
    except yaml.YAMLError:
        value = raw
    return parts, value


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
        node[last] = deep_merge(node[last], value)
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


def resolve_config_dict(path: str | Path, overrides: list[str] | None = None) -> dict[str, Any]:
    """The merged, overridden mapping of a config file, before validation."""
    data = load_with_extends(Path(path))
    for text in overrides or []:
        parts, value = parse_override(text)
        apply_override(data, parts, value)
    return data
