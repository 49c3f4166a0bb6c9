#!/usr/bin/env bash
# Stretch and time of patch unfolding on the shared meshes: GL mean E and Sander L2 (README,
# "Stretch figures") after Floater's map and after each optimizer of the `scaffold` parameterizer
# (scaffold on, Floater initial map). Prints one Markdown table row per mesh and variant.
#   bash bench/unfolding_figures.sh [build/apps/featureatlas] [mesh ...]
# Environment:
#   FIGURES_MODE=disk-cut (default): configs/baseline.yaml, every mesh cut into one disk by
#     `disk-cut`, shelf packing;
#   FIGURES_MODE=feature: configs/paper.yaml, the `feature` segmenter's charts, grid packing.
#   FIGURES_VARIANTS="floater projected-newton ...": which rows (default: floater and every
#     optimizer with Green-Lagrange; `sander:<optimizer>` optimizes Sander's L2 instead,
#     `absolute:<optimizer>` optimizes Green-Lagrange at the absolute scale, not at each chart's
#     3D area).
set -euo pipefail
cli=${1:-build/apps/featureatlas}
shift || true
meshes=("$@")
[ ${#meshes[@]} -eq 0 ] && meshes=(bunny.obj cow.off dinosaur_4k.obj dragon.obj buddha.obj)
here=$(cd "$(dirname "$0")/.." && pwd)
shared="$here/../shared/meshes"
mode=${FIGURES_MODE:-disk-cut}
case "$mode" in
  disk-cut) config="$here/configs/baseline.yaml" ;;
  feature) config="$here/configs/paper.yaml" ;;
  *) echo "FIGURES_MODE must be disk-cut or feature, not '$mode'" >&2; exit 2 ;;
esac
read -r -a variants <<< "${FIGURES_VARIANTS:-floater random-line-search parallel-newton projected-newton ceres}"
out=$(mktemp -d)
echo "| mesh | variant | charts | GL mean E | Sander L2 | flipped | warnings | parameterize s (wall) | process CPU s |"
echo "|---|---|---|---|---|---|---|---|---|"
for mesh in "${meshes[@]}"; do
  for variant in "${variants[@]}"; do
    sets=(--set quality.image_error.enabled=false)
    metric=green-lagrange
    scale=surface-area
    optimizer=$variant
    if [[ "$variant" == sander:* ]]; then
      metric=sander-l2
      optimizer=${variant#sander:}
    elif [[ "$variant" == absolute:* ]]; then
      scale=absolute
      optimizer=${variant#absolute:}
    fi
    if [ "$variant" = floater ]; then
      sets+=(--set parameterizer.name=floater)
    else
      sets+=(--set parameterizer.name=scaffold --set parameterizer.metric=$metric
             --set parameterizer.scale=$scale --set parameterizer.optimizer.name="$optimizer")
    fi
    /usr/bin/time -f "%U %S" -o "$out/time" "$cli" unwrap "$shared/$mesh" -o "$out/atlas.obj" \
      --config "$config" "${sets[@]}" --threads 2 --quiet --report "$out/report.json"
    python3 - "$mesh" "$variant" "$out/report.json" "$out/time" <<'PY'
import json, sys
mesh, variant, report, timing = sys.argv[1:5]
r = json.load(open(report))
s = r["stretch"]
user, system = map(float, open(timing).read().split()[-2:])
print(f"| {mesh} | {variant} | {r['charts']} | {s['gl_mean_E']:.3f} | {s['sander_L2']:.3f} | {s['flipped']} | "
      f"{len(r.get('parameterize_warnings', []))} | {r['stage_seconds']['parameterize']:.2f} | {user + system:.2f} |")
PY
  done
done
rm -rf "$out"
