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
#: cfl the classic kernel (re/r - 1) was measured stable at on the L/40 dam break to 1 s
CLASSIC_KERNEL_CFL = 0.2


def stability_warnings(config: Any) -> list[str]:
    """One line per setting outside the measured stable range (empty when all are inside)."""
    out: list[str] = []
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
            f"break diverged at cfl 0.5 (a particle at 51 m/s, t = 0.73 s; docs/validation.md); "
            f"measured limit {CLASSIC_KERNEL_CFL:g}"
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
