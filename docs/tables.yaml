# Every table of docs/*.md and the measured paragraphs of the README and docs/, and what each
# measured one was measured with (checked by tests/test_doc_tables.py; tool:
# docs/scripts/tables.py).
#
# depends: the settings (dotted config paths; a section stands for everything below it) that
#   a measured table's numbers depend on.
# tables: one entry per table of docs/ (table: its header row) or measured paragraph of the
#   README or a docs page (anchor: a snippet of it, on one line of the file).  measured: false marks a reference table (what: what it lists).  A measured
#   entry names the commit whose code its numbers were measured on and its runs; a note
#   (<sub>Measured at ...</sub>, written by `docs/scripts/tables.py notes`) under the table
#   repeats them.  note: what the rows measured elsewhere or with other settings say.
# runs: a config (or a sweep file: its base with its overrides; its axes and variants are the
#   table's rows) with the `--set` overrides the measurement ran (set); the resolved values of
#   its `depends` settings are in docs/tables.lock.yaml (`docs/scripts/tables.py record`).  A set value
#   marks where the shipped config has changed since the table was measured: the table was
#   made with the value in set, found by resolving the config with the code of the commit
#   (a setting that did not exist then is given the behaviour it had: the end-of-step
#   collision, one smoothing length for all, nearest-neighbour coalescing, no reordering).
#   When a table is re-measured: its new commit, no set values the configs now hold, then
#   `python docs/scripts/tables.py record && python docs/scripts/tables.py notes`.
# Tables measured before 19de4d5 ran without the time step's start-up limit (the first step at
# most cfl l_min / sqrt(2 g H), then at most time.dt_growth = 1.1 times the step before): it
# changes the first steps of the dam breaks where cfl l0 / sqrt(2 g H) < dt_max (L/40 and
# finer), which no setting can switch off.
depends:
- seed
- scene
- fluid
- time.cfl
- time.dt_max
- time.dt_min
- time.viscous_number
- method
- intervals
- regions
- bodies
- stability
- diagnostics.front_radius
- diagnostics.front_neighbours
tables:
- id: results-columns
  doc: docs/ablation.md
  table: '| column | |'
  measured: false
  what: the columns of results.csv
- id: metrics
  doc: docs/ablation.md
  table: '| metric | params | value |'
  measured: false
  what: the built-in metrics
- id: shipped-sweeps
  doc: docs/ablation.md
  table: '| file | base | points | question |'
  measured: false
  what: what each shipped sweep file varies and asks
- id: sweep-vsp-vs-avsp
  doc: docs/ablation.md
  table: '| variant | coarse l0 | run_wall_time | mean / max particles (all kinds) | body_force_error
    |'
  commit: 178576e
  runs:
  - vsp_vs_avsp@178576e
- id: sweep-entry-criterion
  doc: docs/ablation.md
  table: '| variant | front_rms raw / shift 0.2 | n_diameters_final | run_wall_time | mean particles (all
    kinds) |'
  commit: 178576e
  runs:
  - entry_criterion@178576e
- id: sweep-surface-gradient
  doc: docs/ablation.md
  table: '| surface | gradient | front_rms | run_wall_time | momentum_budget_error | diverged |'
  commit: 178576e
  runs:
  - surface_gradient@178576e
- id: sweep-stability
  doc: docs/ablation.md
  table: '| variant | diverged | where, when, why | front_rms of the stable points (min / median / max)
    | largest max_velocity of a stable point |'
  commit: fb09fd5
  runs:
  - stability@fb09fd5
- id: modules
  doc: docs/architecture.md
  table: '| module | owns |'
  measured: false
  what: what each module owns
- id: phases
  doc: docs/architecture.md
  table: '| phase | payload |'
  measured: false
  what: the observer phases and their payloads
- id: obstacle-configs
  doc: docs/avsp.md
  table: '| config | resolution | fine region |'
  commit: ce16bef
  runs:
  - mps_obstacle
  - vsp_obstacle
  - avsp_obstacle
  describes: true
- id: obstacle-runs
  doc: docs/avsp.md
  table: '| run (to 2 s) | wall time | steps | fluid particles mean / max | list pairs x steps | list
    length fine / coarse | distinct diameters (max over frames) | fluid finer than 0.7 l0 beyond 0.05
    m of the body, at 1 s / 2 s | max abs(u) |'
  commit: 29f9181
  runs:
  - mps_obstacle@29f9181
  - mps_obstacle_coarse@29f9181
  - vsp_obstacle@29f9181
  - vsp_obstacle_paper@29f9181
  - avsp_obstacle@29f9181
  - avsp_obstacle_paper@29f9181
  note: 'the paper-faithful VSP row: the previous landing''s run (42047e7)'
- id: obstacle-reductions
  doc: docs/avsp.md
  table: '| | paper | paper-faithful (ours) | size-aware (ours) |'
  commit: 29f9181
  runs:
  - mps_obstacle@29f9181
  - mps_obstacle_coarse@29f9181
  - vsp_obstacle@29f9181
  - vsp_obstacle_paper@29f9181
  - avsp_obstacle@29f9181
  - avsp_obstacle_paper@29f9181
  note: 'the paper-faithful VSP column: the previous landing''s run (42047e7)'
- id: obstacle-phases
  doc: docs/avsp.md
  table: '| run | ms/step | PPE solve | assembly | correction | explicit | number density | neighbours
    | collision | refinement | diagnostics |'
  commit: 29f9181
  runs:
  - mps_obstacle@29f9181
  - mps_obstacle_coarse@29f9181
  - vsp_obstacle@29f9181
  - vsp_obstacle_paper@29f9181
  - avsp_obstacle@29f9181
  - avsp_obstacle_paper@29f9181
- id: obstacle-accuracy
  doc: docs/avsp.md
  table: '| run | impulse, first impact (fine: 1.244 N s/m) | impulse, return (-3.663) | impulse, after
    (0.419) | depth, all | depth, first impact | depth, return | depth, after |'
  commit: 29f9181
  runs:
  - mps_obstacle@29f9181
  - mps_obstacle_coarse@29f9181
  - vsp_obstacle@29f9181
  - vsp_obstacle_paper@29f9181
  - avsp_obstacle@29f9181
  - avsp_obstacle_paper@29f9181
- id: vsp-static-moving
  doc: docs/avsp.md
  table: '| fine region | front RMS vs Martin & Moyce, raw / shift 0.2 | RMS front difference to the static
    region (x < 3.9 L) | wall time (to 0.3 s; to 1 s) | fluid particles (mean, to 0.3 s) |'
  commit: e58311f
  runs:
  - vsp_dam_break@e58311f
  - vsp_dam_break_moving@e58311f
  - dam_break_fine@e58311f
- id: bench-concurrent
  doc: docs/benchmarks.md
  table: '| | wall time of each | against alone |'
  commit: a6d2ba5
  runs:
  - dam_break@a6d2ba5
  note: results/concurrent.json
- id: bench-time-to-solution
  doc: docs/benchmarks.md
  table: '| code | settings | wall time | steps | front raw / shift 0.2 | penetrations |'
  commit: 9da9b96
  runs:
  - dam_break
  note: the rows of earlier code name their commit and settings; results/cli_l40.json
- id: sweep-collision
  doc: docs/benchmarks.md
  table: '| collision | cfl | front raw / shift 0.2 | penetrations | nearest pair (l0) | paired < 0.5
    l0 | < 0.7 l0 | pressure noise | density error | wall time |'
  commit: cfd4f10
  runs:
  - collision_swept@cfd4f10
- id: sweep-time-step
  doc: docs/benchmarks.md
  table: '| cfl | L/20: front raw / shift 0.2 | nearest pair | wall time | L/40: front raw / shift 0.2
    | nearest pair | wall time |'
  commit: da4498c
  runs:
  - time_step@da4498c
- id: sweep-ppe-tolerance
  doc: docs/benchmarks.md
  table: '| cfl | tol | front raw / shift 0.2 | density error | pressure noise | PPE it./step | nearest
    pair | paired < 0.5 l0 | wall time |'
  commit: cfd4f10
  runs:
  - ppe_tolerance@cfd4f10
- id: bench-dam-break
  doc: docs/benchmarks.md
  table: '| case | particles (fluid) | cfl | steps | wall time | ms/step | particle-steps/s | fluid particle-steps/s
    | PPE it./step | front RMS raw / shift 0.2 | code |'
  commit: 9da9b96
  runs:
  - dam_break_l20-tol1e-08
  - dam_break-tol1e-08
  - dam_break_l80-tol1e-08
  - dam_break_l160-tol1e-08
  note: each row names its results file; the cfl 0.2 row sets time.cfl=0.2
- id: bench-step-phases
  doc: docs/benchmarks.md
  table: '| code | particle-steps/s | ms/step | PPE solve | assembly | correction | number density | neighbours
    | explicit | collision | diagnostics |'
  commit: 9da9b96
  runs:
  - dam_break-cfl0.2-tol1e-08
  note: each row names its code
- id: bench-scale
  doc: docs/benchmarks.md
  table: '| case | particles (fluid) | ms/step | particle-steps/s | fluid particle-steps/s | PPE it./step
    | peak memory | PPE share of the step |'
  commit: 9da9b96
  runs:
  - dam_break_l20-tol1e-08
  - dam_break-tol1e-08
  - dam_break_l80-tol1e-08
  - dam_break_l160-tol1e-08
  note: results/scale.json
- id: bench-threads
  doc: docs/benchmarks.md
  table: '| threads | median wall time | particle-steps/s | ms/step |'
  commit: acf4442
  runs:
  - dam_break@acf4442
  note: results/threads.json
- id: bench-solvers
  doc: docs/benchmarks.md
  table: '| solver | t = 0.1 ms (it.) | t = 0.3 | t = 0.6 |'
  commit: 9da9b96
  runs:
  - dam_break-tol1e-08
  note: results/solvers.json
- id: bench-solver-runs
  doc: docs/benchmarks.md
  table: '| solver | wall time | particle-steps/s | PPE ms/step | iterations |'
  commit: e068db2
  runs:
  - dam_break@acf4442
  - solver_cg_jacobi@e068db2
  - solver_bicgstab@e068db2
  - solver_amg@e068db2
  - solver_direct@e068db2
- id: bench-deflation-split
  doc: docs/benchmarks.md
  table: '| run (to t, 1 thread, cProfile) | code | PPE it./step | aggregates, band at t | `_deflated_cg`
    | `_az_rows` | `_band_cholesky` | whole PPE solve | PPE solve per fluid particle-step |'
  commit: '3544654'
  runs:
  - vsp_dam_break@478e5c5
  - dam_break_fine@478e5c5
  - vsp_obstacle@478e5c5
  note: time.end 0.4 s (the obstacle 0.5 s); the single-level rows ran the code of 3af75a8
- id: bench-variable-size
  doc: docs/benchmarks.md
  table: '| run | end | wall time | steps | fluid particles (mean) | ms/step | PPE solve | assembly |
    correction | explicit | number density | neighbours | refinement | diagnostics | list length, fine
    particles |'
  commit: 29f9181
  runs:
  - mps_obstacle@29f9181
  - mps_obstacle_coarse@29f9181
  - vsp_obstacle@29f9181
  - avsp_obstacle@29f9181
  - avsp_obstacle_paper@29f9181
  - dam_break_fine@e58311f
  - vsp_dam_break@29f9181
  - vsp_dam_break_paper@29f9181
- id: commands
  doc: docs/outputs.md
  table: '| command | writes |'
  measured: false
  what: what each command writes
- id: slots
  doc: docs/plugins.md
  table: '| slot | interface | the contract (what the core calls) | config key |'
  measured: false
  what: the component slots and their interfaces
- id: operators
  doc: docs/validation.md
  table: '| cloud | quantity | bound in the test | value stated in the test |'
  measured: false
  what: the bounds and values tests/test_operators.py asserts (the test checks them)
- id: momentum-budget
  doc: docs/validation.md
  table: '| run | max mismatch / max abs(p) | ptp(fluid volume) |'
  commit: 0ae5e1d
  runs:
  - dam_break_l20
  - dam_break
  - dam_break_l80
- id: still-conceptual
  doc: docs/validation.md
  table: '| run | conceptual pressure | interior RMS e final (last 0.5 s) | max e final | offset / l0
    | surface drift / l0 (1 s) | max speed / sqrt(gH) (t) | last 0.2 s |'
  commit: bef492b
  runs:
  - hydrostatic
  - hydrostatic-l00.004
  note: the zero rows set method.surface.conceptual_pressure=zero
- id: still-dry-walls
  doc: docs/validation.md
  table: '| run | max speed / sqrt(gH), first 0.1 s | 0.1-1 s (median of the steps) | whole run (t) |
    surface: highest particle''s median offset over the last 0.5 s / l0 |'
  commit: 3b4d975
  runs:
  - hydrostatic
  - hydrostatic-l00.004
  note: 'the ''before'' rows: 0f1c4a6'
- id: still-wall-condition
  doc: docs/validation.md
  table: '| run | zero_gradient (default) | hydrostatic |'
  commit: dfbe9df
  runs:
  - hydrostatic
  - hydrostatic-l00.004
  note: the hydrostatic column sets method.ppe.wall_condition=hydrostatic
- id: still-shipped
  doc: docs/validation.md
  table: '| run | fluid (interior) | RMS e final | max e final | RMS e last 0.5 s | max e last 0.5 s |
    offset / l0 final (last 0.5 s) | max speed / sqrt(gH) run (t) | last 0.2 s | surface drift / l0, final
    frame | n/n0 interior | fastest particle per frame |'
  commit: 3b4d975
  runs:
  - hydrostatic
  - hydrostatic-l00.004
- id: still-zero
  doc: docs/validation.md
  table: '| run | fluid (interior) | RMS e final | max e final | RMS e last 0.5 s | max e last 0.5 s |
    offset / l0 final (last 0.5 s) | max speed / sqrt(gH) run (t) | last 0.2 s | surface drift / l0 |
    n/n0 all fluid | n/n0 interior | steps | wall [s] |'
  commit: 0a7b82c
  runs:
  - hydrostatic-conceptual_pressurezero@0a7b82c
  - hydrostatic-conceptual_pressurezero-l00.004@0a7b82c
- id: still-fastest
  doc: docs/validation.md
  table: '| run | fastest particle per frame | the three fastest frames |'
  commit: 0a7b82c
  runs:
  - hydrostatic-conceptual_pressurezero@0a7b82c
  - hydrostatic-conceptual_pressurezero-l00.004@0a7b82c
- id: resolution
  doc: docs/validation.md
  table: '| run | fluid / all particles | steps | wall time [s] (first step) | front RMS raw | front RMS
    shift 0.2 | best shift (RMS) | residual H RMS (tau <= 4.2 / reached) | max penetrations | min nearest
    pair / l0 | pairs < 0.7 l0, last frame | collisions / step | max P [Pa] | mean (max) PPE it. | status
    |'
  commit: 0ae5e1d
  runs:
  - dam_break_l20
  - dam_break
  - dam_break_l80
- id: resolution-summary
  doc: docs/validation.md
  table: '| | L/20 | L/40 | L/80 | prototype (method notes) |'
  commit: 0ae5e1d
  runs:
  - dam_break_l20
  - dam_break
  - dam_break_l80
- id: ablations
  doc: docs/validation.md
  table: '| run | status (t reached) | front RMS raw | front RMS shift 0.2 | best shift (RMS) | max penetrations
    | min nearest pair / l0 (t) | pairs < 0.7 l0, last frame | collisions / step | max P [Pa] | max P<0
    share | mean PPE it. | steps | wall time [s] (first step) |'
  commit: 0ae5e1d
  runs:
  - dam_break
  - classic_gradient
  - classic_kernel
  - classic_surface
  - continuous_lambda
  - keep_negative_pressure
  - no_collision
  - previous_density
- id: ci-validation
  doc: docs/validation.md
  table: '| check | bound | measured |'
  commit: 0ae5e1d
  runs:
  - dam_break
  - hydrostatic
  - lobovsky_dam_break
  note: 'the Lobovsky rows: b0cb1e2'
- id: sweep-wall-pressure-noise
  doc: docs/validation.md
  table: '| point | setting | noise P1 | noise P2 | front RMS | nearest pair | PPE it. | steps | P1 peak
    (t) | plateau | run wall time | CPU time |'
  commit: 4acba1a
  runs:
  - wall_pressure_noise
- id: lobovsky
  doc: docs/validation.md
  table: '| sensor | RMS vs median | RMS of 25 ms means | in 2.5-97.5 % band | arrival tau | peak | peak
    tau | plateau (tau 4-6) | noise | noise tau > 3.5 |'
  commit: b0cb1e2
  runs:
  - lobovsky_dam_break
- id: sweep-lobovsky-pressure
  doc: docs/validation.md
  table: '| point | RMS S1 / S2 / S3 | RMS of means S1 / S2 / S3 | noise S1 / S2 | noise tau > 3.5 S1
    / S2 | peak S1 / S2 | nearest pair | CPU s |'
  commit: 6c13e10
  runs:
  - lobovsky_pressure
- id: sweep-lobovsky-ensemble
  doc: docs/validation.md
  table: '| median of N runs | RMS vs median S1 / S2 / S3 | noise after tau 3.5, S1 / S2 / S3 | in the
    2.5-97.5 % band S1 / S2 |'
  commit: 61a8a5e
  runs:
  - lobovsky_ensemble
- id: sweep-shifting
  doc: docs/validation.md
  table: '| point | noise P1 | noise P2 | front RMS raw | nearest pair / l0 | paired | density error |
    PPE it. |'
  commit: 95e6f3e
  runs:
  - shifting
- id: shifting-checks
  doc: docs/validation.md
  table: '| check | no shifting (default) | inverse square, C = 0.01 |'
  commit: c3c26b5
  runs:
  - dam_break
  - hydrostatic
  - stability
  note: 'each inverse-square column sets method.shifting={type: inverse_square, coefficient: 0.01}'
- id: released-column
  doc: docs/validation.md
  table: '| resolution | t = 1 ms: RMS / mean | t = 2 ms: RMS / mean | t = 4 ms: RMS / mean |'
  commit: 3fc6934
  runs:
  - dam_break_l20@3fc6934
  - dam_break@a6d2ba5
  - dam_break_l80@3fc6934
- id: front-convergence
  doc: docs/validation.md
  table: '| front | l0 (m) | RMS vs Martin & Moyce, raw | best shift in T | RMS at it |'
  commit: 9ddee2e
  runs:
  - dam_break_l20@9ddee2e
  - dam_break@9ddee2e
  - dam_break_l80@9ddee2e
  note: 'the L/160 row: 5847bba'
- id: front-l160
  doc: docs/validation.md
  table: '| front | RMS vs Martin & Moyce, raw | best shift in T | RMS at it |'
  commit: 5847bba
  runs:
  - dam_break_l160
- id: lobovsky-front
  doc: docs/validation.md
  table: '| run | l0 | RMS, no shift | best shift in tau (RMS) | X = (x - a)/H at tau 0.5 / 1 / 2 (experiment
    0.41 / 0.91 / 2.37) |'
  commit: 95e6f3e
  runs:
  - lobovsky_pressure
- id: interface-operators
  doc: docs/vsp.md
  table: '| smoothing | gradient of x | Laplacian of x^2 | n (min .. max) | list of a daughter |'
  measured: false
  what: what tests/test_smoothing.py measures on a lattice (the test checks it)
- id: still-patch
  doc: docs/vsp.md
  table: '| method | speed | patch pressure | daughters with surface terms after 16 steps |'
  commit: 29f9181
  runs:
  - vsp_still_tank@29f9181
  - vsp_still_tank_paper@29f9181
- id: core-step-sweeps
  doc: docs/avsp.md
  table: '| sweep point (to 1 s) | cfl | max abs(u) | first impact vs uniform fine | wall time |'
  commit: 478e5c5
  runs:
  - core_step_obstacle@478e5c5
  - core_step_vsp_dam_break@478e5c5
  note: each row is one point of the two sweeps (variant, cfl)
- id: core-step-own-defaults
  doc: docs/avsp.md
  table: '| run | wall time | fluid particles mean / max | max abs(u) | first impact | return | near-body
    depth vs fine |'
  commit: 478e5c5
  runs:
  - mps_obstacle@478e5c5
  - mps_obstacle_coarse@478e5c5
  - avsp_obstacle@478e5c5
  - vsp_obstacle@478e5c5
  - dam_break_fine@478e5c5
  - vsp_dam_break@478e5c5
  note: the second uniform fine run sets fluid.g = 9.8000000000001; the dam breaks run to 1 s
- id: least-squares-still-water
  doc: docs/vsp.md
  table: '| operators | speed, median / max | interior pressure | surface |'
  commit: 88c0b87
  runs:
  - hydrostatic
  - hydrostatic_least_squares
- id: adaptivity-lobovsky
  doc: docs/avsp.md
  table: '| point | mean particles | CPU (x fine) | RMS S1 / S2 / S3 | peak error S1 / S2 | plateau error
    S1 / S2 / S3 | max speed (m/s) |'
  commit: 54ad51a
  runs:
  - adaptivity_lobovsky@54ad51a
  - lobovsky_vsp
- id: adaptivity-obstacle
  doc: docs/avsp.md
  table: '| point | mean particles | CPU (x fine) | first impact | return | near-body depth (mm) |
    max speed (m/s) |'
  commit: 829d6d0
  runs:
  - adaptivity_obstacle@829d6d0
  - mps_obstacle@54ad51a
- id: least-squares-stability
  doc: docs/vsp.md
  table: '| scene | eq. 9 + eq. 11 (default) | least squares, own surface estimate | least squares,
    4 smoothing passes | least squares, ghosts frozen |'
  commit: 88c0b87
  runs:
  - hydrostatic
  - hydrostatic_least_squares
- id: anti-clustering
  doc: docs/vsp.md
  table: '| anti_clustering | max abs(u): any step / median step | RMS abs(u) at 0.5 s | nearest fluid
    pair | daughters with a neighbour closer than 0.7 of their diameter | patch P error |'
  commit: 178576e
  runs:
  - vsp_still_tank@178576e
  note: each row sets method.anti_clustering.type
- id: vsp-cost
  doc: docs/vsp.md
  table: '| run | end | wall time | steps | fluid particles mean / max | list pairs x steps | list length
    fine / coarse | diameters (max) | front raw / shift 0.2 |'
  commit: 29f9181
  runs:
  - dam_break_fine@e58311f
  - vsp_dam_break@29f9181
  - vsp_dam_break_paper@29f9181
- id: vsp-paper-landing
  doc: docs/vsp.md
  table: '| run (to t = 1 s) | wall time | steps | fluid particles mean / max / at 1 s | fluid particle-steps
    | PPE it./step | diameters (near a boundary) at 1 s | penetrations | neighbours per fluid particle
    (coarse / fine) |'
  commit: 08f2c4a
  runs:
  - dam_break_fine@e58311f
  - entry_criterion@178576e
- id: vsp-against-paper
  doc: docs/vsp.md
  table: '| quantity | paper | mpsframe |'
  commit: 08f2c4a
  runs:
  - dam_break_fine@e58311f
  - entry_criterion@178576e
- id: readme-main-example
  doc: README.md
  anchor: in about half a minute on 2 cores (27 s
  commit: babede8
  runs:
  - mps_obstacle@478e5c5
  - avsp_obstacle@478e5c5
  note: the wall time on 2 threads at babede8, the reductions from the one-thread runs at 478e5c5
- id: readme-compile
  doc: README.md
  anchor: 'The first run after an install compiles the numba loops first: 50 s'
  commit: e9b6070
  runs:
  - avsp_obstacle@478e5c5
  - dam_break
  note: the compile time the first run reports, on 2 cores shared with other processes
- id: fresh-install
  doc: docs/measurements.md
  table: '| step (fresh clone, empty numba cache) | wall time | of which compiling |'
  commit: e9b6070
  runs:
  - avsp_obstacle@478e5c5
  - dam_break
  note: the compile rows at e125a1a (300 steps on one thread; at e9b6070, 10 steps left 5 loops
    to the run after it); one 2-core machine shared with another engineer's processes
- id: usage-dam-break
  doc: docs/usage.md
  anchor: to t = 1 s, about 22 s on 2 cores
  commit: 9da9b96
  runs:
  - dam_break
- id: measurements-speed
  doc: docs/measurements.md
  anchor: '- **Speed** (commit 9da9b96): the L/40 dam break'
  commit: 9da9b96
  runs:
  - dam_break_l20-tol1e-08
  - dam_break-tol1e-08
  - dam_break_l80-tol1e-08
  - dam_break_l160-tol1e-08
- id: measurements-accuracy
  doc: docs/measurements.md
  anchor: '- **Accuracy** (commit 0ae5e1d): the front against'
  commit: 0ae5e1d
  runs:
  - dam_break_l20
  - dam_break
  - dam_break_l80
- id: measurements-variable-size
  doc: docs/measurements.md
  anchor: '- **Variable-size particles**'
  commit: 478e5c5
  runs:
  - mps_obstacle@478e5c5
  - avsp_obstacle@478e5c5
  - dam_break_fine@478e5c5
  - vsp_dam_break@478e5c5
  - vsp_still_tank@29f9181
  - hydrostatic_least_squares
runs:
  avsp_obstacle:
    config: configs/avsp_obstacle.yaml
    set:
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  avsp_obstacle@29f9181:
    config: configs/avsp_obstacle.yaml
    set:
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  avsp_obstacle_paper@29f9181:
    config: configs/avsp_obstacle_paper.yaml
    set:
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  classic_gradient:
    config: configs/ablations/classic_gradient.yaml
  core_step_obstacle@478e5c5:
    sweep: configs/sweeps/core_step_obstacle.yaml
  core_step_vsp_dam_break@478e5c5:
    sweep: configs/sweeps/core_step_vsp_dam_break.yaml
  mps_obstacle@478e5c5:
    config: configs/mps_obstacle.yaml
  mps_obstacle_coarse@478e5c5:
    config: configs/mps_obstacle_coarse.yaml
  avsp_obstacle@478e5c5:
    config: configs/avsp_obstacle.yaml
  vsp_obstacle@478e5c5:
    config: configs/vsp_obstacle.yaml
  dam_break_fine@478e5c5:
    config: configs/dam_break_fine.yaml
  vsp_dam_break@478e5c5:
    config: configs/vsp_dam_break.yaml
  hydrostatic_least_squares:
    config: configs/hydrostatic_least_squares.yaml
  classic_kernel:
    config: configs/ablations/classic_kernel.yaml
  classic_surface:
    config: configs/ablations/classic_surface.yaml
  collision_swept@cfd4f10:
    sweep: configs/sweeps/collision_swept.yaml
    set:
      method.pressure.deflation_cell: 6.0
  continuous_lambda:
    config: configs/ablations/continuous_lambda.yaml
  dam_break:
    config: configs/dam_break.yaml
  dam_break-cfl0.2-tol1e-08:
    config: configs/dam_break.yaml
    set:
      time.cfl: 0.2
      method.pressure.tol: 1.0e-08
  dam_break-tol1e-08:
    config: configs/dam_break.yaml
    set:
      method.pressure.tol: 1.0e-08
  dam_break@9ddee2e:
    config: configs/dam_break.yaml
    set:
      method.pressure.deflation_cell: 6.0
  dam_break@a6d2ba5:
    config: configs/dam_break.yaml
    set:
      method.collision.passes: 1
      method.collision.swept: false
      method.pressure.deflation_cell: 6.0
      method.pressure.tol: 1.0e-08
      time.cfl: 0.2
  dam_break@acf4442:
    config: configs/dam_break.yaml
    set:
      method.collision.passes: 1
      method.collision.swept: false
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.pressure.tol: 1.0e-08
      time.cfl: 0.2
  dam_break_fine@e58311f:
    config: configs/dam_break_fine.yaml
    set:
      method.collision.passes: 1
      method.collision.swept: false
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.pressure.tol: 1.0e-08
      time.cfl: 0.2
  dam_break_l160:
    config: configs/dam_break_l160.yaml
  dam_break_l160-tol1e-08:
    config: configs/dam_break_l160.yaml
    set:
      method.pressure.tol: 1.0e-08
  dam_break_l20:
    config: configs/dam_break_l20.yaml
  dam_break_l20-tol1e-08:
    config: configs/dam_break_l20.yaml
    set:
      method.pressure.tol: 1.0e-08
  dam_break_l20@3fc6934:
    config: configs/dam_break_l20.yaml
    set:
      method.collision.passes: 1
      method.collision.swept: false
      method.pressure.deflation_cell: 6.0
      method.pressure.tol: 1.0e-08
      time.cfl: 0.2
  dam_break_l20@9ddee2e:
    config: configs/dam_break_l20.yaml
    set:
      method.pressure.deflation_cell: 6.0
  dam_break_l80:
    config: configs/dam_break_l80.yaml
  dam_break_l80-tol1e-08:
    config: configs/dam_break_l80.yaml
    set:
      method.pressure.tol: 1.0e-08
  dam_break_l80@3fc6934:
    config: configs/dam_break_l80.yaml
    set:
      method.collision.passes: 1
      method.collision.swept: false
      method.pressure.deflation_cell: 6.0
      method.pressure.tol: 1.0e-08
      time.cfl: 0.2
  dam_break_l80@9ddee2e:
    config: configs/dam_break_l80.yaml
    set:
      method.pressure.deflation_cell: 6.0
  entry_criterion@178576e:
    sweep: configs/sweeps/entry_criterion.yaml
    set:
      intervals.fine: auto
      method.coalescing.type: nearest
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.pressure.tol: 1.0e-08
      method.smoothing.type: fixed
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  hydrostatic:
    config: configs/hydrostatic.yaml
  hydrostatic-conceptual_pressurezero-l00.004@0a7b82c:
    config: configs/hydrostatic.yaml
    set:
      method.surface.conceptual_pressure: zero
      scene.l0: 0.004
      method.pressure.deflation_cell: 6.0
  hydrostatic-conceptual_pressurezero@0a7b82c:
    config: configs/hydrostatic.yaml
    set:
      method.surface.conceptual_pressure: zero
      method.pressure.deflation_cell: 6.0
  hydrostatic-l00.004:
    config: configs/hydrostatic.yaml
    set:
      scene.l0: 0.004
  keep_negative_pressure:
    config: configs/ablations/keep_negative_pressure.yaml
  lobovsky_dam_break:
    config: configs/lobovsky_dam_break.yaml
  lobovsky_ensemble:
    sweep: configs/sweeps/lobovsky_ensemble.yaml
  lobovsky_pressure:
    sweep: configs/sweeps/lobovsky_pressure.yaml
  mps_obstacle:
    config: configs/mps_obstacle.yaml
    set:
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  mps_obstacle@29f9181:
    config: configs/mps_obstacle.yaml
    set:
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  mps_obstacle_coarse@29f9181:
    config: configs/mps_obstacle_coarse.yaml
    set:
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  no_collision:
    config: configs/ablations/no_collision.yaml
  ppe_tolerance@cfd4f10:
    sweep: configs/sweeps/ppe_tolerance.yaml
    set:
      method.pressure.deflation_cell: 6.0
  previous_density:
    config: configs/ablations/previous_density.yaml
  shifting:
    sweep: configs/sweeps/shifting.yaml
  solver_amg@e068db2:
    config: configs/ablations/solver_amg.yaml
    set:
      method.collision.passes: 1
      method.collision.swept: false
      method.neighbours.reorder: 0
      time.cfl: 0.2
  solver_bicgstab@e068db2:
    config: configs/ablations/solver_bicgstab.yaml
    set:
      method.collision.passes: 1
      method.collision.swept: false
      method.neighbours.reorder: 0
      time.cfl: 0.2
  solver_cg_jacobi@e068db2:
    config: configs/ablations/solver_cg_jacobi.yaml
    set:
      method.collision.passes: 1
      method.collision.swept: false
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.pressure.tol: 1.0e-08
      time.cfl: 0.2
  solver_direct@e068db2:
    config: configs/ablations/solver_direct.yaml
    set:
      method.collision.passes: 1
      method.collision.swept: false
      method.neighbours.reorder: 0
      time.cfl: 0.2
  stability:
    sweep: configs/sweeps/stability.yaml
  stability@fb09fd5:
    sweep: configs/sweeps/stability.yaml
    set:
      method.pressure.deflation_cell: 6.0
  surface_gradient@178576e:
    sweep: configs/sweeps/surface_gradient.yaml
    set:
      method.collision.passes: 1
      method.collision.swept: false
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.pressure.tol: 1.0e-08
      time.cfl: 0.2
  time_step@da4498c:
    sweep: configs/sweeps/time_step.yaml
    set:
      method.pressure.deflation_cell: 6.0
  vsp_dam_break@29f9181:
    config: configs/vsp_dam_break.yaml
    set:
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.pressure.tol: 1.0e-08
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  vsp_dam_break@e58311f:
    config: configs/vsp_dam_break.yaml
    set:
      intervals.fine: auto
      method.coalescing.type: nearest
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.pressure.tol: 1.0e-08
      method.smoothing.type: fixed
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  vsp_dam_break_moving@e58311f:
    config: configs/vsp_dam_break_moving.yaml
    set:
      intervals.fine: auto
      method.coalescing.type: nearest
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.pressure.tol: 1.0e-08
      method.smoothing.type: fixed
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  vsp_dam_break_paper@29f9181:
    config: configs/vsp_dam_break_paper.yaml
    set:
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.pressure.tol: 1.0e-08
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  vsp_obstacle:
    config: configs/vsp_obstacle.yaml
    set:
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  vsp_obstacle@29f9181:
    config: configs/vsp_obstacle.yaml
    set:
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  vsp_obstacle_paper@29f9181:
    config: configs/vsp_obstacle_paper.yaml
    set:
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  vsp_still_tank@178576e:
    config: configs/vsp_still_tank.yaml
    set:
      intervals.fine: auto
      method.coalescing.type: nearest
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.smoothing.type: fixed
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  vsp_still_tank@29f9181:
    config: configs/vsp_still_tank.yaml
    set:
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  vsp_still_tank_paper@29f9181:
    config: configs/vsp_still_tank_paper.yaml
    set:
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  adaptivity_lobovsky@54ad51a:
    sweep: configs/sweeps/adaptivity_lobovsky.yaml
  adaptivity_obstacle@829d6d0:
    sweep: configs/sweeps/adaptivity_obstacle.yaml
  lobovsky_vsp:
    config: configs/lobovsky_vsp.yaml
  mps_obstacle@54ad51a:
    config: configs/mps_obstacle.yaml
  vsp_vs_avsp@178576e:
    sweep: configs/sweeps/vsp_vs_avsp.yaml
    set:
      method.neighbours.reorder: 0
      method.pressure.deflation_cell: 6.0
      method.collision.passes: 1
      method.collision.swept: false
      time.cfl: 0.2
  wall_pressure_noise:
    sweep: configs/sweeps/wall_pressure_noise.yaml
