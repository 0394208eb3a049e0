"""Hook specifications of the ``mpsframe`` plugin system (pluggy).

A plugin is any module registered under the ``mpsframe`` entry-point group.  It implements the
hooks below with ``@mpsframe.hookimpl``.  The built-in components live in the
``mpsframe_plugins`` package and are registered through the same entry points.

Example::

    import mpsframe
    from mpsframe.interfaces import Kernel

    class Wendland(Kernel):
        name = "wendland_c2"
        ...

    @mpsframe.hookimpl
    def mpsframe_register_components():
        return [Wendland]
"""

from __future__ import annotations

import pluggy

PROJECT = "mpsframe"
hookspec = pluggy.HookspecMarker(PROJECT)
hookimpl = pluggy.HookimplMarker(PROJECT)


@hookspec
def mpsframe_register_components() -> list[type]:
    """Return the component classes this plugin adds.

    Called once, when the registry is first used.  Each class subclasses one interface of
    :mod:`mpsframe.interfaces` (which fixes its slot), sets a unique ``name`` within that slot
    and a pydantic ``Params`` model.  Returning a name that another plugin already registered in
    the same slot is an error reported at start-up.
    """
