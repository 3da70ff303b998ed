# voxlab: effective config (after quick: and --set) of configs/thesis/soft_blob_params.yaml
experiment: thesis/soft_blob_params
title: "Thesis Figure 5.2: effect of the radius of influence R and the iso-value tau"
datasets:
  droplets: {stage: soft.droplets, params: {size: 40, radius: 30, tau: 0.5, gap: 10, frames: 100, frame: 30}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0.5}}
  - {stage: metric.mesh_topology, label: topo}
  - {stage: metric.mesh_vs_analytic, label: err}
  - {stage: metric.mesh_render, label: render, inputs: {mesh: mc, volume: dataset}, params: {view: [-60, 0, 0], width: &1 48, height: &2 48, zoom: 1.8, colour: [0.55, 0.7, 0.95]}}
sweep:
  grid:
    dataset.radius: [24, 30, 36]
    mc.threshold: [0.3, 0.5, 0.7]
repeats: &3 1
warmups: &4 0
outputs:
  meshes: false
  images: true
tables:
  - name: soft_blob_params
    title: "Figure 5.2: R (rows) against tau (columns) at frame 30"
    columns:
      - {header: centre distance, column: source.separation_world}
      - {header: components, column: topo.components}
      - {header: triangles, column: mc.triangles}
      - {header: primitive evaluations, column: source.primitive_evaluations}
      - {header: saved, column: source.saved_fraction}
      - {header: RMS error (voxels), column: err.rms_voxels}
    notes: "Figure 5.2 varies R vertically and tau horizontally on the droplets. Here the droplets of\nsoft_droplets at frame 30 (centres 38.3 units apart for R = 30; the placement follows R and tau = 0.5, so\na row shows one field cut at three levels). Lower tau and larger R both join the droplets: at R = 24 only\ntau = 0.3 joins them, at R = 36 all three levels do. The evaluations grow with R^3 (7,416, 14,488, 24,192\nof 128,000: the finite-radius saving falls from 94 % to 81 %). contact_strip.png is the 3 x 3 figure\n(rows R = 24, 30, 36; columns tau = 0.3, 0.5, 0.7).\n"
    rows:
      - {label: "R = 24, tau = 0.3", where: {dataset.radius: 24, mc.threshold: 0.3}, step: mc}
      - {label: "R = 24, tau = 0.5", where: {dataset.radius: 24, mc.threshold: 0.5}, step: mc}
      - {label: "R = 24, tau = 0.7", where: {dataset.radius: 24, mc.threshold: 0.7}, step: mc}
      - {label: "R = 30, tau = 0.3", where: {dataset.radius: 30, mc.threshold: 0.3}, step: mc}
      - {label: "R = 30, tau = 0.5", where: {dataset.radius: 30, mc.threshold: 0.5}, step: mc}
      - {label: "R = 30, tau = 0.7", where: {dataset.radius: 30, mc.threshold: 0.7}, step: mc}
      - {label: "R = 36, tau = 0.3", where: {dataset.radius: 36, mc.threshold: 0.3}, step: mc}
      - {label: "R = 36, tau = 0.5", where: {dataset.radius: 36, mc.threshold: 0.5}, step: mc}
      - {label: "R = 36, tau = 0.7", where: {dataset.radius: 36, mc.threshold: 0.7}, step: mc}
quick:
  repeats: *3
  warmups: *4
  render.width: *1
  render.height: *2
