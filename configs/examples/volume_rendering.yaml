# Volume rendering on embedded data (no files needed): the analytic hydrogen orbital quantised to
# 8 bits and classified by the thesis's hydrogen transfer function (§3.2.4), rendered by Levoy's
# model (trilinear and bilinear sampling), depth cueing and MIP; every render reports its error
# against its own reference render, and metric.image compares bilinear with trilinear directly.
#   build/bin/voxlab run configs/examples/volume_rendering.yaml
experiment: examples/volume_rendering
title: "Volume rendering models on the analytic hydrogen orbital"

datasets:
  hydrogen_f: {stage: source.hydrogen, params: {dims: [64, 64, 64]}}
  hydrogen8: {stage: source.quantise, inputs: {volume: hydrogen_f}, params: {r: 0, s: 1}}

steps:
  - {stage: vr.levoy, label: levoy, params: {width: 256, height: 256, zoom: 2}}
  - {stage: vr.levoy, label: levoy_bil, params: {width: 256, height: 256, zoom: 2, sampling: bilinear}}
  - {stage: vr.depth_cue, label: cue, params: {width: 256, height: 256, zoom: 2}}
  - {stage: vr.mip, label: mip, params: {width: 256, height: 256, zoom: 2}}
  - {stage: metric.image, label: bil_vs_tri, inputs: {image: levoy_bil, reference: levoy}}

sweep:
  grid:
    dataset: [hydrogen8]
  zip:
    levoy.view: &views [[45, 45, 45], [0, 90, 0]]
    levoy_bil.view: *views
    cue.view: *views
    mip.view: *views

repeats: 3
warmups: 1

outputs:
  images: true
  chart:
    - {name: chart, x: [levoy.render_ms, levoy_bil.render_ms, cue.render_ms, mip.render_ms],
       y: [levoy.rmse, levoy_bil.rmse, cue.rmse, mip.rmse],
       labels: ["Levoy trilinear", "Levoy bilinear", "depth cue", "MIP"], logx: true,
       title: "Render time against RMS error to each model's reference"}

quick:
  repeats: 1
  warmups: 0
  levoy.width: 64
  levoy.height: 64
  levoy_bil.width: 64
  levoy_bil.height: 64
  cue.width: 64
  cue.height: 64
  mip.width: 64
  mip.height: 64
