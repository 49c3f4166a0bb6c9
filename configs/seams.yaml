# Seam straightening (segmenter.seams, docs/unfolding.md "Seam straightening"; issue 18) on the
# paper's five models: `base` is the paper's pipeline, whose region-grown borders are staircases of
# edges; the others straighten every border inside a feature region within a band of 1, 2 (the
# default band) or 4 rings of edges, and the last straightens the budget's splits too (T = 0.5).
#   featureatlas bench configs/seams.yaml --out seams.jsonl
#   featureatlas table seams.jsonl --format markdown        # charts, GL, image RMS, seam length
# Only the image error at 128 and 256 texels is measured (PEERS.md's sizes).
name: seams
description: seam length against stretch and image error with the borders straightened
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
  - {sweep: {segmenter.seams.straighten: [true], segmenter.seams.band_rings: [1, 2, 4]}}
  - {sweep: {segmenter.max_stretch: [0.5]}}
  - {sweep: {segmenter.max_stretch: [0.5], segmenter.seams.straighten: [true]}}
seeds: [1]
timeout: 900
