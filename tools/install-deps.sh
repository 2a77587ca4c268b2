#!/usr/bin/env bash
# Installs the Debian 12 packages lightpath builds against, if any are missing. Idempotent.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libembree-dev libopenexr-dev libglm-dev libnanoflann-dev libpugixml-dev libtbb-dev
  libtinyobjloader-dev libstb-dev zlib1g-dev libboost-dev libboost-program-options-dev libboost-math-dev
  libgtest-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib
)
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
