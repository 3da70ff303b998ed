experiment: thesis/table_5_1
title: "Thesis Table 5.1: voxelisation timings at 60^3"
datasets:
  octahedron:
    stage: source.polyhedron
    params:
      shape: octahedron
      radius: 1
      centre: [0, 0, 0]
  dodecahedron:
    stage: source.polyhedron
    params:
      shape: dodecahedron
      radius: 1
      centre: [0, 0, 0]
  soccerball:
    stage: source.polyhedron
    params:
      shape: truncated_icosahedron
      radius: 1
      centre: [0, 0, 0]
  teapot:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/teapot.obj
      scale: 1
      translate: [0, 0, 0]
  bunny_lowres:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/bunny_lowres.obj
      scale: 1
      translate: [0, 0, 0]
  cow:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/cow.off
      scale: 1
      translate: [0, 0, 0]
steps:
  - stage: vox.distance
    label: vox
    params:
      resolution: 30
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
    default_inputs:
      mesh: dataset
  - stage: metric.sdf_vs_mesh
    label: err
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 1
    inputs:
      volume: vox.volume
      band: vox.band
    default_inputs:
      mesh: dataset
sweep:
  grid:
    dataset: [octahedron, dodecahedron, soccerball, teapot, bunny_lowres, cow]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: none
  volumes: none
  chart:
    - name: chart
      x: vox.time_ms
      y: err.max_abs_error_voxels
      series: dataset
      logx: true
      logy: true
      lines: false
      error_bars: minmax
run:
  git_revision: b5e36e5f9dea-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/table_5_1.yaml
  config_key: 95adb43fd13f66da
  quick: true
  shard: 0/1
  hosts:
    - vm
  builds: 0
