experiment: bad
datasets:
  s: {stage: source.sphere}
  s: {stage: source.cube}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0, threshold: 1}
