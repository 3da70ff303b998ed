experiment: corpus/rtstruct_garbage
datasets:
  c:
    stage: contour.rtstruct
    params: {path: "@DATA@/rtstruct_garbage.dcm"}
steps:
  - stage: contour.field
