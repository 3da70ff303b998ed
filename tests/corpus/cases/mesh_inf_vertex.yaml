experiment: corpus/mesh_inf_vertex
datasets:
  m:
    stage: source.mesh
    params: {path: "@DATA@/mesh_inf_vertex.ply"}
steps:
  - stage: contour.slice_mesh
    params: {spacing: 0.1}
