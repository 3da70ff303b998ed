# voxlab: effective config (after quick: and --set) of configs/thesis/shading_4_7.yaml
experiment: thesis/shading_4_7
title: "Thesis Figures 4.7-4.12: voxel shading methods against direct surface rendering"
datasets:
  ct12:
    stage: source.raw
    params: {path: ../../../shared/data/volumes/cthead/CThead.%d, dims: [256, 256, 113], type: uint16, endian: big, spacing: [1, 1, 2]}
  hydrogen_f: {stage: source.nrrd, params: {path: ../../../shared/data/volumes/hydrogen.nrrd}}
  hydrogen8: {stage: source.quantise, inputs: {volume: hydrogen_f}, params: {r: 0, s: 1}}
  sphere: {stage: source.sphere, params: {dims: [64, 64, 64]}}
steps:
  - {stage: shade.depth, label: depth, params: {threshold: 0, width: 400, height: 400}}
  - {stage: metric.surface_image, label: err_depth, inputs: {geometry: depth.geometry}}
  - {stage: shade.zgradient, label: grad, params: {threshold: 0, width: 400, height: 400}}
  - {stage: metric.surface_image, label: err_grad, inputs: {geometry: grad.geometry}}
  - {stage: shade.grey6, label: g6, params: {threshold: 0, width: 400, height: 400}}
  - {stage: metric.surface_image, label: err_g6, inputs: {geometry: g6.geometry}}
  - {stage: shade.grey26, label: g26, params: {threshold: 0, width: 400, height: 400}}
  - {stage: metric.surface_image, label: err_g26, inputs: {geometry: g26.geometry}}
  - {stage: dsr.render, label: dsr, params: {threshold: 0, width: 400, height: 400}}
  - {stage: metric.surface_image, label: err_dsr, inputs: {geometry: dsr.geometry}}
sweep:
  zip:
    dataset: [ct12, hydrogen8, sphere]
    depth.threshold: [400, 64, 0]
    depth.view: [[-90, 0, 180], [30, 20, 0], [30, 20, 0]]
    depth.zoom: [1.3, 1.6, 1.4]
    grad.threshold: [400, 64, 0]
    grad.view: [[-90, 0, 180], [30, 20, 0], [30, 20, 0]]
    grad.zoom: [1.3, 1.6, 1.4]
    g6.threshold: [400, 64, 0]
    g6.view: [[-90, 0, 180], [30, 20, 0], [30, 20, 0]]
    g6.zoom: [1.3, 1.6, 1.4]
    g26.threshold: [400, 64, 0]
    g26.view: [[-90, 0, 180], [30, 20, 0], [30, 20, 0]]
    g26.zoom: [1.3, 1.6, 1.4]
    dsr.threshold: [400, 64, 0]
    dsr.view: [[-90, 0, 180], [30, 20, 0], [30, 20, 0]]
    dsr.zoom: [1.3, 1.6, 1.4]
repeats: 3
warmups: 1
outputs:
  meshes: false
  images: true
tables:
  - name: shading_4_7
    title: "Figures 4.7-4.12: render time (ms), pixels drawn and, on the sphere, depth (voxels) and normal (degrees) error"
    columns:
      - {header: render ms, column: $.render_ms}
      - {header: pixels, column: $.hit_pixels}
      - {header: depth mean, column: err_$.depth_mean_voxels}
      - {header: normal mean, column: err_$.normal_mean_deg}
      - {header: normal max, column: err_$.normal_max_deg}
    notes: "Every method casts the same rays. The voxel methods stop at the first voxel above tau (cuberille\nvoxels) and differ only in the normal: none (depth only: the image is depth cueing alone, no\nshape), the Z-buffer gradient (central differences of neighbouring hit points: the voxel staircase\nshows as banding), or the grey-level gradient at the hit voxel (6 or 26 neighbours: smooth\nshading on a blocky silhouette). Direct surface rendering intersects the trilinear interpolant\nand interpolates the gradients: on the sphere its depth error is about 1/30 and its normal error\nabout 1/40 of the best voxel method's (see configs/thesis/dsr_accuracy.yaml). CThead and hydrogen\nhave no analytic field, so their error columns are empty. Times on two shared cores.\n"
    rows:
      - {label: "ct12 (Fig. 4.7, 4.8) · (a) depth only", where: {dataset: ct12}, step: depth}
      - {label: "ct12 (Fig. 4.7, 4.8) · (b) gradient", where: {dataset: ct12}, step: grad}
      - {label: "ct12 (Fig. 4.7, 4.8) · (c) grey-level data", where: {dataset: ct12}, step: g6}
      - {label: "ct12 (Fig. 4.7, 4.8) · 26-neighbours", where: {dataset: ct12}, step: g26}
      - {label: "ct12 (Fig. 4.7, 4.8) · direct surface rendering", where: {dataset: ct12}, step: dsr}
      - {label: "hydrogen8 (Fig. 4.9, 4.10) · (a) depth only", where: {dataset: hydrogen8}, step: depth}
      - {label: "hydrogen8 (Fig. 4.9, 4.10) · (b) gradient", where: {dataset: hydrogen8}, step: grad}
      - {label: "hydrogen8 (Fig. 4.9, 4.10) · (c) grey-level data", where: {dataset: hydrogen8}, step: g6}
      - {label: "hydrogen8 (Fig. 4.9, 4.10) · 26-neighbours", where: {dataset: hydrogen8}, step: g26}
      - {label: "hydrogen8 (Fig. 4.9, 4.10) · direct surface rendering", where: {dataset: hydrogen8}, step: dsr}
      - {label: "sphere (Fig. 4.11, 4.12) · (a) depth only", where: {dataset: sphere}, step: depth}
      - {label: "sphere (Fig. 4.11, 4.12) · (b) gradient", where: {dataset: sphere}, step: grad}
      - {label: "sphere (Fig. 4.11, 4.12) · (c) grey-level data", where: {dataset: sphere}, step: g6}
      - {label: "sphere (Fig. 4.11, 4.12) · 26-neighbours", where: {dataset: sphere}, step: g26}
      - {label: "sphere (Fig. 4.11, 4.12) · direct surface rendering", where: {dataset: sphere}, step: dsr}
quick:
  repeats: 1
  warmups: 0
  depth.width: 64
  depth.height: 64
  grad.width: 64
  grad.height: 64
  g6.width: 64
  g6.height: 64
  g26.width: 64
  g26.height: 64
  dsr.width: 64
  dsr.height: 64
