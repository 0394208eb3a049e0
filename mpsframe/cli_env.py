"""``MPSFRAME_SET``: ``--set`` overrides from the environment, for every command that reads a
config (run, validate, show-config, sweep, compile).

Its value is shell words, each a ``path=value`` as ``--set`` takes it
(``MPSFRAME_SET="time.end=0.25 output.frame_interval=0.05"``; quote a value holding spaces).
They are applied before the command line's own ``--set``, which therefore wins, as
``PYTEST_ADDOPTS`` goes before pytest's arguments.  It shortens every run of a script or a
walkthrough without editing its commands (tests/test_walkthrough.py shortens the README's this
way).  A bad item is the usual one-line config error, naming the variable and the path.
"""

from __future__ import annotations

import contextlib
import os
import re
import shlex
from collections.abc import Iterator

from mpsframe.config import ConfigError
from mpsframe.config.load import parse_override

__all__ = ["ENV", "env_overrides", "with_env", "blaming_env"]

#: the environment variable
ENV = "MPSFRAME_SET"


def env_overrides() -> list[str]:
    """The ``path=value`` items of ``MPSFRAME_SET`` (none when unset or blank); an item that
    is not ``path=value`` or a value that is not YAML raises a ConfigError naming the variable."""
    raw = os.environ.get(ENV, "")
    try:
        words = shlex.split(raw)
    except ValueError as exc:  # an unclosed quote
        raise ConfigError(ENV, f"cannot split {raw!r} into path=value words: {exc}") from None
    for word in words:
        parse_override(word, ENV)
    return words


def with_env(cli: list[str]) -> list[str]:
    """The overrides a command applies: ``MPSFRAME_SET``'s, then the command line's."""
    return [*env_overrides(), *cli]


def _parts(text: str) -> list[str]:
    """``scene.fluid[0].x`` and ``scene.fluid.0.x`` -> ``['scene', 'fluid', '0', 'x']``."""
    return [p for p in re.split(r"[.\[\]]+", text.strip()) if p]


def _covers(a: list[str], b: list[str]) -> bool:
    """Whether one dotted path lies within the other (a section holds its keys)."""
    n = min(len(a), len(b))
    return n > 0 and a[:n] == b[:n]


def culprit(path: str, env: list[str], cli: list[str]) -> str | None:
    """The last ``MPSFRAME_SET`` item that sets ``path`` (or a section holding it, or a key
    inside it), unless a ``--set`` of the command line replaced it."""
    where = _parts(path)
    if any(_covers(_parts(item.split("=", 1)[0]), where) for item in cli):
        return None
    hits = [item for item in env if _covers(_parts(item.split("=", 1)[0]), where)]
    return hits[-1] if hits else None


@contextlib.contextmanager
def blaming_env(cli: list[str]) -> Iterator[None]:
    """Re-raise a ConfigError whose path an ``MPSFRAME_SET`` item set, naming the variable and
    the item (the command-line ``--set`` and the config file are blamed as before); any other
    ConfigError, while the variable is set, says that it was applied."""
    try:
        yield
    except ConfigError as exc:
        if exc.path == ENV:
            raise
        env = env_overrides()
        if not env:
            raise
        item = culprit(exc.path, env, cli)
        note = f"from {ENV}: {item}" if item else f"also applied: {ENV}={os.environ.get(ENV, '')!r}"
        raise ConfigError(exc.path, f"{exc.message} ({note})") from None
