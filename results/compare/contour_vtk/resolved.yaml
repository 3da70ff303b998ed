experiment: compare/contour_vtk
title: "Surfaces from contours: voxlab against VTK's vtkVoxelContoursToSurfaceFilter on the same stacks"
datasets:
  sphere:
    stage: source.phantom
    params:
      shape: sphere
      resolution: 0.25
  torus_z:
    stage: source.phantom
    params:
      shape: torus_z
      resolution: 0.25
  torus_x:
    stage: source.phantom
    params:
      shape: torus_x
      resolution: 0.25
  two_spheres:
    stage: source.phantom
    params:
      shape: two_spheres
      resolution: 0.25
  ellipsoid:
    stage: source.phantom
    params:
      shape: ellipsoid
      resolution: 0.25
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
  - stage: contour.file
    label: stack
    params:
      path: results/compare/contours/stacks/sphere.contours
      validate: true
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
      contours: stack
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
      contours: stack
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
  - stage: source.mesh
    label: vtk
    params:
      path: results/compare/contours/vtk/sphere.ply
      scale: 1
      translate: [0, 0, 0]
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
  - stage: metric.mesh_topology
    label: topo_vtk
    params:
      {}
    inputs:
      mesh: vtk
  - stage: metric.mesh_distance
    label: err_vtk
    params:
      dice_voxel: 0.25
      slice_spacing: 2.5
    inputs:
      mesh: vtk
      reference: dataset
sweep:
  zip:
    - dataset: [sphere, torus_z, torus_x, two_spheres, ellipsoid, femur, cow, bunny, torus3]
      stack.path: [results/compare/contours/stacks/sphere.contours, results/compare/contours/stacks/torus_z.contours, results/compare/contours/stacks/torus_x.contours, results/compare/contours/stacks/two_spheres.contours, results/compare/contours/stacks/ellipsoid.contours, results/compare/contours/stacks/femur.contours, results/compare/contours/stacks/cow.contours, results/compare/contours/stacks/bunny.contours, results/compare/contours/stacks/torus3.contours]
      vtk.path: [results/compare/contours/vtk/sphere.ply, results/compare/contours/vtk/torus_z.ply, results/compare/contours/vtk/torus_x.ply, results/compare/contours/vtk/two_spheres.ply, results/compare/contours/vtk/ellipsoid.ply, results/compare/contours/vtk/femur.ply, results/compare/contours/vtk/cow.ply, results/compare/contours/vtk/bunny.ply, results/compare/contours/vtk/torus3.ply]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: false
run:
  git_revision: be4869e0222e-dirty
  compiler: gcc 12.2.0
  cpu: Intel(R) Xeon(R) Processor
  threads: 2
  config_file: configs/compare/contour_vtk.yaml
  config_key: 50051c5758912cd1
  quick: false
