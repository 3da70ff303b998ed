experiment: bad
datasets:
  s:
    stage: source.sphere
    params: {dims: [64, 1, 64]}
