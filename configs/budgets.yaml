# The trade-off between stretch and seams that the distortion budget (segmenter.max_stretch, T) and
# the chart budget (segmenter.max_charts, N) control (docs/unfolding.md, "Distortion and chart
# budgets"), on the paper's five models. `base` is the paper's pipeline (no budget); each T splits
# every chart above it; N merges neighbouring charts down to N (28: the paper's Buddha); the last
# variant holds both.
#   featureatlas bench configs/budgets.yaml --out budgets.jsonl
#   featureatlas table budgets.jsonl --format markdown        # charts, GL, image RMS, seam length
#   /usr/bin/python3 bench/budget_figure.py budgets.jsonl bench/figures/budget_tradeoff.png
# Only the image error at 128 and 256 texels is measured (PEERS.md's sizes).
name: budgets
description: stretch against charts and seams under the distortion and chart budgets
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
variants:
  - {name: base}
  - {sweep: {segmenter.max_stretch: [0.6, 0.5, 0.4, 0.3, 0.2]}}
  - {sweep: {segmenter.max_charts: [10, 28]}}
  - {sweep: {segmenter.max_stretch: [0.5], segmenter.max_charts: [28]}}
seeds: [1]
timeout: 900
