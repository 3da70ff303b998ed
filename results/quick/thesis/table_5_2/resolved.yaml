experiment: thesis/table_5_2
title: "Thesis Table 5.2: voxelisation with the accelerations of §5.5"
datasets:
  king:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/bunny_lowres.obj
      scale: 1
      translate: [0, 0, 0]
steps:
  - stage: vox.distance
    label: naive
    params:
      resolution: 24
      padding: 3
      sign: winding
      band: all
      distance: 3d
      cull: false
      cull_voxels: 3.4641016151377544
      triangles: all
      inside: positive
      far_voxels: 3
      vdb: ""
    inputs:
      mesh: dataset
  - stage: metric.sdf_vs_mesh
    label: err_naive
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 1
    inputs:
      volume: naive.volume
      band: naive.band
      mesh: dataset
  - stage: vox.distance
    label: two
    params:
      resolution: 24
      padding: 3
      sign: winding
      band: narrow
      distance: 2d
      cull: false
      cull_voxels: 3.4641016151377544
      triangles: all
      inside: positive
      far_voxels: 3
      vdb: ""
    inputs:
      mesh: dataset
  - stage: metric.sdf_vs_mesh
    label: err_two
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 0
    inputs:
      volume: two.volume
      band: two.band
      mesh: dataset
  - stage: vox.distance
    label: all3
    params:
      resolution: 24
      padding: 3
      sign: winding
      band: narrow
      distance: 2d
      cull: true
      cull_voxels: 3.4641016151377544
      triangles: all
      inside: positive
      far_voxels: 3
      vdb: ""
    inputs:
      mesh: dataset
  - stage: metric.sdf_vs_mesh
    label: err_all3
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 0
    inputs:
      volume: all3.volume
      band: all3.band
      mesh: dataset
  - stage: vox.distance
    label: two3d
    params:
      resolution: 24
      padding: 3
      sign: winding
      band: narrow
      distance: 3d
      cull: false
      cull_voxels: 3.4641016151377544
      triangles: all
      inside: positive
      far_voxels: 3
      vdb: ""
    inputs:
      mesh: dataset
  - stage: metric.sdf_vs_mesh
    label: err_two3d
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 0
    inputs:
      volume: two3d.volume
      band: two3d.band
      mesh: dataset
  - stage: vox.distance
    label: all3d
    params:
      resolution: 24
      padding: 3
      sign: winding
      band: narrow
      distance: 3d
      cull: true
      cull_voxels: 3.4641016151377544
      triangles: all
      inside: positive
      far_voxels: 3
      vdb: ""
    inputs:
      mesh: dataset
  - stage: metric.sdf_vs_mesh
    label: err_all3d
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 0
    inputs:
      volume: all3d.volume
      band: all3d.band
      mesh: dataset
  - stage: vox.distance
    label: exact
    params:
      resolution: 24
      padding: 3
      sign: winding
      band: narrow
      distance: exact
      cull: true
      cull_voxels: 3.4641016151377544
      triangles: all
      inside: positive
      far_voxels: 3
      vdb: ""
    inputs:
      mesh: dataset
  - stage: metric.sdf_vs_mesh
    label: err_exact
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 0
    inputs:
      volume: exact.volume
      band: exact.band
      mesh: dataset
  - stage: vox.distance
    label: binned
    params:
      resolution: 24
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
    inputs:
      mesh: dataset
  - stage: metric.sdf_vs_mesh
    label: err_binned
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 0
    inputs:
      volume: binned.volume
      band: binned.band
      mesh: dataset
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: false
  volumes: none
  chart:
    - name: chart
      x:
        - naive.time_ms
        - two.time_ms
        - all3.time_ms
        - two3d.time_ms
        - all3d.time_ms
        - exact.time_ms
        - binned.time_ms
      labels:
        - naive
        - 5.5.1 + 2D
        - all three (2D)
        - 5.5.1 + 3D
        - all three (3D)
        - all three (exact)
        - exact + bins
      y:
        - err_naive.max_abs_error_voxels
        - err_two.max_abs_error_voxels
        - err_all3.max_abs_error_voxels
        - err_two3d.max_abs_error_voxels
        - err_all3d.max_abs_error_voxels
        - err_exact.max_abs_error_voxels
        - err_binned.max_abs_error_voxels
      logx: true
      logy: true
      lines: false
      error_bars: minmax
run:
  git_revision: 0e38e52ef85b-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/table_5_2.yaml
  config_key: e572346447edb1f0
  quick: true
  shard: 0/1
  hosts:
    - vm
  builds: 0
