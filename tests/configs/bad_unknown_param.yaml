experiment: bad
datasets:
  s: {stage: source.sphere}
steps:
  - stage: iso.marching_cubes
    params: {threshhold: 0}
