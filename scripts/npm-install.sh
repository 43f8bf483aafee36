#!/usr/bin/env bash
# Installs the report's front-end packages (scripts/report-js/package-lock.json) into a build
# directory, so that the build can inline echarts into report.html and the browser test can use
# playwright-core. Called by the build (cmake/report_js.cmake); never at run time.
# Usage: npm-install.sh DEST_DIR   (DEST_DIR/node_modules is created or refreshed)
set -euo pipefail
src="$(cd "$(dirname "$0")/report-js" && pwd)"
dest="$1"
mkdir -p "$dest"
if ! command -v npm >/dev/null; then
  echo "npm-install: npm not found; installing Debian's npm" >&2
  SUDO=""; if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; fi
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends npm
fi
cp "$src/package.json" "$src/package-lock.json" "$dest/"
cd "$dest"
# --ignore-scripts: no package may run code at install; playwright-core downloads no browser.
npm ci --ignore-scripts --no-audit --no-fund --loglevel=error
touch "$dest/node_modules/.iwdsim-stamp"
