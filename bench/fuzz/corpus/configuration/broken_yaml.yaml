seed: [1
segmenter: {name: feature, alpha: .nan}
