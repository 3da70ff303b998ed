experiment: corpus/mesh_huge_count_ply
datasets:
  m:
    stage: source.mesh
    params: {path: "@DATA@/mesh_huge_count.ply"}
steps:
  - stage: contour.slice_mesh
    params: {spacing: 0.1}
