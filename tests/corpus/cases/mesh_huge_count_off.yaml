experiment: corpus/mesh_huge_count_off
datasets:
  m:
    stage: source.mesh
    params: {path: "@DATA@/mesh_huge_count.off"}
steps:
  - stage: contour.slice_mesh
    params: {spacing: 0.1}
