# Scale-out benchmark: 24 CThead isosurfaces (thresholds 300-1450), one build-free point each,
# for timing a sweep over MPI ranks against one process (experiments/bench/scaleout.sh).
#   build/bin/voxlab run configs/scaleout/cthead_24.yaml --threads 1
#   mpirun -n 2 build/bin/voxlab run configs/scaleout/cthead_24.yaml --threads 1
experiment: scaleout/cthead_24
title: "24 CThead isosurfaces: one process against MPI ranks"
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
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 400}}
  - {stage: metric.mesh_topology, label: topo}
sweep:
  grid:
    mc.threshold: [300, 350, 400, 450, 500, 550, 600, 650, 700, 750, 800, 850,
                   900, 950, 1000, 1050, 1100, 1150, 1200, 1250, 1300, 1350, 1400, 1450]
repeats: 1
outputs: {images: false}
quick:
  sweep.grid.mc.threshold: [400, 1200]
