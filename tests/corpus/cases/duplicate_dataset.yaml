experiment: corpus/duplicate_dataset
datasets:
  s: {stage: source.sphere}
  s: {stage: source.cube}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0}
