# Table II as a controlled, repeated comparison (issue 19): the same segmentation unfolded twice,
# guided once by Sander's L2 stretch and once by Green-Lagrange, with projected Newton and with the
# paper's own random line search; the image error at equal texel density (each size N puts N²
# texels on the charts, whatever the packing: docs/image_error.md), so the metric is not confounded
# with how densely the charts pack; one packer with one setting for every variant; three seeds,
# each reaching the AGD sources' start (so each seed is a slightly different segmentation, shared
# by the four variants) and the line search's directions (the report's `seed_reaches`).
#   featureatlas bench configs/table2_controlled.yaml --out table2_controlled.jsonl
#   featureatlas table table2_controlled.jsonl --layout compare --baseline pn-gl
#   featureatlas table table2_controlled.jsonl --layout compare --baseline rls-gl
#   featureatlas table table2_controlled.jsonl --layout compare --baseline pn-gl --format csv -o c.csv
#   /usr/bin/python3 bench/compare_plot.py c.csv compare.png
name: table2_controlled
description: Table II - Sander against Green-Lagrange, two optimizers, equal texel density, three seeds
layout: compare
set:
  segmenter.name: feature
  segmenter.agd.start: seeded
  parameterizer.name: scaffold
  packer: {name: grid, resolution: 1024, gutter: 2, rotation: free, chart_scale: uniform, orders: 3}
  quality.image_error.sizes: [128, 256]
  quality.image_error.normalize: texel-density
# The paper's models among the shared meshes (bench/RESULTS.md's Table II).
meshes:
  - ../../shared/meshes/bunny.obj
  - ../../shared/meshes/cow.off
  - ../../shared/meshes/dinosaur_4k.obj
  - ../../shared/meshes/rabbit_lowpoly.off
  - ../../shared/meshes/dragon.obj
  - ../../shared/meshes/buddha.obj
variants:
  - {name: pn-sander, set: {parameterizer.metric: sander-l2, parameterizer.optimizer.name: projected-newton}}
  - {name: pn-gl, set: {parameterizer.metric: green-lagrange, parameterizer.optimizer.name: projected-newton}}
  - {name: rls-sander, set: {parameterizer.metric: sander-l2, parameterizer.optimizer.name: random-line-search}}
  - {name: rls-gl, set: {parameterizer.metric: green-lagrange, parameterizer.optimizer.name: random-line-search}}
seeds: [1, 2, 3]
timeout: 1800
