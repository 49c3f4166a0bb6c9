# The baselines every paper stage is compared against: one disk per component cut along
# shortest paths, Floater's shape-preserving map with the boundary on a circle, shelf packing.

seed: 1

segmenter:
  name: disk-cut

parameterizer:
  name: floater

packer:
  name: shelf
  resolution: 1024
  gutter: 2

quality:
  stretch_metrics: [green-lagrange, sander-l2, sander-linf, sorkine, symmetric-dirichlet]
