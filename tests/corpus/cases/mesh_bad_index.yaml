experiment: corpus/mesh_bad_index
datasets:
  m:
    stage: source.mesh
    params: {path: "@DATA@/mesh_bad_index.off"}
steps:
  - stage: contour.slice_mesh
    params: {spacing: 0.1}
