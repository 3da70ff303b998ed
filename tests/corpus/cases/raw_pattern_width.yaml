experiment: corpus/raw_pattern_width
datasets:
  d:
    stage: source.raw
    params: {path: "@DATA@/x.%0999999999d", dims: [2, 2, 2]}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
