experiment: corpus/nrrd_spacing_nan
datasets:
  d:
    stage: source.nrrd
    params: {path: "@DATA@/nrrd_spacing_nan.nrrd"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
