experiment: examples/procedural
title: "Marching cubes on analytic fields: time vs surface error"
datasets:
  sphere:
    stage: source.sphere
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      radius: 22
  torus:
    stage: source.torus
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      major_radius: 18
      minor_radius: 7
  cube:
    stage: source.cube
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      half_size: 20
  hydrogen:
    stage: source.hydrogen
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      orbital: 3dz2
      bohr: ~
  blobs:
    stage: source.blobs
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centres: []
      strengths: []
      decays: []
steps:
  - stage: iso.marching_cubes
    label: mc
    params:
      threshold: 0
      shell: true
      normals: gradient
      ambiguity: none
      table: library
  - stage: metric.mesh_topology
    label: topo
    params:
      {}
  - stage: metric.mesh_vs_analytic
    label: err
    params:
      threshold: ~
  - stage: metric.mesh_render
    label: preview
    params:
      view: [30, 20, 0]
      width: 256
      height: 256
      projection: orthographic
      fov: 30
      zoom: 1
      colour: [0.9, 0.85, 0.75]
sweep:
  zip:
    - dataset: [sphere, torus, cube, hydrogen, blobs]
      mc.threshold: [0, 0, -2, 0.05, 0.5]
    - dataset.dims: [[33, 33, 33], [65, 65, 65], [129, 129, 129]]
      dataset.spacing: [[2, 2, 2], [1, 1, 1], [0.5, 0.5, 0.5]]
repeats: 3
warmups: 1
outputs:
  meshes: false
  images: true
  chart:
    - name: chart
      x: mc.extract_ms
      y: err.rms_world
      series: dataset
      logx: true
      logy: true
      lines: false
      pareto_by:
        - dataset
      error_bars: minmax
run:
  git_revision: bbfb3c959a3f-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/examples/procedural.yaml
  config_key: ae314b1f7b4ecba5
  quick: false
