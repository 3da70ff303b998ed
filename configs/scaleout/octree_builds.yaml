# Build once, query many, across shards and ranks: the Branch-On-Need octree of CThead is built
# for shell off and on (2 builds) and queried at 12 thresholds each. Whatever the number of
# shards or MPI ranks, the run records exactly 2 builds (resolved.yaml run.builds).
#   build/bin/voxlab run configs/scaleout/octree_builds.yaml --shard 0/3   (and 1/3, 2/3)
#   mpirun -n 3 build/bin/voxlab run configs/scaleout/octree_builds.yaml
experiment: scaleout/octree_builds
title: "Octree: 2 builds x 12 thresholds over shards and ranks"
datasets:
  cthead:
    stage: source.raw
    params:
      path: ../../../shared/data/volumes/cthead/CThead.%d
      dims: [256, 256, 113]
      type: uint16
      endian: big
      spacing: [1, 1, 2]
steps:
  - {stage: iso.octree, label: oct, params: {threshold: 400}}
sweep:
  grid:
    oct.shell: [false, true]
    oct.threshold: [300, 400, 500, 600, 700, 800, 900, 1000, 1100, 1200, 1300, 1400]
repeats: 1
outputs: {images: false}
quick:
  sweep.grid.oct.threshold: [400, 1200]
