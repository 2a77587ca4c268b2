#!/usr/bin/env bash
# Renders one scene with `path` and with `bdpt` at the same settings, in one run, and prints
# samples per second and rays per second of each from lightpath's statistics block.
# Not a test: numbers depend on the machine and its load. Defaults: the Cornell box bench
# scene at 256x256, 64 spp, maxDepth 8, 2 threads.
#
#   tools/bench/bench_path_vs_bdpt.sh [-b build-dir] [-s scene.xml] [-n spp] [-d maxDepth] [-p threads]
#                                     [-r WxH] [-i "path bdpt"]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${here}/../../build"
scene="${here}/../../../shared/scenes/cornell-box/bench.xml"
spp=64 depth=8 threads=2 res=256x256 integrators="path bdpt"
while getopts "b:s:n:d:p:r:i:h" opt; do
  case "$opt" in
    b) build="$OPTARG" ;; s) scene="$OPTARG" ;; n) spp="$OPTARG" ;; d) depth="$OPTARG" ;;
    p) threads="$OPTARG" ;; r) res="$OPTARG" ;; i) integrators="$OPTARG" ;;
    *) sed -n '2,9p' "$0"; exit 2 ;;
  esac
done
exe="${build}/lightpath"
[[ -x "$exe" ]] || { echo "bench: no lightpath executable at $exe (use -b build-dir)" >&2; exit 2; }
[[ -f "$scene" ]] || { echo "bench: no scene file $scene (use -s)" >&2; exit 2; }
width="${res%x*}" height="${res#*x}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

printf "scene %s, %sx%s, %s spp, maxDepth %s, %s threads, %s\n" "$scene" "$width" "$height" "$spp" "$depth" "$threads" "$(date -u +%FT%TZ)"
printf "%-8s %10s %14s %14s %14s %12s\n" integrator "time [s]" "samples/s" "closest/s" "shadow/s" "Mrays/s"
for integ in $integrators; do
  log="$out/$integ.log"
  "$exe" -p "$threads" --seed 1 --no-progress -o "$out/$integ.exr" "$scene" -Dintegrator="$integ" \
    -Dspp="$spp" -DmaxDepth="$depth" -Dwidth="$width" -Dheight="$height" 2> "$log" > /dev/null
  # Statistics block: "render time  T s", "camera samples  N (R /s)", "rays  C closest-hit, S shadow (M M/s)"
  awk -v name="$integ" '
    /render time/    { t = $3 }
    /camera samples/ { gsub(/[()]/, "", $4); sps = $4 }
    /^  rays/        { closest = $2; shadow = $4; gsub(/[()]/, "", $6); mrays = $6 }
    END { printf "%-8s %10.2f %14.0f %14.0f %14.0f %12.3f\n", name, t, sps, closest / t, shadow / t, mrays }
  ' "$log"
done
