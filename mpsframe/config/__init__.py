"""Configuration: YAML files composed with ``extends``, overridden with ``--set``, validated
by pydantic models built from the plugin registry."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from mpsframe.config.errors import ConfigError
from mpsframe.config.load import resolve_config_dict
from mpsframe.config.schema import config_model, validate_config

__all__ = ["ConfigError", "load_config", "config_model", "validate_config", "dump_config"]


def load_config(path: str | Path, overrides: list[str] | None = None):
    """Read, compose, override and validate a config file.

    The returned model carries ``source`` (the file) as a private attribute; ``name``
    defaults to the file's stem.
    """
    data = resolve_config_dict(path, overrides)
    config = validate_config(data)
    if config.name is None:
        config.name = Path(path).stem
    return config


def dump_config(config: Any) -> str:
    """The resolved configuration as YAML (every default filled in)."""
    return yaml.safe_dump(config.model_dump(mode="json"), sort_keys=False)
