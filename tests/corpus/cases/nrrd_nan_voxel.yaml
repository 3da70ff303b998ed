experiment: corpus/nrrd_nan_voxel
datasets:
  d:
    stage: source.nrrd
    params: {path: "@DATA@/nrrd_nan_voxel.nrrd"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
