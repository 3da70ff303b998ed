# voxlab: effective config (after quick: and --set) of configs/thesis/fig_5_7b.yaml
experiment: thesis/fig_5_7b
title: "Figure 5.7(b): voxelised mesh and CThead in one image"
datasets:
  ct:
    stage: source.raw
    params: {path: ../../../shared/data/volumes/cthead/CThead.%d, dims: [256, 256, 113], type: uint16, endian: big, spacing: [1, 1, 2]}
  pawn: {stage: source.mesh, params: {path: ../../../shared/data/meshes/bunny_lowres.obj, scale: 8, translate: [212, 175, 60]}}
steps:
  - {stage: vox.distance, label: vox, inputs: {mesh: pawn, like: ct}, params: {sign: winding, distance: 2d, band: narrow, triangles: all, far_voxels: 3, vdb: ../../results/thesis/fig_5_7b/bunny_in_cthead.vdb}}
  - {stage: metric.sdf_vs_mesh, label: err, inputs: {volume: vox.volume, band: vox.band, mesh: pawn}, params: {sample_stride: 4}}
  - {stage: vox.composite, label: comp, inputs: {volume: ct, sdf: vox.volume}, params: {threshold: 1150, scale: 0.01}}
  - {stage: iso.fast, label: iso, inputs: {volume: comp}, params: {threshold: 0, shell: true}}
  - {stage: metric.mesh_render, label: render, inputs: {mesh: iso}, params: {view: [90, 215, 0], width: 600, height: 600}}
sweep:
  grid:
    dataset: [ct]
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: true
quick:
  render.width: 128
  render.height: 128
