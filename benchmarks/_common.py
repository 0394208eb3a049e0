"""Shared helpers of the benchmark scripts: machine description, bare neighbour pass."""

from __future__ import annotations

import contextlib
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from numba import njit, prange

ROOT = Path(__file__).resolve().parents[1]


@njit(cache=True, parallel=True)
def _bare_pass(pos, rows, indptr, indices, out):
    """One distance evaluation per stored pair, over the list's real rows (as the operators)."""
    for q in prange(rows.shape[0]):
        i = rows[q]
        acc = 0.0
        for k in range(indptr[i], indptr[i + 1]):
            j = indices[k]
            dx = pos[j, 0] - pos[i, 0]
            dy = pos[j, 1] - pos[i, 1]
            acc += dx * dx + dy * dy
        out[i] = acc


def bare_pass_time(state, neighbours, repeats: int = 30) -> float:
    """Best-of-``repeats`` wall time [s] of one bare numba pass over the neighbour list."""
    out = np.zeros(state.n)
    args = (state.position, neighbours.rows, neighbours.indptr, neighbours.indices, out)
    _bare_pass(*args)
    best = np.inf
    for _ in range(repeats):
        t = time.perf_counter()
        _bare_pass(*args)
        best = min(best, time.perf_counter() - t)
    return best


def cpu_counters() -> dict:
    """Machine-wide CPU time [s] by state (/proc/stat), plus this process's CPU time."""
    out = {"process": time.process_time()}
    with contextlib.suppress(OSError):
        fields = Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]
        tick = os.sysconf("SC_CLK_TCK")
        names = ("user", "nice", "system", "idle", "iowait", "irq", "softirq", "steal")
        out.update({k: int(v) / tick for k, v in zip(names, fields, strict=False)})
    return out


def cpu_usage(before: dict, after: dict, wall: float) -> dict:
    """Over an interval: cores busy in this process, machine-wide busy cores, steal [s]."""
    d = {k: after[k] - before[k] for k in before if k in after}
    busy = sum(d.get(k, 0.0) for k in ("user", "nice", "system", "irq", "softirq"))
    return {
        "process_cores": d["process"] / wall,
        "machine_busy_cores": busy / wall,
        "steal_s": d.get("steal", 0.0),
    }


def cpu_model() -> str:
    with contextlib.suppress(OSError):
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    return platform.processor()


def git_commit() -> str:
    try:
        out = subprocess.run(
            ["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True
        )
        dirty = subprocess.run(
            ["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
        ).stdout.strip()
        return out.stdout.strip() + (" (modified)" if dirty else "")
    except OSError:
        return ""


_START_COMMIT = git_commit()


def code_info() -> dict:
    """Which code runs: the mpsframe and plugin packages imported, and their commit.

    Runs from an exported snapshot (``git archive <commit> mpsframe plugins`` first on
    PYTHONPATH, as docs/validation.md does) set ``MPSFRAME_CODE_COMMIT`` to that commit;
    otherwise the commit is that of the working tree when the script started.
    """
    import mpsframe_plugins

    import mpsframe

    return {
        "commit": os.environ.get("MPSFRAME_CODE_COMMIT") or _START_COMMIT,
        "mpsframe": str(Path(mpsframe.__file__).parent),
        "mpsframe_plugins": str(Path(mpsframe_plugins.__file__).parent),
    }


def machine_info() -> dict:
    """CPU, cores, software versions and numba's threading (call after a parallel kernel ran)."""
    import numba
    import numpy
    import scipy

    info = {
        "cpu": cpu_model(),
        "logical_cores": os.cpu_count(),
        "platform": platform.platform(),
        "python": sys.version.split()[0],
        "numba": numba.__version__,
        "numpy": numpy.__version__,
        "scipy": scipy.__version__,
        "numba_threads": numba.get_num_threads(),
        "NUMBA_NUM_THREADS": os.environ.get("NUMBA_NUM_THREADS"),
        "threading_layer": None,
        "numba_cache_dir": numba.config.CACHE_DIR or "(next to the sources)",
        **code_info(),
        "load_average_at_end": os.getloadavg(),
    }
    with contextlib.suppress(ImportError):
        import pyamg

        info["pyamg"] = pyamg.__version__
    with contextlib.suppress(ValueError):
        info["threading_layer"] = numba.threading_layer()
    return info
