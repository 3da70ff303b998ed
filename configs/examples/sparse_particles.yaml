# The §5.3.3 explosion sampled dense and sparse: soft.particles with storage: sparse samples only
# the 8^3 blocks its soft objects reach, into an OpenVDB tree (the same value at every voxel as
# the dense sampler, tests/soft/test_sparse_soft.cpp); iso.fast reads the tree directly. Same
# triangles and error against the analytic field; volume_bytes shows the memory.
#   build/bin/voxlab run configs/examples/sparse_particles.yaml --out results/examples/sparse_particles   # committed
#   build/bin/voxlab run configs/examples/sparse_particles.yaml --quick
experiment: examples/sparse_particles
title: "The particle explosion sampled dense and sparse: the same surface, memory of the particles"

datasets:
  dense: {stage: soft.particles, params: {dims: [200, 200, 200], border: 5, particles: 15, position: [0, 0, 5], velocity: 30, velocity_variation: 10, angle: 60, angle_variation: 10, duration: 8, dt: 0.05, seed: 1, primitive: soft, radius: 10, frame: 80, storage: dense}}
  sparse: {stage: soft.particles, params: {dims: [200, 200, 200], border: 5, particles: 15, position: [0, 0, 5], velocity: 30, velocity_variation: 10, angle: 60, angle_variation: 10, duration: 8, dt: 0.05, seed: 1, primitive: soft, radius: 10, frame: 80, storage: sparse}}

steps:
  - {stage: iso.fast, label: iso, params: {threshold: 0.5}}
  - {stage: metric.mesh_vs_analytic, label: err}

sweep:
  grid:
    dataset: [dense, sparse]

outputs: {meshes: false, images: false}

quick: {dense.dims: [50, 50, 50], sparse.dims: [50, 50, 50]}
