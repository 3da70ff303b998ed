experiment: bad
datasets:
  a:
    stage: source.quantise
    inputs: {volume: b}
  b:
    stage: source.quantise
    inputs: {volume: a}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 100}
