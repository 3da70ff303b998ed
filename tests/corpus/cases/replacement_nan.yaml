experiment: corpus/replacement_nan
datasets:
  d:
    stage: source.nrrd
    params: {path: "@DATA@/nrrd_nan_voxel.nrrd", non_finite: replace, replacement: .nan}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
