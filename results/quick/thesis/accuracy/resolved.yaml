experiment: thesis/accuracy
title: "Chapter 2 tilers: extraction time against vertex error on analytic fields"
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
  hydrogen:
    stage: source.hydrogen
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      orbital: 3dz2
      bohr: ~
  marschner_lobb:
    stage: source.marschner_lobb
    params:
      dims: [64, 64, 64]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      fm: 6
      alpha: 0.25
steps:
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
  - stage: metric.mesh_vs_analytic
    label: err_mc
    params:
      threshold: ~
    inputs:
      mesh: mc
    default_inputs:
      field: dataset
      volume: dataset
  - stage: iso.marching_cubes
    label: mcf
    params:
      threshold: 0
      shell: false
      normals: gradient
      ambiguity: facial
      table: library
    default_inputs:
      volume: dataset
  - stage: metric.mesh_vs_analytic
    label: err_mcf
    params:
      threshold: ~
    inputs:
      mesh: mcf
    default_inputs:
      field: dataset
      volume: dataset
  - stage: iso.marching_cubes
    label: mca
    params:
      threshold: 0
      shell: false
      normals: gradient
      ambiguity: asymptotic
      table: library
    default_inputs:
      volume: dataset
  - stage: metric.mesh_vs_analytic
    label: err_mca
    params:
      threshold: ~
    inputs:
      mesh: mca
    default_inputs:
      field: dataset
      volume: dataset
  - stage: iso.marching_tetrahedra
    label: mt5
    params:
      threshold: 0
      shell: false
      normals: gradient
      split: five
    default_inputs:
      volume: dataset
  - stage: metric.mesh_vs_analytic
    label: err_mt5
    params:
      threshold: ~
    inputs:
      mesh: mt5
    default_inputs:
      field: dataset
      volume: dataset
  - stage: iso.marching_tetrahedra
    label: mt6
    params:
      threshold: 0
      shell: false
      normals: gradient
      split: six
    default_inputs:
      volume: dataset
  - stage: metric.mesh_vs_analytic
    label: err_mt6
    params:
      threshold: ~
    inputs:
      mesh: mt6
    default_inputs:
      field: dataset
      volume: dataset
  - stage: iso.mc33
    label: mc33
    params:
      threshold: 0
      shell: false
      normals: gradient
    default_inputs:
      volume: dataset
  - stage: metric.mesh_vs_analytic
    label: err_mc33
    params:
      threshold: ~
    inputs:
      mesh: mc33
    default_inputs:
      field: dataset
      volume: dataset
  - stage: iso.fast
    label: fast
    params:
      threshold: 0
      shell: false
      normals: gradient
      ambiguity: none
      table: library
      chunk_slabs: 8
    default_inputs:
      volume: dataset
  - stage: metric.mesh_vs_analytic
    label: err_fast
    params:
      threshold: ~
    inputs:
      mesh: fast
    default_inputs:
      field: dataset
      volume: dataset
  - stage: iso.fast
    label: fast33
    params:
      threshold: 0
      shell: false
      normals: gradient
      ambiguity: mc33
      table: library
      chunk_slabs: 8
    default_inputs:
      volume: dataset
  - stage: metric.mesh_vs_analytic
    label: err_fast33
    params:
      threshold: ~
    inputs:
      mesh: fast33
    default_inputs:
      field: dataset
      volume: dataset
sweep:
  grid:
    dataset.dims: [[24, 24, 24]]
  zip:
    - dataset: [sphere, torus, hydrogen, marschner_lobb]
      mc.threshold: [0, 0, 0.05, 0.5]
      mcf.threshold: [0, 0, 0.05, 0.5]
      mca.threshold: [0, 0, 0.05, 0.5]
      mt5.threshold: [0, 0, 0.05, 0.5]
      mt6.threshold: [0, 0, 0.05, 0.5]
      mc33.threshold: [0, 0, 0.05, 0.5]
      fast.threshold: [0, 0, 0.05, 0.5]
      fast33.threshold: [0, 0, 0.05, 0.5]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: none
  volumes: none
  chart:
    - name: chart
      x:
        - mc.extract_ms
        - mcf.extract_ms
        - mca.extract_ms
        - mt5.extract_ms
        - mt6.extract_ms
        - mc33.extract_ms
        - fast.extract_ms
        - fast33.extract_ms
      labels:
        - marching cubes
        - MC facial average
        - MC asymptotic decider
        - tetrahedra (5)
        - tetrahedra (6)
        - MC33
        - iso.fast
        - iso.fast (MC33)
      y:
        - err_mc.rms_voxels
        - err_mcf.rms_voxels
        - err_mca.rms_voxels
        - err_mt5.rms_voxels
        - err_mt6.rms_voxels
        - err_mc33.rms_voxels
        - err_fast.rms_voxels
        - err_fast33.rms_voxels
      logx: true
      logy: true
      lines: false
      error_bars: minmax
run:
  git_revision: bf7016a0f78c-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/accuracy.yaml
  config_key: eb90b2ffc4e60196
  quick: true
  shard: 0/1
  hosts:
    - vm
  builds: 0
