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
  slice_aspect: 0  # long charts stay whole (the pipeline's slicing is not part of the baseline)

quality:
  stretch_metrics: [green-lagrange, sander-l2, sander-linf, sorkine, symmetric-dirichlet]
  # Image-based error (paper 6.1): checkerboard period 1/16 of the largest bbox side, 20 views
  # from the dodecahedron's vertices, texture sizes 2^i.
  image_error:
    enabled: true
    sizes: [64, 128, 256, 512]
    views: 20
    image_size: 512
