"""The component registry: pluggy's PluginManager plus a table of components per slot.

Plugins are discovered from the ``mpsframe`` entry-point group (built-ins included); nothing in
the core imports a plugin by name.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass, field
from functools import lru_cache
from types import ModuleType

import pluggy

from mpsframe import hookspecs
from mpsframe.interfaces import INTERFACES, Component


class RegistryError(RuntimeError):
    """A plugin is malformed (duplicate name, unknown slot, missing attributes)."""


@dataclass(frozen=True)
class ComponentInfo:
    """One registered component and where it came from."""

    cls: type[Component]
    plugin: str
    package: str
    version: str


@dataclass(eq=False)
class Registry:
    """Components per slot, built from a PluginManager."""

    manager: pluggy.PluginManager
    table: dict[str, dict[str, ComponentInfo]] = field(default_factory=dict)

    def names(self, slot: str) -> list[str]:
        """Sorted component names of one slot."""
        return sorted(self.table.get(slot, {}))

    def get(self, slot: str, name: str) -> type[Component]:
        """The class registered as ``name`` in ``slot`` (KeyError with a suggestion if absent)."""
        try:
            return self.table[slot][name].cls
        except KeyError:
            raise KeyError(unknown_name_message(name, self.names(slot))) from None

    def info(self, slot: str, name: str) -> ComponentInfo:
        return self.table[slot][name]


def unknown_name_message(name: object, allowed: list[str]) -> str:
    """``'cgg' is not one of amg, cg (did you mean 'cg'?)``."""
    msg = f"{name!r} is not one of {', '.join(allowed)}"
    if isinstance(name, str):
        close = (
            difflib.get_close_matches(name, allowed, n=1)
            or [a for a in allowed if name and (a.startswith(name) or name.startswith(a))][:1]
        )
        if close:
            msg += f" (did you mean {close[0]!r}?)"
    return msg


def _plugin_origin(manager: pluggy.PluginManager) -> dict[int, tuple[str, str]]:
    origin: dict[int, tuple[str, str]] = {}
    for plugin, dist in manager.list_plugin_distinfo():
        origin[id(plugin)] = (dist.metadata["name"], dist.version)
    return origin


def build_registry(extra_plugins: list[ModuleType | object] = ()) -> Registry:
    """Load every ``mpsframe`` entry point (plus ``extra_plugins``) and tabulate components."""
    manager = pluggy.PluginManager(hookspecs.PROJECT)
    manager.add_hookspecs(hookspecs)
    manager.load_setuptools_entrypoints(hookspecs.PROJECT)
    for plugin in extra_plugins:
        manager.register(plugin)
    manager.check_pending()
    origin = _plugin_origin(manager)
    registry = Registry(manager)
    for plugin in manager.get_plugins():
        impl = getattr(plugin, "mpsframe_register_components", None)
        if impl is None:
            continue
        package, version = origin.get(id(plugin), ("(registered in code)", ""))
        plugin_name = manager.get_name(plugin) or getattr(plugin, "__name__", repr(plugin))
        for cls in impl() or []:
            _add(registry, cls, plugin_name, package, version)
    return registry


def _add(registry: Registry, cls: type, plugin: str, package: str, version: str) -> None:
    if not (isinstance(cls, type) and issubclass(cls, Component)):
        raise RegistryError(f"plugin {plugin} registered {cls!r}, which is not a Component")
    slot = cls.slot
    if slot not in INTERFACES:
        raise RegistryError(f"plugin {plugin}: {cls.__name__} has no known slot ({slot!r})")
    if not cls.name:
        raise RegistryError(f"plugin {plugin}: {cls.__name__} has no name")
    slot_table = registry.table.setdefault(slot, {})
    if cls.name in slot_table:
        other = slot_table[cls.name]
        raise RegistryError(
            f"{slot} {cls.name!r} is registered twice: by {other.plugin} and by {plugin}"
        )
    slot_table[cls.name] = ComponentInfo(cls, plugin, package, version)


@lru_cache(maxsize=1)
def get_registry() -> Registry:
    """The process-wide registry (built once, on first use)."""
    return build_registry()
