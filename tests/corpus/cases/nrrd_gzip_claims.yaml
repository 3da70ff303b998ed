experiment: corpus/nrrd_gzip_claims
datasets:
  d:
    stage: source.nrrd
    params: {path: "@DATA@/nrrd_gzip_claims.nrrd"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
