experiment: corpus/slice_tall_mesh
datasets:
  m:
    stage: source.mesh
    params: {path: "@DATA@/mesh_tall.off"}
steps:
  - stage: contour.slice_mesh
    params: {spacing: 1e-9}
