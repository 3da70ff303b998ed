# iso.fast on the 512^3 hydrogen orbital at one threshold: the stage's wall time (time_ms) against
# its extraction (extract_ms), i.e. what the stage costs beyond the tiler. Before 2026-12-24 the
# threshold-range warning scanned the whole volume first (54-95 ms here); now the range is read
# only when the surface comes out empty.
#   build/bin/voxlab run --threads 1 configs/bench/iso_fast_512.yaml --out results/bench/iso_fast_512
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
