#!/usr/bin/env bash
# Installs the Debian 12 packages lightpath builds against, if any are missing. Idempotent.
# --sanitizer adds clang 14 and its runtimes (ASan, UBSan, libFuzzer) for the sanitizer build
# of tools/run-tests.sh.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libembree-dev libopenexr-dev libglm-dev libnanoflann-dev libpugixml-dev libtbb-dev
  libtinyobjloader-dev libstb-dev libjpeg62-turbo-dev zlib1g-dev libboost-dev libboost-program-options-dev libboost-math-dev
  libgtest-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  python3 python3-numpy python3-matplotlib
)
if [ "${1:-}" = --sanitizer ]; then
  packages+=(clang-14 libclang-rt-14-dev)
elif [ $# -gt 0 ]; then
  echo "usage: tools/install-deps.sh [--sanitizer]" >&2
  exit 2
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
