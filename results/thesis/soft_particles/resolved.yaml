experiment: thesis/soft_particles
title: "Thesis §5.3.3: explosion of blobs driven by a particle system, 160 frames"
datasets:
  explosion:
    stage: soft.particles
    params:
      dims: [50, 50, 50]
      border: 5
      particles: 15
      position: [0, 0, 5]
      position_variation: [0, 0, 0]
      velocity: 30
      velocity_variation: 10
      gravity: -9.81
      angle: 60
      angle_variation: 10
      duration: 8
      dt: 0.05
      retention: 1
      retention_of: velocity
      seed: 1
      frame: 0
      primitive: soft
      radius: 10
      strength: 1
      decay: 0.1386
      blob_exponent: distance
      coef_a: -0.4444444444444444
      coef_b: 1.8888888888888888
      coef_c: -2.4444444444444446
      verify: true
      time_repeats: 3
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
      view: [-75, 0, 25]
      width: 200
      height: 200
      projection: orthographic
      fov: 30
      zoom: 1.3
      colour: [0.95, 0.6, 0.3]
    inputs:
      mesh: mc
      volume: dataset
  - stage: dsr.render
    label: dsr
    params:
      view: [-75, 0, 25]
      width: 200
      height: 200
      projection: orthographic
      fov: 30
      zoom: 1.3
      threshold: 0.5
      intersection: linear
      traversal: plain
      depth_cue: true
      idc: 0
      ka: 0.2
      kd: 0.7
      ks: 0.3
      shininess: 20
      colour: [0.95, 0.6, 0.3]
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
    dataset.frame: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136, 137, 138, 139, 140, 141, 142, 143, 144, 145, 146, 147, 148, 149, 150, 151, 152, 153, 154, 155, 156, 157, 158, 159]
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
  config_file: configs/thesis/soft_particles.yaml
  config_key: 67580b46ce43e516
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 320
