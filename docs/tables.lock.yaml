# Written by `python docs/scripts/tables.py record`: the settings each run of
# docs/tables.yaml was measured with (tests/test_doc_tables.py compares them with the
# configs).  Do not edit by hand.
avsp_obstacle:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions:
  - {volume: auto, reference: null, body: 0, distance: 0.02, buffer: 0.005, type: adaptive}
  intervals.coarse: auto
  intervals.fine: [0.0229, 0.9286]
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
avsp_obstacle@29f9181:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions:
  - {volume: auto, reference: null, body: 0, distance: 0.02, buffer: 0.005, type: adaptive}
  intervals.coarse: auto
  intervals.fine: [0.0229, 0.9286]
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
avsp_obstacle_paper@29f9181:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {type: fixed}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {type: nearest}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions:
  - {volume: auto, reference: null, body: 0, distance: 0.02, buffer: 0.005, type: adaptive}
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
classic_gradient:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: classic}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
core_step_obstacle@478e5c5:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions:
  - {volume: auto, reference: null, body: 0, distance: 0.02, buffer: 0.005, type: adaptive}
  intervals.coarse: auto
  intervals.fine: [0.0229, 0.9286]
  intervals.eq23: printed
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
core_step_vsp_dam_break@478e5c5:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [0.16, 0.32]
      y: [0.0, 0.24]
    type: static
  intervals.coarse: auto
  intervals.fine: [0.0229, 0.9286]
  intervals.eq23: printed
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
mps_obstacle@478e5c5:
  seed: 0
  scene.l0: 0.001889822365046136
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
mps_obstacle_coarse@478e5c5:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
avsp_obstacle@478e5c5:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions:
  - {volume: auto, reference: null, body: 0, distance: 0.02, buffer: 0.005, type: adaptive}
  intervals.coarse: auto
  intervals.fine: [0.0229, 0.9286]
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
vsp_obstacle@478e5c5:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [0.06, 0.32]
      y: [0.0, 0.11]
    type: static
  intervals.coarse: auto
  intervals.fine: [0.0229, 0.9286]
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break_fine@478e5c5:
  seed: 0
  scene.l0: 0.001889822365046136
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
vsp_dam_break@478e5c5:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [0.16, 0.32]
      y: [0.0, 0.24]
    type: static
  intervals.coarse: auto
  intervals.fine: [0.0229, 0.9286]
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
hydrostatic_least_squares:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.08, height: 0.12, closed_top: false}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.08]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {weight: inverse_square, order: 2, type: least_squares}
  method.laplacian: {weight: inverse_square, type: least_squares}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, type: bicgstab}
  method.surface: {threshold: 0.001, conceptual_pressure: extrapolated, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
classic_kernel:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {re_factor: 2.1, type: classic}
  method.smoothing: {type: fixed}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
classic_surface:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {beta: 0.8, type: classic}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
collision_swept@cfd4f10:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
continuous_lambda:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: continuous
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break-cfl0.2-tol1e-08:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break-tol1e-08:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break@9ddee2e:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break@a6d2ba5:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break@acf4442:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break_fine@e58311f:
  seed: 0
  scene.l0: 0.001889822365046136
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break_l160:
  seed: 0
  scene.l0: 0.0005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break_l160-tol1e-08:
  seed: 0
  scene.l0: 0.0005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break_l20:
  seed: 0
  scene.l0: 0.004
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break_l20-tol1e-08:
  seed: 0
  scene.l0: 0.004
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break_l20@3fc6934:
  seed: 0
  scene.l0: 0.004
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break_l20@9ddee2e:
  seed: 0
  scene.l0: 0.004
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break_l80:
  seed: 0
  scene.l0: 0.001
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break_l80-tol1e-08:
  seed: 0
  scene.l0: 0.001
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break_l80@3fc6934:
  seed: 0
  scene.l0: 0.001
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
dam_break_l80@9ddee2e:
  seed: 0
  scene.l0: 0.001
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
entry_criterion@178576e:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {type: fixed}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {type: nearest}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [0.16, 0.32]
      y: [0.0, 0.24]
    type: static
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
hydrostatic:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.08, height: 0.12, closed_top: false}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.08]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: extrapolated, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
hydrostatic-conceptual_pressurezero-l00.004@0a7b82c:
  seed: 0
  scene.l0: 0.004
  scene.tank: {width: 0.08, height: 0.12, closed_top: false}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.08]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
hydrostatic-conceptual_pressurezero@0a7b82c:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.08, height: 0.12, closed_top: false}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.08]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
hydrostatic-l00.004:
  seed: 0
  scene.l0: 0.004
  scene.tank: {width: 0.08, height: 0.12, closed_top: false}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.08]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: extrapolated, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
keep_negative_pressure:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: keep, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
lobovsky_dam_break:
  seed: 0
  scene.l0: 0.0075
  scene.tank: {width: 1.61, height: 0.6, closed_top: false}
  scene.fluid:
  - x: [0.0, 0.6]
    y: [0.0, 0.3]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 997.0
  fluid.nu: 1.0e-06
  fluid.g: 9.81
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
lobovsky_ensemble:
  seed: 0
  scene.l0: 0.0075
  scene.tank: {width: 1.61, height: 0.6, closed_top: false}
  scene.fluid:
  - x: [0.0, 0.6]
    y: [0.0, 0.3]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 997.0
  fluid.nu: 1.0e-06
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
lobovsky_pressure:
  seed: 0
  scene.tank: {width: 1.61, height: 0.6, closed_top: false}
  scene.fluid:
  - x: [0.0, 0.6]
    y: [0.0, 0.3]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 997.0
  fluid.nu: 1.0e-06
  fluid.g: 9.81
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.viscous_number: 0.125
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
mps_obstacle:
  seed: 0
  scene.l0: 0.001889822365046136
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
mps_obstacle@29f9181:
  seed: 0
  scene.l0: 0.001889822365046136
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
mps_obstacle_coarse@29f9181:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
no_collision:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {type: none}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
ppe_tolerance@cfd4f10:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
previous_density:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: previous, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
shifting:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
solver_amg@e068db2:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, reuse_steps: 10, type: amg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
solver_bicgstab@e068db2:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, type: bicgstab}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
solver_cg_jacobi@e068db2:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: false, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
solver_direct@e068db2:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {type: direct}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
stability:
  seed: 0
  scene.l0: 0.004
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.viscous_number: 0.125
  time.dt_max: 0.005
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
stability@fb09fd5:
  seed: 0
  scene.l0: 0.004
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.viscous_number: 0.125
  time.dt_max: 0.005
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
surface_gradient@178576e:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
time_step@da4498c:
  seed: 0
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
vsp_dam_break@29f9181:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [0.16, 0.32]
      y: [0.0, 0.24]
    type: static
  intervals.coarse: auto
  intervals.fine: [0.0229, 0.9286]
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
vsp_dam_break@e58311f:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {type: fixed}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {type: nearest}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [0.16, 0.32]
      y: [0.0, 0.24]
    type: static
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
vsp_dam_break_moving@e58311f:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {type: fixed}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {type: nearest}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [0.16, 0.4]
      y: [0.0, 0.24]
    motion:
      type: sinusoidal
      amplitude: [-0.0502654825, 0.0]
      frequency: 0.2
      phase: [0.0, 0.0]
    follow: null
    type: moving
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
vsp_dam_break_paper@29f9181:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {type: fixed}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {type: nearest}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [0.16, 0.32]
      y: [0.0, 0.24]
    type: static
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
vsp_obstacle:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [0.06, 0.32]
      y: [0.0, 0.11]
    type: static
  intervals.coarse: auto
  intervals.fine: [0.0229, 0.9286]
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
vsp_obstacle@29f9181:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [0.06, 0.32]
      y: [0.0, 0.11]
    type: static
  intervals.coarse: auto
  intervals.fine: [0.0229, 0.9286]
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
vsp_obstacle_paper@29f9181:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {type: fixed}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {type: nearest}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [0.06, 0.32]
      y: [0.0, 0.11]
    type: static
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
vsp_still_tank@178576e:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.16, height: 0.12, closed_top: false}
  scene.fluid:
  - x: [0.0, 0.16]
    y: [0.0, 0.08]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {type: fixed}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {type: nearest}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [0.05, 0.11]
      y: [0.02, 0.06]
    type: static
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
vsp_still_tank@29f9181:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.16, height: 0.12, closed_top: false}
  scene.fluid:
  - x: [0.0, 0.16]
    y: [0.0, 0.08]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.25, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [0.05, 0.11]
      y: [0.02, 0.06]
    type: static
  intervals.coarse: auto
  intervals.fine: [0.0229, 0.9286]
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
vsp_still_tank_paper@29f9181:
  seed: 0
  scene.l0: 0.005
  scene.tank: {width: 0.16, height: 0.12, closed_top: false}
  scene.fluid:
  - x: [0.0, 0.16]
    y: [0.0, 0.08]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {type: fixed}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {type: nearest}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies: []
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [0.05, 0.11]
      y: [0.02, 0.06]
    type: static
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
adaptivity_lobovsky@54ad51a:
  seed: 0
  scene.tank: {width: 1.61, height: 0.6, closed_top: false}
  scene.fluid:
  - x: [0.0, 0.6]
    y: [0.0, 0.3]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 997.0
  fluid.nu: 1.0e-06
  fluid.g: 9.81
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  intervals.coarse: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
adaptivity_obstacle@829d6d0:
  seed: 0
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  intervals.coarse: auto
  intervals.fine: [0.0229, 0.9286]
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
lobovsky_vsp:
  seed: 0
  scene.l0: 0.0075
  scene.tank: {width: 1.61, height: 0.6, closed_top: false}
  scene.fluid:
  - x: [0.0, 0.6]
    y: [0.0, 0.3]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 997.0
  fluid.nu: 1.0e-06
  fluid.g: 9.81
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions:
  - volume: auto
    reference: null
    shape:
      type: rectangle
      x: [1.41, 1.61]
      y: [0.0, 0.6]
    type: static
  intervals.coarse: auto
  intervals.fine: [0.0229, 0.9286]
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
mps_obstacle@54ad51a:
  seed: 0
  scene.l0: 0.001889822365046136
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.cfl: 0.5
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
vsp_vs_avsp@178576e:
  seed: 0
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-08, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 6.0,
    type: cg}
  method.surface: {threshold: 0.01, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 1, swept: false, type: pairwise}
  method.refinement:
    split_radius: [0.25, 0.38]
    wall_distance: 0.9
    coalesce_reach: 2.0
    type: whole_particle
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 0}
  bodies:
  - shape:
      type: rectangle
      x: [0.24, 0.28]
      y: [0.03, 0.07]
    motion:
      type: sinusoidal
      amplitude: [-0.5, 0.0]
      frequency: 1.0
      phase: [0.0, 0.0]
    layers: null
    type: rigid
  intervals.coarse: auto
  intervals.eq23: printed
  time.cfl: 0.2
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
wall_pressure_noise:
  seed: 0
  scene.l0: 0.002
  scene.tank: {width: 0.32, height: 0.24, closed_top: true}
  scene.fluid:
  - x: [0.0, 0.08]
    y: [0.0, 0.16]
    velocity: [0.0, 0.0]
  scene.wall_layers: null
  scene.domain: null
  scene.initial_pressure: hydrostatic
  fluid.rho: 988.0
  fluid.nu: 1.0e-06
  fluid.g: 9.8
  method.kernel: {h_factor: 2.1, type: cubic_spline}
  method.smoothing: {pair: mean, density: own, slope: 0.0, type: per_particle}
  method.gradient: {type: momentum_conserving}
  method.laplacian: {type: koshizuka}
  method.pressure: {tol: 1.0e-06, maxiter: 5000, warm_start: true, deflation: true, deflation_cell: 4.5,
    type: cg}
  method.surface: {threshold: 0.001, conceptual_pressure: zero, ghost_depth: 1.0, surface_smoothing: 4,
    type: nsd}
  method.collision: {fluid_fluid: 0.5, fluid_wall: 0.9, restitution: 0.2, passes: 3, swept: true, type: pairwise}
  method.refinement: {type: none}
  method.coalescing: {complete: 0.9, fill: 1.000000001, type: target_volume}
  method.anti_clustering: {type: none}
  method.shifting: {type: none}
  method.ppe: {gamma: 0.008, source_density: predicted, negative_pressure: clamp, wall_condition: zero_gradient,
    sound_speed: null}
  method.normalisation: lattice
  method.neighbours: {skin: 0.4, reorder: 20}
  bodies: []
  regions: []
  intervals.coarse: auto
  intervals.fine: auto
  intervals.eq23: printed
  time.viscous_number: 0.125
  time.dt_max: 0.001
  time.dt_min: 1.0e-08
  diagnostics.front_radius: 2.0
  diagnostics.front_neighbours: 3
  stability.max_velocity: 50.0
  stability.unconverged_solve: stop
