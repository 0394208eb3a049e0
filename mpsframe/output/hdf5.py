"""Writing a run to HDF5.

Layout (``format_version`` 1)::

    /                 attrs: format_version, mpsframe_version, config (resolved YAML), seed,
                      name, status (running | completed | diverged), status_message, l0, n0,
                      c_grad, c_lap, lambda_1, lambda_2, fluid_area
    /diagnostics/     equal-length resizable datasets, one row per step
    /frames/NNNNNN    attrs time, step; position (N,2), velocity (N,2), pressure,
                      number_density, volume, diameter, kind (int8; attr kinds = JSON mapping), id,
                      status (split/coalesce step, 0 idle), region (-1 background)

The file is flushed after every frame, so a killed or diverged run keeps what it wrote.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from mpsframe import __version__
from mpsframe.state import Kind, ParticleState

FORMAT_VERSION = 1
FRAME_FIELDS = (
    "position",
    "velocity",
    "pressure",
    "number_density",
    "volume",
    "diameter",
    "kind",
    "id",
    "status",
    "region",
)


class OutputExistsError(FileExistsError):
    """The output file exists and overwriting was not asked for."""


class RunWriter:
    """Appends frames and diagnostics to one HDF5 file."""

    def __init__(self, path: str | Path, attrs: dict[str, Any], overwrite: bool = False) -> None:
        self.path = Path(path)
        if self.path.exists() and not overwrite:
            raise OutputExistsError(f"output file exists: {self.path} (use --overwrite)")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.file = h5py.File(self.path, "w")
        self.file.attrs["format_version"] = FORMAT_VERSION
        self.file.attrs["mpsframe_version"] = __version__
        for key, value in attrs.items():
            self.file.attrs[key] = value
        self.set_status("running", "")
        self.frames = self.file.create_group("frames")
        self.diagnostics = self.file.create_group("diagnostics")
        self.n_frames = 0

    @classmethod
    def reopen(cls, path: str | Path, frames_keep: int, diagnostics_rows: int) -> RunWriter:
        """Open an existing run to append after a checkpoint: frames from ``frames_keep`` on and
        diagnostics rows from ``diagnostics_rows`` on (written after the checkpoint) are
        dropped."""
        self = cls.__new__(cls)
        self.path = Path(path)
        self.file = h5py.File(self.path, "a")
        self.frames = self.file["frames"]
        self.diagnostics = self.file["diagnostics"]
        for name in sorted(self.frames):
            if int(name) >= frames_keep:
                del self.frames[name]
        for ds in self.diagnostics.values():
            if ds.shape[0] > diagnostics_rows:
                ds.resize(diagnostics_rows, axis=0)
        self.n_frames = frames_keep
        self.set_status("running", "")
        self.file.flush()
        return self

    @property
    def diagnostics_rows(self) -> int:
        return max((ds.shape[0] for ds in self.diagnostics.values()), default=0)

    def set_status(self, status: str, message: str) -> None:
        self.file.attrs["status"] = status
        self.file.attrs["status_message"] = message

    def write_frame(
        self, state: ParticleState, time: float, step: int, include_dummies: bool
    ) -> None:
        n = state.n
        keep = slice(None) if include_dummies else state.kind[:n] != Kind.DUMMY
        group = self.frames.create_group(f"{self.n_frames:06d}")
        group.attrs["time"] = time
        group.attrs["step"] = step
        for name in FRAME_FIELDS:
            data = state.view(name)[keep]
            group.create_dataset(name, data=data)
        group["kind"].attrs["kinds"] = json.dumps(Kind.mapping())
        self.n_frames += 1
        self.file.flush()

    def append_diagnostics(self, rows: dict[str, np.ndarray]) -> None:
        """Append equal-length columns (first axis = steps)."""
        for name, values in rows.items():
            values = np.asarray(values)
            if values.shape[0] == 0:
                continue
            if name not in self.diagnostics:
                self.diagnostics.create_dataset(
                    name,
                    data=values,
                    maxshape=(None, *values.shape[1:]),
                    chunks=(1024, *values.shape[1:]),
                )
            else:
                ds = self.diagnostics[name]
                old = ds.shape[0]
                ds.resize(old + values.shape[0], axis=0)
                ds[old:] = values
        self.file.flush()

    def close(self) -> None:
        if self.file.id.valid:
            self.file.flush()
            self.file.close()
