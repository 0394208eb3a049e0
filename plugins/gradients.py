"""Gradient models: the momentum-conserving form of eq. 9 and the classic MPS gradient."""

from __future__ import annotations

from mpsframe import hookimpl
from mpsframe.interfaces import GradientModel
from mpsframe.jit import pair_function, stable_jit_function


@pair_function
def symmetric_value(phi_i: float, phi_j: float, ref: float) -> float:
    """Eq. 9: phi_i + phi_j (antisymmetric pair force, exact momentum conservation)."""
    return phi_i + phi_j


@pair_function
def unit_geometry(r: float, w: float, vol: float) -> float:
    """Eq. 9: r_ij / |r_ij| w_ij V_j, i.e. w V / r times the vector r_ij."""
    return w * vol / r


@pair_function
def minimum_value(phi_i: float, phi_j: float, ref: float) -> float:
    """Classic MPS: phi_j - min_j phi (repulsive for any pressure field)."""
    return phi_j - ref


@pair_function
def inverse_square_geometry(r: float, w: float, vol: float) -> float:
    """Classic MPS: r_ij / |r_ij|^2 w_ij V_j."""
    return w * vol / (r * r)


class MomentumConserving(GradientModel):
    """Eq. 9 (Tanaka & Masunaga): sum (phi_i + phi_j) r_ij/|r_ij| w_ij V_j."""

    name = "momentum_conserving"
    summary = "eq. 9, (P_i + P_j) pair form, conserves momentum exactly"

    @property
    def value(self):
        return stable_jit_function(symmetric_value)

    @property
    def geometry(self):
        return stable_jit_function(unit_geometry)


class ClassicGradient(GradientModel):
    """Koshizuka's gradient with P_min: sum (phi_j - phi_min) r_ij/|r_ij|^2 w_ij V_j."""

    name = "classic"
    summary = "classic MPS gradient, (P_j - P_min) r_ij / r^2"
    needs_minimum = True

    @property
    def value(self):
        return stable_jit_function(minimum_value)

    @property
    def geometry(self):
        return stable_jit_function(inverse_square_geometry)


@hookimpl
def mpsframe_register_components():
    return [MomentumConserving, ClassicGradient]
