experiment: examples/quickstart
title: "Quickstart: marching cubes on CThead and an analytic sphere"
datasets:
  cthead:
    stage: source.raw
    params:
      path: ../shared/data/volumes/cthead/CThead.%d
      dims: [256, 256, 113]
      type: uint16
      endian: big
      header_bytes: 0
      slice_first: 1
      slice_step: 1
      spacing: [1, 1, 2]
      origin: [0, 0, 0]
      non_finite: error
      replacement: 0
  sphere:
    stage: source.sphere
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      radius: 22.4
steps:
  - stage: iso.marching_cubes
    label: mc
    params:
      threshold: 400
      shell: true
      normals: gradient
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
      view: [-90, 0, 0]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      colour: [0.9, 0.85, 0.75]
sweep:
  zip:
    dataset: [cthead, sphere]
    mc.threshold: [400, 0]
repeats: 1
warmups: 0
outputs:
  meshes: true
  images: true
  chart:
    x: mc.extract_ms
    y: err.rms_voxels
    series: dataset
    logx: true
    logy: false
run:
  git_revision: d6caadc8aeae-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/examples/quickstart.yaml
  config_key: 57b07b1900e98dc8
  quick: true
