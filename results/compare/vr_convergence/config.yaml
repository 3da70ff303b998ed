# voxlab: effective config (after quick: and --set) of configs/compare/vr_convergence.yaml
experiment: compare/vr_convergence
title: vr.levoy's own convergence on CThead around a one-voxel step, along a principal axis
datasets:
  ct12:
    stage: source.raw
    params: {path: ../../../shared/data/volumes/cthead/CThead.%d, dims: [256, 256, 113], type: uint16, endian: big, spacing: [1, 1, 2]}
steps:
  - {stage: vr.levoy, label: pre, params: {width: 512, height: 512, view: [90, 0, 0], zoom: 1.5, transfer: cthead, reference_step: 0.1, opacity_correction: true}}
  - {stage: vr.levoy, label: post, params: {width: 512, height: 512, view: [90, 0, 0], zoom: 1.5, transfer: cthead, reference_step: 0.1, opacity_correction: true, classification: post}}
  - {stage: vr.unshaded, label: unshaded, params: {width: 512, height: 512, view: [90, 0, 0], zoom: 1.5, transfer: cthead, reference_step: 0.1, opacity_correction: true}}
sweep:
  zip:
    pre.step: &1 [0.5, 0.75, 0.9, 1, 1.1, 1.25, 2]
    post.step: *1
    unshaded.step: *1
outputs: {meshes: false, images: none}
quick:
  sweep.zip.pre.step: [1, 1.1]
  sweep.zip.post.step: [1, 1.1]
  sweep.zip.unshaded.step: [1, 1.1]
  pre.width: 96
  pre.height: 96
  post.width: 96
  post.height: 96
  unshaded.width: 96
  unshaded.height: 96
