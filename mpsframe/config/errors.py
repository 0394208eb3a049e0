"""One-line configuration errors that name the YAML path."""

from __future__ import annotations


class ConfigError(ValueError):
    """Bad user input: ``config error: <path>: <message>``; the CLI exits with code 2."""

    def __init__(self, path: str, message: str) -> None:
        self.path = path
        self.message = message
        super().__init__(f"{path}: {message}" if path else message)

    def __str__(self) -> str:
        return f"{self.path}: {self.message}" if self.path else self.message


def format_path(loc: tuple) -> str:
    """('scene', 'fluid', 0, 'x') -> 'scene.fluid[0].x'."""
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out
