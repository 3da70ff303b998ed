experiment: bad
datasets:
  s: {stage: source.sphere}
repeat: 3
