experiment: examples/sparse_2048
title: "bunny.ply at 2048^3: voxelised into a sparse tree and rendered from it"
datasets:
  bunny:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/bunny.ply
      scale: 1
      translate: [0, 0, 0]
steps:
  - stage: vox.distance
    label: vox
    params:
      resolution: 2048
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
      storage: sparse
    inputs:
      mesh: dataset
  - stage: dsr.render
    label: dsr
    params:
      view: [0, 0, 0]
      width: 512
      height: 512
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
      volume: vox.volume
  - stage: dsr.render
    label: side
    params:
      view: [0, 90, 0]
      width: 512
      height: 512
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
      volume: vox.volume
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: png
  png_bits: 8
  volumes: none
run:
  git_revision: a5183bc12bfa-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/examples/sparse_2048.yaml
  config_key: 990b09bf9f985a26
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 2
