# truth: mesh needs a mesh the config names: the isosurface extracted before the render is
# not the ground truth, so it is not bound silently (also when the mode comes from a sweep).
experiment: bad
datasets:
  s: {stage: source.sphere, params: {dims: [16, 16, 16], radius: 5}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
  - {stage: dsr.render, label: dsr, params: {threshold: 0, width: 16, height: 16}}
  - {stage: metric.surface_image, label: err, inputs: {geometry: dsr.geometry}, params: {truth: mesh}}
  - {stage: dsr.render, label: tex, params: {threshold: 0, width: 16, height: 16}}
sweep:
  grid:
    tex.texture: [false, true]
