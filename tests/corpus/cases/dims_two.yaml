experiment: corpus/dims_two
datasets:
  s: {stage: source.sphere, params: {dims: [64, 64]}}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0}
