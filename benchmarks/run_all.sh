#!/usr/bin/env bash
# Every measurement of docs/benchmarks.md, one after the other (about 40 min on 2 cores).
#
#   benchmarks/run_all.sh            # the code of the working tree
#   benchmarks/run_all.sh HEAD       # an exported snapshot of a commit, first on PYTHONPATH, so
#                                    # that edits to the working tree cannot change code mid-run
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python}
if [ $# -ge 1 ]; then
    commit=$(git rev-parse "$1")
    snap=$(mktemp -d)/mpsframe_${commit:0:7}
    mkdir -p "$snap"
    git archive "$commit" mpsframe plugins | tar -x -C "$snap"
    ln -s plugins "$snap/mpsframe_plugins"
    export PYTHONPATH="$snap${PYTHONPATH:+:$PYTHONPATH}" MPSFRAME_CODE_COMMIT=$commit
    echo "code: $snap ($commit)"
fi
R=benchmarks/results
$PY benchmarks/bench_dam_break.py --cases L/20 -o $R/dam_break_l20.json   # also compiles
$PY benchmarks/bench_dam_break.py                                        # L/40, L/80 to 1 s
$PY benchmarks/bench_cli.py                                              # mpsframe run, L/40
$PY benchmarks/bench_threads.py                                          # 1 vs 2 threads
$PY benchmarks/bench_solvers.py                                          # captured + whole runs
$PY benchmarks/bench_solvers.py --no-runs --config configs/dam_break_l80.yaml --times 0.1 \
    -o $R/solvers_l80.json
for skin in 0 0.2 0.8; do                                                # Verlet skin [l0]
    $PY benchmarks/bench_dam_break.py --quick --set method.neighbours.skin=$skin \
        -o $R/skin_$skin.json
done
$PY benchmarks/plot_speed_accuracy.py
