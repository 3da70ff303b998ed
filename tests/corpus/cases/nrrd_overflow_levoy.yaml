experiment: corpus/nrrd_overflow_levoy
datasets:
  d:
    stage: source.nrrd
    params: {path: "@DATA@/nrrd_overflow.nrrd"}
steps:
  - stage: vr.levoy
    params: {width: 16, height: 16}
