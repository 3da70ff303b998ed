# voxlab: effective config (after quick: and --set) of configs/bench/vr_fast_512.yaml
experiment: bench/vr_fast_512
title: "vr.fast at 512^3 float: peak memory and build time"
datasets:
  h: {stage: source.hydrogen, params: {dims: [512, 512, 512]}}
steps:
  - {stage: vr.fast, label: fast, params: {transfer: hydrogen, tf_scale: 0.00392156862745098, width: 512, height: 512, reference: false}}
outputs: {images: false}
quick:
  datasets:
    h: {stage: source.hydrogen, params: {dims: [64, 64, 64]}}
