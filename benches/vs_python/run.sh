#!/usr/bin/env bash
# Times the three RAPID programs through `rapidvc run` (release build) next to the same
# algorithms in CPython 3, as whole processes: RUNS runs each, medians, and the ratio.
# Usage: benches/vs_python/run.sh [RUNS]   (default 5)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
runs="${1:-5}"
cargo build --release --quiet --manifest-path "$root/Cargo.toml" --bin rapidvc
bin="$root/target/release/rapidvc"
python="${PYTHON:-python3}"

# Median wall time in seconds of running a command RUNS times; stdout must stay the same.
median() {
    local times=() out first=""
    for _ in $(seq "$runs"); do
        local t0 t1
        t0=$(date +%s%N)
        out=$("$@" 2>/dev/null)
        t1=$(date +%s%N)
        if [[ -z "$first" ]]; then first="$out"; elif [[ "$out" != "$first" ]]; then
            echo "output changed between runs of $*" >&2; exit 1
        fi
        times+=("$(( t1 - t0 ))")
    done
    LAST_OUT="$first"
    printf '%s\n' "${times[@]}" | sort -n | awk '{a[NR]=$1} END {m=(NR%2)?a[(NR+1)/2]:(a[NR/2]+a[NR/2+1])/2; printf "%.4f", m/1e9}'
}

printf '%-14s %10s %10s %8s\n' program rapidvc_s python_s speedup
for prog in numeric_loop recursion records; do
    r=$(median "$bin" run "$here/$prog.mod"); rout="$LAST_OUT"
    p=$(median "$python" "$here/$prog.py"); pout="$LAST_OUT"
    if [[ "$rout" != "$pout" ]]; then
        echo "$prog: outputs differ: rapidvc '$rout' vs python '$pout'" >&2; exit 1
    fi
    printf '%-14s %10s %10s %7.1fx\n' "$prog" "$r" "$p" "$(echo "$p / $r" | bc -l)"
done
