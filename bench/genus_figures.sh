#!/usr/bin/env bash
# The closing figures of genus reduction (issue 4) on the shared meshes of genus > 0: genus, number
# of cuts, total cut length / sqrt(surface area), how many cuts needed a fallback, and the time,
# from `featureatlas reeb MESH -o DIR --cuts` (AGD with 64 fast-marching sources, alpha = 1.1).
# Prints one Markdown table row per mesh. Usage:
#   bash bench/genus_figures.sh [build/apps/featureatlas] [mesh ...]
set -euo pipefail
cli=${1:-build/apps/featureatlas}
shift || true
meshes=("$@")
[ ${#meshes[@]} -eq 0 ] && meshes=(tiny_torus.obj torus.obj double_torus.obj 3holes.off eight.off knot.obj
  dragon.obj buddha.obj fertility.off kitten.off rocker_arm.obj plate_holes.stl kitten_106k.obj
  featuretype.stl eight_hole.off hand_zero_area.obj)
here=$(cd "$(dirname "$0")/.." && pwd)
shared="$here/../shared/meshes"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| mesh | faces | genus | cuts | cut length / √area | ρ from tree-cotree | γ = ρ | γ shortened at r | genus reduction s | AGD s |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for mesh in "${meshes[@]}"; do
  "$cli" reeb "$shared/$mesh" -o "$out/$mesh" --cuts --quiet
  python3 - "$mesh" "$out/$mesh/reeb.json" <<'PY'
import json, sys
mesh, path = sys.argv[1:3]
r = json.load(open(path))
genus = sum(c["genus"] for c in r["components"])
cuts = r["cuts"]
tree_cotree = sum(1 for c in cuts if not c["basis_from_reeb_graph"])
basis_loop = sum(1 for c in cuts if not c["from_fronts"])
shortened = sum(1 for c in cuts if c["shortened"])
t = r["timing"]
print(f"| {mesh} | {r['faces']} | {genus} | {len(cuts)} | {r['total_cut_length_over_sqrt_area']:.3f} | "
      f"{tree_cotree} | {basis_loop} | {shortened} | {t['genus_reduction_seconds']:.2f} | {t['agd_seconds']:.2f} |")
PY
done
