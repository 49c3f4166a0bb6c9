# The paper's Table II: the same segmentation unfolded twice, the optimizer guided once by
# Sander's L2 stretch and once by Green-Lagrange. Columns: stretch in Sander's metric and in
# Green-Lagrange after each, packing ratio after each, and the image error at 128² and 256² as
# the percent difference of Sander's over Green-Lagrange's.
#   featureatlas bench configs/table2.yaml --out table2.jsonl
#   featureatlas table table2.jsonl --layout table2
name: table2
description: Table II - Sander's metric against Green-Lagrange for guiding the optimization
layout: table2
set:
  segmenter.name: feature
  parameterizer.name: scaffold
  packer.name: grid
  quality.image_error.sizes: [128, 256]
meshes:
  - "../../shared/meshes/*.{obj,off,ply,stl}"
variants:
  - {name: sander, set: {parameterizer.metric: sander-l2}}
  - {name: green-lagrange, set: {parameterizer.metric: green-lagrange}}
seeds: [1]
timeout: 1800
