experiment: corpus/contours_garbage
datasets:
  c:
    stage: contour.file
    params: {path: "@DATA@/contours_garbage.contours"}
steps:
  - stage: contour.field
