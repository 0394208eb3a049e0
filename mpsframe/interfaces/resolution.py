"""Interfaces of variable resolution: the entry criterion (and its split/coalesce engine), the
coalescing partner rule, the refinement regions (a shape, or the flow: :class:`FlowView`).
"""

from __future__ import annotations

from abc import abstractmethod
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from mpsframe.interfaces.base import Component

if TYPE_CHECKING:
    from mpsframe.neighbors import NeighbourList
    from mpsframe.refinement import SplitCoalesce
    from mpsframe.state import ParticleState


@dataclass(frozen=True)
class FlowView:
    """What a region may read of the flow when it claims particles (once per cycle, after the
    cycle's merges, before its splits; indices are the state's current ones).

    ``state``: positions, velocities, pressure, number density, sizes and kinds of every
    particle (solids too: wall and body particles carry their own velocity);
    ``neighbours``: the Verlet list of the current particle set (pairs within the kernel's
    support plus the skin); ``reference_density``: n0 of each particle's own size (a
    particle's number density below a fraction of it marks the free surface);
    ``time`` and ``bodies``: as :meth:`Region.update` gets them.
    """

    state: ParticleState
    neighbours: NeighbourList
    reference_density: Callable[[], Any]
    time: float
    bodies: Sequence[Any] = ()

class RefinementCriterion(Component):
    """Entry criterion: which refinement region each fluid particle belongs to.

    Called once per five-step split/coalesce cycle with the signed distance of every particle
    centre to every region (negative inside).  The split/coalesce engine belongs to the core
    (:mod:`mpsframe.refinement`) and is built by :meth:`build_engine`; it then splits or merges
    particles whose volume lies outside their region's interval.  The default ``none`` keeps a
    single resolution (``active`` is false and the cycle never runs).
    """

    slot = "refinement"

    @property
    def active(self) -> bool:
        """False when no particle can ever change size (the loop then skips the cycle)."""
        return True

    def build_engine(
        self,
        regions: list[Region],
        background: tuple[float, float],
        rng: np.random.Generator,
        *,
        coalescing: CoalescingRule,
        background_reference: float,
    ) -> SplitCoalesce | None:
        """The split/coalesce engine that runs this criterion's cycle, or None when inactive.

        Called once per run with the built regions, the background volume interval (m^2), the
        run's random generator (seeded with ``seed``), the coalescing partner rule and the
        volume the background is meant to hold (l0^2).  The default builds the core engine
        with its default cycle geometry; a criterion with its own cycle parameters (daughter
        radii, wall distance, coalescing reach) overrides this and passes them, so the core
        reads nothing of a criterion's params.
        """
        if not self.active:
            return None
        from mpsframe.refinement import SplitCoalesce

        return SplitCoalesce(
            self, regions, background, rng, coalescing=coalescing,
            background_reference=background_reference,
        )  # fmt: skip

    @abstractmethod
    def assign(
        self,
        signed_distance: np.ndarray,
        diameter: np.ndarray,
        current: np.ndarray,
        buffer: np.ndarray,
    ) -> np.ndarray:
        """New region index per particle (-1: background) from ``signed_distance`` (n, R),
        regions ordered by priority (the first region that claims a particle wins).  A member
        of region k leaves it only beyond ``buffer[k]`` outside (hysteresis against
        flickering between levels)."""


class CoalescingRule(Component):
    """Which particles look for a coalescing partner, how much a merge may hold, and which
    partner each one takes (paper §2.4: the nearest; other rules aim at a target size).

    The engine gives every candidate pair (i seeking, j an idle fluid neighbour within reach)
    a ``score``; pairs are accepted in increasing score, each particle in one pair at most.
    """

    slot = "coalescing"

    @abstractmethod
    def seeking(self, volume: np.ndarray, v_min: np.ndarray, v_ref: np.ndarray) -> np.ndarray:
        """Mask of the particles (of their level's interval ``v_min`` and reference volume
        ``v_ref``, m^2) that look for a partner."""

    @abstractmethod
    def merge_cap(self, v_ref: np.ndarray, v_max: np.ndarray) -> np.ndarray:
        """Largest merged volume (m^2) a particle of the level may form; at most ``v_max``
        (a merge must never make a particle its own level would split again)."""

    @property
    @abstractmethod
    def score(self) -> Any:
        """``@njit`` ``(distance, reach, v_i, v_j, v_ref) -> float``: lower is preferred;
        ``reach`` is the largest distance a partner may have."""


class Region(Component):
    """A refinement region: a shape (possibly moving) and the volume interval inside it.

    ``volume`` is [V_min, V_max] in m^2 (the config gives it in units of l0^2 or ``auto`` for
    the interval LP).  ``update`` is called before each split/coalesce check, so a region may
    follow a prescribed motion or a body.
    """

    slot = "region"

    @property
    def buffer(self) -> float:
        """Extra distance (m) outside the region a member must pass before it leaves."""
        return 0.0

    @property
    @abstractmethod
    def volume(self) -> tuple[float, float]:
        """[V_min, V_max] (m^2) of particles inside the region."""

    @property
    def reference_volume(self) -> float:
        """The size (m^2) the region is meant to hold: a coalescing rule may aim at it.
        By default the middle of the interval (1/7 l0^2 for the interval LP's)."""
        lo, hi = self.volume
        return 0.5 * (lo + hi)

    @abstractmethod
    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        """Signed distance (m) of each point to the region boundary, negative inside."""

    def update(self, time: float, bodies: Any) -> None:
        """Move the region to ``time`` (static regions do nothing)."""

    @property
    def flow_driven(self) -> bool:
        """True when membership follows the flow (:meth:`particle_distance`), not a shape:
        such a region has no boundary to draw or to count diameters near."""
        return False

    def particle_distance(self, flow: FlowView, particles: np.ndarray) -> np.ndarray:
        """Signed distance (m, negative: the region claims it) of the given particles, the
        entry criterion's input.  A shape's is its centre's :meth:`signed_distance`; a
        flow-driven region measures how far a particle is from needing the fine size (a
        distance to the free surface, a time to contact times the closing speed, an
        indicator's margin)."""
        return self.signed_distance(flow.state.position[particles])

    @property
    def hold(self) -> int:
        """Cycles a member stays after it last qualified (0: only the criterion's buffer).
        Daughters then never coalesce in the cycle after their split."""
        return 0

    @property
    def cap(self) -> int | None:
        """At most this many particles of the region's reference size (members count by
        volume); beyond it the least needed (largest distance) go back first."""
        return None

