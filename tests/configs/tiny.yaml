# Small, fast experiment used by the driver tests (determinism, shards, resume, interrupts).
experiment: tests/tiny
title: "tiny"
datasets:
  sphere:
    stage: source.sphere
    params: {dims: [24, 24, 24], radius: 8}
  torus:
    stage: source.torus
    params: {dims: [28, 28, 20], major_radius: 7, minor_radius: 3}
steps:
  - stage: iso.marching_cubes
    label: mc
    params: {threshold: 0}
  - stage: metric.mesh_topology
    label: topo
  - stage: metric.mesh_vs_analytic
    label: err
  - stage: metric.mesh_render
    label: img
    params: {width: 48, height: 40, view: [30, 20, 0]}
sweep:
  grid:
    mc.threshold: [-1, 0, 1.5]
repeats: 2
outputs:
  images: true
  chart: {x: mc.extract_ms, y: err.rms_voxels, series: dataset}
tables:
  - name: tiny_table
    title: "Tiny table"
    unit: triangles
    baseline: "sphere tau 0"
    rows:
      - {label: "sphere tau 0", where: {dataset: sphere, mc.threshold: "0"}, column: mc.triangles, published: 100}
      - {label: "torus tau 0", where: {dataset: torus, mc.threshold: "0"}, column: mc.triangles, published: 150}
quick:
  repeats: 1
