experiment: bad
datasets:
  s:
    stage: source.sphere
    params: {radius: .nan, spacing: [1, 0, 1], dims: [64, 64]}
  r:
    stage: source.nrrd
    params: {path: x.nrrd, non_finite: replace, replacement: .nan}
steps:
  - stage: iso.marching_cubes
    params: {threshold: .inf}
  - stage: iso.marching_cubes
    label: mc2
    params: {threshold: .nan}
