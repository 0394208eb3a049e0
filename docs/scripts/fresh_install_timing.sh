#!/usr/bin/env bash
# What a new user waits for: the wall times of a fresh install, in a temporary clone with an
# empty numba cache, in the README's order (docs/measurements.md#fresh-install quotes them).
#
#   docs/scripts/fresh_install_timing.sh [COMMIT]     # default: HEAD; about 20-25 min on 2 cores
#
# Prints, one line each: the install; the main example's first run (compiling, with the
# compile time the run itself reports) and second run; the dam break's first run with a cache
# of its own and its second run; `mpsframe compile` of the main example with a cache of its own
# and the first run after it; `pytest`; `pytest -m validation`.  Run it on an otherwise idle
# machine: other processes on the same cores stretch every number.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
rev=${1:-HEAD}
tmp=$(mktemp -d -t mpsframe-fresh-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
log="$tmp/logs"
mkdir -p "$log"

step() {  # step NAME CACHE COMMAND...: run COMMAND with numba's cache in CACHE, print its time
    local name=$1 cache=$2; shift 2
    local t0 t1 compiled
    t0=$(date +%s.%N)
    if ! NUMBA_CACHE_DIR="$tmp/$cache" "$@" >"$log/$name.out" 2>"$log/$name.err"; then
        echo "$name failed:" >&2
        tail -n 20 "$log/$name.out" "$log/$name.err" >&2
        exit 1
    fi
    t1=$(date +%s.%N)
    compiled=$(tr '\r' '\n' <"$log/$name.err" | grep -o "compiled [0-9]* numba loops in [0-9.]* s" \
               || true)
    printf '%-34s %7.1f s%s\n' "$name" "$(awk "BEGIN {print $t1 - $t0}")" "${compiled:+  ($compiled)}"
}

git clone -q "$repo" "$tmp/clone"
cd "$tmp/clone"
git checkout -q "$rev"
echo "fresh clone of $(git rev-parse --short HEAD) in $tmp/clone; $(nproc) cores," \
     "load average $(cut -d' ' -f1-3 /proc/loadavg)"
step "install" cache bash -c \
    'python3 -m venv .venv && . .venv/bin/activate && pip install -e ".[test,distributed]"'
. .venv/bin/activate
step "main example, first run" cache mpsframe run configs/avsp_obstacle.yaml
step "main example, second run" cache mpsframe run configs/avsp_obstacle.yaml --overwrite
step "dam break, first run (own cache)" cache-dam mpsframe run configs/dam_break.yaml
step "dam break, second run" cache-dam mpsframe run configs/dam_break.yaml --overwrite
step "mpsframe compile (own cache)" cache-compile mpsframe compile configs/avsp_obstacle.yaml
grep -h "compiled" "$log/mpsframe compile (own cache).out" | sed 's/^/    /'
step "main example after compile" cache-compile mpsframe run configs/avsp_obstacle.yaml --overwrite
step "pytest" cache pytest
step "pytest -m validation" cache pytest -m validation
tail -qn 1 "$log/pytest.out" "$log/pytest -m validation.out" | sed 's/^/    /'
echo "load average at the end $(cut -d' ' -f1-3 /proc/loadavg)"
