#!/usr/bin/env bash
# Installs the Debian packages grainlab builds with, skipping those already present.
# Uses sudo when not run as root. Safe to run repeatedly.
set -euo pipefail

packages=(
  g++ cmake make pkg-config
  libgtest-dev    # unit and verification tests (GoogleTest, registered with ctest)
  libcli11-dev    # command-line parsing of grainlab and grainlab-bench
  libfmt-dev      # formatting of reports, progress and error messages
  zlib1g-dev      # reading gzip-compressed packings (*.xyzr.gz)
  libtomlplusplus-dev # scenario files (TOML) and saved specimens
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all build dependencies present"
  exit 0
fi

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
