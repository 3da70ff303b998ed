experiment: corpus/label_escape
datasets:
  s: {stage: source.sphere, params: {dims: [8, 8, 8]}}
steps:
  - stage: iso.marching_cubes
    label: ../../../tmp/escape
    params: {threshold: 0}
outputs: {meshes: true}
