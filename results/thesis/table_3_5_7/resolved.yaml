experiment: thesis/table_3_5_7
title: "Thesis Tables 3.5-3.7: viewing models and accelerations"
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
  ironprot:
    stage: source.nrrd
    params:
      path: ../shared/data/volumes/ironprot.nrrd
      non_finite: error
      replacement: 0
steps:
  - stage: vr.levoy
    label: std
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: hydrogen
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
    label: std_t
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0.1
      transfer: hydrogen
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
  - stage: vr.unshaded
    label: noshade_t
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0.1
      transfer: hydrogen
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
  - stage: vr.template
    label: templ_t
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0.1
      transfer: hydrogen
      ranges: []
      tf_scale: 1
      depth_cue: false
      window: []
      level_width: []
      reference: true
      reference_step: 0.1
      model: levoy_f2b
    default_inputs:
      volume: dataset
  - stage: vr.levoy
    label: bil_t
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: bilinear
      step: 1
      opacity_correction: false
      epsilon: 0.1
      transfer: hydrogen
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
    label: jump_t
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: jumps
      step: 1
      opacity_correction: false
      epsilon: 0.1
      transfer: hydrogen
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
    label: bil
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: bilinear
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: hydrogen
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
    label: jump
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: jumps
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: hydrogen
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
  - stage: vr.xray
    label: xray
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: hydrogen
      ranges: []
      tf_scale: 1
      depth_cue: false
      window: []
      level_width: []
      reference: true
      reference_step: 0.1
      rule: trapezium
    default_inputs:
      volume: dataset
  - stage: vr.mip
    label: mip
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: hydrogen
      ranges: []
      tf_scale: 1
      depth_cue: false
      window: []
      level_width: []
      reference: true
      reference_step: 0.1
    default_inputs:
      volume: dataset
  - stage: vr.depth_mip
    label: dmip
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: hydrogen
      ranges: []
      tf_scale: 1
      depth_cue: false
      window: []
      level_width: []
      reference: true
      reference_step: 0.1
    default_inputs:
      volume: dataset
  - stage: vr.sabella
    label: sab
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: hydrogen
      ranges: []
      tf_scale: 1
      depth_cue: false
      window: []
      level_width: []
      reference: true
      reference_step: 0.1
    default_inputs:
      volume: dataset
  - stage: vr.adaptive
    label: adapt
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: hydrogen
      ranges: []
      tf_scale: 1
      depth_cue: false
      window: []
      level_width: []
      reference: true
      reference_step: 0.1
      model: levoy_f2b
      classification: pre
      initial_size: 16
      tolerance: 0.0275
    default_inputs:
      volume: dataset
  - stage: vr.fast
    label: fast_t
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      step: 1
      opacity_correction: false
      epsilon: 0.1
      transfer: hydrogen
      ranges: []
      tf_scale: 1
      depth_cue: false
      reference: true
      reference_step: 0.1
      block: 8
      skip_empty: true
      packets: true
      simd_shading: true
      compare_levoy: true
    default_inputs:
      volume: dataset
  - stage: vr.levoy
    label: post_t
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0.1
      transfer: hydrogen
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
  - stage: vr.template
    label: templ_p
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: perspective
      fov: 30
      zoom: 1
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0.1
      transfer: hydrogen
      ranges: []
      tf_scale: 1
      depth_cue: false
      window: []
      level_width: []
      reference: true
      reference_step: 0.1
      model: levoy_f2b
    default_inputs:
      volume: dataset
  - stage: vr.adaptive
    label: adapt_x
    params:
      view: [45, 45, 45]
      width: 400
      height: 400
      projection: orthographic
      fov: 30
      zoom: 1
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: hydrogen
      ranges: []
      tf_scale: 1
      depth_cue: false
      window: []
      level_width: []
      reference: true
      reference_step: 0.1
      model: xray_trapezium
      classification: pre
      initial_size: 16
      tolerance: 0.0275
    default_inputs:
      volume: dataset
sweep:
  zip:
    - dataset: [ct12, hydrogen8, ironprot]
      std.transfer: [cthead, hydrogen, ranges]
      std.reference_step: [0.5, 0.1, 0.1]
      std.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      std_t.transfer: [cthead, hydrogen, ranges]
      std_t.reference_step: [0.5, 0.1, 0.1]
      std_t.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      noshade_t.transfer: [cthead, hydrogen, ranges]
      noshade_t.reference_step: [0.5, 0.1, 0.1]
      noshade_t.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      templ_t.transfer: [cthead, hydrogen, ranges]
      templ_t.reference_step: [0.5, 0.1, 0.1]
      templ_t.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      bil_t.transfer: [cthead, hydrogen, ranges]
      bil_t.reference_step: [0.5, 0.1, 0.1]
      bil_t.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      jump_t.transfer: [cthead, hydrogen, ranges]
      jump_t.reference_step: [0.5, 0.1, 0.1]
      jump_t.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      bil.transfer: [cthead, hydrogen, ranges]
      bil.reference_step: [0.5, 0.1, 0.1]
      bil.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      jump.transfer: [cthead, hydrogen, ranges]
      jump.reference_step: [0.5, 0.1, 0.1]
      jump.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      xray.transfer: [cthead, hydrogen, ranges]
      xray.reference_step: [0.5, 0.1, 0.1]
      xray.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      mip.transfer: [cthead, hydrogen, ranges]
      mip.reference_step: [0.5, 0.1, 0.1]
      mip.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      dmip.transfer: [cthead, hydrogen, ranges]
      dmip.reference_step: [0.5, 0.1, 0.1]
      dmip.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      sab.transfer: [cthead, hydrogen, ranges]
      sab.reference_step: [0.5, 0.1, 0.1]
      sab.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      adapt.transfer: [cthead, hydrogen, ranges]
      adapt.reference_step: [0.5, 0.1, 0.1]
      adapt.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      fast_t.transfer: [cthead, hydrogen, ranges]
      fast_t.reference_step: [0.5, 0.1, 0.1]
      fast_t.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      post_t.transfer: [cthead, hydrogen, ranges]
      post_t.reference_step: [0.5, 0.1, 0.1]
      post_t.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      templ_p.transfer: [cthead, hydrogen, ranges]
      templ_p.reference_step: [0.5, 0.1, 0.1]
      templ_p.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
      adapt_x.transfer: [cthead, hydrogen, ranges]
      adapt_x.reference_step: [0.5, 0.1, 0.1]
      adapt_x.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
repeats: 2
warmups: 1
outputs:
  meshes: false
  images: png
  png_bits: 8
  volumes: none
  chart:
    - name: chart
      x:
        - std.render_ms
        - std_t.render_ms
        - noshade_t.render_ms
        - templ_t.render_ms
        - bil_t.render_ms
        - jump_t.render_ms
        - bil.render_ms
      labels:
        - Standard no
        - Standard yes (eps = 0.1)
        - No shading yes (eps = 0.1)
        - Template yes (eps = 0.1)
        - Bilinear yes (eps = 0.1)
        - Jumps yes (eps = 0.1)
        - Bilinear no
      y:
        - std.rmse
        - std_t.rmse
        - noshade_t.rmse
        - templ_t.rmse
        - bil_t.rmse
        - jump_t.rmse
        - bil.rmse
      logx: true
      logy: false
      lines: false
      error_bars: minmax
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
  ironprot:
    - path: ../shared/data/volumes/ironprot.nrrd
      canonical_index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"
      dims: 68 68 68
      index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"
      spacing: 1 1 1
      type: uint8
run:
  git_revision: 5604fcd214f7-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/table_3_5_7.yaml
  config_key: eaa5b7de9b65db0b
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 3
