experiment: thesis/table_6_1
title: "Table 6.1: surface construction from contour data"
datasets:
  1to2:
    stage: contour.synthetic
    params:
      case: 1to2
  1to2_complex:
    stage: contour.synthetic
    params:
      case: 1to2_complex
  1to4:
    stage: contour.synthetic
    params:
      case: 1to4
  3to5:
    stage: contour.synthetic
    params:
      case: 3to5
  1_2_3:
    stage: contour.synthetic
    params:
      case: 1_2_3
  s_to_o:
    stage: contour.synthetic
    params:
      case: s_to_o
  c_hulls:
    stage: contour.synthetic
    params:
      case: c_hulls
  spiral:
    stage: contour.synthetic
    params:
      case: spiral
  offset:
    stage: contour.synthetic
    params:
      case: offset
  overlap:
    stage: contour.synthetic
    params:
      case: overlap
  interior:
    stage: contour.synthetic
    params:
      case: interior
steps:
  - stage: contour.field
    label: naive
    params:
      function: distance
      narrow_band: false
      sectors: 0
      grid: [50, 50]
      cell_size: ~
      extent: [0, 0, 200, 200]
      margin_cells: 2
      between: linear
      z_subdivisions: 1
      caps: half
      cancel_channels: true
      vdb: false
      vdb_path: ""
    default_inputs:
      contours: dataset
  - stage: contour.field
    label: field
    params:
      function: distance
      narrow_band: true
      sectors: 16
      grid: [50, 50]
      cell_size: ~
      extent: [0, 0, 200, 200]
      margin_cells: 2
      between: linear
      z_subdivisions: 1
      caps: half
      cancel_channels: true
      vdb: true
      vdb_path: ""
    default_inputs:
      contours: dataset
  - stage: iso.marching_cubes
    label: mc
    params:
      threshold: 0
      shell: false
      normals: gradient
      ambiguity: none
      table: library
    inputs:
      volume: field
  - stage: contour.field
    label: field_open
    params:
      function: distance
      narrow_band: true
      sectors: 16
      grid: [50, 50]
      cell_size: ~
      extent: [0, 0, 200, 200]
      margin_cells: 2
      between: linear
      z_subdivisions: 1
      caps: none
      cancel_channels: true
      vdb: false
      vdb_path: ""
    default_inputs:
      contours: dataset
  - stage: iso.marching_cubes
    label: mc_open
    params:
      threshold: 0
      shell: false
      normals: gradient
      ambiguity: none
      table: library
    inputs:
      volume: field_open
  - stage: metric.mesh_topology
    label: topo
    params:
      {}
    inputs:
      mesh: mc
  - stage: metric.contour_fidelity
    label: fid
    params:
      cell: ~
    inputs:
      mesh: mc
      contours: dataset
  - stage: metric.mesh_render
    label: img
    params:
      view: [-70, 0, 30]
      width: 300
      height: 300
      projection: orthographic
      fov: 30
      zoom: 1.2
      colour: [0.9, 0.85, 0.75]
    inputs:
      mesh: mc
    default_inputs:
      volume: field_open
sweep:
  zip:
    - dataset: [1to2, 1to2_complex, 1to4, 3to5, 1_2_3, s_to_o, c_hulls, spiral, offset, overlap, interior]
      naive.grid: [[50, 50], [50, 50], [50, 50], [60, 60], [50, 50], [50, 50], [50, 50], [60, 60], [50, 50], [50, 50], [65, 65]]
      naive.extent: [[0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 240, 240], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 240, 240], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 260, 260]]
      field.grid: [[50, 50], [50, 50], [50, 50], [60, 60], [50, 50], [50, 50], [50, 50], [60, 60], [50, 50], [50, 50], [65, 65]]
      field.extent: [[0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 240, 240], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 240, 240], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 260, 260]]
      field_open.grid: [[50, 50], [50, 50], [50, 50], [60, 60], [50, 50], [50, 50], [50, 50], [60, 60], [50, 50], [50, 50], [65, 65]]
      field_open.extent: [[0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 240, 240], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 240, 240], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 260, 260]]
repeats: 5
warmups: 1
outputs:
  meshes: false
  images: png
  png_bits: 8
  volumes: none
  chart:
    - name: chart
      x: field.volume_ms
      y: fid.max
      series: dataset
      logx: true
      logy: false
      lines: false
      error_bars: minmax
run:
  git_revision: b6d2e3c813f4-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/table_6_1.yaml
  config_key: e7e65940640e381a
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 11
