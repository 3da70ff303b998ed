experiment: thesis/topology
title: "Where methods fail: mesh topology per extractor"
datasets:
  noise:
    stage: source.noise
    params:
      dims: [48, 48, 48]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      seed: 1
      upsample: 1
  noise_up:
    stage: source.noise
    params:
      dims: [45, 45, 45]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      seed: 2
      upsample: 4
  ct12:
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
steps:
  - stage: iso.marching_cubes
    label: mcp
    params:
      threshold: 0
      shell: true
      normals: gradient
      ambiguity: none
      table: thesis_printed
    default_inputs:
      volume: dataset
  - stage: metric.mesh_topology
    label: topo_mcp
    params:
      {}
    inputs:
      mesh: mcp
  - stage: iso.marching_cubes
    label: mc
    params:
      threshold: 0
      shell: true
      normals: gradient
      ambiguity: none
      table: library
    default_inputs:
      volume: dataset
  - stage: metric.mesh_topology
    label: topo_mc
    params:
      {}
    inputs:
      mesh: mc
  - stage: iso.marching_cubes
    label: mcf
    params:
      threshold: 0
      shell: true
      normals: gradient
      ambiguity: facial
      table: library
    default_inputs:
      volume: dataset
  - stage: metric.mesh_topology
    label: topo_mcf
    params:
      {}
    inputs:
      mesh: mcf
  - stage: iso.marching_cubes
    label: mca
    params:
      threshold: 0
      shell: true
      normals: gradient
      ambiguity: asymptotic
      table: library
    default_inputs:
      volume: dataset
  - stage: metric.mesh_topology
    label: topo_mca
    params:
      {}
    inputs:
      mesh: mca
  - stage: iso.marching_tetrahedra
    label: mt5
    params:
      threshold: 0
      shell: true
      normals: gradient
      split: five
    default_inputs:
      volume: dataset
  - stage: metric.mesh_topology
    label: topo_mt5
    params:
      {}
    inputs:
      mesh: mt5
  - stage: iso.marching_tetrahedra
    label: mt6
    params:
      threshold: 0
      shell: true
      normals: gradient
      split: six
    default_inputs:
      volume: dataset
  - stage: metric.mesh_topology
    label: topo_mt6
    params:
      {}
    inputs:
      mesh: mt6
  - stage: iso.mc33
    label: mc33
    params:
      threshold: 0
      shell: true
      normals: gradient
    default_inputs:
      volume: dataset
  - stage: metric.mesh_topology
    label: topo_mc33
    params:
      {}
    inputs:
      mesh: mc33
  - stage: iso.fast
    label: fast
    params:
      threshold: 0
      shell: true
      normals: gradient
      ambiguity: none
      table: library
      chunk_slabs: 8
    default_inputs:
      volume: dataset
  - stage: metric.mesh_topology
    label: topo_fast
    params:
      {}
    inputs:
      mesh: fast
  - stage: iso.fast
    label: fast33
    params:
      threshold: 0
      shell: true
      normals: gradient
      ambiguity: mc33
      table: library
      chunk_slabs: 8
    default_inputs:
      volume: dataset
  - stage: metric.mesh_topology
    label: topo_fast33
    params:
      {}
    inputs:
      mesh: fast33
sweep:
  zip:
    - dataset: [noise, noise_up, ct12]
      mcp.threshold: [0.5, 0.5, 400]
      mc.threshold: [0.5, 0.5, 400]
      mcf.threshold: [0.5, 0.5, 400]
      mca.threshold: [0.5, 0.5, 400]
      mt5.threshold: [0.5, 0.5, 400]
      mt6.threshold: [0.5, 0.5, 400]
      mc33.threshold: [0.5, 0.5, 400]
      fast.threshold: [0.5, 0.5, 400]
      fast33.threshold: [0.5, 0.5, 400]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: none
  volumes: none
inputs:
  ct12:
    - path: ../shared/data/volumes/cthead/CThead.%d
      canonical_index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,2,0],[0,0,0,1]]"
      dims: 256 256 113
      index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,2,0],[0,0,0,1]]"
      spacing: 1 1 2
      type: uint16
run:
  git_revision: bf7016a0f78c-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/topology.yaml
  config_key: 10b1a2f5ce28d06a
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 0
