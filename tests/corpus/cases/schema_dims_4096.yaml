experiment: corpus/schema_dims_4096
datasets:
  d:
    stage: source.sphere
    params: {dims: [4096, 4096, 4096]}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
