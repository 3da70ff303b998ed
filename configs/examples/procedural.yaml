# The default experiment: marching cubes on embedded analytic data (no files needed), at three
# resolutions of the same world box, so the chart shows speed against accuracy per shape.
#   build/bin/voxlab run configs/examples/procedural.yaml
# Error is the distance of every vertex to the exact surface (world units; the box is 64 units).
experiment: examples/procedural
title: "Marching cubes on analytic fields: time vs surface error"

datasets:
  sphere:   {stage: source.sphere, params: {radius: 22}}
  torus:    {stage: source.torus, params: {major_radius: 18, minor_radius: 7}}
  cube:     {stage: source.cube, params: {half_size: 20}}
  hydrogen: {stage: source.hydrogen, params: {orbital: 3dz2}}
  blobs:    {stage: source.blobs}

steps:
  - stage: iso.marching_cubes
    label: mc
    params: {threshold: 0, shell: true}
  - stage: metric.mesh_topology
    label: topo
  - stage: metric.mesh_vs_analytic
    label: err
  - stage: metric.mesh_render
    label: preview
    params: {view: [30, 20, 0], width: 256, height: 256}

sweep:
  zip:
    # the threshold belongs to the data: a signed distance at 0, densities at a level
    - dataset: [sphere, torus, cube, hydrogen, blobs]
      mc.threshold: [0, 0, -2, 0.05, 0.5]
    # the same 64-unit box sampled three ways
    - dataset.dims: [[33, 33, 33], [65, 65, 65], [129, 129, 129]]
      dataset.spacing: [[2, 2, 2], [1, 1, 1], [0.5, 0.5, 0.5]]

repeats: 3
warmups: 1

outputs:
  images: true
  chart: {x: mc.extract_ms, y: err.rms_world, series: dataset, logy: true, pareto_by: dataset}   # one front per shape, across resolutions

quick:
  repeats: 1
  warmups: 0
