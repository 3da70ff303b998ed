experiment: corpus/mesh_truncated
datasets:
  m:
    stage: source.mesh
    params: {path: "@DATA@/mesh_truncated.off"}
steps:
  - stage: contour.slice_mesh
    params: {spacing: 0.1}
