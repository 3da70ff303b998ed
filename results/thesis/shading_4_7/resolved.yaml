experiment: thesis/shading_4_7
title: "Thesis Figures 4.7-4.12: voxel shading methods against direct surface rendering"
datasets:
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
  sphere:
    stage: source.sphere
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      radius: ~
steps:
  - stage: shade.depth
    label: depth
    params:
      view: [90, 0, 0]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      threshold: 0
      cast: voxel
      step: 0.5
      depth_cue: true
      idc: 0
      ka: 0.2
      kd: 0.7
      ks: 0.3
      shininess: 20
      colour: [1, 1, 1]
    default_inputs:
      volume: dataset
  - stage: metric.surface_image
    label: err_depth
    params:
      truth: field
      threshold: ~
      step: 0.05
    inputs:
      geometry: depth.geometry
    default_inputs:
      field: dataset
      volume: dataset
  - stage: shade.zgradient
    label: grad
    params:
      view: [90, 0, 0]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      threshold: 0
      cast: voxel
      step: 0.5
      difference: central
      depth_cue: true
      idc: 0
      ka: 0.2
      kd: 0.7
      ks: 0.3
      shininess: 20
      colour: [1, 1, 1]
    default_inputs:
      volume: dataset
  - stage: metric.surface_image
    label: err_grad
    params:
      truth: field
      threshold: ~
      step: 0.05
    inputs:
      geometry: grad.geometry
    default_inputs:
      field: dataset
      volume: dataset
  - stage: shade.grey6
    label: g6
    params:
      view: [90, 0, 0]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      threshold: 0
      cast: voxel
      step: 0.5
      depth_cue: true
      idc: 0
      ka: 0.2
      kd: 0.7
      ks: 0.3
      shininess: 20
      colour: [1, 1, 1]
    default_inputs:
      volume: dataset
  - stage: metric.surface_image
    label: err_g6
    params:
      truth: field
      threshold: ~
      step: 0.05
    inputs:
      geometry: g6.geometry
    default_inputs:
      field: dataset
      volume: dataset
  - stage: shade.grey26
    label: g26
    params:
      view: [90, 0, 0]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      threshold: 0
      cast: voxel
      step: 0.5
      depth_cue: true
      idc: 0
      ka: 0.2
      kd: 0.7
      ks: 0.3
      shininess: 20
      colour: [1, 1, 1]
    default_inputs:
      volume: dataset
  - stage: metric.surface_image
    label: err_g26
    params:
      truth: field
      threshold: ~
      step: 0.05
    inputs:
      geometry: g26.geometry
    default_inputs:
      field: dataset
      volume: dataset
  - stage: dsr.render
    label: dsr
    params:
      view: [90, 0, 0]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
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
      texture: false
      texture_range: []
      colour_map: rainbow
    default_inputs:
      volume: dataset
  - stage: metric.surface_image
    label: err_dsr
    params:
      truth: field
      threshold: ~
      step: 0.05
    inputs:
      geometry: dsr.geometry
    default_inputs:
      field: dataset
      volume: dataset
sweep:
  zip:
    - dataset: [ct12, hydrogen8, sphere]
      depth.threshold: [400, 64, 0]
      depth.view: [[-90, 0, 180], [30, 20, 0], [30, 20, 0]]
      depth.zoom: [1.3, 1.6, 1.4]
      grad.threshold: [400, 64, 0]
      grad.view: [[-90, 0, 180], [30, 20, 0], [30, 20, 0]]
      grad.zoom: [1.3, 1.6, 1.4]
      g6.threshold: [400, 64, 0]
      g6.view: [[-90, 0, 180], [30, 20, 0], [30, 20, 0]]
      g6.zoom: [1.3, 1.6, 1.4]
      g26.threshold: [400, 64, 0]
      g26.view: [[-90, 0, 180], [30, 20, 0], [30, 20, 0]]
      g26.zoom: [1.3, 1.6, 1.4]
      dsr.threshold: [400, 64, 0]
      dsr.view: [[-90, 0, 180], [30, 20, 0], [30, 20, 0]]
      dsr.zoom: [1.3, 1.6, 1.4]
repeats: 3
warmups: 1
outputs:
  meshes: false
  images: png
  png_bits: 8
  volumes: none
inputs:
  ct12:
    - path: ../shared/data/volumes/cthead/CThead.%d
      canonical_index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,2,0],[0,0,0,1]]"
      dims: 256 256 113
      index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,2,0],[0,0,0,1]]"
      spacing: 1 1 2
      type: uint16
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
  config_file: configs/thesis/shading_4_7.yaml
  config_key: a018301c69e68bc0
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 15
