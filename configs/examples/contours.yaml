# Surfaces from contour slices (thesis chapter 6) on an embedded Table 6.1 case and on the small
# DICOM RT Structure Set of ../shared/data (3 rectangles of ROI "patient", 10 mm apart).
#   build/bin/voxlab run configs/examples/contours.yaml        # runs/examples/contours/ (the committed copy: --out results/examples/contours)
#   build/bin/voxlab run configs/examples/contours.yaml --set dataset=case   # embedded data only
experiment: examples/contours
title: "Contour stacks to surfaces: contour.field + marching cubes"

datasets:
  case: {stage: contour.synthetic, params: {case: 1_2_3}}
  rtstruct: {stage: contour.rtstruct, params: {path: ../../../shared/data/contours/rtstruct_small.dcm, roi: patient}}

steps:
  - {stage: contour.field, label: field, params: {cell_size: 4}}
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
  - {stage: metric.mesh_topology, label: topo}
  - {stage: metric.contour_fidelity, label: fid, inputs: {mesh: mc, contours: dataset}}
  - {stage: metric.mesh_render, label: img, inputs: {mesh: mc}, params: {view: [-70, 0, 30], width: 300, height: 300}}

sweep:
  zip:
    dataset: [case, rtstruct]
    field.cell_size: [4, 5]

outputs: {meshes: false, images: true}
quick: {repeats: 1}
