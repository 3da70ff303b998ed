experiment: thesis/dsr_animation
title: "Direct surface rendering animations: rotation and threshold sweep of hydrogen"
datasets:
  hydrogen_f:
    stage: source.nrrd
    params:
      path: ../shared/data/volumes/hydrogen.nrrd
      non_finite: error
      replacement: 0
  hydrogen8:
    stage: source.quantise
    params:
      r: 0
      s: 1
    inputs:
      volume: hydrogen_f
steps:
  - stage: dsr.render
    label: dsr
    params:
      view: [90, 0, 0]
      width: 200
      height: 200
      projection: orthographic
      fov: 30
      zoom: 1.5
      threshold: 64
      intersection: linear
      traversal: plain
      depth_cue: true
      idc: 0
      ka: 0.2
      kd: 0.7
      ks: 0.3
      shininess: 20
      colour: [1, 1, 1]
      planes: []
      mirrors: []
      mirror_colours: []
      reflectivity: 0.7
      mirror_bounces: 2
      texture: false
      texture_range: []
      colour_map: rainbow
    default_inputs:
      volume: dataset
sweep:
  zip:
    - dataset: [hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8]
      dsr.view: [[30, 0, 0], [30, 30, 0], [30, 60, 0], [30, 90, 0], [30, 120, 0], [30, 150, 0], [30, 180, 0], [30, 210, 0], [30, 240, 0], [30, 270, 0], [30, 300, 0], [30, 330, 0], [30, 0, 0], [30, 0, 0], [30, 0, 0], [30, 0, 0], [30, 0, 0], [30, 0, 0], [30, 0, 0], [30, 0, 0], [30, 0, 0]]
      dsr.threshold: [64, 64, 64, 64, 64, 64, 64, 64, 64, 64, 64, 64, 10, 40, 70, 100, 130, 160, 190, 220, 250]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: png
  png_bits: 8
  volumes: none
inputs:
  hydrogen_f:
    - path: ../shared/data/volumes/hydrogen.nrrd
      canonical_index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"
      dims: 64 64 64
      index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"
      spacing: 1 1 1
      type: float
run:
  git_revision: b6d2e3c813f4-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/dsr_animation.yaml
  config_key: a0ba8a9702a06656
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 1
