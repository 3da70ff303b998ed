# The 512^3 float hydrogen orbital of configs/bench/vr_fast_512.yaml written as a gzip NRRD, the
# input experiments/compare/vtk_volume_memory.py gives VTK's fixed-point ray caster:
#   build/bin/voxlab run configs/bench/vr_fast_512_volume.yaml --out /tmp/vr512
experiment: bench/vr_fast_512_volume
title: "The 512^3 hydrogen orbital as an NRRD for VTK"
datasets:
  h: {stage: source.hydrogen, params: {dims: [8, 8, 8]}}
steps:
  - {stage: source.hydrogen, label: field, params: {dims: [512, 512, 512]}}
outputs: {volumes: nrrd}
quick:
  steps:
    - {stage: source.hydrogen, label: field, params: {dims: [16, 16, 16]}}
