"""Crash-safe checkpoints: the full state of a run, written atomically next to its HDF5 file.

``RUN.checkpoint.h5`` holds every particle array, the time, step and frame counters, the
random generator of the split/coalesce engine and every component's saved state, and the
identity of the run file it belongs to (``run_id``, written in both when the run file is
created): :func:`check_belongs` refuses to continue a run file from another run's checkpoint.
It is written to ``RUN.checkpoint.h5.tmp`` and swapped in with ``os.replace``, so a kill at any
moment leaves the previous checkpoint intact.  At a checkpoint the run also drops the caches
that would make results depend on when it was taken (the Verlet list, an AMG hierarchy), so a
resumed run repeats an uninterrupted one step for step.
"""

from __future__ import annotations

import json
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from mpsframe.config.compare import first_difference
from mpsframe.state import ParticleState

FORMAT_VERSION = 1
_WALL = re.compile(r"^\s*(\d+(?:\.\d+)?)\s*(s|sec|min|h)\s*$")
_UNITS = {"s": 1.0, "sec": 1.0, "min": 60.0, "h": 3600.0}


def checkpoint_path(run_path: str | Path) -> Path:
    run_path = Path(run_path)
    return run_path.with_name(run_path.stem + ".checkpoint.h5")


def remove_checkpoint(run_path: str | Path) -> None:
    """Delete the checkpoint next to ``run_path`` (and a half-written one), if any."""
    path = checkpoint_path(run_path)
    for stale in (path, path.with_name(path.name + ".tmp")):
        stale.unlink(missing_ok=True)


def checkpoint_position(run_path: str | Path) -> tuple[float, int] | None:
    """(time, step) of the checkpoint next to ``run_path``, or None when there is none or it
    cannot be read (resuming then reports why)."""
    try:
        with h5py.File(checkpoint_path(run_path), "r", locking=False) as f:
            return float(f.attrs["time"]), int(f.attrs["step"])
    except (OSError, KeyError, ValueError, TypeError):
        return None


def parse_interval(value: float | str | None) -> tuple[str, float] | None:
    """``0.1`` -> ('sim', 0.1) simulated seconds; ``'10min'`` -> ('wall', 600.0)."""
    if value is None:
        return None
    if isinstance(value, int | float):
        if value <= 0:
            raise ValueError("must be > 0")
        return ("sim", float(value))
    m = _WALL.match(str(value))
    if not m:
        raise ValueError(
            f"{value!r} is neither simulated seconds (e.g. 0.1) nor a wall-clock interval "
            "such as '30s', '10min', '1h'"
        )
    seconds = float(m.group(1)) * _UNITS[m.group(2)]
    if seconds <= 0:
        raise ValueError("must be > 0")
    return ("wall", seconds)


@dataclass
class Checkpoint:
    """What a resumed run needs."""

    state: ParticleState
    time: float
    step: int
    frames_written: int
    next_frame_time: float
    diagnostics_rows: int
    wall_time: float
    config: str
    rng_state: dict[str, Any] | None
    components: dict[str, Any]
    #: the identity of the run file it belongs to (None: written before identities existed)
    run_id: str | None = None


class ResumeError(ValueError):
    """A run file and a checkpoint that do not belong together: one line, exit code 2."""


def check_belongs(
    run_path: Path, cp_path: Path, cp: Checkpoint, run_id: str | None, frames: int, rows: int
) -> None:
    """ResumeError naming both files unless the checkpoint was taken of this run file (the same
    ``run_id``) and the file still holds the frames and diagnostics rows it had then."""
    refuse = f"cannot resume {run_path} from {cp_path}"
    if cp.run_id != run_id:
        raise ResumeError(
            f"{refuse}: the checkpoint belongs to another run (run id {cp.run_id or 'none'}; "
            f"{run_path.name} has {run_id or 'none'}); the run file was replaced after the "
            "checkpoint was written: start the run afresh"
        )
    if frames < cp.frames_written or rows < cp.diagnostics_rows:
        raise ResumeError(
            f"{refuse}: the checkpoint was taken after {cp.frames_written} frames and "
            f"{cp.diagnostics_rows} diagnostics rows, {run_path.name} holds {frames} and {rows}"
        )


def write_checkpoint(path: Path, cp: Checkpoint) -> None:
    """Write ``cp`` to ``path`` atomically."""
    tmp = path.with_name(path.name + ".tmp")
    s = cp.state
    with h5py.File(tmp, "w") as f:
        f.attrs["format_version"] = FORMAT_VERSION
        for key in ("time", "step", "frames_written", "next_frame_time", "diagnostics_rows",
                    "wall_time", "config"):
            f.attrs[key] = getattr(cp, key)
        f.attrs["n"] = s.n
        f.attrs["next_id"] = s.next_id
        f.attrs["rng_state"] = json.dumps(cp.rng_state)
        f.attrs["components"] = json.dumps(cp.components)
        if cp.run_id is not None:
            f.attrs["run_id"] = cp.run_id
        group = f.create_group("state")
        for name, arr in s._arrays().items():
            group.create_dataset(name, data=arr[: s.n])
        group.attrs["extra"] = json.dumps(sorted(s.extra))
        f.flush()
        os.fsync(f.id.get_vfd_handle())
    os.replace(tmp, path)


def read_checkpoint(path: Path) -> Checkpoint:
    with h5py.File(path, "r", locking=False) as f:
        n = int(f.attrs["n"])
        state = ParticleState.allocate(int(n * 1.2) + 16)
        extra = json.loads(f["state"].attrs["extra"])
        for name, ds in f["state"].items():
            data = ds[()]
            if name in extra:
                buf = np.zeros((state.capacity, *data.shape[1:]), data.dtype)
                state.extra[name] = buf
            else:
                buf = getattr(state, name)
            buf[:n] = data
        state.n = n
        state.next_id = int(f.attrs["next_id"])
        return Checkpoint(
            state=state,
            time=float(f.attrs["time"]),
            step=int(f.attrs["step"]),
            frames_written=int(f.attrs["frames_written"]),
            next_frame_time=float(f.attrs["next_frame_time"]),
            diagnostics_rows=int(f.attrs["diagnostics_rows"]),
            wall_time=float(f.attrs["wall_time"]),
            config=str(f.attrs["config"]),
            rng_state=json.loads(f.attrs["rng_state"]),
            components=json.loads(f.attrs["components"]),
            run_id=_text_or_none(f.attrs.get("run_id")),
        )


def _text_or_none(value: Any) -> str | None:
    return None if value is None else str(value)


#: Config paths a resumed run may change; everything else must equal the file's.
RESUMABLE = (("output",), ("time", "end"), ("name",))


def resume_difference(stored: Any, new: Any) -> tuple[tuple, Any, Any] | None:
    """The first path where two resolved configs differ outside :data:`RESUMABLE`."""
    return first_difference(stored, new, ignore=RESUMABLE)
