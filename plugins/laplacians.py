"""Laplacian models: Koshizuka's eq. 11."""

from __future__ import annotations

from mpsframe import hookimpl
from mpsframe.interfaces import LaplacianModel
from mpsframe.jit import pair_function, stable_jit_function


@pair_function
def kernel_volume_weight(r: float, w: float, vol: float) -> float:
    """Eq. 11 pair weight w_ij V_j."""
    return w * vol


class Koshizuka(LaplacianModel):
    """Eq. 11: 2d/(lambda_2 n0) sum (phi_j - phi_i) w_ij V_j."""

    name = "koshizuka"
    summary = "eq. 11, 2d/(lambda_2 n0) sum (phi_j - phi_i) w V"

    @property
    def pair_weight(self):
        return stable_jit_function(kernel_volume_weight)


@hookimpl
def mpsframe_register_components():
    return [Koshizuka]
