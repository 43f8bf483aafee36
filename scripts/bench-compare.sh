#!/usr/bin/env bash
# Side-by-side wall time of two iwdsim builds on the same scenario, runs interleaved so that
# both see the same machine load (this machine's absolute speed drifts).
#   scripts/bench-compare.sh BASE_EXE NEW_EXE [SCENARIO] [RUNS] [iwdsim run options...]
# Prints the median and the spread of each, and NEW/BASE. `make bench-compare BASELINE=rev`
# builds BASE_EXE from a commit and calls this.
set -euo pipefail
base=$1 new=$2
scenario=${3:-scenarios/paper-8x8-soil.yaml}
runs=${4:-11}
shift $(( $# < 4 ? $# : 4 ))
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
extra=("$@")
declare -a tb tn
run() {  # prints the wall time of one run in seconds
  local t0 t1
  t0=$(date +%s%N)
  "$1" run "$scenario" -o "$out/$2" "${extra[@]}" > /dev/null
  t1=$(date +%s%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.4f\n", (b - a) / 1e9 }'
}
"$base" run "$scenario" -o "$out/warm" "${extra[@]}" > /dev/null  # warm the page cache
for ((i = 0; i < runs; ++i)); do
  tb+=("$(run "$base" b)")
  tn+=("$(run "$new" n)")
done
median() { printf '%s\n' "$@" | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
range() { printf '%s\n' "$@" | sort -n | awk 'NR==1{lo=$1} {hi=$1} END {printf "%s-%s", lo, hi}'; }
mb=$(median "${tb[@]}") mn=$(median "${tn[@]}")
echo "scenario $scenario, $runs interleaved runs each, wall time of the whole process [s]"
echo "  base  median $mb  (range $(range "${tb[@]}"))  $base"
echo "  new   median $mn  (range $(range "${tn[@]}"))  $new"
awk -v a="$mb" -v b="$mn" 'BEGIN { printf "  new / base = %.3f\n", b / a }'
