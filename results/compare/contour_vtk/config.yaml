# voxlab: effective config (after quick: and --set) of configs/compare/contour_vtk.yaml
experiment: compare/contour_vtk
title: "Surfaces from contours: voxlab against VTK's vtkVoxelContoursToSurfaceFilter on the same stacks"
datasets:
  sphere: {stage: source.phantom, params: {shape: sphere}}
  torus_z: {stage: source.phantom, params: {shape: torus_z}}
  torus_x: {stage: source.phantom, params: {shape: torus_x}}
  two_spheres: {stage: source.phantom, params: {shape: two_spheres}}
  ellipsoid: {stage: source.phantom, params: {shape: ellipsoid}}
  femur: {stage: source.mesh, params: {path: ../shared/data/meshes/femur.off, scale: 40}}
  cow: {stage: source.mesh, params: {path: ../shared/data/meshes/cow.off, scale: 40}}
  bunny: {stage: source.mesh, params: {path: ../shared/data/meshes/bunny_lowres.obj, scale: 4}}
  torus3: {stage: source.mesh, params: {path: ../shared/data/meshes/3torus.off, scale: 13}}
steps:
  - {stage: contour.file, label: stack, params: {path: results/compare/contours/stacks/sphere.contours}}
  - {stage: contour.field, label: field_lin, params: {cell_size: 1}, inputs: {contours: stack}}
  - {stage: iso.marching_cubes, label: lin, params: {threshold: 0}, inputs: {volume: field_lin}}
  - {stage: contour.field, label: field_cub, params: {cell_size: 1, z_subdivisions: 4, between: cubic}, inputs: {contours: stack}}
  - {stage: iso.marching_cubes, label: cub, params: {threshold: 0}, inputs: {volume: field_cub}}
  - {stage: source.mesh, label: vtk, params: {path: results/compare/contours/vtk/sphere.ply}}
  - {stage: metric.mesh_topology, label: topo_lin, inputs: {mesh: lin}}
  - {stage: metric.mesh_distance, label: err_lin, params: {slice_spacing: 2.5, dice_voxel: 0.25}, inputs: {mesh: lin, reference: dataset}}
  - {stage: metric.mesh_topology, label: topo_cub, inputs: {mesh: cub}}
  - {stage: metric.mesh_distance, label: err_cub, params: {slice_spacing: 2.5, dice_voxel: 0.25}, inputs: {mesh: cub, reference: dataset}}
  - {stage: metric.mesh_topology, label: topo_vtk, inputs: {mesh: vtk}}
  - {stage: metric.mesh_distance, label: err_vtk, params: {slice_spacing: 2.5, dice_voxel: 0.25}, inputs: {mesh: vtk, reference: dataset}}
sweep:
  zip:
    dataset: [sphere, torus_z, torus_x, two_spheres, ellipsoid, femur, cow, bunny, torus3]
    stack.path: [results/compare/contours/stacks/sphere.contours, results/compare/contours/stacks/torus_z.contours, results/compare/contours/stacks/torus_x.contours, results/compare/contours/stacks/two_spheres.contours, results/compare/contours/stacks/ellipsoid.contours, results/compare/contours/stacks/femur.contours, results/compare/contours/stacks/cow.contours, results/compare/contours/stacks/bunny.contours, results/compare/contours/stacks/torus3.contours]
    vtk.path: [results/compare/contours/vtk/sphere.ply, results/compare/contours/vtk/torus_z.ply, results/compare/contours/vtk/torus_x.ply, results/compare/contours/vtk/two_spheres.ply, results/compare/contours/vtk/ellipsoid.ply, results/compare/contours/vtk/femur.ply, results/compare/contours/vtk/cow.ply, results/compare/contours/vtk/bunny.ply, results/compare/contours/vtk/torus3.ply]
repeats: 1
outputs: {meshes: false, images: false}
tables:
  - name: contour_vtk
    title: voxlab vs VTK vtkVoxelContoursToSurfaceFilter on the same contour stacks (world units; lower is better)
    columns:
      - {header: mean, column: err_$.mean}
      - {header: HD95, column: err_$.hd95}
      - {header: max, column: err_$.max}
      - {header: Dice, column: err_$.dice}
      - {header: volume error %, column: err_$.volume_error_pct}
      - {header: watertight, column: topo_$.watertight}
      - {header: genus, column: topo_$.genus}
      - {header: triangles, column: topo_$.triangles}
    notes: "VTK's times (its filter's Update, median of 5) are in results/compare/contours/vtk/vtk_contours.csv;\nours are field_lin.volume_ms + lin.extract_ms in summary.csv. See README, \"Contour reconstruction\nagainst VTK\".\n"
    rows:
      - {label: "sphere r 20 (genus 0) · voxlab, thesis (linear)", where: {dataset: sphere}, step: lin}
      - {label: "sphere r 20 (genus 0) · voxlab, monotone cubic x4", where: {dataset: sphere}, step: cub}
      - {label: sphere r 20 (genus 0) · VTK vtkVoxelContoursToSurfaceFilter, where: {dataset: sphere}, step: vtk}
      - {label: "torus, axis z (holes in the slices) (genus 1) · voxlab, thesis (linear)", where: {dataset: torus_z}, step: lin}
      - {label: "torus, axis z (holes in the slices) (genus 1) · voxlab, monotone cubic x4", where: {dataset: torus_z}, step: cub}
      - {label: "torus, axis z (holes in the slices) (genus 1) · VTK vtkVoxelContoursToSurfaceFilter", where: {dataset: torus_z}, step: vtk}
      - {label: "torus, axis x (2 <-> 1 branching) (genus 1) · voxlab, thesis (linear)", where: {dataset: torus_x}, step: lin}
      - {label: "torus, axis x (2 <-> 1 branching) (genus 1) · voxlab, monotone cubic x4", where: {dataset: torus_x}, step: cub}
      - {label: "torus, axis x (2 <-> 1 branching) (genus 1) · VTK vtkVoxelContoursToSurfaceFilter", where: {dataset: torus_x}, step: vtk}
      - {label: "two merging spheres (genus 0) · voxlab, thesis (linear)", where: {dataset: two_spheres}, step: lin}
      - {label: "two merging spheres (genus 0) · voxlab, monotone cubic x4", where: {dataset: two_spheres}, step: cub}
      - {label: two merging spheres (genus 0) · VTK vtkVoxelContoursToSurfaceFilter, where: {dataset: two_spheres}, step: vtk}
      - {label: "tilted ellipsoid (genus 0) · voxlab, thesis (linear)", where: {dataset: ellipsoid}, step: lin}
      - {label: "tilted ellipsoid (genus 0) · voxlab, monotone cubic x4", where: {dataset: ellipsoid}, step: cub}
      - {label: tilted ellipsoid (genus 0) · VTK vtkVoxelContoursToSurfaceFilter, where: {dataset: ellipsoid}, step: vtk}
      - {label: "femur.off x 40 (genus 2) · voxlab, thesis (linear)", where: {dataset: femur}, step: lin}
      - {label: "femur.off x 40 (genus 2) · voxlab, monotone cubic x4", where: {dataset: femur}, step: cub}
      - {label: femur.off x 40 (genus 2) · VTK vtkVoxelContoursToSurfaceFilter, where: {dataset: femur}, step: vtk}
      - {label: "cow.off x 40 (genus 0) · voxlab, thesis (linear)", where: {dataset: cow}, step: lin}
      - {label: "cow.off x 40 (genus 0) · voxlab, monotone cubic x4", where: {dataset: cow}, step: cub}
      - {label: cow.off x 40 (genus 0) · VTK vtkVoxelContoursToSurfaceFilter, where: {dataset: cow}, step: vtk}
      - {label: "bunny_lowres.obj x 4 (genus 0) · voxlab, thesis (linear)", where: {dataset: bunny}, step: lin}
      - {label: "bunny_lowres.obj x 4 (genus 0) · voxlab, monotone cubic x4", where: {dataset: bunny}, step: cub}
      - {label: bunny_lowres.obj x 4 (genus 0) · VTK vtkVoxelContoursToSurfaceFilter, where: {dataset: bunny}, step: vtk}
      - {label: "3torus.off x 13 (genus 3) · voxlab, thesis (linear)", where: {dataset: torus3}, step: lin}
      - {label: "3torus.off x 13 (genus 3) · voxlab, monotone cubic x4", where: {dataset: torus3}, step: cub}
      - {label: 3torus.off x 13 (genus 3) · VTK vtkVoxelContoursToSurfaceFilter, where: {dataset: torus3}, step: vtk}
