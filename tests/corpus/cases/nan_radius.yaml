experiment: corpus/nan_radius
datasets:
  s: {stage: source.sphere, params: {radius: .nan}}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0}
