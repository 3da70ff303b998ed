experiment: corpus/nrrd_datafile_range
datasets:
  d:
    stage: source.nrrd
    params: {path: "@DATA@/nrrd_datafile_range.nhdr"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
