experiment: thesis/dsr_meshes
title: DSR on voxelised meshes against Embree hits on the mesh
datasets:
  bunny:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/bunny_lowres.obj
      scale: 1
      translate: [0, 0, 0]
  cow:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/cow.off
      scale: 1
      translate: [0, 0, 0]
  femur:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/femur.off
      scale: 1
      translate: [0, 0, 0]
  torus3:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/3torus.off
      scale: 1
      translate: [0, 0, 0]
steps:
  - stage: vox.distance
    label: sdf
    params:
      resolution: 32
      padding: 3
      sign: winding
      band: narrow
      distance: 2d
      cull: true
      cull_voxels: 3.4641016151377544
      triangles: binned
      inside: positive
      far_voxels: 3
      vdb: ""
    inputs:
      mesh: dataset
  - stage: dsr.render
    label: dsr
    params:
      view: [60, 20, 0]
      width: 96
      height: 96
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
    inputs:
      volume: sdf.volume
  - stage: dsr.render
    label: dsrx
    params:
      view: [60, 20, 0]
      width: 96
      height: 96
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
    inputs:
      volume: sdf.volume
  - stage: shade.grey26
    label: g26
    params:
      view: [60, 20, 0]
      width: 96
      height: 96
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
    inputs:
      volume: sdf.volume
  - stage: metric.surface_image
    label: err_dsr
    params:
      truth: mesh
      threshold: ~
      step: 0.05
    inputs:
      geometry: dsr.geometry
      mesh: dataset
    default_inputs:
      volume: sdf.volume
  - stage: metric.surface_image
    label: err_dsrx
    params:
      truth: mesh
      threshold: ~
      step: 0.05
    inputs:
      geometry: dsrx.geometry
      mesh: dataset
    default_inputs:
      volume: sdf.volume
  - stage: metric.surface_image
    label: err_g26
    params:
      truth: mesh
      threshold: ~
      step: 0.05
    inputs:
      geometry: g26.geometry
      mesh: dataset
    default_inputs:
      volume: sdf.volume
sweep:
  grid:
    sdf.resolution: [32]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: true
  volumes: none
  chart:
    - name: chart
      x:
        - dsr.render_ms
        - dsrx.render_ms
        - g26.render_ms
      labels:
        - DSR, eq. 4.14
        - DSR, exact root
        - grey-level gradient, 26 neighbours
      y:
        - err_dsr.depth_mean_voxels
        - err_dsrx.depth_mean_voxels
        - err_g26.depth_mean_voxels
      logx: true
      logy: true
      lines: false
      error_bars: minmax
run:
  git_revision: 0e38e52ef85b-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/dsr_meshes.yaml
  config_key: ca17f17e191fbf03
  quick: true
  shard: 0/1
  hosts:
    - vm
  builds: 12
