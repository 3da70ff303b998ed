experiment: bad
datasets:
  s: {stage: source.sphere}
steps:
  - stage: iso.marching_cubes
    label: mc
    params: {threshold: 0}
  - stage: metric.mesh_topology
    inputs: {mesh: mcc}
