#!/usr/bin/env bash
# The campaign benchmark (docs/campaigns.md §7): the paper scenario's jobs (summary only) with
# -j 1 and -j 2 — wall time, jobs per second, the scaling from one thread to two — and peak memory
# for N jobs against N/10, which must not grow with the number of jobs.
#   bash scripts/bench-campaign.sh [IWDSIM] [N] [N_SCALING]
set -euo pipefail
exe=${1:-build/release/src/iwdsim}
n=${2:-1000}
n_scaling=${3:-200}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
plan() {  # plan FILE SEEDS
  printf 'scenario: %s\nseeds: 1..%s\n' "$(pwd)/scenarios/paper-8x8-soil.yaml" "$2" > "$1"
}
run() {  # run NAME SEEDS THREADS: prints the campaign's summary lines
  plan "$work/$1.yaml" "$2"
  "$exe" campaign "$work/$1.yaml" -o "$work/$1" -j "$3" 2>/dev/null | grep -E "ran|peak"
}
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "== $n_scaling jobs, 1 thread";  run s1 "$n_scaling" 1 | tee "$work/s1.txt"
echo "== $n_scaling jobs, 2 threads"; run s2 "$n_scaling" 2 | tee "$work/s2.txt"
r1=$(grep -oE '[0-9.]+ jobs/s' "$work/s1.txt" | cut -d' ' -f1)
r2=$(grep -oE '[0-9.]+ jobs/s' "$work/s2.txt" | cut -d' ' -f1)
awk -v a="$r1" -v b="$r2" 'BEGIN { printf "scaling 1 -> 2 threads: %.2fx\n", b / a }'
echo "== $((n / 10)) jobs, 2 threads"; run m1 $((n / 10)) 2
echo "== $n jobs, 2 threads"; run m2 "$n" 2
