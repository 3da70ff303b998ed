experiment: corpus/nrrd_overflow
datasets:
  d:
    stage: source.nrrd
    params: {path: "@DATA@/nrrd_overflow.nrrd"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
