# Issue 6's check over every shared mesh: the `feature` segmenter's charts unfolded from Floater's
# map by each optimizer of the `scaffold` parameterizer (Green-Lagrange at each chart's 3D area).
# Every optimizer must lower GL against the `floater` row, with no flipped or degenerate triangle.
# The two slow optimizers run a bounded number of sweeps (as in tests/unfolding_shared_test.cpp),
# so their rows show what a bounded budget reaches, not their converged figures.
#   featureatlas bench configs/optimizers.yaml --out optimizers.jsonl
#   featureatlas table optimizers.jsonl
name: optimizers
description: every optimizer against Floater's map on every shared mesh
layout: summary
set:
  segmenter.name: feature
  parameterizer.name: scaffold
  parameterizer.metric: green-lagrange
  packer.name: grid
  quality.image_error.enabled: false
meshes:
  - "../../shared/meshes/*.{obj,off,ply,stl}"
variants:
  - {name: floater, set: {parameterizer.name: floater}}
  - {name: projected-newton, set: {parameterizer.optimizer.name: projected-newton}}
  - {name: parallel-newton, set: {parameterizer.optimizer.name: parallel-newton}}
  - {name: random-line-search-30, set: {parameterizer.optimizer.name: random-line-search, parameterizer.optimizer.max_sweeps: 30}}
  - {name: ceres-2x20, set: {parameterizer.optimizer.name: ceres, parameterizer.optimizer.max_sweeps: 2, parameterizer.optimizer.iterations_per_round: 20}}
seeds: [1]
timeout: 600
