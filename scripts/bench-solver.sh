#!/usr/bin/env bash
# Solver throughput side by side (docs/performance.md §1): two iwdsim builds, runs interleaved so
# that both see the same machine load (this machine's absolute speed drifts). For the 200 s
# open-loop manoeuvre and the paper scenario (seed 1): the median over RUNS of the run loop's
# realtime factor (summary.json solver.realtime_factor) and of the whole process's (simulated
# time / wall time of `iwdsim run`), right-hand sides and steps per frame, rejected steps per
# accepted step; then NEW/BASE. With BASE_BENCH and NEW_BENCH (bench_solver of each build) also
# the Google Benchmark figures of both, one after the other.
#   scripts/bench-solver.sh BASE_EXE NEW_EXE [RUNS] [BASE_BENCH NEW_BENCH]
set -euo pipefail
base=$1 new=$2 runs=${3:-7}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); $runs interleaved runs each"
one() {  # one EXE SCENARIO TAG [options]: prints "process_rtf loop_rtf rhs/frame steps/frame rejected/step"
  local exe=$1 scenario=$2 tag=$3 t0 t1
  shift 3
  t0=$(date +%s%N)
  "$exe" run "$scenario" -o "$out/$tag" "$@" > /dev/null 2>&1
  t1=$(date +%s%N)
  python3 - "$out/$tag/summary.json" "$t0" "$t1" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
v = s["solver"]
sim = v["frames"] * 0.01
wall = (int(sys.argv[3]) - int(sys.argv[2])) / 1e9
print(f"{sim / wall:.1f} {v['realtime_factor']:.1f} {v['rhs_evals'] / v['frames']:.3f} "
      f"{v['steps'] / v['frames']:.3f} {v['rejected_steps'] / v['steps']:.4f}")
PY
}
compare() {  # compare NAME SCENARIO [options]
  local name=$1 scenario=$2
  shift 2
  : > "$out/b.txt"; : > "$out/n.txt"
  one "$base" "$scenario" warm "$@" > /dev/null
  for ((i = 0; i < runs; ++i)); do
    one "$base" "$scenario" b "$@" >> "$out/b.txt"
    one "$new" "$scenario" n "$@" >> "$out/n.txt"
  done
  python3 - "$name" "$out/b.txt" "$out/n.txt" <<'PY'
import statistics, sys
name = sys.argv[1]
rows = [[list(map(float, l.split())) for l in open(f)] for f in sys.argv[2:4]]
med = [[statistics.median(c) for c in zip(*r)] for r in rows]
lo = [[min(c) for c in zip(*r)] for r in rows]
hi = [[max(c) for c in zip(*r)] for r in rows]
print(f"\n{name}")
print("| build | whole process x real time | run loop x real time | rhs per frame | steps per frame | rejected per step |")
print("|---|---|---|---|---|---|")
for tag, m, a, b in zip(("base", "new"), med, lo, hi):
    print(f"| {tag} | {m[0]:.0f} ({a[0]:.0f}–{b[0]:.0f}) | {m[1]:.0f} ({a[1]:.0f}–{b[1]:.0f}) | {m[2]:.2f} | {m[3]:.3f} | {100 * m[4]:.1f} % |")
print(f"| new/base | {med[1][0] / med[0][0]:.2f} | {med[1][1] / med[0][1]:.2f} | {med[1][2] / med[0][2]:.2f} | {med[1][3] / med[0][3]:.2f} | |")
PY
}
compare "open-loop manoeuvre, 200 s (bench/scenarios/openloop-200s.yaml)" bench/scenarios/openloop-200s.yaml
compare "paper scenario, seed 1 (scenarios/paper-8x8-soil.yaml)" scenarios/paper-8x8-soil.yaml --seed 1 --set output.rate_hz=0
if [[ $# -ge 5 ]]; then
  for b in "$4" "$5"; do
    echo; echo "== $b"
    "$b" --benchmark_counters_tabular=true 2>/dev/null
  done
fi
