# The narrow band without a dense volume: bunny.ply (69,451 triangles, holes at the base) voxelised
# by vox.distance with storage dense and storage sparse at 128^3 to 512^3, winding signs, exact
# distances. The sparse run writes the eq. 5.4 band straight into an OpenVDB tree, block by block,
# and gives every voxel the dense run's value (tests/voxelise/test_sparse_voxelise.cpp): the same
# band, the same error against Embree (metric.sdf_vs_mesh reads the sparse volume as it is, its
# active voxels being the band), at the memory of the band (volume_bytes) instead of the box.
#   build/bin/voxlab run configs/examples/sparse_voxelise.yaml --out results/examples/sparse_voxelise   # committed
#   build/bin/voxlab run configs/examples/sparse_voxelise.yaml --quick
experiment: examples/sparse_voxelise
title: "Voxelising bunny.ply dense and sparse: the same band and error, memory that follows the surface"

datasets:
  bunny: {stage: source.mesh, params: {path: ../../../shared/data/meshes/bunny.ply}}

steps:
  - {stage: vox.distance, label: dense, inputs: {mesh: dataset}, params: {resolution: 128, sign: winding, distance: exact, storage: dense}}
  - {stage: metric.sdf_vs_mesh, label: err_dense, inputs: {volume: dense.volume, band: dense.band, mesh: dataset}, params: {sample_stride: 8}}
  - {stage: vox.distance, label: sparse, inputs: {mesh: dataset}, params: {resolution: 128, sign: winding, distance: exact, storage: sparse}}
  - {stage: metric.sdf_vs_mesh, label: err_sparse, inputs: {volume: sparse.volume, mesh: dataset}, params: {sample_stride: 8}}

sweep:
  zip:
    dense.resolution: &res [128, 256, 384, 512]
    sparse.resolution: *res

repeats: 1
warmups: 0

outputs:
  meshes: false
  images: false
  chart:
    - {name: chart, x: [dense.time_ms, sparse.time_ms], y: [err_dense.max_abs_error_voxels, err_sparse.max_abs_error_voxels],
       labels: ["dense", "sparse"], logx: true, logy: false,
       title: "bunny.ply 128^3-512^3: voxelisation time against the largest band distance error (voxels)"}
    - {name: chart_memory, x: [dense.resolution, sparse.resolution], y: [dense.volume_bytes, sparse.volume_bytes],
       labels: ["dense (three volumes)", "sparse (the tree)"], logx: false, logy: true,
       title: "bunny.ply: memory of vox.distance's output against the grid resolution (bytes)"}

quick:
  sweep:
    zip:
      dense.resolution: [48, 64]
      sparse.resolution: [48, 64]
