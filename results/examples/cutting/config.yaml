# voxlab: effective config (after quick: and --set) of configs/examples/cutting.yaml
experiment: examples/cutting
title: Intersection buffer and cutting planes on the hydrogen orbital
datasets:
  hydrogen: {stage: source.hydrogen, params: {dims: [64, 64, 64]}}
steps:
  - {stage: cut.buffer, label: buffer, params: {thresholds: [0.05, 0.3], view: [60, 20, 0], width: 256, height: 256}}
  - {stage: cut.planes, label: cut, params: {thresholds: [0.05], view: [60, 20, 0], width: 256, height: 256}}
  - {stage: dsr.render, label: full, params: {threshold: 0.05, view: [60, 20, 0], width: 256, height: 256}}
  - {stage: metric.image, label: same, inputs: {image: cut.image, reference: full.image}, params: {alpha: true}}
sweep:
  zip:
    cut.planes: [[0, 1, 0, 0], [0, 0, 1, 0.2], [1, 0, 0, 0.1, -1, 0, 0, 0.1]]
    full.planes: [[0, 1, 0, 0], [0, 0, 1, 0.2], [1, 0, 0, 0.1, -1, 0, 0, 0.1]]
repeats: 3
outputs: {meshes: false, images: true}
quick: {repeats: 1}
