#!/usr/bin/env bash
# Stretch and time of patch unfolding on the shared meshes: GL mean E and Sander L2 (README,
# "Stretch figures") after Floater's map and after each optimizer of the `scaffold` parameterizer
# (Green-Lagrange, scaffold on), every chart cut by the `disk-cut` baseline, shelf packing.
# Prints one Markdown table row per mesh and parameterizer. Usage:
#   bash bench/unfolding_figures.sh [build/apps/featureatlas] [mesh ...]
set -euo pipefail
cli=${1:-build/apps/featureatlas}
shift || true
meshes=("$@")
[ ${#meshes[@]} -eq 0 ] && meshes=(bunny.obj cow.off dinosaur_4k.obj dragon.obj buddha.obj)
here=$(cd "$(dirname "$0")/.." && pwd)
shared="$here/../shared/meshes"
out=$(mktemp -d)
echo "| mesh | parameterizer | charts | GL mean E | Sander L2 | flipped | parameterize s (wall) | process CPU s |"
echo "|---|---|---|---|---|---|---|---|"
for mesh in "${meshes[@]}"; do
  for variant in floater random-line-search parallel-newton projected-newton ceres; do
    sets=(--set quality.image_error.enabled=false)
    if [ "$variant" = floater ]; then
      sets+=(--set parameterizer.name=floater)
    else
      sets+=(--set parameterizer.name=scaffold --set parameterizer.metric=green-lagrange
             --set parameterizer.optimizer.name="$variant")
    fi
    /usr/bin/time -f "%U %S" -o "$out/time" "$cli" unwrap "$shared/$mesh" -o "$out/atlas.obj" \
      --config "$here/configs/baseline.yaml" "${sets[@]}" --threads 2 --quiet --report "$out/report.json"
    python3 - "$mesh" "$variant" "$out/report.json" "$out/time" <<'PY'
import json, sys
mesh, variant, report, timing = sys.argv[1:5]
r = json.load(open(report))
s = r["stretch"]
user, system = map(float, open(timing).read().split()[-2:])
print(f"| {mesh} | {variant} | {r['charts']} | {s['gl_mean_E']:.3f} | {s['sander_L2']:.3f} | {s['flipped']} | "
      f"{r['stage_seconds']['parameterize']:.2f} | {user + system:.2f} |")
PY
  done
done
rm -rf "$out"
