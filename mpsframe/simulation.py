"""The time loop: one MPS fractional step per iteration (paper Fig. 4a), and its phases.

dt from the Courant and viscous limits
bodies moved to t + dt
split/coalesce cycle (refinement; none by default)
neighbour list (reused while its skin covers the motion)
explicit step: viscosity + gravity -> u*, r*
collision (non-penetration) on u*, r*
number density n* at r*; free-surface treatment
PPE (eq. 13) at r*, solve, clamp negative pressure, dummy pressure
pressure gradient (eq. 9) -> u^{n+1}, r^{n+1}
fluid kept out of the bodies; diagnostics row; stability guard

Everything else sits beside the loop: schedules (:mod:`mpsframe.schedules`), diagnostics rows
(:mod:`mpsframe.diagnostics`), bodies and fluid (:mod:`mpsframe.coupling`), the stability guard
(:mod:`mpsframe.guard`), the observer seam (:mod:`mpsframe.phases`) and the writers that put a
run on disk (:mod:`mpsframe.output.writers`).  The loop reads the built method and plain
numbers, never a config section.
"""

from __future__ import annotations

import time as _time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from threadpoolctl import threadpool_limits

from mpsframe.coupling import BodyCoupling
from mpsframe.diagnostics import DiagnosticsLog, StepDiagnostics, refinement_row
from mpsframe.fitted_operators import fitted_gradient, walls_from_fluid
from mpsframe.guard import Diverged, StabilityGuard
from mpsframe.interfaces import SurfaceInputs
from mpsframe.method import Method, build_method
from mpsframe.neighbors import NeighbourList, spatial_order
from mpsframe.operators import (
    add_anti_clustering,
    explicit_update,
    extrapolate_dummy_pressure,
    number_density,
    pressure_gradient,
    pressure_update,
    viscous_acceleration,
)
from mpsframe.phases import Observers, PressureSolve, StepReport
from mpsframe.ppe import assemble_ppe
from mpsframe.probes import ProbeSampler, probes_of
from mpsframe.reconstruction import LeastSquaresFits
from mpsframe.refinement import RefinementStats
from mpsframe.resumable import Resumable
from mpsframe.run_info import LoopSettings, RunResult
from mpsframe.scene import build_scene
from mpsframe.schedules import IterationInterval, Schedule
from mpsframe.state import Kind
from mpsframe.threads import apply_threads
from mpsframe.timestep import clamp_to_end, stable_dt
from mpsframe.workspace import PhaseClock, Workspace

__all__ = ["Simulation", "RunResult", "LoopSettings", "Diverged"]

class Simulation(Resumable):
    """Runs one configured scene; the Python API behind ``mpsframe run``.

    ``Simulation(config, output=...)`` builds the method and the scene and attaches the
    writers of ``config.output`` (:func:`~mpsframe.output.writers.default_writers`); callbacks
    (:meth:`add_callback`), further writers (:meth:`add_writer`) and observers of the step's
    phases (:meth:`add_observer`) can be attached before :meth:`run`.
    """

    def __init__(
        self,
        config,
        output: str | Path | None = None,
        overwrite: bool = False,
        progress: bool = False,
        registry=None,
        threads: str | int | None = None,
    ) -> None:
        """``threads``: None leaves numba's thread count alone, an int sets it, ``"auto"``
        follows the cores other processes leave free while the run goes
        (:class:`~mpsframe.threads.ThreadGovernor`; ``mpsframe run``'s default)."""
        from mpsframe.output.writers import default_writers

        self.config = config
        # numba's threads do the work; a multithreaded BLAS (the deflation's small Cholesky,
        # AMG) would spin on the same cores and slow every parallel loop down 2-3x.
        threadpool_limits(1, user_api="blas")
        m = build_method(config, registry)
        self.method: Method = m
        self.scene = build_scene(config, m.largest_support, m.bodies)
        self.settings = LoopSettings.from_config(config)
        self.state = self.scene.state
        l0 = config.scene.l0
        self.neighbours = NeighbourList(
            m.kernel.support_ratio,
            m.skin / m.kernel.h,
            m.smoothing.pair_h,
            lambda d: m.smoothing.particle_h(d, m.kernel.h, l0),
            slope=m.smoothing.slope,
            own_density=m.smoothing.own_density,
        )
        self.refiner = self.method.refiner
        #: the least-squares fits of a fitted gradient or Laplacian (None: pair forms only)
        self.fits = LeastSquaresFits.of_method(m, self.state.position.shape[1])
        self.coupling = BodyCoupling(
            self.method.bodies, config.fluid.rho, config.fluid.nu, config.scene.l0
        )
        st = config.stability
        self.guard = StabilityGuard(config.time.dt_min, st.max_velocity, self.scene.domain,
                                    st.unconverged_solve == "stop")  # fmt: skip
        d = config.diagnostics
        self.diagnostics = StepDiagnostics(
            rho=config.fluid.rho,
            l0=config.scene.l0,
            front_radius=d.front_radius,
            front_neighbours=d.front_neighbours,
            dam_break=d.dam_break,
            penetration_box=self._penetration_box(),
            probes=ProbeSampler(probes_of(config), self.scene.tank, m.kernel, m.constants.n0)
            if d.probes
            else None,
        )
        self.time = 0.0
        self.step_index = 0
        self.dt = 0.0
        #: the stable step of the step before, which the next may exceed by ``time.dt_growth``
        self.last_stable_dt = 0.0
        self.work = Workspace()
        self.log = DiagnosticsLog()
        self.last_row: dict[str, Any] | None = None
        self.last_solve = None
        self.refinement_stats = RefinementStats()
        self.clock = PhaseClock()
        self.first_step_time: float | None = None
        self._observers = Observers()
        self._callbacks: list[tuple[Callable[[Simulation], None], Schedule]] = []
        self._structure_changed = True
        self._start: float | None = None
        self._wall_offset = 0.0
        self.output_path = self._resolve_output(output)
        self.writers = default_writers(config, self.output_path, overwrite, progress)
        self.threads = self._set_threads(threads)

    # --- public API ---------------------------------------------------------------------

    def add_callback(self, fn: Callable[[Simulation], None], schedule=None) -> None:
        """Call ``fn(sim)`` after every step on which ``schedule`` is due (default: every step)."""
        self._callbacks.append((fn, schedule or IterationInterval(1)))

    def add_writer(self, writer) -> None:
        """Run ``writer`` (an :class:`~mpsframe.output.writers.Writer`) on its schedule, after
        the callbacks and the writers attached before it."""
        self.writers.append(writer)

    def add_observer(self, phase: str, fn: Callable[[Simulation, Any], None]) -> None:
        """Call ``fn(sim, payload)`` each time ``phase`` of the step ends; the phases and their
        payloads are listed in :data:`mpsframe.phases.PHASES` (``ppe_solve`` gets the system,
        the warm start and the solver's result).  Observers must not modify what they see."""
        self._observers.add(phase, fn)

    def run(self, resume: str | Path | None = None) -> RunResult:
        """Advance to ``time.end``, running callbacks and writers; never raises on divergence.

        ``resume``: a run file with a checkpoint next to it; the run continues from the
        checkpoint, keeps the frames up to it and appends after it.
        """
        resume = Path(resume) if resume is not None else None
        for writer in self.writers:
            writer.start(self, resume)
        self._start = _time.perf_counter() - self._wall_offset
        status, message = "completed", ""
        try:
            if resume is None:
                self.prepare()  # the first frame shows the initial n
                self._run_writers()
            while self.time < self.settings.end - 1e-12:
                t0 = _time.perf_counter()
                self.step()
                if self.step_index == 1:
                    self.first_step_time = _time.perf_counter() - t0
                for fn, schedule in self._callbacks:
                    if schedule.due(self):
                        fn(self)
                self._run_writers()
        except Diverged as exc:
            status, message = "diverged", str(exc)
        except KeyboardInterrupt:
            status, message = "interrupted", f"interrupted at step {self.step_index}"
            raise
        except Exception as exc:  # a bug or a broken component: the file must not say done
            status = "failed"
            message = f"failed at step {self.step_index}: {type(exc).__name__}: {exc}"
            raise
        finally:
            path = resume if resume is not None else self.output_path
            result = RunResult(status, message, self.step_index, self.time, self.wall_time, path)
            for writer in self.writers:
                writer.finish(self, result)
        return result

    def prepare(self) -> None:
        """Neighbour list and number density of the current positions (what frame 0 shows),
        and the diagnostics row of the initial state (t = 0: no step taken, so dt, the
        impulses, collisions and PPE iterations are 0)."""
        self.neighbours.update(self.state)
        self._number_density(self.state.number_density)
        self.work.ensure(self.state.capacity)
        if self.refiner is not None:
            self.refiner.update_regions(self.time, self.method.bodies)
        self._record(StepReport.initial(len(self.method.bodies)))

    def step(self) -> None:
        """One fractional step, as in the paper's flowchart."""
        s, m, clock = self.state, self.method, self.clock
        dt = self._time_step()
        with clock("bodies"):
            self.coupling.move(s, self.time + dt)
        with clock("refinement"):
            self._refine()
        self._observers.notify("refinement", self, self.refinement_stats if self.refiner else None)
        self.work.ensure(s.capacity)
        with clock("neighbours"):
            self._reorder()
            self.neighbours.update(s)
        with clock("explicit"):
            if m.source_density == "previous":
                self._number_density(self.work.n_previous)
            self._predict(dt)
        with clock("collision"):
            collision = m.collision.apply(s, self.neighbours, dt, self.settings.rho)
        self._observers.notify("collision", self, collision)
        with clock("neighbours"):
            self.neighbours.update(s)
        with clock("number_density"):
            self._number_density(s.number_density)
            self._classify_surface()
        self._observers.notify("surface", self, self.work.flags)
        if self.fits is not None:
            with clock("reconstruction"):
                self.fits.build(s, self.neighbours, self.work.flags)
        with clock("ppe_assembly"):
            system = self._assemble_pressure(dt)
        self._observers.notify("ppe_assembly", self, system)
        with clock("ppe_solve"):
            solve = self._solve_pressure(system)
        self._observers.notify("ppe_solve", self, solve)
        with clock("correction"):
            self._correct(dt)
        if m.shifting.active:
            with clock("shifting"):
                m.shifting.shift(s, self.neighbours, self.work.flags, dt)
        with clock("bodies"):
            self.coupling.keep_out(s, self.time + dt)
        self.time += dt
        self.step_index += 1
        self.dt = dt
        report = StepReport(dt, collision, solve)
        with clock("diagnostics"):
            self._record(report)
            self.guard.check_state(s, self.step_index, self.time)
        self._observers.notify("step", self, report)

    # --- the steps of Fig. 4a -----------------------------------------------------------

    def _time_step(self) -> float:
        t0, t1 = self.time, self.time + self.settings.limits.dt_max
        body_speed = self.coupling.max_speed(t0, t1)
        dt = stable_dt(self.state, self.settings.limits, self.settings.nu, body_speed,
                       self.last_stable_dt)  # fmt: skip
        self.guard.check_time_step(dt, self.state, self.step_index, self.time)
        self.last_stable_dt = dt  # the next step grows from it (not from a shortened last one)
        return clamp_to_end(dt, self.time, self.settings.end)

    def _refine(self) -> None:
        """Split/coalesce cycle (every five steps); the single-resolution default skips it."""
        if self.refiner is None:
            return
        stats = self.refiner.advance(
            self.state, self.step_index, self.time, self.neighbours, self.method.bodies,
            reference_density=self._reference_density,
        )  # fmt: skip
        if stats.changed:
            self._structure_changed = True
        self.refinement_stats = stats

    def _reorder(self) -> None:
        """Every ``method.neighbours.reorder`` steps, sort the particles along a Z-order curve
        (neighbours close in memory for the pair loops and the PPE) and rebuild the list; on
        step numbers only, so a resumed run reorders where the uninterrupted one did."""
        every = self.method.reorder_every
        if every == 0 or self.step_index % every != 0:
            return
        s = self.state
        s.reorder(spatial_order(s.position, s.n, self.neighbours.cell_size(s)))
        self.neighbours.invalidate()
        self._structure_changed = True

    def _reference_density(self) -> np.ndarray:
        """n0 of every particle's own size, refreshed when the particle set changed."""
        w, nb, s = self.work, self.neighbours, self.state
        w.ensure(s.capacity)
        if w.n0_for != nb.set_changes:
            self.method.constants.reference_density(s.diameter[: s.n], self.scene.l0, w.n0)
            w.n0_for = nb.set_changes
        return w.n0

    def _number_density(self, out: np.ndarray) -> None:
        """n = sum w V at the current positions (+ the anti-clustering weight if enabled)."""
        s, k, ac = self.state, self.method.kernel, self.method.anti_clustering
        nb = self.neighbours
        pv = nb.values
        number_density(
            s.position, s.volume, s.kind, nb.rows, nb.indptr, nb.indices, k.weight, nb.h,
            nb.pair_h, nb.support_ratio, k.includes_self, nb.own_density, out, pv.r, pv.w, pv.h,
        )  # fmt: skip
        if ac.active:
            partner = s.index_of(s.partner[: s.n])
            add_anti_clustering(
                s.position, s.volume, s.diameter, s.kind, partner, nb.fluid_rows, nb.indptr,
                nb.indices,
                ac.pair_weight, ac.factor, out,
            )  # fmt: skip

    def _predict(self, dt: float) -> None:
        """u* = u + dt (nu lap u + g), r* = r + dt u* for fluid particles."""
        s, m, w = self.state, self.method, self.work
        k, nb, c = m.kernel, self.neighbours, m.constants
        viscous_acceleration(
            s.position, s.velocity, s.volume, s.kind, nb.fluid_rows, nb.indptr, nb.indices,
            k.weight, nb.h, nb.pair_h, nb.support_ratio, m.laplacian.pair_weight, c.c_lap,
            c.h_ref, c.p_lap, self.settings.nu, w.viscous, w.viscous_solid,
        )  # fmt: skip
        explicit_update(s.position, s.velocity, w.viscous, s.kind, s.n, 0.0, -self.settings.g, dt)

    def _classify_surface(self) -> None:
        """Surface flags from n*; with ``source_density: previous`` the PND source uses n^n
        where the treatment leaves it."""
        s, m, w = self.state, self.method, self.work
        n, nd = s.n, s.number_density
        base = w.n_previous if m.source_density == "previous" else nd
        inputs = SurfaceInputs(
            nd[:n], base[:n], self._reference_density()[:n], s.kind[:n], self.neighbours.h[:n],
            m.constants, s.position[:n], s.volume[:n], s.diameter[:n], self.neighbours,
        )  # fmt: skip
        m.surface.classify(inputs, w.flags)

    def _assemble_pressure(self, dt: float):
        """Eq. 13 at the predicted positions, in CSR."""
        s, m, w = self.state, self.method, self.work
        return assemble_ppe(
            s,
            self.neighbours,
            m.laplacian,
            m.gradient,
            m.constants,
            w.flags,
            self._reference_density(),
            m.gamma,
            self.settings.rho,
            dt,
            w.divergence,
            m.compressibility,
            (
                self.coupling.dummy_accelerations(self.settings.g, self.time)
                if m.hydrostatic_wall
                else None
            ),
            self.fits,
        )

    def _solve_pressure(self, system) -> PressureSolve:
        """Solve the PPE; set fluid, wall and dummy pressures (clamped if so configured)."""
        s, m = self.state, self.method
        x0 = s.pressure[system.particle_of]
        result = m.pressure.solve(system, x0, self._structure_changed)
        self._structure_changed = False
        self.last_solve = result
        self.guard.check_pressure(result, self.step_index, self.time)
        p = s.pressure
        p[: s.n] = 0.0
        p[system.particle_of] = result.x
        fluid_x = result.x[s.kind[system.particle_of] == Kind.FLUID]
        raw_min = float(fluid_x.min()) if fluid_x.size else 0.0
        n_negative = int((fluid_x < 0).sum())
        if m.clamp_negative_pressure:
            np.maximum(p[: s.n], 0.0, out=p[: s.n])
        accel = self.coupling.dummy_accelerations(self.settings.g, self.time)
        if self.fits is not None and self.fits.neumann:  # walls: no unknowns, from the fluid
            walls_from_fluid(s, self.neighbours, self.settings.rho, accel)
        extrapolate_dummy_pressure(
            s.position, p, s.kind, s.wall_anchor, s.body, s.n, self.settings.rho, accel
        )  # fmt: skip
        return PressureSolve(system, x0, result, raw_min, n_negative)

    def _correct(self, dt: float) -> None:
        """u^{n+1} = u* - dt/rho grad P; r^{n+1} = r* + dt (u^{n+1} - u*)."""
        s, m, w = self.state, self.method, self.work
        nb, c = self.neighbours, m.constants
        pv = nb.values  # stored by the number density at these (predicted) positions
        g, fits, flags = m.gradient, self.fits, w.flags
        if g.reconstruction:  # the fits' pressure set: the surface is its ghost samples
            fitted_gradient(fits, s, nb, g, c, flags, self.settings.rho, dt, w)
        else:
            pressure_gradient(
                s.position, s.pressure, s.volume, s.kind, nb.fluid_rows, nb.indptr, nb.indices,
                pv.r, pv.w, pv.h, g.value, g.geometry, g.needs_minimum, c.c_grad, c.h_ref,
                c.p_grad, w.grad, w.grad_solid,
            )  # fmt: skip
            m.surface.add_gradient(s, nb, g, c, flags, w.grad, w.grad_surface)
        pressure_update(s.position, s.velocity, w.grad, s.kind, s.n, self.settings.rho, dt)

    def _record(self, report: StepReport) -> None:
        """The step's diagnostics row: the core's, the engine's, the front, the bodies'."""
        s, nb = self.state, self.neighbours
        row = self.diagnostics.row(
            s, nb, self.work, report, self.time, self.step_index, self.wall_time,
            partners=self.refiner is not None,
        )  # fmt: skip
        if self.refiner is not None:
            row.update(
                refinement_row(
                    s, self.refiner, self.refinement_stats, self.settings.rho, self.method.kernel.h
                )
            )
        row.update(self.diagnostics.front_row(s, self.work.close_count))
        self.coupling.add_rows(row, s, nb, self.method, report.dt, report.collision, self.time)
        self.log.record(**row)
        self.last_row = row

    # --- state for checkpoints and the writers ------------------------------------------

    @property
    def wall_time(self) -> float:
        """Wall-clock seconds of the run so far (0 before :meth:`run` starts)."""
        now = _time.perf_counter()
        return now - (now if self._start is None else self._start)

    # --- plumbing -----------------------------------------------------------------------

    def _set_threads(self, threads: str | int | None):
        """Apply ``threads`` (see :meth:`__init__`); returns the governor for ``auto``."""
        governor = apply_threads(threads)
        if governor is not None:
            self.add_callback(governor)
        return governor

    def _run_writers(self) -> None:
        for writer in self.writers:
            if writer.schedule.due(self):
                writer.write(self)

    def _penetration_box(self) -> np.ndarray:
        tank = self.scene.tank
        if tank is None:
            return np.array([-np.inf, np.inf, -np.inf, np.inf])
        return tank.wall_line_box()

    def _resolve_output(self, output: str | Path | None) -> Path:
        if output is not None:
            return Path(output)
        if self.config.output.path:
            return Path(self.config.output.path)
        return Path("runs") / f"{self.config.name or 'run'}.h5"
