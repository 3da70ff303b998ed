experiment: thesis/dsr_accuracy
title: "Direct surface rendering and voxel shading: depth and normal error against analytic truth"
datasets:
  sphere:
    stage: source.sphere
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      radius: ~
  torus:
    stage: source.torus
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      major_radius: ~
      minor_radius: ~
  thin_torus:
    stage: source.torus
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      major_radius: 20
      minor_radius: 1.2
  marschner_lobb:
    stage: source.marschner_lobb
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      fm: 6
      alpha: 0.25
  sphere8:
    stage: source.quantise
    params:
      r: -40
      s: 40
    inputs:
      volume: sphere
steps:
  - stage: dsr.render
    label: dsr
    params:
      view: [90, 0, 0]
      width: 256
      height: 256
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
  - stage: dsr.render
    label: dsrx
    params:
      view: [90, 0, 0]
      width: 256
      height: 256
      projection: orthographic
      fov: 30
      zoom: 1
      threshold: 0
      intersection: exact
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
    label: err_dsrx
    params:
      truth: field
      threshold: ~
      step: 0.05
    inputs:
      geometry: dsrx.geometry
    default_inputs:
      field: dataset
      volume: dataset
  - stage: shade.depth
    label: depth
    params:
      view: [90, 0, 0]
      width: 256
      height: 256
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
    label: zgc
    params:
      view: [90, 0, 0]
      width: 256
      height: 256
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
    label: err_zgc
    params:
      truth: field
      threshold: ~
      step: 0.05
    inputs:
      geometry: zgc.geometry
    default_inputs:
      field: dataset
      volume: dataset
  - stage: shade.zgradient
    label: zgf
    params:
      view: [90, 0, 0]
      width: 256
      height: 256
      projection: orthographic
      fov: 30
      zoom: 1
      threshold: 0
      cast: voxel
      step: 0.5
      difference: forward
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
    label: err_zgf
    params:
      truth: field
      threshold: ~
      step: 0.05
    inputs:
      geometry: zgf.geometry
    default_inputs:
      field: dataset
      volume: dataset
  - stage: shade.zgradient
    label: zgb
    params:
      view: [90, 0, 0]
      width: 256
      height: 256
      projection: orthographic
      fov: 30
      zoom: 1
      threshold: 0
      cast: voxel
      step: 0.5
      difference: backward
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
    label: err_zgb
    params:
      truth: field
      threshold: ~
      step: 0.05
    inputs:
      geometry: zgb.geometry
    default_inputs:
      field: dataset
      volume: dataset
  - stage: shade.constant
    label: const
    params:
      view: [90, 0, 0]
      width: 256
      height: 256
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
    label: err_const
    params:
      truth: field
      threshold: ~
      step: 0.05
    inputs:
      geometry: const.geometry
    default_inputs:
      field: dataset
      volume: dataset
  - stage: shade.contextual
    label: ctx
    params:
      view: [90, 0, 0]
      width: 256
      height: 256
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
    label: err_ctx
    params:
      truth: field
      threshold: ~
      step: 0.05
    inputs:
      geometry: ctx.geometry
    default_inputs:
      field: dataset
      volume: dataset
  - stage: shade.grey6
    label: g6
    params:
      view: [90, 0, 0]
      width: 256
      height: 256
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
      width: 256
      height: 256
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
  - stage: shade.adaptive
    label: adapt
    params:
      view: [90, 0, 0]
      width: 256
      height: 256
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
    label: err_adapt
    params:
      truth: field
      threshold: ~
      step: 0.05
    inputs:
      geometry: adapt.geometry
    default_inputs:
      field: dataset
      volume: dataset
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
  - stage: metric.surface_image
    label: tri_dsr
    params:
      truth: trilinear
      threshold: ~
      step: 0.02
    inputs:
      geometry: dsr.geometry
      volume: dataset
    default_inputs:
      field: dataset
  - stage: metric.surface_image
    label: tri_dsrx
    params:
      truth: trilinear
      threshold: ~
      step: 0.02
    inputs:
      geometry: dsrx.geometry
      volume: dataset
    default_inputs:
      field: dataset
  - stage: metric.surface_image
    label: mesh_dsr
    params:
      truth: mesh
      threshold: ~
      step: 0.05
    inputs:
      geometry: dsr.geometry
      mesh: mc
    default_inputs:
      field: dataset
      volume: dataset
  - stage: metric.surface_image
    label: mesh_dsrx
    params:
      truth: mesh
      threshold: ~
      step: 0.05
    inputs:
      geometry: dsrx.geometry
      mesh: mc
    default_inputs:
      field: dataset
      volume: dataset
  - stage: metric.surface_image
    label: mesh_g6
    params:
      truth: mesh
      threshold: ~
      step: 0.05
    inputs:
      geometry: g6.geometry
      mesh: mc
    default_inputs:
      field: dataset
      volume: dataset
sweep:
  zip:
    - dataset: [sphere, torus, thin_torus, marschner_lobb, sphere8]
      dsr.threshold: [0, 0, 0, 0.5, 128]
      dsrx.threshold: [0, 0, 0, 0.5, 128]
      depth.threshold: [0, 0, 0, 0.5, 128]
      zgc.threshold: [0, 0, 0, 0.5, 128]
      zgf.threshold: [0, 0, 0, 0.5, 128]
      zgb.threshold: [0, 0, 0, 0.5, 128]
      const.threshold: [0, 0, 0, 0.5, 128]
      ctx.threshold: [0, 0, 0, 0.5, 128]
      g6.threshold: [0, 0, 0, 0.5, 128]
      g26.threshold: [0, 0, 0, 0.5, 128]
      adapt.threshold: [0, 0, 0, 0.5, 128]
      mc.threshold: [0, 0, 0, 0.5, 128]
    - dsr.view: [[30, 20, 0], [0, 0, 0]]
      dsrx.view: [[30, 20, 0], [0, 0, 0]]
      depth.view: [[30, 20, 0], [0, 0, 0]]
      zgc.view: [[30, 20, 0], [0, 0, 0]]
      zgf.view: [[30, 20, 0], [0, 0, 0]]
      zgb.view: [[30, 20, 0], [0, 0, 0]]
      const.view: [[30, 20, 0], [0, 0, 0]]
      ctx.view: [[30, 20, 0], [0, 0, 0]]
      g6.view: [[30, 20, 0], [0, 0, 0]]
      g26.view: [[30, 20, 0], [0, 0, 0]]
      adapt.view: [[30, 20, 0], [0, 0, 0]]
repeats: 3
warmups: 1
outputs:
  meshes: false
  images: none
  volumes: none
  chart:
    - name: chart
      x:
        - dsr.render_ms
        - dsrx.render_ms
        - depth.render_ms
        - zgc.render_ms
        - zgf.render_ms
        - zgb.render_ms
        - const.render_ms
        - ctx.render_ms
        - g6.render_ms
        - g26.render_ms
        - adapt.render_ms
      labels:
        - DSR linear (eq. 4.14)
        - DSR exact (cubic root)
        - depth only (§4.3.2)
        - Z-gradient central (§4.3.3)
        - Z-gradient forward
        - Z-gradient backward
        - constant / face (§4.3.4)
        - contextual (§4.3.5)
        - grey-level 6 (eq. 4.11)
        - grey-level 26 (eq. 4.12)
        - adaptive grey-level (§4.3.6)
      y:
        - err_dsr.depth_mean_voxels
        - err_dsrx.depth_mean_voxels
        - err_depth.depth_mean_voxels
        - err_zgc.depth_mean_voxels
        - err_zgf.depth_mean_voxels
        - err_zgb.depth_mean_voxels
        - err_const.depth_mean_voxels
        - err_ctx.depth_mean_voxels
        - err_g6.depth_mean_voxels
        - err_g26.depth_mean_voxels
        - err_adapt.depth_mean_voxels
      logx: true
      logy: true
      lines: false
      error_bars: minmax
    - name: chart_normals
      x:
        - dsr.render_ms
        - dsrx.render_ms
        - zgc.render_ms
        - zgf.render_ms
        - zgb.render_ms
        - const.render_ms
        - ctx.render_ms
        - g6.render_ms
        - g26.render_ms
        - adapt.render_ms
      labels:
        - DSR linear (eq. 4.14)
        - DSR exact (cubic root)
        - Z-gradient central (§4.3.3)
        - Z-gradient forward
        - Z-gradient backward
        - constant / face (§4.3.4)
        - contextual (§4.3.5)
        - grey-level 6 (eq. 4.11)
        - grey-level 26 (eq. 4.12)
        - adaptive grey-level (§4.3.6)
      y:
        - err_dsr.normal_mean_deg
        - err_dsrx.normal_mean_deg
        - err_zgc.normal_mean_deg
        - err_zgf.normal_mean_deg
        - err_zgb.normal_mean_deg
        - err_const.normal_mean_deg
        - err_ctx.normal_mean_deg
        - err_g6.normal_mean_deg
        - err_g26.normal_mean_deg
        - err_adapt.normal_mean_deg
      logx: true
      logy: true
      lines: false
      error_bars: minmax
run:
  git_revision: b6d2e3c813f4-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/dsr_accuracy.yaml
  config_key: 424df38117ed3fff
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 55
