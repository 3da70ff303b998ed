# voxlab: effective config (after quick: and --set) of configs/thesis/dsr_animation.yaml
experiment: thesis/dsr_animation
title: "Direct surface rendering animations: rotation and threshold sweep of hydrogen"
datasets:
  hydrogen_f: {stage: source.nrrd, params: {path: ../../../shared/data/volumes/hydrogen.nrrd}}
  hydrogen8: {stage: source.quantise, inputs: {volume: hydrogen_f}, params: {r: 0, s: 1}}
steps:
  - {stage: dsr.render, label: dsr, params: {threshold: 64, width: 200, height: 200, zoom: 1.5}}
sweep:
  zip:
    dataset: [hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8, hydrogen8]
    dsr.view: [[30, 0, 0], [30, 30, 0], [30, 60, 0], [30, 90, 0], [30, 120, 0], [30, 150, 0], [30, 180, 0], [30, 210, 0], [30, 240, 0], [30, 270, 0], [30, 300, 0], [30, 330, 0], [30, 0, 0], [30, 0, 0], [30, 0, 0], [30, 0, 0], [30, 0, 0], [30, 0, 0], [30, 0, 0], [30, 0, 0], [30, 0, 0]]
    dsr.threshold: [64, 64, 64, 64, 64, 64, 64, 64, 64, 64, 64, 64, 10, 40, 70, 100, 130, 160, 190, 220, 250]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: true
quick:
  dsr.width: 32
  dsr.height: 32
