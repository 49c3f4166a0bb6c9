#!/usr/bin/env bash
# Runs every Google Benchmark target (bench/*_bench.cpp) and writes one JSON file per target to
# bench/results/<target>.json. Builds the targets first (Release, build/ or $BUILD_DIR).
#   bash bench/run_all.sh [--filter REGEX] [extra --benchmark_* flags]
# --filter selects targets by name (e.g. --filter 'agd|packing'); other flags go to every target.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${BUILD_DIR:-build}"
filter="."
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --filter) filter="$2"; shift 2 ;;
    *) extra+=("$1"); shift ;;
  esac
done
mapfile -t targets < <(ls bench/*_bench.cpp 2>/dev/null | xargs -r -n1 basename | sed 's/\.cpp$//' | grep -E "$filter" || true)
if [ ${#targets[@]} -eq 0 ]; then
  echo "run_all.sh: no bench/*_bench.cpp target matches '$filter'" >&2
  exit 1
fi
[ -f "$build_dir/CMakeCache.txt" ] || cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j2 --target "${targets[@]}"
mkdir -p bench/results
status=0
for target in "${targets[@]}"; do
  binary="$build_dir/bench/$target"
  echo "== $target" >&2
  if ! "$binary" --benchmark_out="bench/results/$target.json" --benchmark_out_format=json "${extra[@]}"; then
    echo "run_all.sh: $target failed" >&2
    status=1
  fi
done
echo "run_all.sh: results in bench/results/" >&2
exit $status
