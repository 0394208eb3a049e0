"""Shapes with signed distance functions (negative inside), shared by regions and bodies.

Each shape has a pydantic config (a ``shape:`` mapping discriminated by ``type``) and vectorised
numpy methods: ``signed_distance(points)``, ``translated(offset)``.
"""

from __future__ import annotations

from typing import Annotated, Literal, Union

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator


class _ShapeBase(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    def signed_distance(self, points: np.ndarray, offset=(0.0, 0.0)) -> np.ndarray:
        raise NotImplementedError  # abstract

    def bounds(self) -> tuple[float, float, float, float]:
        raise NotImplementedError  # abstract


class Rectangle(_ShapeBase):
    """Axis-aligned rectangle [x0, x1] x [y0, y1]."""

    type: Literal["rectangle"] = "rectangle"
    x: tuple[float, float]
    y: tuple[float, float]

    @field_validator("x", "y")
    @classmethod
    def _ordered(cls, v):
        if not v[0] < v[1]:
            raise ValueError(f"needs lower < upper, got [{v[0]}, {v[1]}]")
        return v

    def signed_distance(self, points, offset=(0.0, 0.0)):
        p = np.atleast_2d(points)
        cx = 0.5 * (self.x[0] + self.x[1]) + offset[0]
        cy = 0.5 * (self.y[0] + self.y[1]) + offset[1]
        hx = 0.5 * (self.x[1] - self.x[0])
        hy = 0.5 * (self.y[1] - self.y[0])
        qx = np.abs(p[:, 0] - cx) - hx
        qy = np.abs(p[:, 1] - cy) - hy
        outside = np.hypot(np.maximum(qx, 0.0), np.maximum(qy, 0.0))
        inside = np.minimum(np.maximum(qx, qy), 0.0)
        return outside + inside

    def bounds(self):
        return (self.x[0], self.x[1], self.y[0], self.y[1])


class Circle(_ShapeBase):
    """Disc of ``radius`` around ``center``."""

    type: Literal["circle"] = "circle"
    center: tuple[float, float]
    radius: float = Field(gt=0)

    def signed_distance(self, points, offset=(0.0, 0.0)):
        p = np.atleast_2d(points)
        return (
            np.hypot(p[:, 0] - self.center[0] - offset[0], p[:, 1] - self.center[1] - offset[1])
            - self.radius
        )

    def bounds(self):
        (cx, cy), r = self.center, self.radius
        return (cx - r, cx + r, cy - r, cy + r)


class Polygon(_ShapeBase):
    """Simple polygon given by its vertices (either orientation)."""

    type: Literal["polygon"] = "polygon"
    vertices: list[tuple[float, float]] = Field(min_length=3)

    def signed_distance(self, points, offset=(0.0, 0.0)):
        p = np.atleast_2d(points) - np.asarray(offset)
        v = np.asarray(self.vertices, float)
        w = np.roll(v, -1, axis=0)
        d2 = np.full(p.shape[0], np.inf)
        inside = np.zeros(p.shape[0], bool)
        for a, b in zip(v, w):
            e = b - a
            t = np.clip(((p - a) @ e) / (e @ e), 0.0, 1.0)
            closest = a + t[:, None] * e
            d2 = np.minimum(d2, ((p - closest) ** 2).sum(axis=1))
            crosses = (a[1] > p[:, 1]) != (b[1] > p[:, 1])
            x_at = a[0] + (p[:, 1] - a[1]) * e[0] / np.where(e[1] == 0, 1.0, e[1])
            inside ^= crosses & (p[:, 0] < x_at)
        d = np.sqrt(d2)
        return np.where(inside, -d, d)

    def bounds(self):
        v = np.asarray(self.vertices, float)
        return (v[:, 0].min(), v[:, 0].max(), v[:, 1].min(), v[:, 1].max())


def outward_normal(signed_distance, points: np.ndarray, eps: float = 1e-7) -> np.ndarray:
    """Unit gradient of a signed distance function at ``points`` (central differences)."""
    ex, ey = np.array([eps, 0.0]), np.array([0.0, eps])
    grad = np.column_stack(
        [
            signed_distance(points + ex) - signed_distance(points - ex),
            signed_distance(points + ey) - signed_distance(points - ey),
        ]
    )
    return grad / np.maximum(np.linalg.norm(grad, axis=1), 1e-30)[:, None]


Shape = Annotated[Union[Rectangle, Circle, Polygon], Field(discriminator="type")]  # noqa: UP007
