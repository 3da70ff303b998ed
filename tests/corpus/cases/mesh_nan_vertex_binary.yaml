experiment: corpus/mesh_nan_vertex_binary
datasets:
  m:
    stage: source.mesh
    params: {path: "@DATA@/mesh_nan_vertex_binary.ply"}
steps:
  - stage: contour.slice_mesh
    params: {spacing: 0.1}
