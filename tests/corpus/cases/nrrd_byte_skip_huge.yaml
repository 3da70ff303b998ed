experiment: corpus/nrrd_byte_skip_huge
datasets:
  d:
    stage: source.nrrd
    params: {path: "@DATA@/nrrd_byte_skip_huge.nrrd"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
