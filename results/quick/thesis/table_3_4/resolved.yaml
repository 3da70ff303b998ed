experiment: thesis/table_3_4
title: "Thesis Table 3.4: CThead, sampling methods and adaptive termination"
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
    label: vr
    params:
      view: [45, 45, 45]
      width: 64
      height: 64
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: cthead
      ranges: []
      tf_scale: 1
      depth_cue: false
      window: []
      reference: true
      reference_step: 0.5
      order: front_to_back
      classification: pre
    default_inputs:
      volume: dataset
sweep:
  grid:
    dataset: [ct12]
    vr.view: [[45, 45, 45], [0, 90, 0], [45, 0, 45]]
    vr.epsilon: [0, 0.1]
    vr.sampling: [trilinear, jumps, bilinear]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: true
  volumes: none
  chart:
    - name: chart
      x: vr.render_ms
      y: vr.rmse
      series: vr.sampling
      logx: true
      logy: false
      lines: false
      error_bars: minmax
run:
  git_revision: 0e38e52ef85b-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/table_3_4.yaml
  config_key: 2ef811308c5b4d1e
  quick: true
  shard: 0/1
  hosts:
    - vm
  builds: 0
