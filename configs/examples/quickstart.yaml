# Quickstart: the CThead surface at tau = 400 (thesis Figure 2.13: the skin of the 12-bit scan)
# and an analytic sphere, by marching cubes.
# Writes meshes, an Embree preview of each, runs.csv / summary.csv and a speed-vs-accuracy chart.
#   build/bin/voxlab run configs/examples/quickstart.yaml
# CThead comes from ../shared/data; without it that point is recorded as failed and the sphere
# still runs (configs/examples/procedural.yaml needs no data at all).
experiment: examples/quickstart
title: "Quickstart: marching cubes on CThead and an analytic sphere"

datasets:
  cthead:
    stage: source.raw
    params:
      path: ../../../shared/data/volumes/cthead/CThead.%d
      dims: [256, 256, 113]
      type: uint16
      endian: big
      spacing: [1, 1, 2]
  sphere:
    stage: source.sphere
    params: {dims: [64, 64, 64], radius: 22.4}

steps:
  - stage: iso.marching_cubes
    label: mc
    params: {threshold: 400, shell: true}
  - stage: metric.mesh_topology
    label: topo
  - stage: metric.mesh_vs_analytic
    label: err
  - stage: metric.mesh_render
    label: preview
    params: {view: [-90, 30, 180], width: 400, height: 400}

sweep:
  zip:
    dataset: [cthead, sphere]
    mc.threshold: [400, 0]

repeats: 3
warmups: 1

outputs:
  meshes: true
  images: true
  chart: {x: mc.extract_ms, y: err.rms_voxels, series: dataset}

quick:
  repeats: 1
  warmups: 0
