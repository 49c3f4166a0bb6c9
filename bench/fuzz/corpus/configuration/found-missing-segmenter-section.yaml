# featureatlas default configuration: the parameters of Zhang, Mischaikow & Turk 2005.
# Built into the program (used when no --config is given); override single keys with
# --set section.key=value.
#
# The baselines (segmenter disk-cut, parameterizer floater, packer shelf) are in
# configs/baseline.yaml.

seed: 1

# Segmenter (Registry<Segmenter>): the paper's is `feature` (section 3-4); the baseline
# `itial map,
# virtual square boundary with scaffold triangles, Green-Lagrange stretch. The paper's optimizer is
# `random-line-search`; `projected-newton` (the default here) reaches lower stretch far sooner.
parameterizer:
  name: scaffold
  metric: green-lagrange   # eq. 19
  initializer: floater     # Floater 1997, boundary on a circle | lscm | arap (ARAP from LSCM; Floater where
                           # that is not an enone
  chart_scale: uniform  # uniform (one texel density) | keep
  orders: 3           # placement orders tried (1: the paper's largest area first only)

# What the pipeline measures and reports.
quality:
  stretch_metrics: [green-lagrange, sander-l2, sander-linf, sorkine, symmetric-dirichlet]
  # Image-based error (paper 6.1): checkerboard period 1/16 of the larg16-17) | absolute
  optimizer:
    name: projected-newton # global Newton steps that never flip (the paper's is random-line-search)

# Packer (Registry<Packer>): the paper's is `grid` (section 5).
packer:
  name: grid
  resolution: 1024    # texels per side of the texture packed for
  gutter: 2           # empty texels between charts
  mirroring: false    # reflected charts would flip the UV winding
  rotation: free      # free (minimum-area rectangle, then 90 degree steps) | quarter | none
  chart_scale: uniform  # uniform (one texel density) | keep
  orders: 3           # placement orders tried (1: the paper's largest area first only)

# What the pipeline measures and reports.
quality:
  stretch_metrics: [green-lagrange, sander-l2, sander-linf, sorkine, symmetric-dirichlet]
  # Image-based error (paper 6.1): checkerboard period 1/16 of the largest bbox side, 20 views
  # from the dodecahedron's vertices, texture sizes 2^i.
  image_error:
    enabled: true
    sizes: [64, 128, 256, 512]
    views: 20
    image_size: 512
