#!/usr/bin/env bash
# Installs the Debian 12 packages TASP Studio needs to build and test, by name.
# Only what is missing is installed; safe to run again. Needs root (uses sudo
# when not root).
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache git
  # clang + compiler-rt give the libFuzzer target and the clang-format check
  clang libclang-rt-14-dev clang-format
  # libraries
  libgtest-dev libgmock-dev   # unit tests (GoogleTest)
  libcli11-dev                # command-line parsing for `tasp`
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
