"""Reading runs: :func:`open_run` returns frames and diagnostics as numpy arrays."""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import yaml


@dataclass
class Frame:
    """One stored frame."""

    time: float
    step: int
    data: dict[str, np.ndarray]
    kinds: dict[str, int]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[name]

    def mask(self, kind: str) -> np.ndarray:
        """Particles of one kind (``fluid``, ``wall``, ``dummy``)."""
        return self.data["kind"] == self.kinds[kind]


class Run:
    """A run file opened read-only; frames are loaded lazily."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        if not self.path.is_file():
            raise FileNotFoundError(f"no such run file: {self.path}")
        # no file lock: a run can be inspected while it is still being written (the writer
        # flushes after every frame, so what is read is complete up to the last frame)
        self._file = h5py.File(self.path, "r", locking=False)

    def close(self) -> None:
        self._file.close()

    def __enter__(self) -> Run:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    @cached_property
    def attrs(self) -> dict[str, Any]:
        return {k: (v.item() if hasattr(v, "item") else v) for k, v in self._file.attrs.items()}

    @property
    def status(self) -> str:
        return str(self._file.attrs["status"])

    @property
    def status_message(self) -> str:
        return str(self._file.attrs["status_message"])

    @cached_property
    def config(self) -> dict[str, Any]:
        return yaml.safe_load(self._file.attrs["config"])

    @cached_property
    def diagnostics(self) -> dict[str, np.ndarray]:
        return {name: ds[()] for name, ds in self._file["diagnostics"].items()}

    @cached_property
    def frame_names(self) -> list[str]:
        return sorted(self._file["frames"])

    @cached_property
    def times(self) -> np.ndarray:
        return np.array([self._file["frames"][k].attrs["time"] for k in self.frame_names])

    def __len__(self) -> int:
        return len(self.frame_names)

    def frame(self, index: int) -> Frame:
        group = self._file["frames"][self.frame_names[index]]
        data = {name: ds[()] for name, ds in group.items()}
        kinds = json.loads(group["kind"].attrs["kinds"])
        return Frame(float(group.attrs["time"]), int(group.attrs["step"]), data, kinds)

    def frame_at(self, time: float) -> Frame:
        """The stored frame nearest to ``time``."""
        return self.frame(int(np.argmin(np.abs(self.times - time))))

    def __iter__(self):
        for i in range(len(self)):
            yield self.frame(i)


def open_run(path: str | Path) -> Run:
    """Open a run file written by mpsframe."""
    return Run(path)
