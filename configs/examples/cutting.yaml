# Real-time cutting (thesis §4.5) on embedded data: cast every ray once into the intersection
# buffer (cut.buffer: all surfaces of two thresholds of the hydrogen orbital), then extract cut
# images by comparisons only (cut.planes) for three plane sets, each checked against a full
# direct-surface re-render with the same planes (metric.image max_error = 0).
#   build/bin/voxlab run configs/examples/cutting.yaml        # runs/examples/cutting/ (the committed copy: --out results/examples/cutting)
experiment: examples/cutting
title: "Intersection buffer and cutting planes on the hydrogen orbital"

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
