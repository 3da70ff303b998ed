experiment: examples/sparse_voxelise
title: "Voxelising bunny.ply dense and sparse: the same band and error, memory that follows the surface"
datasets:
  bunny:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/bunny.ply
      scale: 1
      translate: [0, 0, 0]
steps:
  - stage: vox.distance
    label: dense
    params:
      resolution: 128
      padding: 3
      sign: winding
      band: narrow
      distance: exact
      cull: true
      cull_voxels: 3.4641016151377544
      triangles: binned
      inside: positive
      far_voxels: 3
      vdb: ""
      storage: dense
    inputs:
      mesh: dataset
  - stage: metric.sdf_vs_mesh
    label: err_dense
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 8
    inputs:
      volume: dense.volume
      band: dense.band
      mesh: dataset
  - stage: vox.distance
    label: sparse
    params:
      resolution: 128
      padding: 3
      sign: winding
      band: narrow
      distance: exact
      cull: true
      cull_voxels: 3.4641016151377544
      triangles: binned
      inside: positive
      far_voxels: 3
      vdb: ""
      storage: sparse
    inputs:
      mesh: dataset
  - stage: metric.sdf_vs_mesh
    label: err_sparse
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 8
    inputs:
      volume: sparse.volume
      mesh: dataset
sweep:
  zip:
    - dense.resolution: [128, 256, 384, 512]
      sparse.resolution: [128, 256, 384, 512]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: none
  volumes: none
  chart:
    - name: chart
      x:
        - dense.time_ms
        - sparse.time_ms
      labels:
        - dense
        - sparse
      y:
        - err_dense.max_abs_error_voxels
        - err_sparse.max_abs_error_voxels
      logx: true
      logy: false
      lines: false
      error_bars: minmax
    - name: chart_memory
      x:
        - dense.resolution
        - sparse.resolution
      labels:
        - dense (three volumes)
        - sparse (the tree)
      y:
        - dense.volume_bytes
        - sparse.volume_bytes
      logx: false
      logy: true
      lines: false
      error_bars: minmax
run:
  git_revision: a5183bc12bfa-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/examples/sparse_voxelise.yaml
  config_key: 3be74fee0e0fec32
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 0
