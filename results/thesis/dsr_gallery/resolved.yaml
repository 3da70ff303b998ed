experiment: thesis/dsr_gallery
title: Direct surface rendering with partial mirrors and texture mapping (thesis page 91)
datasets:
  sphere:
    stage: source.sphere
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      radius: 14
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
  ml:
    stage: source.marschner_lobb
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      fm: 6
      alpha: 0.25
steps:
  - stage: dsr.render
    label: mirrors
    params:
      view: [25, 35, 0]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1.2
      threshold: 0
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
      mirrors: [-z, -x, -y]
      mirror_colours: [0.4, 0.6, 1, 1, 1, 1, 0.5, 1, 0.5]
      reflectivity: 0.7
      mirror_bounces: 2
      texture: false
      texture_range: []
      colour_map: rainbow
    inputs:
      volume: dataset
  - stage: dsr.render
    label: texture
    params:
      view: [25, 35, 0]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1.6
      threshold: 0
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
      texture: true
      texture_range: [0, 1]
      colour_map: rainbow
    inputs:
      volume: dataset
      texture: ml
sweep:
  zip:
    - dataset: [sphere, hydrogen8]
      mirrors.threshold: [0, 64]
      texture.threshold: [0, 64]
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
  config_file: configs/thesis/dsr_gallery.yaml
  config_key: 9b90471ae6ebbe22
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 4
