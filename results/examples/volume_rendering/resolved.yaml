experiment: examples/volume_rendering
title: Volume rendering models on the analytic hydrogen orbital
datasets:
  hydrogen_f:
    stage: source.hydrogen
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      orbital: 3dz2
      bohr: ~
  hydrogen8:
    stage: source.quantise
    params:
      r: 0
      s: 1
    inputs:
      volume: hydrogen_f
steps:
  - stage: vr.levoy
    label: levoy
    params:
      view: [45, 45, 45]
      width: 256
      height: 256
      projection: orthographic
      fov: 30
      zoom: 2
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: hydrogen
      ranges: []
      tf_scale: 1
      depth_cue: false
      reference: true
      reference_step: 0.1
      order: front_to_back
      classification: pre
  - stage: vr.levoy
    label: levoy_bil
    params:
      view: [45, 45, 45]
      width: 256
      height: 256
      projection: orthographic
      fov: 30
      zoom: 2
      sampling: bilinear
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: hydrogen
      ranges: []
      tf_scale: 1
      depth_cue: false
      reference: true
      reference_step: 0.1
      order: front_to_back
      classification: pre
  - stage: vr.depth_cue
    label: cue
    params:
      view: [45, 45, 45]
      width: 256
      height: 256
      projection: orthographic
      fov: 30
      zoom: 2
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: hydrogen
      ranges: []
      tf_scale: 1
      depth_cue: false
      reference: true
      reference_step: 0.1
      classification: pre
  - stage: vr.mip
    label: mip
    params:
      view: [45, 45, 45]
      width: 256
      height: 256
      projection: orthographic
      fov: 30
      zoom: 2
      sampling: trilinear
      step: 1
      opacity_correction: false
      epsilon: 0
      transfer: hydrogen
      ranges: []
      tf_scale: 1
      depth_cue: false
      reference: true
      reference_step: 0.1
  - stage: metric.image
    label: bil_vs_tri
    params:
      alpha: false
    inputs:
      image: levoy_bil
      reference: levoy
sweep:
  grid:
    dataset: [hydrogen8]
  zip:
    - levoy.view: [[45, 45, 45], [0, 90, 0]]
      levoy_bil.view: [[45, 45, 45], [0, 90, 0]]
      cue.view: [[45, 45, 45], [0, 90, 0]]
      mip.view: [[45, 45, 45], [0, 90, 0]]
repeats: 3
warmups: 1
outputs:
  meshes: false
  images: true
  chart:
    - name: chart
      x:
        - levoy.render_ms
        - levoy_bil.render_ms
        - cue.render_ms
        - mip.render_ms
      labels:
        - Levoy trilinear
        - Levoy bilinear
        - depth cue
        - MIP
      y:
        - levoy.rmse
        - levoy_bil.rmse
        - cue.rmse
        - mip.rmse
      logx: true
      logy: false
      lines: false
      error_bars: minmax
run:
  git_revision: bbfb3c959a3f-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/examples/volume_rendering.yaml
  config_key: e49b58f34a310805
  quick: false
