experiment: examples/vdb_level_set
title: An OpenVDB narrow-band level set read back and tiled
datasets:
  bunny:
    stage: source.vdb
    params:
      path: results/thesis/fig_5_7b/bunny_in_cthead.vdb
      grid: ""
steps:
  - stage: iso.marching_cubes
    label: mc
    params:
      threshold: 0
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
  - stage: metric.mesh_render
    label: img
    params:
      view: [90, 0, 0]
      width: 256
      height: 256
      projection: orthographic
      fov: 30
      zoom: 1
      colour: [0.9, 0.85, 0.75]
    inputs:
      mesh: mc
    default_inputs:
      volume: dataset
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: png
  png_bits: 8
  volumes: none
inputs:
  bunny:
    - path: results/thesis/fig_5_7b/bunny_in_cthead.vdb
      grid: sdf
      type: float
run:
  git_revision: 2acf9b440e80-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/examples/vdb_level_set.yaml
  config_key: 2ee2062835f8849f
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 1
