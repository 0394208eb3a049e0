"""Particle state: a structure of float64 arrays with spare capacity.

Particles ``[0, n)`` are active.  Ids are never reused (``next_id`` only grows), so particles can
be added and removed (split, coalesce) while outputs still follow each one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import IntEnum

import numpy as np


class Kind(IntEnum):
    """Particle kinds, stored as int8."""

    FLUID = 0
    WALL = 1  #: solid particle whose pressure is solved with the fluid
    DUMMY = 2  #: solid particle that only completes the number density

    @classmethod
    def mapping(cls) -> dict[str, int]:
        return {k.name.lower(): int(k.value) for k in cls}


_FLOAT_FIELDS_2D = ("position", "velocity")
_FLOAT_FIELDS_1D = ("pressure", "number_density", "volume", "diameter")


@dataclass
class ParticleState:
    """Structure-of-arrays particle state.

    ``body`` is the index of the moving body a solid particle belongs to (-1: the tank, or a
    fluid particle).  ``wall_anchor`` is, for a dummy particle, the index of the solved wall
    particle its pressure is extrapolated from (-1 otherwise); it is rebuilt when particles
    are reordered.
    """

    position: np.ndarray
    velocity: np.ndarray
    pressure: np.ndarray
    number_density: np.ndarray
    volume: np.ndarray
    diameter: np.ndarray
    kind: np.ndarray
    id: np.ndarray
    body: np.ndarray
    wall_anchor: np.ndarray
    n: int = 0
    next_id: int = 0
    extra: dict[str, np.ndarray] = field(default_factory=dict)

    @classmethod
    def allocate(cls, capacity: int) -> ParticleState:
        capacity = max(int(capacity), 1)
        return cls(
            position=np.zeros((capacity, 2)),
            velocity=np.zeros((capacity, 2)),
            pressure=np.zeros(capacity),
            number_density=np.zeros(capacity),
            volume=np.zeros(capacity),
            diameter=np.zeros(capacity),
            kind=np.zeros(capacity, np.int8),
            id=np.full(capacity, -1, np.int64),
            body=np.full(capacity, -1, np.int32),
            wall_anchor=np.full(capacity, -1, np.int64),
        )

    @property
    def capacity(self) -> int:
        return self.position.shape[0]

    def _arrays(self) -> dict[str, np.ndarray]:
        names = (*_FLOAT_FIELDS_2D, *_FLOAT_FIELDS_1D, "kind", "id", "body", "wall_anchor")
        arrays = {name: getattr(self, name) for name in names}
        arrays.update(self.extra)
        return arrays

    def reserve(self, capacity: int) -> None:
        """Grow every array to at least ``capacity`` rows, keeping the active particles."""
        if capacity <= self.capacity:
            return
        new_cap = max(capacity, int(self.capacity * 1.5) + 16)
        for name, arr in self._arrays().items():
            grown = np.zeros((new_cap, *arr.shape[1:]), arr.dtype)
            if name in ("id", "body", "wall_anchor"):
                grown[:] = -1
            grown[: self.n] = arr[: self.n]
            if name in self.extra:
                self.extra[name] = grown
            else:
                setattr(self, name, grown)

    def add(
        self,
        position: np.ndarray,
        kind: int,
        diameter: float | np.ndarray,
        velocity: np.ndarray | None = None,
        body: int = -1,
    ) -> slice:
        """Append particles; returns the slice they occupy.  Volume is diameter^2 (2-D)."""
        position = np.atleast_2d(np.asarray(position, float))
        m = position.shape[0]
        self.reserve(self.n + m)
        s = slice(self.n, self.n + m)
        self.position[s] = position
        self.velocity[s] = 0.0 if velocity is None else velocity
        self.pressure[s] = 0.0
        self.number_density[s] = 0.0
        self.diameter[s] = diameter
        self.volume[s] = self.diameter[s] ** 2
        self.kind[s] = kind
        self.id[s] = np.arange(self.next_id, self.next_id + m)
        self.body[s] = body
        self.wall_anchor[s] = -1
        self.n += m
        self.next_id += m
        return s

    def view(self, name: str) -> np.ndarray:
        """The active part of one array."""
        return self._arrays()[name][: self.n]

    @property
    def fluid(self) -> np.ndarray:
        """Boolean mask of active fluid particles."""
        return self.kind[: self.n] == Kind.FLUID

    def fluid_volume(self) -> float:
        return float(self.volume[: self.n][self.fluid].sum())

    def copy(self) -> ParticleState:
        """A deep copy trimmed to the active particles (plus a little room)."""
        other = ParticleState.allocate(self.n)
        for name, arr in self._arrays().items():
            target = np.array(arr[: self.n], copy=True)
            if name in self.extra:
                other.extra[name] = target
            else:
                setattr(other, name, target)
        other.n = self.n
        other.next_id = self.next_id
        return other
