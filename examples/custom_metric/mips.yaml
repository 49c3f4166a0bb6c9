# The pipeline of configs/paper.yaml with the scaffold parameterizer minimizing the example's MIPS
# energy instead of Green-Lagrange; every key left out keeps its default (configs/paper.yaml says
# what they are).
seed: 1
segmenter: feature
parameterizer:
  name: scaffold
  metric: mips
packer: grid
quality:
  stretch_metrics: [mips, green-lagrange]
  image_error:
    enabled: false
