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
  - stage: metric.mesh_topology
    label: topo
    params:
      {}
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
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: true
run:
  git_revision: 0f74e2b3eeeb
  compiler: gcc 12.2.0
  cpu: Intel(R) Xeon(R) Processor
  threads: 2
  config_file: configs/examples/vdb_level_set.yaml
  config_key: 6152a9619250e75d
  quick: false
