name: bad
meshes: mesh.obj
variants:
  - {name: a, set: {seed: 3}}
  - {name: b, set: {segmenter..alpha: 1}}
  - sweep: {packer.gutter: 4}
seeds: one
timeout: -1
unknown: true
