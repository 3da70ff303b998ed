experiment: thesis/table_4_1
title: "Thesis Table 4.1: direct surface rendering and real-time cutting"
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
  mri8:
    stage: source.nifti
    params:
      path: ../shared/data/volumes/mni152_t1.nii.gz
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
steps:
  - stage: dsr.render
    label: dsr
    params:
      view: [90, 0, 0]
      width: 300
      height: 300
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
  - stage: cut.planes
    label: cut
    params:
      view: [90, 0, 0]
      width: 300
      height: 300
      projection: orthographic
      fov: 30
      zoom: 1
      thresholds: [0]
      intersection: linear
      depth_cue: true
      idc: 0
      ka: 0.2
      kd: 0.7
      ks: 0.3
      shininess: 20
      colour: [1, 1, 1]
      planes: []
      colours: []
      light: [0, 0, 0]
    default_inputs:
      volume: dataset
  - stage: dsr.render
    label: dsrcut
    params:
      view: [90, 0, 0]
      width: 300
      height: 300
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
  - stage: metric.image
    label: same
    params:
      alpha: true
    inputs:
      image: cut.image
      reference: dsrcut.image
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
sweep:
  zip:
    - dataset: [ct12, ct12, ct12, ct12, mri8, mri8, mri8, mri8, hydrogen8, hydrogen8, hydrogen8, hydrogen8]
      dsr.threshold: [400, 400, 400, 400, 90, 90, 90, 90, 64, 64, 64, 64]
      dsrcut.threshold: [400, 400, 400, 400, 90, 90, 90, 90, 64, 64, 64, 64]
      mc.threshold: [400, 400, 400, 400, 90, 90, 90, 90, 64, 64, 64, 64]
      cut.thresholds: [[400], [400], [400], [400], [90], [90], [90], [90], [64], [64], [64], [64]]
      dsr.view: [[-90, 0, 180], [-90, 0, 180], [-90, 0, 180], [-90, 0, 180], [90, 0, 180], [90, 0, 180], [90, 0, 180], [90, 0, 180], [30, 20, 0], [30, 20, 0], [30, 20, 0], [30, 20, 0]]
      dsr.zoom: [1.3, 1.3, 1.3, 1.3, 1.5, 1.5, 1.5, 1.5, 1.6, 1.6, 1.6, 1.6]
      cut.view: [[-90, 0, 180], [-90, 0, 180], [-90, 0, 180], [-90, 0, 180], [90, 0, 180], [90, 0, 180], [90, 0, 180], [90, 0, 180], [30, 20, 0], [30, 20, 0], [30, 20, 0], [30, 20, 0]]
      cut.zoom: [1.3, 1.3, 1.3, 1.3, 1.5, 1.5, 1.5, 1.5, 1.6, 1.6, 1.6, 1.6]
      dsrcut.view: [[-90, 0, 180], [-90, 0, 180], [-90, 0, 180], [-90, 0, 180], [90, 0, 180], [90, 0, 180], [90, 0, 180], [90, 0, 180], [30, 20, 0], [30, 20, 0], [30, 20, 0], [30, 20, 0]]
      dsrcut.zoom: [1.3, 1.3, 1.3, 1.3, 1.5, 1.5, 1.5, 1.5, 1.6, 1.6, 1.6, 1.6]
      cut.planes: [[0, -1, 0, 0.05], [0, -1, -1, 0.1], [0, -1, 0, 0.05, 1, 0, 0, 0], [0, -1, 0, -0.1, 0, 0, 1, 0.2], [0, 1, 0, 0.1], [0, 1, 0, 0], [0, 1, 0, -0.1], [0, 1, 1, 0.1], [0, 0, 1, 0.1, 0, 0, -1, 0.1], [1, 0, 0, 0.1, -1, 0, 0, 0.1], [0, 1, 1, 0.1, 0, -1, -1, 0.1], [0, 0, 1, 0.1]]
      dsrcut.planes: [[0, -1, 0, 0.05], [0, -1, -1, 0.1], [0, -1, 0, 0.05, 1, 0, 0, 0], [0, -1, 0, -0.1, 0, 0, 1, 0.2], [0, 1, 0, 0.1], [0, 1, 0, 0], [0, 1, 0, -0.1], [0, 1, 1, 0.1], [0, 0, 1, 0.1, 0, 0, -1, 0.1], [1, 0, 0, 0.1, -1, 0, 0, 0.1], [0, 1, 1, 0.1, 0, -1, -1, 0.1], [0, 0, 1, 0.1]]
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
  mri8:
    - path: ../shared/data/volumes/mni152_t1.nii.gz
      canonical_index_to_world: "[[1,0,0,-98],[0,1,0,-98],[0,0,1,-72],[0,0,0,1]]"
      dims: 197 233 189
      index_to_world: "[[-1,0,0,98],[0,-1,0,134],[0,0,1,-72],[0,0,0,1]]"
      spacing: 1 1 1
      type: uint8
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
  config_file: configs/thesis/table_4_1.yaml
  config_key: d6b07da90d324e6e
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 9
