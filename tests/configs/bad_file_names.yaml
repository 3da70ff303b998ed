experiment: bad
datasets:
  ../up: {stage: source.sphere}
steps:
  - stage: iso.marching_cubes
    label: /tmp/escape
    params: {threshold: 0}
  - stage: iso.marching_cubes
    label: .hidden
    params: {threshold: 0}
tables:
  - name: ../../table
    rows: [{label: a, column: point}]
