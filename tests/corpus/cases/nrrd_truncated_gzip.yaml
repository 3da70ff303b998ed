experiment: corpus/nrrd_truncated_gzip
datasets:
  d:
    stage: source.nrrd
    params: {path: "@DATA@/nrrd_truncated_gzip.nrrd"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
