name: glob
config: missing.yaml
meshes: ["*.{obj,off}"]
variants:
  - {name: sander, set: {parameterizer.metric: sander-l2}}
  - {name: sander, set: {parameterizer.metric: green-lagrange}}
seeds: [1]
