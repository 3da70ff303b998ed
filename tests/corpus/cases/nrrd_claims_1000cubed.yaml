experiment: corpus/nrrd_claims_1000cubed
datasets:
  d:
    stage: source.nrrd
    params: {path: "@DATA@/nrrd_claims_1000cubed.nrrd"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
