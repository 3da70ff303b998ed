# vr.fast on the 512^3 float hydrogen orbital (0..1, the thesis's hydrogen transfer function
# scaled by 1/255), one 512 x 512 frame without the reference render: the process's peak memory
# (the 0.5 GB volume, the 1.07 GB of voxel records and what the build holds on the way) and
# build_ms. Peak RSS by /usr/bin/time -v:
#   /usr/bin/time -v build/bin/voxlab run --threads 1 configs/bench/vr_fast_512.yaml --out results/bench/vr_fast_512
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
