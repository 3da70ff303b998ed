experiment: thesis/fig_5_7b
title: "Figure 5.7(b): voxelised mesh and CThead in one image"
datasets:
  ct:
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
  pawn:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/bunny_lowres.obj
      scale: 8
      translate: [212, 175, 60]
steps:
  - stage: vox.distance
    label: vox
    params:
      resolution: 60
      padding: 3
      sign: winding
      band: narrow
      distance: 2d
      cull: true
      cull_voxels: 3.4641016151377544
      triangles: all
      inside: positive
      far_voxels: 3
      vdb: results/thesis/fig_5_7b/bunny_in_cthead.vdb
      storage: dense
    inputs:
      mesh: pawn
      like: ct
  - stage: metric.sdf_vs_mesh
    label: err
    params:
      inside: positive
      sign_truth: winding
      sample_stride: 4
    inputs:
      volume: vox.volume
      band: vox.band
      mesh: pawn
  - stage: vox.composite
    label: comp
    params:
      threshold: 1150
      scale: 0.01
    inputs:
      volume: ct
      sdf: vox.volume
  - stage: iso.fast
    label: iso
    params:
      threshold: 0
      shell: true
      normals: gradient
      ambiguity: none
      table: library
      chunk_slabs: 8
    inputs:
      volume: comp
  - stage: metric.mesh_render
    label: render
    params:
      view: [90, 215, 0]
      width: 600
      height: 600
      projection: orthographic
      fov: 30
      zoom: 1
      colour: [0.9, 0.85, 0.75]
    inputs:
      mesh: iso
    default_inputs:
      volume: comp
sweep:
  grid:
    dataset: [ct]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: png
  png_bits: 8
  volumes: none
inputs:
  ct:
    - path: ../shared/data/volumes/cthead/CThead.%d
      canonical_index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,2,0],[0,0,0,1]]"
      dims: 256 256 113
      index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,2,0],[0,0,0,1]]"
      spacing: 1 1 2
      type: uint16
run:
  git_revision: bf7016a0f78c-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/fig_5_7b.yaml
  config_key: 079775ca36cfd615
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 1
