# Ablations of the paper's choices on the paper models: the Reeb-graph filter alpha, the feature
# threshold, scaffold triangles on/off, fast marching against the heat method for AGD, and every
# optimizer. Each variant changes one thing against `paper`.
#   featureatlas bench configs/ablations.yaml --out ablations.jsonl
#   featureatlas table ablations.jsonl            (layout summary: charts, stretch, packing, image error, time)
name: ablations
description: one-at-a-time ablations of the paper configuration
layout: summary
set:
  segmenter.name: feature
  parameterizer.name: scaffold
  parameterizer.metric: green-lagrange
  packer.name: grid
  quality.image_error.sizes: [128, 256]
meshes:
  - ../../shared/meshes/bunny.obj
  - ../../shared/meshes/cow.off
  - ../../shared/meshes/dinosaur_4k.obj
  - ../../shared/meshes/dragon.obj
  - ../../shared/meshes/buddha.obj
  - ../../shared/meshes/rabbit_lowpoly.off
variants:
  - {name: paper}
  - sweep: {segmenter.alpha: [1.01, 1.1, 1.3, 1.5]}
  - sweep: {segmenter.feature_threshold: [1.3, 1.4, 1.5]}
  - {name: no-scaffold, set: {parameterizer.scaffold: false}}
  - {name: heat-agd, set: {segmenter.agd.solver: heat}}
  - sweep: {parameterizer.optimizer: [random-line-search, parallel-newton, ceres]}
seeds: [1]
timeout: 1800
