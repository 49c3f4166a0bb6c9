name: sweeps
description: variants and sweeps over the one mesh beside the file
layout: summary
set:
  segmenter.name: feature
  quality.image_error.sizes: [128, 256]
meshes:
  - mesh.obj
variants:
  - {name: paper}
  - sweep: {segmenter.alpha: [1.01, 1.1]}
  - {name: no-scaffold, set: {parameterizer.scaffold: false}}
  - sweep: {parameterizer.optimizer: [random-line-search, ceres]}
seeds: [1, 2]
repetitions: 2
timeout: 60
