# featureatlas default configuration: the parameters of Zhang, Mischaikow & Turk 2005.
# Built into the program (used when no --config is given); override single keys with
# --set section.key=value.
#
# The baselines (segmenter disk-cut, parameterizer floater, packer shelf) are in
# configs/baseline.yaml.

seed: 1

# Segmenter (Registry<Segmenter>): the paper's is `feature` (section 3-4); the baseline
# `disk-cut` is in configs/baseline.yaml (--set segmenter.name=disk-cut).
segmenter:
  name: feature
  feature_threshold: 1.4  # AGD maxima above it are feature tips (paper: 1.4, range 1.3-1.5)
  bands: 100              # k, equal bands of the distance from a tip
? gaussian_passes: 30     # N, low-pass passes over the band areas
  epsilon: 0.02           # half width of the separating region around m
  smoothing_rounds: 2     # t1/t2 shortening of the separating cycle (Fig. 7), twice
  alpha: 1.1              # Reeb graph filter (eq. 8) for genus reduction
  baseball: true          # spheres get the baseball decomposition
  min_component_faces: 64 # smaller components are cut by the disk-cut baseline (n positive peak
  first_peak: true        # the A'' peak nearest the tip; false: the paper's global maximum
  recut_features: false   # search features that were cutoff for features of their own
  min_feature_area: 0.001 # features below this fraction of the surface area ;tay on the body
  min_chart_faces: 3      # charts of fewer input faces join a neighbour when the union is a disk
  agd:
    n: 2                  # AGD_2
    sources: 64           # evenly spaced fast-marching sources
    solver: fast-marching
  filler:
    subdivisions: 2       # filler fans subdivided twice
    smoothing_iteratioed: true
    sizes: [64, 128, 256, 512]
    views: 20
    image_size: 512
