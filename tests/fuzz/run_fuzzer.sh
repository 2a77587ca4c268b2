#!/usr/bin/env bash
# Runs one libFuzzer target for a fixed time on a fresh corpus: the seeds of
# tests/fuzz/seeds/<target>/ plus the small files of ../shared/scenes of the target's formats.
# The corpus and any crash artifacts live in the build tree (<build>/fuzz/<target>/); nothing
# else is written, the seed folders and ../shared are only read.
# Usage: run_fuzzer.sh FUZZER TARGET SECONDS SOURCE_DIR BUILD_DIR
set -euo pipefail
fuzzer=$(realpath "$1") target=$2 seconds=$3 source_dir=$4 build_dir=$5
shared=${LIGHTPATH_SHARED:-$source_dir/../shared}
work=$build_dir/fuzz/$target
rm -rf "$work"
mkdir -p "$work/corpus"
cp "$source_dir/tests/fuzz/seeds/$target"/* "$work/corpus/"

# The shared files taken as seeds are those under 64 KiB; for images under 16 KiB, since a
# decoded texture of a few hundred KiB already slows the image target to tens of runs a second.
limit=-64k
case $target in
  scene_xml)  patterns=('*.xml') ;;
  obj)        patterns=('*.obj') ;;
  ply)        patterns=('*.ply') ;;
  serialized) patterns=('*.serialized') ;;
  bitmap)     patterns=('*.png' '*.jpg' '*.jpeg' '*.exr' '*.hdr') limit=-16k ;;
  *) echo "run_fuzzer.sh: unknown target '$target'" >&2; exit 2 ;;
esac
if [ -d "$shared/scenes" ]; then
  n=0
  for pattern in "${patterns[@]}"; do
    while IFS= read -r -d '' file; do
      install -m 644 "$file" "$work/corpus/shared-$n-$(basename "$file")"
      n=$((n + 1))
    done < <(find "$shared/scenes" -name "$pattern" -size "$limit" -print0 | sort -z)
  done
  echo "seeds: $(ls "$source_dir/tests/fuzz/seeds/$target" | wc -l) from tests/fuzz/seeds/$target, $n from $shared/scenes"
elif [ -n "${LIGHTPATH_REQUIRE_SHARED:-}" ] && [ "${LIGHTPATH_REQUIRE_SHARED}" != 0 ]; then
  echo "../shared not found at $shared and LIGHTPATH_REQUIRE_SHARED is set" >&2
  exit 1
else
  echo "seeds: tests/fuzz/seeds/$target only (../shared not found at $shared)"
fi

dict=()
[ -f "$source_dir/tests/fuzz/$target.dict" ] && dict=(-dict="$source_dir/tests/fuzz/$target.dict")
# 64 KiB inputs, 2 GiB of memory, 20 s per input: beyond any of these is a finding.
cd "$work"
export TMPDIR=$work  # the targets' scratch folder for their inputs (fuzz_input_file.h)
exec "$fuzzer" "${dict[@]}" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 -timeout=20 \
  -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus"
