# voxlab: effective config (after quick: and --set) of configs/examples/sparse_voxelise.yaml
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
    dense.resolution: &1 [128, 256, 384, 512]
    sparse.resolution: *1
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: false
  chart:
    - {name: chart, x: [dense.time_ms, sparse.time_ms], y: [err_dense.max_abs_error_voxels, err_sparse.max_abs_error_voxels], labels: [dense, sparse], logx: true, logy: false, title: "bunny.ply 128^3-512^3: voxelisation time against the largest band distance error (voxels)"}
    - {name: chart_memory, x: [dense.resolution, sparse.resolution], y: [dense.volume_bytes, sparse.volume_bytes], labels: [dense (three volumes), sparse (the tree)], logx: false, logy: true, title: "bunny.ply: memory of vox.distance's output against the grid resolution (bytes)"}
quick:
  sweep:
    zip:
      dense.resolution: [48, 64]
      sparse.resolution: [48, 64]
