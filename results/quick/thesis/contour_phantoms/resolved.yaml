experiment: thesis/contour_phantoms
title: "Surfaces from contours: accuracy on phantoms sliced every 2.5 units, 1-unit grid"
datasets:
  sphere:
    stage: source.phantom
    params:
      shape: sphere
      resolution: 0.5
  torus_z:
    stage: source.phantom
    params:
      shape: torus_z
      resolution: 0.5
  torus_x:
    stage: source.phantom
    params:
      shape: torus_x
      resolution: 0.5
  two_spheres:
    stage: source.phantom
    params:
      shape: two_spheres
      resolution: 0.5
  ellipsoid:
    stage: source.phantom
    params:
      shape: ellipsoid
      resolution: 0.5
  femur:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/femur.off
      scale: 40
      translate: [0, 0, 0]
  cow:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/cow.off
      scale: 40
      translate: [0, 0, 0]
  bunny:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/bunny_lowres.obj
      scale: 4
      translate: [0, 0, 0]
  torus3:
    stage: source.mesh
    params:
      path: ../shared/data/meshes/3torus.off
      scale: 13
      translate: [0, 0, 0]
steps:
  - stage: contour.slice_mesh
    label: cut
    params:
      spacing: 2.5
      first: ~
      save_path: ""
    inputs:
      mesh: dataset
  - stage: contour.field
    label: field_lin
    params:
      function: distance
      narrow_band: true
      sectors: 16
      grid: []
      cell_size: 1
      extent: []
      margin_cells: 2
      between: linear
      z_subdivisions: 1
      caps: half
      cancel_channels: true
      vdb: true
      vdb_path: ""
    inputs:
      contours: cut
  - stage: iso.marching_cubes
    label: lin
    params:
      threshold: 0
      shell: false
      normals: gradient
      ambiguity: none
      table: library
    inputs:
      volume: field_lin
  - stage: metric.mesh_topology
    label: topo_lin
    params:
      {}
    inputs:
      mesh: lin
  - stage: metric.mesh_distance
    label: err_lin
    params:
      dice_voxel: 0.25
      slice_spacing: 2.5
    inputs:
      mesh: lin
      reference: dataset
  - stage: metric.contour_fidelity
    label: fid_lin
    params:
      cell: ~
    inputs:
      mesh: lin
      contours: cut
  - stage: contour.field
    label: field_dec
    params:
      function: decision
      narrow_band: true
      sectors: 16
      grid: []
      cell_size: 1
      extent: []
      margin_cells: 2
      between: linear
      z_subdivisions: 1
      caps: half
      cancel_channels: true
      vdb: true
      vdb_path: ""
    inputs:
      contours: cut
  - stage: iso.marching_cubes
    label: dec
    params:
      threshold: 0
      shell: false
      normals: gradient
      ambiguity: none
      table: library
    inputs:
      volume: field_dec
  - stage: metric.mesh_topology
    label: topo_dec
    params:
      {}
    inputs:
      mesh: dec
  - stage: metric.mesh_distance
    label: err_dec
    params:
      dice_voxel: 0.25
      slice_spacing: 2.5
    inputs:
      mesh: dec
      reference: dataset
  - stage: metric.contour_fidelity
    label: fid_dec
    params:
      cell: ~
    inputs:
      mesh: dec
      contours: cut
  - stage: contour.field
    label: field_cub
    params:
      function: distance
      narrow_band: true
      sectors: 16
      grid: []
      cell_size: 1
      extent: []
      margin_cells: 2
      between: cubic
      z_subdivisions: 4
      caps: half
      cancel_channels: true
      vdb: true
      vdb_path: ""
    inputs:
      contours: cut
  - stage: iso.marching_cubes
    label: cub
    params:
      threshold: 0
      shell: false
      normals: gradient
      ambiguity: none
      table: library
    inputs:
      volume: field_cub
  - stage: metric.mesh_topology
    label: topo_cub
    params:
      {}
    inputs:
      mesh: cub
  - stage: metric.mesh_distance
    label: err_cub
    params:
      dice_voxel: 0.25
      slice_spacing: 2.5
    inputs:
      mesh: cub
      reference: dataset
  - stage: metric.contour_fidelity
    label: fid_cub
    params:
      cell: ~
    inputs:
      mesh: cub
      contours: cut
  - stage: metric.mesh_render
    label: img
    params:
      view: [-70, 0, 30]
      width: 240
      height: 240
      projection: orthographic
      fov: 30
      zoom: 1
      colour: [0.9, 0.85, 0.75]
    inputs:
      mesh: lin
    default_inputs:
      volume: field_cub
  - stage: metric.mesh_render
    label: img_truth
    params:
      view: [-70, 0, 30]
      width: 240
      height: 240
      projection: orthographic
      fov: 30
      zoom: 1
      colour: [0.9, 0.85, 0.75]
    inputs:
      mesh: dataset
    default_inputs:
      volume: field_cub
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: true
  volumes: none
  chart:
    - name: chart
      x:
        - field_lin.volume_ms
        - field_dec.volume_ms
        - field_cub.volume_ms
      labels:
        - thesis (distance, linear)
        - decision function (eq. 6.2)
        - monotone cubic, 4 planes per gap
      y:
        - err_lin.mean
        - err_dec.mean
        - err_cub.mean
      logx: true
      logy: true
      lines: false
      error_bars: minmax
run:
  git_revision: 0e38e52ef85b-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 2
  config_file: configs/thesis/contour_phantoms.yaml
  config_key: c466a3ea4b3583b2
  quick: true
  shard: 0/1
  hosts:
    - vm
  builds: 18
