# bunny.ply voxelised at 2048^3 and rendered, which the dense path cannot do on a 24 GB machine:
# the float volume alone would be 32 GB (and vox.distance's dense path holds three volumes). With
# storage: sparse the eq. 5.4 band goes straight into an OpenVDB tree (about 0.64 GB for 46 M band
# voxels), metric.sdf_vs_mesh checks its distances against Embree at a sample of the band, and
# dsr.render traces the tree directly (its transverse-cell bits built only in the blocks that can
# hold the surface). Winding-number signs: bunny.ply has holes at its base.
#   build/bin/voxlab run configs/examples/sparse_2048.yaml --out results/examples/sparse_2048   # committed (~3 min)
#   build/bin/voxlab run configs/examples/sparse_2048.yaml --quick                            # 128^3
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
