experiment: corpus/nifti_claims_gz
datasets:
  d:
    stage: source.nifti
    params: {path: "@DATA@/nifti_claims.nii.gz"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
