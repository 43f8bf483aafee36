#!/usr/bin/env bash
# Real-time soak of `iwdsim drive` (docs/drive.md, Soak benchmark): the automatic driver at the
# controls for SOAK_S wall seconds at 1x, under Xvfb with Mesa's llvmpipe (software GL), on a
# route long enough not to end. Prints the pacing and drawing figures (drive --stats).
#   scripts/drive-soak.sh IWDSIM [SOAK_S=600] [WIDTH=1280] [HEIGHT=720]
set -euo pipefail
iwdsim=${1:?usage: drive-soak.sh IWDSIM [SOAK_S] [WIDTH] [HEIGHT]}
soak_s=${2:-600}
width=${3:-1280}
height=${4:-720}
here=$(cd "$(dirname "$0")/.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "soak: ${soak_s} s of driving at 1x, ${width}x${height}, $(nproc) cores, $(uname -m)," \
  "GL: llvmpipe under Xvfb"
LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 $((width + 100))x$((height + 100))x24" \
  "$iwdsim" drive "$here/scenarios/paper-8x8-soil.yaml" -o "$out/run" --autopilot \
  --set route.length_m=20000 --set stop.distance_m=20000 --width "$width" --height "$height" \
  --quit-at-s "$soak_s" --stats "$out/stats.json" > "$out/log.txt"
cat "$out/log.txt"
python3 - "$out/stats.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(f"late physics frames     {j['late_frames']} of {j['physics_frames']} "
      f"(resyncs {j['resyncs']}, max lag {j['max_lag_ms']:.1f} ms)")
print(f"render time per picture median {j['render_ms_median']:.1f} ms, "
      f"p99 {j['render_ms_p99']:.1f} ms, max {j['render_ms_max']:.1f} ms; "
      f"{j['render_hz']:.1f} pictures/s drawn")
print(f"physics time per frame  median {1e3 * j['physics_ms_median']:.0f} us, "
      f"p99 {1e3 * j['physics_ms_p99']:.0f} us")
print(f"CPU share               {100 * j['cpu_share_of_one_core']:.0f} % of one core "
      f"(process, all threads)")
print(f"start to first picture  {j['first_frame_s']:.2f} s")
print(f"peak RSS                {j['max_rss_mb']:.0f} MB")
PY
