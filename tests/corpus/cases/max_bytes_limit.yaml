experiment: corpus/max_bytes_limit
datasets:
  d:
    stage: source.sphere
    params: {dims: [128, 128, 128]}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
