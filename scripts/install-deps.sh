#!/usr/bin/env bash
# Installs every Debian 12 package that iwdsim's build, tests and demo need. Idempotent:
# packages already present are skipped, so a second run costs one dpkg query.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git clang-format
  libsundials-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libpugixml-dev libssl-dev libgtest-dev libgmock-dev libbenchmark-dev
  libboost-dev openmpi-bin libopenmpi-dev
  libproj-dev libcerf-dev
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-scipy
  python3-matplotlib
)
# Extra packages for the report's browser test, added by later capabilities.
if [[ -f "$(dirname "$0")/extra-packages.txt" ]]; then
  mapfile -t extra < <(grep -v '^#' "$(dirname "$0")/extra-packages.txt" | grep -v '^$')
  packages+=("${extra[@]}")
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
