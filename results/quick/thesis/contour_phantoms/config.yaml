# voxlab: effective config (after quick: and --set) of configs/thesis/contour_phantoms.yaml
experiment: thesis/contour_phantoms
title: "Surfaces from contours: accuracy on phantoms sliced every 2.5 units, 1-unit grid"
datasets:
  sphere: {stage: source.phantom, params: {shape: sphere, resolution: &1 0.5}}
  torus_z: {stage: source.phantom, params: {shape: torus_z, resolution: &2 0.5}}
  torus_x: {stage: source.phantom, params: {shape: torus_x, resolution: &3 0.5}}
  two_spheres: {stage: source.phantom, params: {shape: two_spheres, resolution: &4 0.5}}
  ellipsoid: {stage: source.phantom, params: {shape: ellipsoid, resolution: &5 0.5}}
  femur: {stage: source.mesh, params: {path: ../shared/data/meshes/femur.off, scale: 40}}
  cow: {stage: source.mesh, params: {path: ../shared/data/meshes/cow.off, scale: 40}}
  bunny: {stage: source.mesh, params: {path: ../shared/data/meshes/bunny_lowres.obj, scale: 4}}
  torus3: {stage: source.mesh, params: {path: ../shared/data/meshes/3torus.off, scale: 13}}
steps:
  - {stage: contour.slice_mesh, label: cut, params: {spacing: 2.5}, inputs: {mesh: dataset}}
  - {stage: contour.field, label: field_lin, params: {cell_size: 1}, inputs: {contours: cut}}
  - {stage: iso.marching_cubes, label: lin, params: {threshold: 0}, inputs: {volume: field_lin}}
  - {stage: metric.mesh_topology, label: topo_lin, inputs: {mesh: lin}}
  - {stage: metric.mesh_distance, label: err_lin, params: {slice_spacing: 2.5, dice_voxel: 0.25}, inputs: {mesh: lin, reference: dataset}}
  - {stage: metric.contour_fidelity, label: fid_lin, inputs: {mesh: lin, contours: cut}}
  - {stage: contour.field, label: field_dec, params: {cell_size: 1, function: decision}, inputs: {contours: cut}}
  - {stage: iso.marching_cubes, label: dec, params: {threshold: 0}, inputs: {volume: field_dec}}
  - {stage: metric.mesh_topology, label: topo_dec, inputs: {mesh: dec}}
  - {stage: metric.mesh_distance, label: err_dec, params: {slice_spacing: 2.5, dice_voxel: 0.25}, inputs: {mesh: dec, reference: dataset}}
  - {stage: metric.contour_fidelity, label: fid_dec, inputs: {mesh: dec, contours: cut}}
  - {stage: contour.field, label: field_cub, params: {cell_size: 1, z_subdivisions: 4, between: cubic}, inputs: {contours: cut}}
  - {stage: iso.marching_cubes, label: cub, params: {threshold: 0}, inputs: {volume: field_cub}}
  - {stage: metric.mesh_topology, label: topo_cub, inputs: {mesh: cub}}
  - {stage: metric.mesh_distance, label: err_cub, params: {slice_spacing: 2.5, dice_voxel: 0.25}, inputs: {mesh: cub, reference: dataset}}
  - {stage: metric.contour_fidelity, label: fid_cub, inputs: {mesh: cub, contours: cut}}
  - {stage: metric.mesh_render, label: img, inputs: {mesh: lin}, params: {view: [-70, 0, 30], width: 240, height: 240}}
  - {stage: metric.mesh_render, label: img_truth, inputs: {mesh: dataset}, params: {view: [-70, 0, 30], width: 240, height: 240}}
repeats: &6 1
warmups: &7 0
outputs:
  meshes: false
  images: true
  chart:
    - {name: chart, x: [field_lin.volume_ms, field_dec.volume_ms, field_cub.volume_ms], y: [err_lin.mean, err_dec.mean, err_cub.mean], labels: ["thesis (distance, linear)", decision function (eq. 6.2), "monotone cubic, 4 planes per gap"], logx: true, logy: true, title: "Volume construction time against mean surface distance, every phantom"}
tables:
  - name: contour_phantoms
    title: Reconstruction from contours sliced every 2.5 units (1-unit grid) against the solid they were cut from
    columns:
      - {header: mean, column: err_$.mean}
      - {header: HD95, column: err_$.hd95}
      - {header: max, column: err_$.max}
      - {header: max / spacing, column: err_$.max_over_spacing}
      - {header: Dice, column: err_$.dice}
      - {header: volume error %, column: err_$.volume_error_pct}
      - {header: watertight, column: topo_$.watertight}
      - {header: genus, column: topo_$.genus}
      - {header: fidelity max, column: fid_$.max}
      - {header: volume ms, column: field_$.volume_ms}
      - {header: triangles, column: $.triangles}
    notes: "Every phantom is cut every 2.5 units (planes centred on its height) and rebuilt on a 1-unit grid; the\nground truth is the solid it was cut from (analytic phantoms as marching cubes of the exact field at\n0.25 units, vertex error ~1e-3; the shared meshes as given, scaled to about 40 units). Distances in\nworld units, both directions, by exact Embree point queries; Dice on a 0.25-unit voxel grid.\n`voxlab run configs/thesis/contour_phantoms.yaml` regenerates the table.\n\n- The thesis's method (signed distance, linear between slices, dome caps) meets the issue's goals on\n  the sphere: mean 0.063, HD95 0.18, max 0.33 (0.13 x spacing), Dice 0.995, volume error -0.93 %\n  (CI asserts all five). Every analytic phantom is watertight with the right genus, including the\n  torus whose slices have holes (z axis) and the one whose slices branch 2 <-> 1 (x axis).\n- Contour fidelity holds (§6.7): the surface cut at an input plane lies within 0.02-0.05 units of\n  the input contour on the smooth phantoms; the decision function (eq. 6.2) is off by up to half a\n  cell (0.5), and its surfaces are blocky: mean errors 2-4x those of the distance field. On torus_z\n  (six slices only, the error dominated by the caps) the decision function's mean is slightly lower\n  (0.26 vs 0.28): its flat half-gap cap happens to lie nearer the tube's top than the dome.\n- Linear interpolation between slices cuts corners: every reconstruction is smaller than the solid\n  (volume error -0.9 % on the sphere, -7 % on torus_z, up to -15 % on the coarse 3-torus). Monotone\n  cubic interpolation with 4 planes per gap (beyond the thesis) halves the mean error on the smooth\n  phantoms and the volume error on most, at about the same field time.\n- Where it fails: a thin feature between two planes is lost or shortened. The caps of the two\n  merging spheres and the ellipsoid reach 1.0-1.2 units (0.4-0.5 x spacing) from the solid; the\n  femur (x 40) loses its two small tunnels (genus 2 -> 0: they are narrower than the slice spacing;\n  cut every 0.5 units on a 0.25 grid it keeps genus 2, and scaled x 160 or x 200 at 2.5 units it\n  comes out genus 3 or 1: its topology is not stable at this sampling);\n  the cow's legs and horns lie along the planes, so its error reaches 4.4 and the contour fidelity\n  11.8 (contours smaller than a grid cell vanish); the 3-torus keeps its genus 3.\n- Against VTK's vtkVoxelContoursToSurfaceFilter on the same stacks and grid\n  (results/compare/contour_vtk/contour_vtk.md): our mean distance is lower on every phantom.\n"
    rows:
      - {label: "sphere r 20 (genus 0) · thesis (distance, linear)", where: {dataset: sphere}, step: lin}
      - {label: sphere r 20 (genus 0) · decision function (eq. 6.2), where: {dataset: sphere}, step: dec}
      - {label: "sphere r 20 (genus 0) · monotone cubic, 4 planes per gap", where: {dataset: sphere}, step: cub}
      - {label: "torus, axis z (holes in the slices) (genus 1) · thesis (distance, linear)", where: {dataset: torus_z}, step: lin}
      - {label: "torus, axis z (holes in the slices) (genus 1) · decision function (eq. 6.2)", where: {dataset: torus_z}, step: dec}
      - {label: "torus, axis z (holes in the slices) (genus 1) · monotone cubic, 4 planes per gap", where: {dataset: torus_z}, step: cub}
      - {label: "torus, axis x (2 <-> 1 branching) (genus 1) · thesis (distance, linear)", where: {dataset: torus_x}, step: lin}
      - {label: "torus, axis x (2 <-> 1 branching) (genus 1) · decision function (eq. 6.2)", where: {dataset: torus_x}, step: dec}
      - {label: "torus, axis x (2 <-> 1 branching) (genus 1) · monotone cubic, 4 planes per gap", where: {dataset: torus_x}, step: cub}
      - {label: "two merging spheres (genus 0) · thesis (distance, linear)", where: {dataset: two_spheres}, step: lin}
      - {label: two merging spheres (genus 0) · decision function (eq. 6.2), where: {dataset: two_spheres}, step: dec}
      - {label: "two merging spheres (genus 0) · monotone cubic, 4 planes per gap", where: {dataset: two_spheres}, step: cub}
      - {label: "tilted ellipsoid (genus 0) · thesis (distance, linear)", where: {dataset: ellipsoid}, step: lin}
      - {label: tilted ellipsoid (genus 0) · decision function (eq. 6.2), where: {dataset: ellipsoid}, step: dec}
      - {label: "tilted ellipsoid (genus 0) · monotone cubic, 4 planes per gap", where: {dataset: ellipsoid}, step: cub}
      - {label: "femur.off x 40 (genus 2) · thesis (distance, linear)", where: {dataset: femur}, step: lin}
      - {label: femur.off x 40 (genus 2) · decision function (eq. 6.2), where: {dataset: femur}, step: dec}
      - {label: "femur.off x 40 (genus 2) · monotone cubic, 4 planes per gap", where: {dataset: femur}, step: cub}
      - {label: "cow.off x 40 (genus 0) · thesis (distance, linear)", where: {dataset: cow}, step: lin}
      - {label: cow.off x 40 (genus 0) · decision function (eq. 6.2), where: {dataset: cow}, step: dec}
      - {label: "cow.off x 40 (genus 0) · monotone cubic, 4 planes per gap", where: {dataset: cow}, step: cub}
      - {label: "bunny_lowres.obj x 4 (genus 0) · thesis (distance, linear)", where: {dataset: bunny}, step: lin}
      - {label: bunny_lowres.obj x 4 (genus 0) · decision function (eq. 6.2), where: {dataset: bunny}, step: dec}
      - {label: "bunny_lowres.obj x 4 (genus 0) · monotone cubic, 4 planes per gap", where: {dataset: bunny}, step: cub}
      - {label: "3torus.off x 13 (genus 3) · thesis (distance, linear)", where: {dataset: torus3}, step: lin}
      - {label: 3torus.off x 13 (genus 3) · decision function (eq. 6.2), where: {dataset: torus3}, step: dec}
      - {label: "3torus.off x 13 (genus 3) · monotone cubic, 4 planes per gap", where: {dataset: torus3}, step: cub}
quick: {repeats: *6, warmups: *7, sphere.resolution: *1, torus_z.resolution: *2, torus_x.resolution: *3, two_spheres.resolution: *4, ellipsoid.resolution: *5}
