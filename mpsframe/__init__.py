"""mpsframe: the Moving Particle Semi-implicit method with adaptive variable-size particles."""

from mpsframe.hookspecs import hookimpl

__version__ = "0.1.0"

__all__ = ["hookimpl", "__version__", "load_config", "Simulation", "open_run", "sweep"]


def __getattr__(name):
    # The public API is imported lazily so that plugins can import ``mpsframe.hookimpl``
    # without pulling in numba-heavy modules.
    if name == "load_config":
        from mpsframe.config import load_config

        return load_config
    if name == "Simulation":
        from mpsframe.simulation import Simulation

        return Simulation
    if name == "open_run":
        from mpsframe.output.reader import open_run

        return open_run
    if name == "sweep":
        # the module mpsframe.sweep; calling it calls mpsframe.sweep.sweep (once imported, a
        # submodule is the package attribute of its name, so the module is made callable)
        import importlib

        return importlib.import_module("mpsframe.sweep")
    raise AttributeError(name)
