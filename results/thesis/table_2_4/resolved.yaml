experiment: thesis/table_2_4
title: "Thesis Table 2.4: isosurface traversal methods"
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
  ct8:
    stage: source.quantise
    params:
      r: 0
      s: 4080
    inputs:
      volume: ct12
  mri8:
    stage: source.nifti
    params:
      path: ../shared/data/volumes/mni152_t1.nii.gz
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
  lobster8:
    stage: source.nrrd
    params:
      path: ../shared/data/volumes/neghip.nrrd
      non_finite: error
      replacement: 0
  cube_f:
    stage: source.cube
    params:
      dims: [100, 100, 100]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      half_size: 30
  cube8:
    stage: source.quantise
    params:
      r: -40
      s: 40
    inputs:
      volume: cube_f
  sphere_f:
    stage: source.sphere
    params:
      dims: [100, 100, 100]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      radius: 40
  sphere8:
    stage: source.quantise
    params:
      r: -40
      s: 40
    inputs:
      volume: sphere_f
steps:
  - stage: iso.marching_cubes
    label: mc
    params:
      threshold: 0
      shell: true
      normals: gradient
      ambiguity: none
      table: library
    default_inputs:
      volume: dataset
  - stage: iso.octree
    label: oct
    params:
      threshold: 0
      shell: true
      normals: gradient
      ambiguity: none
      table: library
    default_inputs:
      volume: dataset
  - stage: iso.index
    label: idx
    params:
      threshold: 0
      shell: true
      normals: gradient
      ambiguity: none
      table: library
      buckets: 256
    default_inputs:
      volume: dataset
  - stage: iso.chain_of_cubes
    label: chain
    params:
      threshold: 0
      shell: true
      normals: gradient
      ambiguity: none
      table: library
      seeds: ray
      seed: []
      report_missed: true
    default_inputs:
      volume: dataset
  - stage: iso.fast
    label: fast
    params:
      threshold: 0
      shell: true
      normals: gradient
      ambiguity: none
      table: library
      chunk_slabs: 8
    default_inputs:
      volume: dataset
  - stage: metric.mesh_topology
    label: topo
    params:
      {}
    default_inputs:
      mesh: fast
sweep:
  zip:
    - dataset: [ct12, ct8, mri8, hydrogen8, lobster8, cube8, sphere8]
      mc.threshold: [400, 25, 90, 128, 132, 128, 128]
      oct.threshold: [400, 25, 90, 128, 132, 128, 128]
      idx.threshold: [400, 25, 90, 128, 132, 128, 128]
      chain.threshold: [400, 25, 90, 128, 132, 128, 128]
      fast.threshold: [400, 25, 90, 128, 132, 128, 128]
repeats: 5
warmups: 1
outputs:
  meshes: false
  images: none
  volumes: none
  chart:
    - name: chart
      x: fast.extract_ms
      y: topo.boundary_edges
      series: dataset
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
  mri8:
    - path: ../shared/data/volumes/mni152_t1.nii.gz
      canonical_index_to_world: "[[1,0,0,-98],[0,1,0,-98],[0,0,1,-72],[0,0,0,1]]"
      dims: 197 233 189
      index_to_world: "[[-1,0,0,98],[0,-1,0,134],[0,0,1,-72],[0,0,0,1]]"
      spacing: 1 1 1
      type: uint8
  hydrogen_f:
    - path: ../shared/data/volumes/hydrogen.nrrd
      canonical_index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"
      dims: 64 64 64
      index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"
      spacing: 1 1 1
      type: float
  lobster8:
    - path: ../shared/data/volumes/neghip.nrrd
      canonical_index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"
      dims: 66 66 66
      index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"
      spacing: 1 1 1
      type: uint8
run:
  git_revision: 5ba186e890a1-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/table_2_4.yaml
  config_key: 7e2cc190d67719e2
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 14
