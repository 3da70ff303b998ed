experiment: examples/cutting
title: Intersection buffer and cutting planes on the hydrogen orbital
datasets:
  hydrogen:
    stage: source.hydrogen
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      orbital: 3dz2
      bohr: ~
steps:
  - stage: cut.buffer
    label: buffer
    params:
      view: [60, 20, 0]
      width: 256
      height: 256
      projection: orthographic
      fov: 30
      zoom: 1
      thresholds: [0.05, 0.3]
      intersection: linear
      depth_cue: true
      idc: 0
      ka: 0.2
      kd: 0.7
      ks: 0.3
      shininess: 20
      colour: [1, 1, 1]
      colours: []
  - stage: cut.planes
    label: cut
    params:
      view: [60, 20, 0]
      width: 256
      height: 256
      projection: orthographic
      fov: 30
      zoom: 1
      thresholds: [0.05]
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
  - stage: dsr.render
    label: full
    params:
      view: [60, 20, 0]
      width: 256
      height: 256
      projection: orthographic
      fov: 30
      zoom: 1
      threshold: 0.05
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
  - stage: metric.image
    label: same
    params:
      alpha: true
    inputs:
      image: cut.image
      reference: full.image
sweep:
  zip:
    - cut.planes: [[0, 1, 0, 0], [0, 0, 1, 0.2], [1, 0, 0, 0.1, -1, 0, 0, 0.1]]
      full.planes: [[0, 1, 0, 0], [0, 0, 1, 0.2], [1, 0, 0, 0.1, -1, 0, 0, 0.1]]
repeats: 3
warmups: 0
outputs:
  meshes: false
  images: true
run:
  git_revision: b3086633bfb0
  compiler: gcc 12.2.0
  cpu: Intel(R) Xeon(R) Processor
  threads: 2
  config_file: configs/examples/cutting.yaml
  config_key: 6970aaae6548248e
  quick: false
