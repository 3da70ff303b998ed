# voxlab: effective config (after quick: and --set) of configs/examples/sparse_2048.yaml
experiment: examples/sparse_2048
title: "bunny.ply at 2048^3: voxelised into a sparse tree and rendered from it"
datasets:
  bunny: {stage: source.mesh, params: {path: ../../../shared/data/meshes/bunny.ply}}
steps:
  - {stage: vox.distance, label: vox, inputs: {mesh: dataset}, params: {resolution: 2048, sign: winding, storage: sparse}}
  - {stage: dsr.render, label: dsr, inputs: {volume: vox.volume}, params: {threshold: 0, width: 512, height: 512, view: [0, 0, 0]}}
  - {stage: dsr.render, label: side, inputs: {volume: vox.volume}, params: {threshold: 0, width: 512, height: 512, view: [0, 90, 0]}}
repeats: 1
warmups: 0
outputs:
  images: true
quick: {vox.resolution: 128}
