experiment: corpus/nrrd_datafile_width
datasets:
  d:
    stage: source.nrrd
    params: {path: "@DATA@/nrrd_datafile_width.nhdr"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
