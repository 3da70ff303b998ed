# voxlab: effective config (after quick: and --set) of configs/thesis/dsr_gallery.yaml
experiment: thesis/dsr_gallery
title: Direct surface rendering with partial mirrors and texture mapping (thesis page 91)
datasets:
  sphere: {stage: source.sphere, params: {dims: [64, 64, 64], radius: 14}}
  hydrogen_f: {stage: source.nrrd, params: {path: ../../../shared/data/volumes/hydrogen.nrrd}}
  hydrogen8: {stage: source.quantise, inputs: {volume: hydrogen_f}, params: {r: 0, s: 1}}
  ml: {stage: source.marschner_lobb, params: {dims: [64, 64, 64]}}
steps:
  - stage: dsr.render
    label: mirrors
    inputs: {volume: dataset}
    params: {threshold: 0, width: 400, height: 400, view: [25, 35, 0], zoom: 1.2, mirrors: [-z, -x, -y], mirror_colours: [0.4, 0.6, 1, 1, 1, 1, 0.5, 1, 0.5], reflectivity: 0.7}
  - stage: dsr.render
    label: texture
    inputs: {volume: dataset, texture: ml}
    params: {threshold: 0, width: 400, height: 400, view: [25, 35, 0], zoom: 1.6, texture: true, texture_range: [0, 1]}
sweep:
  zip:
    dataset: [sphere, hydrogen8]
    mirrors.threshold: [0, 64]
    texture.threshold: [0, 64]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: true
quick:
  mirrors.width: 64
  mirrors.height: 64
  texture.width: 64
  texture.height: 64
