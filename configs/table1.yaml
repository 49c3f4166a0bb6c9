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
# Base configuration: the built-in configs/paper.yaml. Stated here so the table does not change
# if the defaults do.
set:
  segmenter.name: feature
  parameterizer.name: scaffold
  parameterizer.metric: green-lagrange
meshes:
  - "../../shared/meshes/*.{obj,off,ply,stl}"
seeds: [1]
repetitions: 1
timeout: 1800
