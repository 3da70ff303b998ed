experiment: thesis/vox_scaling
title: "Voxelisation from 64^3 to 256^3: time, work and error per distance method"
datasets:
  bunny:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/bunny.ply
      scale: 1
      translate: [0, 0, 0]
  femur:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/femur.off
      scale: 1
      translate: [0, 0, 0]
steps:
  - stage: vox.distance
    label: v3d
    params:
      resolution: 64
      padding: 3
      sign: winding
      band: narrow
      distance: 3d
      cull: true
      cull_voxels: 2.5
      triangles: binned
      inside: positive
      far_voxels: 3
      vdb: ""
    inputs:
      mesh: dataset
  - stage: metric.sdf_vs_mesh
    label: err_v3d
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 0
    inputs:
      volume: v3d.volume
      band: v3d.band
      mesh: dataset
  - stage: vox.distance
    label: v2d
    params:
      resolution: 64
      padding: 3
      sign: winding
      band: narrow
      distance: 2d
      cull: true
      cull_voxels: 2.5
      triangles: binned
      inside: positive
      far_voxels: 3
      vdb: ""
    inputs:
      mesh: dataset
  - stage: metric.sdf_vs_mesh
    label: err_v2d
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 0
    inputs:
      volume: v2d.volume
      band: v2d.band
      mesh: dataset
  - stage: vox.distance
    label: vex
    params:
      resolution: 64
      padding: 3
      sign: winding
      band: narrow
      distance: exact
      cull: true
      cull_voxels: 2.5
      triangles: binned
      inside: positive
      far_voxels: 3
      vdb: ""
    inputs:
      mesh: dataset
  - stage: metric.sdf_vs_mesh
    label: err_vex
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 1
    inputs:
      volume: vex.volume
      band: vex.band
      mesh: dataset
  - stage: vox.distance
    label: vpar
    params:
      resolution: 64
      padding: 3
      sign: parity
      band: narrow
      distance: exact
      cull: true
      cull_voxels: 2.5
      triangles: binned
      inside: positive
      far_voxels: 3
      vdb: ""
    inputs:
      mesh: dataset
  - stage: metric.sdf_vs_mesh
    label: err_vpar
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 1
    inputs:
      volume: vpar.volume
      band: vpar.band
      mesh: dataset
sweep:
  grid:
    dataset: [bunny, femur]
  zip:
    - v3d.resolution: [32, 48]
      v2d.resolution: [32, 48]
      vex.resolution: [32, 48]
      vpar.resolution: [32, 48]
      err_vex.sample_stride: [2, 2]
      err_vpar.sample_stride: [2, 2]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: none
  volumes: none
  chart:
    - name: chart
      x:
        - v3d.time_ms
        - v2d.time_ms
        - vex.time_ms
      labels:
        - thesis 3D
        - thesis 2D
        - exact
      y:
        - err_v3d.max_abs_error_voxels
        - err_v2d.max_abs_error_voxels
        - err_vex.max_abs_error_voxels
      logx: true
      logy: true
      lines: false
      error_bars: minmax
    - name: chart_sign
      x:
        - vex.time_ms
        - vpar.time_ms
      labels:
        - winding number
        - parity
      y:
        - err_vex.sign_error_fraction
        - err_vpar.sign_error_fraction
      logx: true
      logy: false
      lines: false
      error_bars: minmax
run:
  git_revision: b5e36e5f9dea-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/vox_scaling.yaml
  config_key: e1f5c010eb25ec18
  quick: true
  shard: 0/1
  hosts:
    - vm
  builds: 0
