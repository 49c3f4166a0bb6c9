#!/bin/bash
# Segment-stage speed of two builds on the same meshes, alternating them: process CPU seconds
# (perf's task-clock, both threads), the report's segmentation seconds per stage, and whether the
# two segment PLYs are the same bytes.
#   bench/segment_speed.sh OLD_BINARY NEW_BINARY ROUNDS THREADS MESH...
set -euo pipefail
old=$1 new=$2 rounds=$3 threads=$4
shift 4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for mesh in "$@"; do
  name=$(basename "${mesh%.*}")
  for _ in $(seq "$rounds"); do
    for which in old new; do
      binary=$old
      [ "$which" = new ] && binary=$new
      cpu=$(perf stat -x, -e task-clock "$binary" --threads "$threads" segment "$mesh" -o "$work/$which.ply" \
              --report "$work/$which.json" 2>&1 >/dev/null | grep task-clock | cut -d, -f1)
      python3 - "$name" "$which" "$cpu" "$work/$which.json" <<'PY'
import json, sys
name, which, cpu, path = sys.argv[1:]
report = json.load(open(path))
first = report['components'][0]
stage = lambda key: first.get('seconds_' + key, 0.0)
total = sum(c.get('seconds', 0.0) for c in report['components'])
print(f"{name:14s} {which}  cpu {float(cpu) / 1000:6.2f} s  segment {total:6.3f} s  agd {stage('agd'):.3f}"
      f"  genus {stage('genus_reduction'):.3f}  features {stage('feature_identification'):.3f}"
      f"  patches {stage('patch_creation'):.3f}  charts {report['charts']}")
PY
    done
    cmp -s "$work/old.ply" "$work/new.ply" && echo "$name: same bytes" || echo "$name: DIFFERENT"
  done
done
