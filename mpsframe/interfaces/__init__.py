"""The interfaces every replaceable numerical piece implements.

A component is a class with a ``name`` (its ``type:`` in YAML), a pydantic ``Params`` model and a
constructor taking those params and a :class:`BuildContext`.  Its slot (``kernel``,
``gradient``, ...) comes from the interface it subclasses.  Pieces that run per particle pair
expose small ``@njit`` scalar functions which the core's jitted loops receive as arguments; pieces
that run once per step expose ordinary methods that work on whole arrays.
"""


from __future__ import annotations

from mpsframe.interfaces.base import BuildContext, Component, Params, layers_covering
from mpsframe.interfaces.pairs import (
    AntiClustering,
    GradientModel,
    Kernel,
    LaplacianModel,
    SmoothingLength,
)
from mpsframe.interfaces.resolution import (
    CoalescingRule,
    FlowView,
    RefinementCriterion,
    Region,
)
from mpsframe.interfaces.scene import Metric, MovingBody
from mpsframe.interfaces.steps import (
    Collision,
    CollisionStats,
    ParticleShifting,
    PressureSolver,
    SolveResult,
    SurfaceFlags,
    SurfaceInputs,
    SurfaceTreatment,
)

#: Every slot the core knows, in the order ``mpsframe plugins`` lists them.
INTERFACES: dict[str, type[Component]] = {
    cls.slot: cls
    for cls in (
        Kernel,
        SmoothingLength,
        GradientModel,
        LaplacianModel,
        PressureSolver,
        SurfaceTreatment,
        Collision,
        ParticleShifting,
        RefinementCriterion,
        CoalescingRule,
        Region,
        AntiClustering,
        MovingBody,
        Metric,
    )
}


__all__ = [
    "AntiClustering",
    "BuildContext",
    "CoalescingRule",
    "Collision",
    "CollisionStats",
    "Component",
    "FlowView",
    "GradientModel",
    "INTERFACES",
    "Kernel",
    "LaplacianModel",
    "Metric",
    "MovingBody",
    "Params",
    "ParticleShifting",
    "PressureSolver",
    "RefinementCriterion",
    "Region",
    "SmoothingLength",
    "SolveResult",
    "SurfaceFlags",
    "SurfaceInputs",
    "SurfaceTreatment",
    "layers_covering",
]
