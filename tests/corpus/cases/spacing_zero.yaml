experiment: corpus/spacing_zero
datasets:
  s: {stage: source.sphere, params: {spacing: [1, 0, 1]}}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0}
