experiment: corpus/vdb_garbage
datasets:
  d:
    stage: source.vdb
    params: {path: "@DATA@/vdb_garbage.vdb"}
steps:
  - stage: iso.marching_cubes
    params: {threshold: 0.5}
