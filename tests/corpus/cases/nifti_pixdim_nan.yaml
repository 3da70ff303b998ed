experiment: corpus/nifti_pixdim_nan
datasets:
  d:
    stage: source.nifti
    params: {path: "@DATA@/nifti_pixdim_nan.nii"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
