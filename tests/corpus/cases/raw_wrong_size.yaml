experiment: corpus/raw_wrong_size
datasets:
  d:
    stage: source.raw
    params: {path: "@DATA@/raw_8bytes.raw", dims: [4, 4, 4]}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
