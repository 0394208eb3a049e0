"""What every component shares: its params model, its constructor's build context, its state.

A component is a class with a ``name`` (its ``type:`` in YAML), a pydantic ``Params`` model and
a constructor taking those params and a :class:`BuildContext`; its slot comes from the
interface it subclasses (the other modules of this package).
"""

from __future__ import annotations

import math
from abc import ABC
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any, ClassVar

from pydantic import BaseModel, ConfigDict

if TYPE_CHECKING:
    from mpsframe.interfaces.pairs import Kernel

class Params(BaseModel):
    """Base of every component's parameter model: unknown keys are errors."""

    model_config = ConfigDict(extra="forbid")


def layers_covering(support: float, l0: float) -> int:
    """Solid layers of spacing ``l0`` a wall needs so that its particles fill the kernel's
    support behind its surface (5 for the cubic spline's 4.2 l0)."""
    return max(int(math.ceil(support / l0 - 1e-9)), 1)


@dataclass(frozen=True)
class BuildContext:
    """What a component may know when it is built: the scene's scales, the fluid, the kernel.

    The kernel is built first, from a context without ``h``, ``support`` and ``self_weight``;
    every other component gets them (:meth:`with_kernel`), so that no component hard-codes a
    number another one owns.
    """

    l0: float
    rho: float
    nu: float
    gravity: tuple[float, float]
    seed: int
    dim: int = 2
    #: volume intervals (units of l0^2) of the background and of ``volume: auto`` regions
    coarse_interval: tuple[float, float] = (0.25, 1.75)
    fine_interval: tuple[float, float] = (1 / 7 - 0.12, 1 / 7 + 0.12)
    #: the size (units of l0^2) a ``volume: auto`` region is meant to hold: one daughter
    fine_reference: float = 1 / 7
    #: the kernel's reference smoothing length h (m), the one it uses for particles of size l0
    h: float | None = None
    #: radius (m) beyond which the kernel vanishes
    support: float | None = None
    #: w(0, h) (1/m^2): the kernel's self weight, 0 for a kernel without a self term
    self_weight: float | None = None
    #: the kernel's ``@njit`` w(r, h), for components that integrate it (NSD's depth table)
    kernel_weight: Any = None
    #: the component registry, for components that are built from others (a ``combine``
    #: region builds its member regions through it)
    registry: Any = None

    def with_kernel(self, kernel: Kernel) -> BuildContext:
        """This context plus the kernel's h, support and self weight."""
        self_weight = float(kernel.weight(0.0, kernel.h)) if kernel.includes_self else 0.0
        return replace(
            self,
            h=kernel.h,
            support=kernel.support,
            self_weight=self_weight,
            kernel_weight=kernel.weight,
        )

    @property
    def solid_layers(self) -> int:
        """Layers of l0 a solid needs to cover the kernel's support (as the tank walls have)."""
        if self.support is None:
            raise ValueError("the build context has no kernel yet (only the kernel is built so)")
        return layers_covering(self.support, self.l0)


class Component(ABC):
    """Base of all components; subclasses of an interface below fill ``name`` and ``Params``."""

    slot: ClassVar[str] = ""
    name: ClassVar[str] = ""
    Params: ClassVar[type[Params]] = Params
    summary: ClassVar[str] = ""

    def __init__(self, params: Params, context: BuildContext) -> None:
        self.params = params
        self.context = context

    def state_dict(self) -> dict[str, Any]:
        """State that must survive a checkpoint (none by default)."""
        return {}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Restore what :meth:`state_dict` returned."""

