#!/usr/bin/env bash
# A time-bounded run of one libFuzzer target, as ctest runs it (docs/fuzzing.md):
#   run-fuzz.sh EXE SECONDS WORK DICT SEED_DIR...
# New inputs go to WORK (in the build tree, emptied first); the seed folders of the repository are
# only read (libFuzzer writes to its first corpus folder alone). A finding (crash, sanitizer
# report, leak, timeout, out-of-memory) makes libFuzzer exit non-zero and leaves the input in
# WORK.artifacts/ (crash-*, leak-*, timeout-*, oom-*).
set -euo pipefail
exe=$1 seconds=$2 work=$3 dict=$4
shift 4
seeds=()
for d in "$@"; do [[ -d $d ]] && seeds+=("$d"); done
rm -rf "$work" "$work.artifacts"
mkdir -p "$work" "$work.artifacts"
status=0
"$exe" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=16384 \
  -dict="$dict" -artifact_prefix="$work.artifacts/" -print_final_stats=1 \
  "$work" "${seeds[@]}" || status=$?
if ((status != 0)); then
  echo "run-fuzz: $(basename "$exe") found a problem; input(s):" >&2
  ls -l "$work.artifacts" >&2
  echo "copy the input to fuzz/crashes/ and see docs/fuzzing.md" >&2
fi
exit "$status"
