experiment: examples/sparse_particles
title: "The particle explosion sampled dense and sparse: the same surface, memory of the particles"
datasets:
  dense:
    stage: soft.particles
    params:
      dims: [200, 200, 200]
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
      frame: 80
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
  sparse:
    stage: soft.particles
    params:
      dims: [200, 200, 200]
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
      frame: 80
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
      storage: sparse
steps:
  - stage: iso.fast
    label: iso
    params:
      threshold: 0.5
      shell: false
      normals: gradient
      ambiguity: none
      table: library
      chunk_slabs: 8
    default_inputs:
      volume: dataset
  - stage: metric.mesh_vs_analytic
    label: err
    params:
      threshold: ~
    default_inputs:
      mesh: iso
      field: dataset
      volume: dataset
sweep:
  grid:
    dataset: [dense, sparse]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: none
  volumes: none
run:
  git_revision: 4a151e54680c
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/examples/sparse_particles.yaml
  config_key: 95677e9ec89e5cb1
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 0
