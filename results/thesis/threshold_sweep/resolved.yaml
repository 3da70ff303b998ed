experiment: thesis/threshold_sweep
title: "Threshold sweep: build once, query many"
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
sweep:
  zip:
    - dataset: [ct12, ct12, ct12, ct12, ct12, ct12, ct12, ct12, ct12, ct12, ct12, ct12, ct8, ct8, ct8, ct8, ct8, ct8, ct8, ct8, ct8, ct8, ct8, ct8]
      mc.threshold: [100, 200, 300, 400, 600, 800, 1000, 1200, 1500, 2000, 2500, 3000, 6, 12, 19, 25, 38, 50, 62, 75, 94, 125, 156, 188]
      oct.threshold: [100, 200, 300, 400, 600, 800, 1000, 1200, 1500, 2000, 2500, 3000, 6, 12, 19, 25, 38, 50, 62, 75, 94, 125, 156, 188]
      idx.threshold: [100, 200, 300, 400, 600, 800, 1000, 1200, 1500, 2000, 2500, 3000, 6, 12, 19, 25, 38, 50, 62, 75, 94, 125, 156, 188]
      fast.threshold: [100, 200, 300, 400, 600, 800, 1000, 1200, 1500, 2000, 2500, 3000, 6, 12, 19, 25, 38, 50, 62, 75, 94, 125, 156, 188]
repeats: 3
warmups: 1
outputs:
  meshes: false
  images: none
  volumes: none
  chart:
    - name: time_per_threshold_12bit
      x: mc.threshold
      y:
        - mc.extract_ms
        - oct.extract_ms
        - idx.extract_ms
        - fast.extract_ms
      logx: false
      logy: true
      lines: true
      where:
        dataset: ct12
      error_bars: minmax
    - name: time_per_threshold_8bit
      x: mc.threshold
      y:
        - mc.extract_ms
        - oct.extract_ms
        - idx.extract_ms
        - fast.extract_ms
      logx: false
      logy: true
      lines: true
      where:
        dataset: ct8
      error_bars: minmax
inputs:
  ct12:
    - path: ../shared/data/volumes/cthead/CThead.%d
      canonical_index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,2,0],[0,0,0,1]]"
      dims: 256 256 113
      index_to_world: "[[1,0,0,0],[0,1,0,0],[0,0,2,0],[0,0,0,1]]"
      spacing: 1 1 2
      type: uint16
run:
  git_revision: 5ba186e890a1-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/threshold_sweep.yaml
  config_key: b40cedec607e6248
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 4
