experiment: bad
datasets:
  s: {stage: source.sphere}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0, normals: gradiant}
