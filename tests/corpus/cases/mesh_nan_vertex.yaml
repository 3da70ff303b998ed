experiment: corpus/mesh_nan_vertex
datasets:
  m:
    stage: source.mesh
    params: {path: "@DATA@/mesh_nan_vertex.off"}
steps:
  - stage: contour.slice_mesh
    params: {spacing: 0.1}
