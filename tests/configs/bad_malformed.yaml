experiment: bad
datasets:
  s: {stage: source.sphere
steps: []
