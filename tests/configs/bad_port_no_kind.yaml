# A required input with nothing of its kind before it, and a dataset of the wrong kind.
experiment: bad
datasets:
  s: {stage: source.sphere, params: {dims: [16, 16, 16], radius: 5}}
steps:
  - {stage: metric.mesh_topology, label: topo}
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
  - {stage: vox.distance, label: vox, inputs: {mesh: dataset}}
