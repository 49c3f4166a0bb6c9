# Man-made models (issue 21; docs/unfolding.md "Man-made components"): the CAD parts, assemblies
# and boxes of the shared set against the peers' figures in /work/shared/PEERS.md ("Man-made
# meshes"; bench/RESULTS.md puts them beside ours). `default` is the default pipeline (man-made
# components: the paper's charts split above man_made_max_stretch); `paper` leaves every component
# to the paper's segmenter (the charts before issue 21's large-component test); `creases` charts
# man-made components along their creases; `gutter-8` is the default with four times the gutter
# (packer.gutter, texels at packer.resolution 1024: one texel at 128), which shows how much of the
# small parts' image error is colour bleeding between neighbouring charts.
#   featureatlas bench configs/manmade.yaml --out manmade.jsonl
#   featureatlas table manmade.jsonl --format markdown       # charts, GL, packing, image RMS 128/256
# Only the image error at 128 and 256 texels is measured (PEERS.md's sizes, its surface form).
name: manmade
description: man-made meshes (CAD parts, assemblies, boxes) with and without the man-made charts
layout: summary
set:
  quality.image_error.sizes: [128, 256]
meshes:
  - ../../shared/meshes/multibody.stl
  - ../../shared/meshes/plate_holes.stl
  - ../../shared/meshes/fandisk.off
  - ../../shared/meshes/featuretype.stl
  - ../../shared/meshes/platonic_shelf.obj
  - ../../shared/meshes/rocker_arm.obj
  - ../../shared/meshes/fandisk_quads.off
  - ../../shared/meshes/wallhole.obj
  - ../../shared/meshes/two_boxes_self_intersecting.ply
  - ../../shared/meshes/cube_split_vertices.ply
  - ../../shared/meshes/joined_tetrahedra.obj
  - ../../shared/meshes/triple_vierbein.obj
variants:
  - {name: default}
  - {name: paper, set: {segmenter.man_made_charts: paper}}
  - {name: creases, set: {segmenter.man_made_charts: creases}}
  - {name: gutter-8, set: {packer.gutter: 8}}
seeds: [1]
timeout: 900
