"""Settings that validate but were measured to fail: one-line warnings naming the YAML path.

The schema's ranges say what a value may be; these rules say where the measurements of
docs/benchmarks.md (the collision and Courant-number sweep, L/40 dam break) and docs/ablation.md
(the stability atlas, L/20 dam break to 3 s) found a run to cluster, penetrate or diverge.  A
run with such settings is still accepted (exploring them is what sweeps are for); ``mpsframe
run`` and ``mpsframe validate`` print the warnings before they start.
"""

from __future__ import annotations

from typing import Any

#: cfl above which the nearest fluid pair fell below issue 2's 0.4 l0 with a collision that
#: tests only the end of the step, or one pass (docs/benchmarks.md: 0.054 and 0.26 l0 at 0.5)
WEAK_COLLISION_CFL = 0.3
#: cfl the classic kernel (re/r - 1) was measured stable at on the L/40 dam break to 1 s (at
#: 0.5 it diverged once and completed once: docs/validation.md section 5)
CLASSIC_KERNEL_CFL = 0.2
#: artificial sound speed, in sqrt(g H) of the deepest fluid block, below which the still tank
#: did not stay still (docs/validation.md: 5.6 sqrt(gH) reached 0.34 m/s, 11 sqrt(gH) 0.049)
SOUND_SPEED_FROUDE = 10.0


def stability_warnings(config: Any) -> list[str]:
    """One line per setting outside the measured stable range (empty when all are inside)."""
    out = _sound_speed_warnings(config)
    collision = config.method.collision
    cfl = config.time.cfl
    if collision.type == "none":
        out.append(
            "method.collision.type = none: without a collision step 34 of 35 dam breaks of the "
            "stability atlas diverged (docs/ablation.md); measured stable: pairwise"
        )
        return out
    if config.method.kernel.type == "classic" and cfl > CLASSIC_KERNEL_CFL:
        out.append(
            f"time.cfl = {cfl:g} with method.kernel.type = classic: the classic-kernel dam "
            f"break diverged at cfl 0.5 at commit 0a7b82c (a particle at 51 m/s, t = 0.73 s) "
            f"and completed at 0ae5e1d (docs/validation.md); measured stable: "
            f"{CLASSIC_KERNEL_CFL:g}"
        )
    swept = getattr(collision, "swept", None)
    passes = getattr(collision, "passes", None)
    if swept is False and cfl > WEAK_COLLISION_CFL:
        out.append(
            f"time.cfl = {cfl:g} with method.collision.swept = false: the end-of-step "
            f"collision lets pairs close to 0.05 l0 and cross walls above cfl "
            f"{WEAK_COLLISION_CFL:g} (docs/benchmarks.md); measured limit {WEAK_COLLISION_CFL:g}, "
            "or swept: true with 3 passes"
        )
    elif swept is True and passes is not None and passes < 3 and cfl > WEAK_COLLISION_CFL:
        out.append(
            f"time.cfl = {cfl:g} with method.collision.passes = {passes}: one Jacobi pass lets "
            f"pairs close to 0.26 l0 at cfl 0.5 (docs/benchmarks.md); measured limit "
            f"{WEAK_COLLISION_CFL:g} below 3 passes"
        )
    return out


def _sound_speed_warnings(config: Any) -> list[str]:
    c = config.method.ppe.sound_speed
    if c is None:
        return []
    depth = max(block.y[1] - block.y[0] for block in config.scene.fluid)
    limit = SOUND_SPEED_FROUDE * (config.fluid.g * depth) ** 0.5
    if c >= limit:
        return []
    return [
        f"method.ppe.sound_speed = {c:g} is below {SOUND_SPEED_FROUDE:g} sqrt(g H) = "
        f"{limit:.3g} m/s (H = {depth:g} m, the deepest fluid block): a still tank at 5.6 "
        f"sqrt(g H) did not stay still (docs/validation.md); measured stable: >= {limit:.3g}"
    ]
