seed: 18446744073709551615
segmenter:
  name: disk-cut
  agd: {n: 2, sources: -4, solver: heat}
parameterizer:
  name: scaffold
  metric: sorkine
  optimizer: {name: ceres}
packer: {name: shelf, resolution: 0, gutter: 1e9}
quality:
  stretch_metrics: [nope]
  image_error: {enabled: maybe, sizes: [], views: 0}
