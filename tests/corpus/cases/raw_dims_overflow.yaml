experiment: corpus/raw_dims_overflow
datasets:
  d:
    stage: source.raw
    params: {path: "@DATA@/raw_8bytes.raw", dims: [1000000, 1000000, 1000000], type: float}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
