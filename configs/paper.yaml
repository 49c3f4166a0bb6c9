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
  gaussian_passes: 30     # N, low-pass passes over the band areas
  epsilon: 0.02           # half width of the separating region around m
  smoothing_rounds: 2     # t1/t2 shortening of the separating cycle (Fig. 7), twice
  alpha: 1.1              # Reeb graph filter (eq. 8) for genus reduction
  baseball: true          # spheres get the baseball decomposition
  join_filled_sides: true # a flat region whose one side is mostly filler: one chart (not in the paper)
  min_component_faces: 64 # smaller components have no features: charted along creases (not in the paper)
  small_components: creases  # creases | disk-cut (docs/unfolding.md, "Small components")
  crease_degrees: 40      # dihedral angle of a crease
  cone_degrees: 60        # a crease region's normal cone
  developable_degrees: 1  # regions join where the union unfolds without stretch (0: never)
  small_region_share: 0.02  # smaller crease regions join a neighbour (0: never) ...
  merge_cone_degrees: 60  # ... where the union's normals stay within this cone of their mean
  # Man-made components (not in the paper; docs/unfolding.md, "Man-made components"): a component
  # with man_made_flat_share of its area in faces with a coplanar neighbour (coplanar_degrees) and
  # man_made_sharp_share of its edges sharper than crease_degrees gets the paper's charts split
  # above man_made_max_stretch (split), crease charts (creases), or nothing else (paper).
  man_made_charts: split  # split | creases | paper
  man_made_max_stretch: 0.15  # GL mean E per chart of a man-made component (0: no budget)
  man_made_flat_share: 0.6
  man_made_sharp_share: 0.01
  coplanar_degrees: 0.5
  # Not in the paper (see segmenters/separating_region.hpp and feature_identification.hpp):
  min_jump: 0.001         # least A''(m) / max A for a junction; 0 accepts any positive peak
  first_peak: true        # the A'' peak nearest the tip; false: the paper's global maximum
  recut_features: false   # search features that were cut off for features of their own
  min_feature_area: 0.001 # features below this fraction of the surface area stay on the body
  min_chart_faces: 3      # charts of fewer input faces join a neighbour when the union is a disk
  # Budgets applied after unfolding, not in the paper, off unless set (docs/unfolding.md,
  # "Distortion and chart budgets"): max_stretch T (--max-stretch), max_charts N (--max-charts),
  # stretch_metric, stretch_statistic, min_split_faces, split_axes, merge_shape_weight.
  # Seam straightening, not in the paper, off unless set (docs/unfolding.md, "Seam straightening";
  # configs/seams.yaml): seams: {straighten: false, band_rings: 2, rounds: 3} shortens the borders
  # that region growing made within a band of band_rings edges, in up to `rounds` passes.
  agd:
    n: 2                  # AGD_2
    sources: 64           # evenly spaced fast-marching sources
    solver: fast-marching
    start: first-vertex   # not in the paper: where farthest-point sampling starts; seeded: the
                          # run's seed picks the vertex (docs/experiments.md, "Seeds")
    proxy_min_faces: 200000 # not in the paper: surfaces with this many faces take AGD and its
                          # distance fields from a decimated proxy (docs/unfolding.md, "Large
                          # surfaces"); 0: never. The paper's models and the 100k scans are below it.
    proxy_faces: 50000    # not in the paper: faces of that proxy
  filler:
    subdivisions: 2       # filler fans subdivided twice
    smoothing_iterations: 20

# Parameterizer (Registry<Parameterizer>): the paper's `scaffold` (section 4): Floater initial map,
# virtual square boundary with scaffold triangles, Green-Lagrange stretch. The paper's optimizer is
# `random-line-search`; `projected-newton` (the default here) reaches lower stretch far sooner.
parameterizer:
  name: scaffold
  metric: green-lagrange   # eq. 19
  initializer: floater     # Floater 1997, boundary on a circle | lscm | arap (ARAP from LSCM; Floater where
                           # that is not an embedding)
  arap_iterations: 10      # ARAP local/global iterations (initializer: arap)
  scaffold: true           # virtual square boundary + scaffold triangles (section 4.2)
  trapped_filler_thinness: 0.03  # a free point in a filled hole leaves the scaffold once squeezed this thin
  scale: surface-area      # each chart measured at UV area = 3D area (rho of eq. 16-17) | absolute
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
  # Not in the paper (issue 18): more layouts are searched and the densest kept; the paper's
  # greedy layouts come first, so the atlas is never less dense than with `placement: corner,
  # angles: 1` (docs/packing.md).
  placement: all      # corner (the paper's) | bottom-left | square | all (each rule searched, densest kept)
  angles: 3           # base angles per large chart (1: the minimum-area rectangle's only), then 90 degree steps; 2-7: also the turn to the smallest bounding square
  search_faces: 50000 # above this many input faces only corner with 1 angle (large meshes pack in ~1 s)
  tiles: 0            # UDIM tiles [k, k+1] x [0, 1]: 0 = one (or as many as texels_per_unit needs), T = at most T
  texels_per_unit: 0  # fixed texel density per unit of surface length (0: searched to fill the tiles)
  aspect: 1           # texture width / height (resolution is the longer side); not 1: a non-square atlas
  # Not in the paper (issue 18): a long chart is cut across its long side when the pieces pack
  # slice_min_gain denser (an unrolled torus 0.33 -> 0.79); 0 keeps every chart whole (docs/packing.md).
  slice_aspect: 1.5          # minimum-area rectangle at least this many times longer than wide
  slice_area_share: 0.03     # ... holding at least this share of the surface
  slice_max_pieces: 8
  slice_min_piece_faces: 100 # fewer: the cut would zigzag along a few large triangles
  slice_min_gain: 0.05       # the sliced layout must pack this much denser (relative)
  # A chart holding half the surface or more is also tried with one strip off an end, which, turned,
  # completes its square (a face scan in one chart 0.54 -> 0.76); 0 never.
  slice_strip_area_share: 0.5
  slice_strip_aspect: 1.2    # ... when it is at least this many times longer than wide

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
    normalize: none       # not in the paper: texel-density puts size^2 texels on the charts,
                          # whatever the packing (docs/image_error.md)
