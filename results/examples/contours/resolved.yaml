experiment: examples/contours
title: "Contour stacks to surfaces: contour.field + marching cubes"
datasets:
  case:
    stage: contour.synthetic
    params:
      case: 1_2_3
  rtstruct:
    stage: contour.rtstruct
    params:
      path: ../shared/data/contours/rtstruct_small.dcm
      roi: patient
      validate: true
steps:
  - stage: contour.field
    label: field
    params:
      function: distance
      narrow_band: true
      sectors: 16
      grid: []
      cell_size: 4
      extent: []
      margin_cells: 2
      between: linear
      z_subdivisions: 1
      caps: half
      cancel_channels: true
      vdb: true
      vdb_path: ""
  - stage: iso.marching_cubes
    label: mc
    params:
      threshold: 0
      shell: false
      normals: gradient
      ambiguity: none
      table: library
  - stage: metric.mesh_topology
    label: topo
    params:
      {}
  - stage: metric.contour_fidelity
    label: fid
    params:
      {}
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
      zoom: 1
      colour: [0.9, 0.85, 0.75]
    inputs:
      mesh: mc
sweep:
  zip:
    - dataset: [case, rtstruct]
      field.cell_size: [4, 5]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: true
run:
  git_revision: 03da2e766637-dirty
  compiler: gcc 12.2.0
  cpu: Intel(R) Xeon(R) Processor
  threads: 2
  config_file: configs/examples/contours.yaml
  config_key: f1ff9d39b7c1d3c8
  quick: false
