#!/usr/bin/env bash
# Writes every output the shipped inputs give, so that two builds can be compared byte for byte
# (a refactoring must keep them; docs/architecture.md, "Keeping the bytes"):
#   bash scripts/same-bytes.sh IWDSIM OUT        run, campaign, size and route --xodr into OUT
#   bash scripts/same-bytes.sh --compare A B     cmp every file of A with B; summaries compared
#                                                without their wall-time fields
# The campaign and the sizing use the shipped plans with fewer seeds (the same keys otherwise),
# so that a comparison takes about a minute.
set -euo pipefail

if [[ ${1:-} == --compare ]]; then
  a=$2 b=$3 bad=0 n=0
  strip() {  # JSON without the fields that measure wall time
    python3 -c '
import json, sys
def walk(v):
    if isinstance(v, dict):
        return {k: walk(x) for k, x in v.items()
                if not any(w in k for w in ("wall", "elapsed", "realtime", "jobs_per_s"))}
    if isinstance(v, list):
        return [walk(x) for x in v]
    return v
print(json.dumps(walk(json.load(open(sys.argv[1]))), indent=1, sort_keys=True))' "$1"
  }
  while IFS= read -r f; do
    n=$((n + 1))
    if [[ ! -f "$b/$f" ]]; then echo "missing in $b: $f"; bad=1; continue; fi
    case "$f" in
      *summary.json | *campaign.json | *sizing.json | *manifest.json | *campaign-state.json)
        if [[ "$f" == *manifest.json ]]; then continue; fi  # holds the others' hashes
        if ! diff -q <(strip "$a/$f") <(strip "$b/$f") > /dev/null; then
          echo "differs: $f"; diff <(strip "$a/$f") <(strip "$b/$f") | head -5; bad=1
        fi ;;
      *timing.csv) ;;  # wall times of the jobs
      *.html) ;;  # the reports embed the summaries, wall times and all: compared below
      *)
        if ! cmp -s "$a/$f" "$b/$f"; then echo "differs: $f"; bad=1; fi ;;
    esac
  done < <(cd "$a" && find . -type f | sort)
  # A report differs only where it embeds a wall time: compare with those numbers masked.
  while IFS= read -r f; do
    if ! diff -q <(sed -E 's/"(wall|elapsed|realtime)[a-z_]*": ?[0-9.e+-]+/W/g' "$a/$f") \
      <(sed -E 's/"(wall|elapsed|realtime)[a-z_]*": ?[0-9.e+-]+/W/g' "$b/$f") > /dev/null; then
      echo "differs: $f"; bad=1
    fi
  done < <(cd "$a" && find . -name '*.html' | sort)
  echo "same-bytes: $n files compared, $([[ $bad == 0 ]] && echo "all the same" || echo "DIFFERENCES")"
  exit $bad
fi

exe=$(realpath "$1")
out=$2
root=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$out"
mkdir -p "$out/plans"
cd "$root"
for s in scenarios/*.yaml; do
  name=$(basename "$s" .yaml)
  case "$name" in campaign-* | size-*) continue ;; esac
  "$exe" run "$s" -o "$out/run-$name" > /dev/null
done
"$exe" run bench/scenarios/openloop-200s.yaml -o "$out/run-openloop-200s" > /dev/null
sed -e "s|^scenario: .*|scenario: $root/scenarios/paper-8x8-soil.yaml|" -e 's|^seeds: .*|seeds: 1..2|' \
  scenarios/campaign-paper-8x8.yaml > "$out/plans/campaign.yaml"
"$exe" campaign "$out/plans/campaign.yaml" -o "$out/campaign" -j 2 --keep-runs > /dev/null
sed -e "s|^scenario: .*|scenario: $root/scenarios/paper-8x8-soil.yaml|" -e 's|^seeds: .*|seeds: 1..3|' \
  scenarios/size-paper-8x8-coolant.yaml > "$out/plans/size.yaml"
"$exe" size "$out/plans/size.yaml" -o "$out/size" -j 2 > /dev/null
for r in roads/*.yaml; do
  name=$(basename "$r" .yaml)
  "$exe" route --road "$name" --length-m 3000 --seed 7 -o "$out/route-$name.csv" \
    --xodr "$out/route-$name.xodr" > /dev/null
done
rm -rf "$out/plans"
echo "same-bytes: outputs in $out"
