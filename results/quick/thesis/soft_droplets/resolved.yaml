experiment: thesis/soft_droplets
title: "Thesis §5.3.2: two merging droplets (soft objects), 100 frames"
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
      frame: 0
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
      width: 64
      height: 64
      projection: orthographic
      fov: 30
      zoom: 1.8
      colour: [0.55, 0.7, 0.95]
    inputs:
      mesh: mc
      volume: dataset
  - stage: dsr.render
    label: dsr
    params:
      view: [-60, 0, 0]
      width: 64
      height: 64
      projection: orthographic
      fov: 30
      zoom: 1.8
      threshold: 0.5
      intersection: linear
      traversal: plain
      depth_cue: true
      idc: 0
      ka: 0.2
      kd: 0.7
      ks: 0.3
      shininess: 20
      colour: [0.55, 0.7, 0.95]
      planes: []
      mirrors: []
      mirror_colours: []
      reflectivity: 0.7
      mirror_bounces: 2
      texture: false
      texture_range: []
      colour_map: rainbow
    inputs:
      volume: dataset
sweep:
  grid:
    dataset.frame: [0, 50, 99]
repeats: 1
warmups: 0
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
  config_file: configs/thesis/soft_droplets.yaml
  config_key: 74470cad574618a2
  quick: true
  shard: 0/1
  hosts:
    - vm
  builds: 6
