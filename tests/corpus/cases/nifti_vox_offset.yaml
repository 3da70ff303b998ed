experiment: corpus/nifti_vox_offset
datasets:
  d:
    stage: source.nifti
    params: {path: "@DATA@/nifti_vox_offset.nii"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
