"""Numba conventions shared by the core and its plugins.

Plugins hand small jitted scalar functions (a kernel weight, a gradient pair term) to the
core's jitted loops, which numba specialises per function.  Numba's on-disk cache keys such a
specialisation on the argument's dispatcher, whose identity is a random UUID per process, so
the cache would miss on every run.  :func:`pair_function` compiles a scalar function and gives
its dispatcher a UUID derived from its qualified name and bytecode, at import time: the cache
then hits across processes, and a changed function gets a new key instead of a stale loop.

Write plugin scalar functions as::

    from mpsframe.jit import pair_function

    @pair_function
    def my_weight(r, h):
        ...
"""

from __future__ import annotations

import hashlib
from typing import Any

from numba import njit
from numba.core.dispatcher import Dispatcher

__all__ = ["njit", "pair_function", "stable_jit_function", "jit_function_key"]


def _code_digest(py, digest, seen: set[int]) -> None:
    """Hash a function's bytecode, constants, and the globals and closure values it reads."""
    if id(py) in seen:
        return
    seen.add(id(py))
    code = py.__code__
    digest.update(code.co_code)
    digest.update(repr(code.co_consts).encode())
    digest.update(repr(code.co_names).encode())
    values = [py.__globals__.get(name) for name in code.co_names]
    values += [cell.cell_contents for cell in (py.__closure__ or ())]
    for value in values:
        if isinstance(value, Dispatcher):
            _code_digest(value.py_func, digest, seen)
        elif isinstance(value, int | float | complex | str | bytes | bool | tuple):
            digest.update(repr(value).encode())


def jit_function_key(func: Dispatcher) -> str:
    """A key for a jitted function that is stable across processes and changes with its code,
    with the numeric globals and closure values it reads, and with the jitted functions it
    calls."""
    py = func.py_func
    digest = hashlib.sha256()
    _code_digest(py, digest, set())
    return f"mpsframe:{py.__module__}.{py.__qualname__}:{digest.hexdigest()[:16]}"


def _is_stamped(func: Dispatcher) -> bool:
    return getattr(func, "_MemoMixin__uuid", None) is not None


def stable_jit_function(func: Any) -> Any:
    """Give a numba dispatcher a process-independent UUID if it has none; return it.

    Functions made with :func:`pair_function` already have one.  A dispatcher whose UUID was
    drawn at random still works, it only misses the on-disk cache.
    """
    if not isinstance(func, Dispatcher):
        raise TypeError(f"expected a numba @njit function, got {type(func).__name__}")
    if not _is_stamped(func):
        key = jit_function_key(func)
        if key not in Dispatcher._memo:
            func._set_uuid(key)
    return func


def pair_function(fn=None, **options):
    """``@njit(cache=True, inline="always")`` plus a stable UUID: for plugin scalar functions."""

    def wrap(f):
        return stable_jit_function(njit(cache=True, inline="always", **options)(f))

    return wrap(fn) if fn is not None else wrap
