experiment: bench/vr_fast_512
title: "vr.fast at 512^3 float: peak memory and build time"
datasets:
  h:
    stage: source.hydrogen
    params:
      dims: [512, 512, 512]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      orbital: 3dz2
      bohr: ~
steps:
  - stage: vr.fast
    label: fast
    params:
      view: [45, 45, 45]
      width: 512
      height: 512
      projection: orthographic
      fov: 30
      zoom: 1
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: hydrogen
      ranges: []
      tf_scale: 0.00392156862745098
      depth_cue: false
      reference: false
      reference_step: 0.1
      block: 8
      skip_empty: true
      packets: true
      simd_shading: true
      compare_levoy: false
    default_inputs:
      volume: dataset
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: none
  volumes: none
run:
  git_revision: 699dfe91a22a-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 1
  config_file: configs/bench/vr_fast_512.yaml
  config_key: 1a55deb1e11f90aa
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 1
