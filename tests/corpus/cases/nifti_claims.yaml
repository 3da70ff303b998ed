experiment: corpus/nifti_claims
datasets:
  d:
    stage: source.nifti
    params: {path: "@DATA@/nifti_claims.nii"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
