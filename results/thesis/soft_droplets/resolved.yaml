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
      time_repeats: 5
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
  - stage: dsr.render
    label: dsr
    params:
      view: [-60, 0, 0]
      width: 200
      height: 200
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
    dataset.frame: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99]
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
  config_file: configs/thesis/soft_droplets.yaml
  config_key: 63bb6d290ba8ccea
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 200
