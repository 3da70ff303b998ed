# voxlab: effective config (after quick: and --set) of configs/bench/iso_fast_512.yaml
experiment: bench/iso_fast_512
title: "iso.fast at 512^3: stage time beyond the extraction"
datasets:
  h: {stage: source.hydrogen, params: {dims: [512, 512, 512]}}
steps:
  - {stage: iso.fast, label: fast, params: {threshold: 0.05}}
repeats: 5
outputs: {meshes: false, images: false}
quick:
  datasets:
    h: {stage: source.hydrogen, params: {dims: [64, 64, 64]}}
  repeats: 1
