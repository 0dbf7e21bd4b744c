#!/usr/bin/env bash
# Installs what grainlab builds and tests with, skipping what is already present: Debian
# packages (with sudo when not root), then the report page's npm packages (web/, npm ci from
# the committed package-lock.json). Safe to run repeatedly.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  g++ cmake make pkg-config
  libgtest-dev    # unit and verification tests (GoogleTest, registered with ctest)
  libcli11-dev    # command-line parsing of grainlab and grainlab-bench
  libfmt-dev      # formatting of reports, progress and error messages
  zlib1g-dev      # gzip-compressed packings (*.xyzr.gz) and compressed VTK snapshots
  libtomlplusplus-dev # scenario files (TOML) and saved specimens
  libeigen3-dev   # clump templates: principal axes of the inertia tensor (symmetric eigen-solver)
  libnlopt-cxx-dev # calibration: the derivative-free optimiser (BOBYQA) of grainlab calibrate
  nlohmann-json3-dev # calibration: reading the candidate runs' summary.json and its journal
  python3-meshio  # test: an independent reader of the VTK snapshots
  chromium        # test: the report page in a headless browser
  clang libclang-rt-14-dev libomp-dev # test: sanitizers and the readers' fuzzing (libFuzzer)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
# Node.js and npm bundle the report page at build time; any installation of them will do.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all Debian packages present"
else
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
      echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1
    fi
  fi
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# chart.js, three.js and esbuild for the report page; playwright-core and pngjs for its test.
if [ ! -f web/node_modules/.package-lock.json ] ||
   [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
  echo "setup: installing the report page's npm packages (web/)"
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
else
  echo "setup: npm packages present"
fi
