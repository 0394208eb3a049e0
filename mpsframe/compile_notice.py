"""Say on stderr when a run compiles numba loops, and how long that took.

The first run after an install (or after a change of the code) spends most of its first minute
in numba's compiler with nothing on screen.  Numba fires a ``numba:compile`` event exactly
when a dispatcher misses its cache and compiles (loading from the cache fires none), so
listening to it tells, without timing guesses, that compiling happens and for how long: the
first compile of a ``cache=True`` loop prints one line, the end of the run one more with the
seconds spent.  A run whose loops all come from the cache prints nothing.  Loops without
``cache=True`` (compiled again by every process) are not announced.
"""

from __future__ import annotations

import sys
import time
from types import TracebackType
from typing import TextIO

from numba.core import event
from numba.core.caching import NullCache

__all__ = ["CompileNotice", "ANNOUNCEMENT", "ESTIMATE"]

#: the compile time of a fresh install's first run of the main example on 2 cores
#: (docs/measurements.md#fresh-install; docs/scripts/fresh_install_timing.sh measures it)
ESTIMATE = "about 50 s on 2 cores"
ANNOUNCEMENT = (
    f"mpsframe: compiling the numba loops once after install ({ESTIMATE}; "
    "later runs load them from the cache)"
)


def _cached(dispatcher: object) -> bool:
    """Whether a dispatcher keeps what it compiles in numba's on-disk cache."""
    cache = getattr(dispatcher, "_cache", None)
    return cache is not None and not isinstance(cache, NullCache)


class CompileNotice(event.Listener):
    """A context manager that listens to numba's compiles while it is active.

    ``loops``: how many specialisations of cached dispatchers were compiled (a loop and the
    jitted functions it calls each count); ``seconds``: wall time spent compiling them (nested
    compiles counted once).  With ``announce``, the first compile prints
    :data:`ANNOUNCEMENT` and leaving the context prints the time, both on ``stream``
    (default: stderr) above a tqdm bar if one is shown.
    """

    def __init__(self, announce: bool = True, stream: TextIO | None = None) -> None:
        self.announce = announce
        self.stream = stream
        self.loops = 0
        self.seconds = 0.0
        self._depth = 0
        self._top_cached = False
        self._t0 = 0.0
        self._said = False

    # --- numba's listener interface -----------------------------------------------------

    def on_start(self, ev: event.Event) -> None:
        cached = _cached(ev.data["dispatcher"])
        if self._depth == 0:
            self._top_cached = cached
            self._t0 = time.perf_counter()
            if cached and self.announce and not self._said:
                self._said = True
                self._write(ANNOUNCEMENT)
        self._depth += 1

    def on_end(self, ev: event.Event) -> None:
        self._depth -= 1
        if _cached(ev.data["dispatcher"]):
            self.loops += 1
        if self._depth == 0 and self._top_cached:
            self.seconds += time.perf_counter() - self._t0

    # --- context manager ----------------------------------------------------------------

    def __enter__(self) -> CompileNotice:
        event.register("numba:compile", self)
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        event.unregister("numba:compile", self)
        if self._said:
            self._write(self.summary())

    def summary(self) -> str:
        """What was compiled, in one line."""
        return (
            f"mpsframe: compiled {self.loops} numba loops in {self.seconds:.1f} s "
            "(once: they are in numba's cache now)"
        )

    def _write(self, line: str) -> None:
        from tqdm import tqdm

        tqdm.write(line, file=self.stream or sys.stderr)
