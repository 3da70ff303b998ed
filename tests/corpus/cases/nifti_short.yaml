experiment: corpus/nifti_short
datasets:
  d:
    stage: source.nifti
    params: {path: "@DATA@/nifti_short.nii"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
