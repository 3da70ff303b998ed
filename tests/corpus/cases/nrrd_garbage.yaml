experiment: corpus/nrrd_garbage
datasets:
  d:
    stage: source.nrrd
    params: {path: "@DATA@/nrrd_garbage.nrrd"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
