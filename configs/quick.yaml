# A small suite on the meshes shipped in data/, to try the harness in a minute on a fresh clone
# (docs/experiments.md): the paper's pipeline guided once by Green-Lagrange and once by Sander's
# L2 stretch, as in Table II, without the image error.
#   build/apps/featureatlas bench configs/quick.yaml --out out/quick.jsonl
#   build/apps/featureatlas table out/quick.jsonl --format markdown
name: quick
description: the bundled meshes unfolded with Green-Lagrange and with Sander's L2 stretch
set:
  quality.image_error.enabled: false
meshes:
  - ../data/bunny.obj
  - ../data/tiny_torus.obj
  - ../data/rabbit_lowpoly.off
variants:
  - {name: green-lagrange, set: {parameterizer.metric: green-lagrange}}
  - {name: sander, set: {parameterizer.metric: sander-l2}}
seeds: [1]
timeout: 300
