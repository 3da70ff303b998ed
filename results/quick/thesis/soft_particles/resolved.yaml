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
      view: [-75, 0, 25]
      width: 64
      height: 64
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
      width: 64
      height: 64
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
    dataset.frame: [0, 80, 159]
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
  config_file: configs/thesis/soft_particles.yaml
  config_key: 80dfc37138de4b1c
  quick: true
  shard: 0/1
  hosts:
    - vm
  builds: 6
