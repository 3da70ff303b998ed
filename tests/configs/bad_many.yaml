# Every error of a config is reported before anything runs.
experiment: bad
datasets:
  s: {stage: source.sphere, params: {radius: -3}}
steps:
  - stage: iso.marching_cubes
    label: mc
    params: {threshold: zero}
  - stage: metric.mesh_topology
    inputs: {mesh: nowhere}
sweep:
  grid:
    mc.treshold: [1, 2]
repeats: 0
outputs:
  chart: {x: mc.extract_ms, y: err.rms}
