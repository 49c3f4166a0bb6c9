# "Optimized for" against "measured in" (issue 19): the paper's five models unfolded five times,
# each time minimizing another stretch metric, and every atlas measured in all five (after the
# global scale of eq. 16, as every reported figure). ARAP has no closed form under a uniform scale,
# so its row is minimized at `scale: absolute` (each chart at the size of Floater's disk, which has
# the chart's 3D area); the other rows at `surface-area`, the default.
#   featureatlas bench configs/metric_matrix.yaml --out metric_matrix.jsonl
#   /usr/bin/python3 bench/metric_matrix.py metric_matrix.jsonl   # the 5 × 5 table of means
name: metric_matrix
description: each stretch metric minimized, every one measured
layout: summary
set:
  segmenter.name: feature
  parameterizer.name: scaffold
  parameterizer.optimizer.name: projected-newton
  packer.name: grid
  quality.image_error.enabled: false
  quality.stretch_metrics: [green-lagrange, sander-l2, symmetric-dirichlet, conformal-mips, arap]
meshes:
  - ../../shared/meshes/bunny.obj
  - ../../shared/meshes/cow.off
  - ../../shared/meshes/dinosaur_4k.obj
  - ../../shared/meshes/dragon.obj
  - ../../shared/meshes/buddha.obj
variants:
  - {name: green-lagrange, set: {parameterizer.metric: green-lagrange}}
  - {name: sander-l2, set: {parameterizer.metric: sander-l2}}
  - {name: symmetric-dirichlet, set: {parameterizer.metric: symmetric-dirichlet}}
  - {name: conformal-mips, set: {parameterizer.metric: conformal-mips}}
  - {name: arap, set: {parameterizer.metric: arap, parameterizer.scale: absolute}}
seeds: [1]
timeout: 1800
