experiment: compare/vr_convergence
title: vr.levoy's own convergence on CThead around a one-voxel step, along a principal axis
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
steps:
  - stage: vr.levoy
    label: pre
    params:
      view: [90, 0, 0]
      width: 512
      height: 512
      projection: orthographic
      fov: 30
      zoom: 1.5
      sampling: trilinear
      step: 1
      sample_offset: 0
      opacity_correction: true
      epsilon: 0
      transfer: cthead
      ranges: []
      tf_scale: 1
      depth_cue: false
      window: []
      level_width: []
      reference: true
      reference_step: 0.1
      order: front_to_back
      classification: pre
    default_inputs:
      volume: dataset
  - stage: vr.levoy
    label: post
    params:
      view: [90, 0, 0]
      width: 512
      height: 512
      projection: orthographic
      fov: 30
      zoom: 1.5
      sampling: trilinear
      step: 1
      sample_offset: 0
      opacity_correction: true
      epsilon: 0
      transfer: cthead
      ranges: []
      tf_scale: 1
      depth_cue: false
      window: []
      level_width: []
      reference: true
      reference_step: 0.1
      order: front_to_back
      classification: post
    default_inputs:
      volume: dataset
  - stage: vr.unshaded
    label: unshaded
    params:
      view: [90, 0, 0]
      width: 512
      height: 512
      projection: orthographic
      fov: 30
      zoom: 1.5
      sampling: trilinear
      step: 1
      sample_offset: 0
      opacity_correction: true
      epsilon: 0
      transfer: cthead
      ranges: []
      tf_scale: 1
      depth_cue: false
      window: []
      level_width: []
      reference: true
      reference_step: 0.1
      classification: pre
    default_inputs:
      volume: dataset
sweep:
  zip:
    - pre.step: [0.5, 0.75, 0.9, 1, 1.1, 1.25, 2]
      post.step: [0.5, 0.75, 0.9, 1, 1.1, 1.25, 2]
      unshaded.step: [0.5, 0.75, 0.9, 1, 1.1, 1.25, 2]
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
  git_revision: a9637d74cb1b-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/compare/vr_convergence.yaml
  config_key: 300cf7d27c6bd767
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 0
