# voxlab: effective config (after quick: and --set) of configs/examples/vdb_level_set.yaml
experiment: examples/vdb_level_set
title: An OpenVDB narrow-band level set read back and tiled
datasets:
  bunny: {stage: source.vdb, params: {path: ../../results/thesis/fig_5_7b/bunny_in_cthead.vdb}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
  - {stage: metric.mesh_topology, label: topo}
  - {stage: metric.mesh_render, label: img, inputs: {mesh: mc}, params: {view: [90, 0, 0], width: 256, height: 256}}
outputs: {meshes: false, images: true}
quick: {repeats: 1}
