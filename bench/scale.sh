#!/usr/bin/env bash
# The scale benchmark: times every stage of `featureatlas unwrap` (image error off) on one shape at
# growing resolutions, with peak resident memory, and fits the log-log slope of each stage.
#
#   bash bench/scale.sh [--runs N] [--series kitten,dragon] [--sizes K] [--cache DIR] [--out DIR]
#                       [--binary PATH]
#
# Series (from ../shared/meshes; Loop-subdivided copies are made by `featureatlas subdivide` into
# the cache folder, never committed):
#   kitten: kitten.off (20k faces), kitten_106k.obj, kitten_106k ×4 (425k), ×16 (1.7M)
#   dragon: dragon.obj (20k), dragon_100k.ply, dragon_100k ×4 (400k), ×16 (1.6M)
# Without ../shared: bunny: data/bunny.obj (10k) and its ×4, ×16, ×64 copies.
# --sizes K (default 4) keeps the K smallest of each series. Each mesh runs N times (default 3),
# meshes alternating within each round, so that a slow minute of a shared machine spreads over all
# sizes. Peak memory comes from GNU time (Debian package `time`). Writes OUT/runs.jsonl (one record per run),
# OUT/scale.md (medians, slopes) and OUT/scale.png (log-log plot, when matplotlib is installed:
# apt-get install python3-matplotlib).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
runs=3
series="kitten,dragon"
sizes=4
cache="${XDG_CACHE_HOME:-$HOME/.cache}/featureatlas/scale"
out="$root/bench/scale"
binary="$root/build/apps/featureatlas"
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --series) series="$2"; shift 2 ;;
    --sizes) sizes="$2"; shift 2 ;;
    --cache) cache="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --binary) binary="$2"; shift 2 ;;
    *) echo "bench/scale.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ -x "$binary" ] || { echo "bench/scale.sh: no binary at $binary (bash scripts/build.sh)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "bench/scale.sh: needs GNU time (apt-get install time)" >&2; exit 2; }
shared="$root/../shared/meshes"
# Debian's interpreter, where python3-matplotlib installs (a python3 earlier on PATH may lack it).
python=python3
[ -x /usr/bin/python3 ] && python=/usr/bin/python3
mkdir -p "$cache" "$out"

subdivided() {  # subdivided SOURCE LEVELS NAME: the cached Loop subdivision of SOURCE (made if needed)
  local path="$cache/$3.ply"
  [ "$in_series" -ge "$sizes" ] || [ -f "$path" ] || "$binary" --quiet subdivide "$1" -o "$path" --levels "$2"
  echo "$path"
}
meshes=()
in_series=0
add() {  # add NAME PATH: the next size of the current series, while fewer than --sizes are taken
  in_series=$((in_series + 1))
  [ "$in_series" -le "$sizes" ] && meshes+=("$1 $2")
  return 0
}
if [ -d "$shared" ]; then
  IFS=, read -ra names <<< "$series"
  for s in "${names[@]}"; do
    in_series=0
    case "$s" in
      kitten)
        add kitten_20k "$shared/kitten.off"
        add kitten_106k "$shared/kitten_106k.obj"
        add kitten_425k "$(subdivided "$shared/kitten_106k.obj" 1 kitten_425k)"
        add kitten_1.7M "$(subdivided "$shared/kitten_106k.obj" 2 kitten_1.7M)" ;;
      dragon)
        add dragon_20k "$shared/dragon.obj"
        add dragon_100k "$shared/dragon_100k.ply"
        add dragon_400k "$(subdivided "$shared/dragon_100k.ply" 1 dragon_400k)"
        add dragon_1.6M "$(subdivided "$shared/dragon_100k.ply" 2 dragon_1.6M)" ;;
      *) echo "bench/scale.sh: unknown series '$s' (kitten, dragon)" >&2; exit 2 ;;
    esac
  done
else
  add bunny_10k "$root/data/bunny.obj"
  add bunny_40k "$(subdivided "$root/data/bunny.obj" 1 bunny_40k)"
  add bunny_160k "$(subdivided "$root/data/bunny.obj" 2 bunny_160k)"
  add bunny_640k "$(subdivided "$root/data/bunny.obj" 3 bunny_640k)"
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
: > "$out/runs.jsonl"
for ((r = 1; r <= runs; ++r)); do
  for entry in "${meshes[@]}"; do
    read -r name path <<< "$entry"
    /usr/bin/time -f "%M" -o "$work/peak_kb" "$binary" --quiet unwrap "$path" -o "$work/atlas.obj" \
      --report "$work/report.json" --set quality.image_error.enabled=false 2> "$work/stderr" ||
      { echo "bench/scale.sh: $name failed:" >&2; cat "$work/stderr" >&2; exit 1; }
    "$python" "$root/bench/scale_report.py" record "$name" "$path" "$r" "$(tail -1 "$work/peak_kb")" \
      "$work/report.json" >> "$out/runs.jsonl"
    echo "bench/scale.sh: round $r, $name done" >&2
  done
done
"$python" "$root/bench/scale_report.py" summarize "$out/runs.jsonl" "$out"
