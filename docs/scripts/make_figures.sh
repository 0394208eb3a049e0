#!/usr/bin/env bash
# The run pictures of docs/ (docs/figures/*), made with mpsframe's own commands.
#
#   docs/scripts/make_figures.sh runs     # the simulations (about 2.5 h on 2 cores, one thread
#                                         # each, two at a time; skips runs already finished)
#   docs/scripts/make_figures.sh figures  # the figures and tables from those runs
#
# Runs go to runs/ and sweeps/ (both git-ignored).  The validation-study figures
# (dam_break_resolution.png, hydrostatic.png, ...) are made by docs/scripts/validation_study.py,
# speed_accuracy.png by benchmarks/plot_speed_accuracy.py.
set -euo pipefail
cd "$(dirname "$0")/../.."
F=docs/figures
P=runs/paper
export NUMBA_NUM_THREADS=${NUMBA_NUM_THREADS:-1}

run() {  # run NAME CONFIG [--set ...]: one simulation unless its file already finished
    local name=$1 cfg=$2; shift 2
    if [ -f "$P/$name.h5" ] && mpsframe info "$P/$name.h5" | grep -Eq "^status +(completed|diverged)"; then
        return
    fi
    mpsframe run "configs/$cfg.yaml" -o "$P/$name.h5" --overwrite -q "$@"
}

runs() {
    mkdir -p "$P"
    run dam_break dam_break &                       # L/40 to 1 s: the README's pictures
    run dam_break_fine dam_break_fine; wait         # single resolution at 0.005/sqrt(7) m, 5 s
    run mps_obstacle mps_obstacle &                 # reference of the obstacle study
    run vsp_dam_break_moving_1s vsp_dam_break_moving --set time.end=1.0; wait
    run avsp_obstacle avsp_obstacle                 # the README's main example
    run vsp_dam_break_eq23_corrected_1s vsp_dam_break --set time.end=1.0 --set intervals.eq23=corrected &
    run vsp_dam_break_moving_fast vsp_dam_break_moving --set 'regions.0.motion.amplitude=[-1.0, 0.0]' \
        --set regions.0.motion.frequency=1.0 --set time.end=0.3; wait
    for ac in "none" "eq7 --set method.anti_clustering.scale=paper" "eq7 --set method.anti_clustering.scale=self_weight"; do
        name=still_tank_ac_$(echo "$ac" | sed 's/.*scale=//; s/self_weight/self/')
        # shellcheck disable=SC2086
        run "$name" vsp_still_tank --set method.anti_clustering.type=$ac
    done
    NUMBA_NUM_THREADS=2 run vsp_dam_break_5s vsp_dam_break   # whole particle to 5 s, alone (~22 min)
    ln -sf paper/mps_obstacle.h5 runs/reference_mps_obstacle.h5
    # VSP dam break, whole particle and centre of mass, 5 s
    mpsframe sweep configs/sweeps/entry_criterion.yaml -o sweeps/entry_criterion --jobs 2 -q --resume
    # single / VSP / AVSP on the obstacle scene
    mpsframe sweep configs/sweeps/vsp_vs_avsp.yaml -o sweeps/vsp_vs_avsp --jobs 2 -q --resume
    mpsframe sweep configs/sweeps/surface_gradient.yaml -o sweeps/surface_gradient --jobs 2 -q --resume
    mpsframe sweep configs/sweeps/stability.yaml -o sweeps/stability --jobs 2 -q --resume
    mpsframe sweep configs/sweeps/avsp_region.yaml -o sweeps/avsp_region --jobs 2 -q --resume
}

one() { ls $1 | head -1; }  # the run file of a sweep point (its name ends in its hash)

figures() {
    mkdir -p "$F"
    # the README's picture of the main example (keep it under 200 kB)
    mpsframe plot $P/avsp_obstacle.h5 snapshot --time 1.0 --color diameter \
        -o $F/avsp_obstacle_readme.png

    # single resolution: front, diagnostics, snapshots, animation (docs/usage.md, docs/outputs.md)
    mpsframe plot $P/dam_break.h5 front -o $F/dam_break_front.png
    mpsframe plot $P/dam_break.h5 diagnostics -o $F/dam_break_diagnostics.png
    mpsframe plot $P/dam_break.h5 snapshot --time 0.2 --time 0.4 --time 0.6 --time 1.0 \
        --color pressure -o $F/dam_break_snapshots.png
    mpsframe animate $P/dam_break.h5 -o $F/dam_break.gif --fps 5 --every 2 --dpi 60 --color velocity

    # VSP dam break (docs/vsp.md): cost, diameters, fronts, snapshots (paper Figs. 7-12)
    local whole com
    whole=$(one "sweeps/entry_criterion/runs/whole-*.h5")
    com=$(one "sweeps/entry_criterion/runs/com-*.h5")
    mpsframe compare $P/dam_break_fine.h5 "$whole" "$com" --curves n_fluid,wall_time,front \
        -o $F/vsp_dam_break_cost.png
    mpsframe compare $P/dam_break_fine.h5 $P/vsp_dam_break_5s.h5 --curves n_fluid,wall_time,n_diameters \
        -o $F/vsp_dam_break_5s_cost.png
    mpsframe compare "$whole" "$com" --curves n_diameters,n_diameters_interface,n_fluid,wall_time \
        -o $F/vsp_dam_break_diameters.png
    mpsframe compare "$whole" $P/vsp_dam_break_moving_1s.h5 $P/vsp_dam_break_moving_fast.h5 \
        $P/dam_break_fine.h5 --curves front,n_fluid -o $F/vsp_dam_break_static_moving.png
    mpsframe plot "$whole" snapshot --time 0.4 --time 1.0 --color pressure -o $F/vsp_dam_break_pressure.png
    mpsframe plot "$whole" snapshot --time 0.4 --time 1.0 --color diameter -o $F/vsp_dam_break_diameter.png
    mpsframe plot "$com" snapshot --time 0.4 --time 1.0 --color diameter -o $F/vsp_dam_break_com_diameter.png

    # obstacle scene (docs/avsp.md): the scene, three-way cost, body force, diameters (Figs. 15-17)
    local single vsp avsp
    single=$(one "sweeps/vsp_vs_avsp/runs/single_*.h5")
    vsp=$(one "sweeps/vsp_vs_avsp/runs/vsp_l0-0.005-*.h5")
    avsp=$(one "sweeps/vsp_vs_avsp/runs/avsp_l0-0.005-*.h5")
    mpsframe plot "$avsp" snapshot --time 0 --color diameter -o $F/obstacle_scene.png
    mpsframe compare "$single" "$vsp" "$avsp" --curves n_fluid,wall_time,ppe_iterations \
        -o $F/obstacle_cost.png
    mpsframe compare "$single" "$vsp" "$avsp" --curves body_force.x,body_force.y \
        -o $F/obstacle_force.png
    mpsframe plot "$avsp" snapshot --time 0.25 --time 0.5 --time 1.0 --time 1.5 --color diameter \
        -o $F/avsp_obstacle_diameter.png
    mpsframe plot "$vsp" snapshot --time 0.5 --time 1.0 --color diameter -o $F/vsp_obstacle_diameter.png
    mpsframe animate "$avsp" -o runs/avsp_obstacle.gif --fps 10 --color diameter   # ~3 MB, not in git

    # sweeps (docs/ablation.md)
    mpsframe plot-sweep sweeps/vsp_vs_avsp --error body_force_error --cost run_wall_time \
        -o $F/sweep_vsp_vs_avsp.png
    mpsframe plot-sweep sweeps/avsp_region --error body_force_error --cost run_wall_time \
        -o $F/sweep_avsp_region.png
    mpsframe plot-sweep sweeps/entry_criterion -o $F/sweep_entry_criterion.png
    mpsframe plot-sweep sweeps/surface_gradient -o $F/sweep_surface_gradient.png
    mpsframe plot-sweep sweeps/stability --atlas time.cfl method.ppe.gamma -o $F/sweep_stability_atlas.png
    mpsframe plot-sweep sweeps/stability -o $F/sweep_stability_cost.png

    # tables of docs/vsp.md and docs/avsp.md
    python docs/scripts/vsp_study.py dam_break $P/dam_break_fine.h5 "$whole" "$com"
    python docs/scripts/vsp_study.py dam_break $P/dam_break_fine.h5 $P/vsp_dam_break_5s.h5
    python docs/scripts/vsp_study.py obstacle "$single" "$vsp" "$avsp"
    python docs/scripts/vsp_study.py still_tank $P/still_tank_ac_none.h5 $P/still_tank_ac_paper.h5 \
        $P/still_tank_ac_self.h5
}

"${1:?usage: make_figures.sh runs|figures}"
