experiment: thesis/soft_blob_params
title: "Thesis Figure 5.2: effect of the radius of influence R and the iso-value tau"
datasets:
  droplets:
    stage: soft.droplets
    params:
      size: 40
      spacing: 2.5
      radius: 30
      tau: 0.5
      gap: 10
      frames: 100
      frame: 30
      coef_a: -0.4444444444444444
      coef_b: 1.8888888888888888
      coef_c: -2.4444444444444446
      verify: true
      time_repeats: 1
      storage: dense
steps:
  - stage: iso.marching_cubes
    label: mc
    params:
      threshold: 0.5
      shell: false
      normals: gradient
      ambiguity: none
      table: library
    default_inputs:
      volume: dataset
  - stage: metric.mesh_topology
    label: topo
    params:
      {}
    default_inputs:
      mesh: mc
  - stage: metric.mesh_vs_analytic
    label: err
    params:
      threshold: ~
    default_inputs:
      mesh: mc
      field: dataset
      volume: dataset
  - stage: metric.mesh_render
    label: render
    params:
      view: [-60, 0, 0]
      width: 200
      height: 200
      projection: orthographic
      fov: 30
      zoom: 1.8
      colour: [0.55, 0.7, 0.95]
    inputs:
      mesh: mc
      volume: dataset
sweep:
  grid:
    dataset.radius: [24, 30, 36]
    mc.threshold: [0.3, 0.5, 0.7]
repeats: 3
warmups: 1
outputs:
  meshes: false
  images: png
  png_bits: 8
  volumes: none
run:
  git_revision: 615b258657b1-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/soft_blob_params.yaml
  config_key: b28f67dffa428f84
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 9
