"""Prescribed rigid motions of bodies and regions (translations).

Each motion gives displacement d(t) (from t = 0), velocity v(t) and acceleration a(t), all (2,)
arrays:

- ``fixed``: d = 0.
- ``constant_velocity``: v = velocity.
- ``sinusoidal``: v_k = A_k sin(2 pi f t + phi_k) per axis (the paper's obstacle:
  A = (-0.5, 0) m/s, f = 1 Hz).
- ``table``: a CSV of ``t, vx, vy`` (``quantity: velocity``) or ``t, x, y`` (``position``,
  displacements from the first row), linearly interpolated; a path is relative to the config
  file.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal, Union

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, ValidationInfo, field_validator


class _Motion(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    def displacement(self, t: float) -> np.ndarray:
        raise NotImplementedError  # abstract

    def velocity(self, t: float) -> np.ndarray:
        raise NotImplementedError  # abstract

    def acceleration(self, t: float) -> np.ndarray:
        raise NotImplementedError  # abstract

    def max_speed(self, t0: float, t1: float) -> float:
        """Largest speed over [t0, t1] (sampled): enters the Courant limit."""
        ts = np.linspace(t0, t1, 5)
        return float(max(np.hypot(*self.velocity(t)) for t in ts))


class Fixed(_Motion):
    type: Literal["fixed"] = "fixed"

    def displacement(self, t):
        return np.zeros(2)

    def velocity(self, t):
        return np.zeros(2)

    def acceleration(self, t):
        return np.zeros(2)


class ConstantVelocity(_Motion):
    type: Literal["constant_velocity"] = "constant_velocity"
    velocity_: tuple[float, float] = Field(alias="velocity")

    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)

    def displacement(self, t):
        return np.asarray(self.velocity_) * t

    def velocity(self, t):
        return np.asarray(self.velocity_, float)

    def acceleration(self, t):
        return np.zeros(2)


class Sinusoidal(_Motion):
    """v_k(t) = amplitude_k sin(2 pi frequency t + phase_k)."""

    type: Literal["sinusoidal"] = "sinusoidal"
    amplitude: tuple[float, float] = Field(description="velocity amplitude per axis (m/s)")
    frequency: float = Field(gt=0, description="Hz")
    phase: tuple[float, float] = (0.0, 0.0)

    def _w(self):
        return 2 * np.pi * self.frequency

    def displacement(self, t):
        a, p, w = np.asarray(self.amplitude), np.asarray(self.phase), self._w()
        return a / w * (np.cos(p) - np.cos(w * t + p))

    def velocity(self, t):
        a, p, w = np.asarray(self.amplitude), np.asarray(self.phase), self._w()
        return a * np.sin(w * t + p)

    def acceleration(self, t):
        a, p, w = np.asarray(self.amplitude), np.asarray(self.phase), self._w()
        return a * w * np.cos(w * t + p)


class Table(_Motion):
    """Interpolated from a CSV file (header line allowed, ``#`` comments)."""

    type: Literal["table"] = "table"
    file: str
    quantity: Literal["velocity", "position"] = "velocity"
    _t: np.ndarray = PrivateAttr()
    _v: np.ndarray = PrivateAttr()
    _d: np.ndarray = PrivateAttr()

    @field_validator("file")
    @classmethod
    def _exists(cls, v: str, info: ValidationInfo) -> str:
        base = (info.context or {}).get("base_dir", ".")
        path = Path(v) if Path(v).is_absolute() else Path(base) / v
        if not path.is_file():
            raise ValueError(f"motion table not found: {path}")
        return str(path)

    def model_post_init(self, _ctx) -> None:
        rows = [
            line for line in Path(self.file).read_text().splitlines()
            if line.strip() and not line.lstrip().startswith("#")
        ]
        try:
            data = np.array([[float(x) for x in r.split(",")] for r in rows])
        except ValueError:
            data = np.array([[float(x) for x in r.split(",")] for r in rows[1:]])
        if data.ndim != 2 or data.shape[1] != 3 or data.shape[0] < 2:
            raise ValueError(f"{self.file}: needs rows of t, x, y (or t, vx, vy)")
        t = data[:, 0]
        if not np.all(np.diff(t) > 0):
            raise ValueError(f"{self.file}: times must increase")
        if self.quantity == "velocity":
            v = data[:, 1:]
            d = np.vstack([np.zeros(2), np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t)[:, None], 0)])
        else:
            d = data[:, 1:] - data[0, 1:]
            v = np.gradient(d, t, axis=0)
        self._t, self._v, self._d = t, v, d

    def _interp(self, arr, t):
        return np.array([np.interp(t, self._t, arr[:, k]) for k in range(2)])

    def displacement(self, t):
        return self._interp(self._d, t)

    def velocity(self, t):
        return self._interp(self._v, t)

    def acceleration(self, t):
        dt = 1e-6
        return (self.velocity(t + dt) - self.velocity(t - dt)) / (2 * dt)


Motion = Annotated[Union[Fixed, ConstantVelocity, Sinusoidal, Table], Field(discriminator="type")]  # noqa: UP007
