experiment: bad
datasets:
  s: {stage: source.sphere}
steps:
  - stage: iso.marching_cube
