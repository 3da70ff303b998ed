experiment: corpus/inf_threshold
datasets:
  s: {stage: source.sphere}
steps:
  - stage: iso.marching_cubes
    params: {threshold: .inf}
