# The paper's Table I: every shared mesh segmented by the `feature` segmenter and unfolded with
# scaffold triangles and the Green-Lagrange metric (the paper's configuration).
#   featureatlas bench configs/table1.yaml --out table1.jsonl
#   featureatlas table table1.jsonl --format markdown
# Columns: #polygons, #patches, stretch (Green-Lagrange), patch creation time, patch unfolding time.
# The robustness meshes of the shared set are included: how each ends (repaired, or a clear error)
# is part of the result.
name: table1
description: Table I - average stretch (Green-Lagrange) and times of patch creation and unfolding
layout: table1
# Base configuration: the built-in configs/paper.yaml; the paper's stages are named here so the
# table does not change with the defaults. Table I has no image error: it is not measured.
set:
  segmenter.name: feature
  parameterizer.name: scaffold
  parameterizer.metric: green-lagrange
  packer.name: grid
  quality.image_error.enabled: false
meshes:
  - "../../shared/meshes/*.{obj,off,ply,stl}"
seeds: [1]
repetitions: 1
timeout: 1800
