#!/bin/sh
# The 2017 Bolt's stated estimates (vehicles/bolt-2017.yaml), each at 0.5× and 1.5×: how much
# the energy at the battery on UDDS (kWh/mi) changes (docs/validation.md, "Cross-check against
# FASTSim"). Usage: scripts/bolt-sensitivity.sh [IWDSIM] [CYCLE-SCENARIO]; prints a Markdown
# table. Each run ~5 s (Release, one core).
set -eu
iwdsim=${1:-build/release/src/iwdsim}
scenario=${2:-scenarios/trace-bolt-udds.yaml}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
kwh_mi() {  # kWh/mi at the battery and the time outside the band of a run with overrides "$@"
  "$iwdsim" run "$scenario" -o "$out/r" --set output.rate_hz=0 "$@" > /dev/null 2>&1
  python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); print("%.5f %.1f" % (s["battery"]["kwh_per_km"]*1.609344, s["drive_quality"]["time_outside_band_s"]))' "$out/r/summary.json"
}
set -- "yaw_inertia_kgm2 2495" "axles.0.track_m 1.5" "axles.1.track_m 1.5" \
  "tyre.patch_length_m 0.15" "tyre.sigma0 0.04" "axles.0.brake_max_torque_nm 2000" \
  "axles.1.brake_max_torque_nm 1000" "steering.ratio 15" \
  "tyre.v_min_mps 1" "tyre.turning_m0_factor 0.3" "motor.regen_omega_eps_radps 1"
base=$(kwh_mi | cut -d' ' -f1)
echo "base: $base kWh/mi"
echo "| estimate | value | 0.5× [kWh/mi] | change | 1.5× [kWh/mi] | change |"
echo "|---|---|---|---|---|---|"
for kv in "$@"; do
  key=${kv% *}
  val=${kv#* }
  lo=$(python3 -c "print($val*0.5)")
  hi=$(python3 -c "print($val*1.5)")
  a=$(kwh_mi --set "vehicle.$key=$lo" | cut -d' ' -f1)
  b=$(kwh_mi --set "vehicle.$key=$hi" | cut -d' ' -f1)
  python3 -c "
base,a,b=$base,$a,$b
print('| \`$key\` | $val | %.5f | %+.2f %% | %.5f | %+.2f %% |' % (a, 100*(a/base-1), b, 100*(b/base-1)))"
done
