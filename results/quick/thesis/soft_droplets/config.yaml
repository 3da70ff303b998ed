# voxlab: effective config (after quick: and --set) of configs/thesis/soft_droplets.yaml
experiment: thesis/soft_droplets
title: "Thesis §5.3.2: two merging droplets (soft objects), 100 frames"
datasets:
  droplets: {stage: soft.droplets, params: {size: 40, radius: 30, tau: 0.5, gap: 10, frames: 100, time_repeats: &1 1}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0.5}}
  - {stage: metric.mesh_topology, label: topo}
  - {stage: metric.mesh_vs_analytic, label: err}
  - {stage: metric.mesh_render, label: render, inputs: {mesh: mc, volume: dataset}, params: {view: [-60, 0, 0], width: &2 64, height: &3 64, zoom: 1.8, colour: [0.55, 0.7, 0.95]}}
  - {stage: dsr.render, label: dsr, params: {threshold: 0.5, view: [-60, 0, 0], width: &4 64, height: &5 64, zoom: 1.8, colour: [0.55, 0.7, 0.95]}, inputs: {volume: dataset}}
sweep:
  grid:
    dataset.frame: &6 [0, 50, 99]
repeats: &7 1
warmups: &8 0
outputs:
  meshes: false
  images: true
tables:
  - name: soft_droplets
    title: "§5.3.2 droplets: selected frames (all 100 in summary.csv)"
    columns:
      - {header: centre distance, column: source.separation_world}
      - {header: components, column: topo.components}
      - {header: triangles, column: mc.triangles}
      - {header: primitive evaluations, column: source.primitive_evaluations}
      - {header: all pairs, column: source.all_pairs_evaluations}
      - {header: saved, column: source.saved_fraction}
      - {header: RMS error (voxels), column: err.rms_voxels}
      - {header: field ms, column: source.field_ms}
      - {header: extract ms, column: mc.extract_ms}
      - {header: render ms, column: render.render_ms}
    notes: "What is the thesis's and what is ours (§5.2.1, §5.3.2):\n- Field: two Wyvill et al. soft objects, C(r) = a r^6/R^6 + b r^4/R^4 + c r^2/R^2 + 1 inside R, 0 beyond,\n  with a = -4/9, b = 17/9, c = -22/9. The thesis prints a = -0.444*, b = 1.888*, c = 2.444*: the stars mark\n  repeating decimals, and c has lost its minus sign (with +22/9, C(R) = 44/9, not the zero the text says C\n  drops to). The coefficients are parameters (coef_a, coef_b, coef_c) of every soft.* stage.\n- R = 30, tau = 0.5, a 40^3 field, 100 frames, the surfaces 10 voxels apart at the start, the centres closing\n  linearly until they coincide at the last frame (\"finally a sphere\"). C(R/2) = 1/2, so an isolated droplet\n  has radius R/2 = 15. At unit voxel spacing that cannot fit (two droplets of 15 voxels, 10 voxels apart, need\n  70 voxels); the thesis does not say which units R is in. We keep R = 30 and tau = 0.5 and give the 40-voxel\n  grid a spacing of 2.5 world units (a 97.5-unit box): droplets of radius 15 units (6 voxels), centres 55\n  apart at frame 0. The spacing is a parameter of soft.droplets.\n- Rendering: every frame is rendered twice at 200 x 200: as the thesis did, by direct surface rendering of\n  the field (dsr.render, chapter 4; `contact_strip_dsr.png`), and as an extracted surface (iso.marching_cubes\n  + metric.mesh_render, Embree; `contact_strip.png`), which also gives the topology and the vertex error.\n  DSR of frame 50 takes about 20 ms against the thesis's \"just over 2 seconds\" for field + DSR.\n- Finite radius: a soft object is evaluated only at the voxels within R of its centre. Here that is\n  13,800-14,520 of the 128,000 (voxel, primitive) pairs, 88.7-89.2 % saved (source.evaluations_saved; CI\n  asserts the count equals the voxels within each radius, and that the sampled volume equals the all-pairs\n  direct evaluation bit for bit, source.direct_max_abs_diff = 0).\n\nMeasured (2 vCPUs shared, medians of 3 repetitions):\n- Topology: two components up to frame 27, one from frame 28 on. Analytically the surfaces touch when the\n  midpoint value 2 C(D/2) reaches 0.5, i.e. C = 1/4 at D/2 = 0.665 R, D = 39.90 units: between frame 27\n  (D = 40.00) and frame 28 (D = 39.44). The sampled surfaces merge at the same frame. Every frame is closed\n  (no boundary edges).\n- Accuracy against the exact field (metric.mesh_vs_analytic, Newton projection): RMS vertex distance\n  0.007-0.016 voxels, largest 0.088 voxels at frame 27, just before the neck forms (the saddle is where\n  trilinear samples fit the field worst).\n- Time per frame: a few milliseconds to a few tens (table below; summary.csv per stage: field about\n  0.1-0.2 ms, about 3x faster than the all-pairs direct evaluation (two primitives whose boxes each cover 27 %\n  of the grid), marching cubes about 0.3 ms, the Embree\n  render most of the rest), against \"just over 2 seconds\" per 200 x 200 frame on a DEC 3000/400 with field\n  creation and DSR. Medians of 3 on 2 vCPUs shared with other jobs: times vary by 2x or more between runs,\n  and the first frame pays for thread start-up. Not the same renderer; the ratio says little more than\n  that the method is interactive today.\n- Committed: every third frame (0, 3, ..., 99) under images/ and contact_strip.png (frames 0, 9, ..., 99,\n  left to right, top to bottom); a run of the config renders all 100\n  (python3 experiments/gen/soft_contact_strip.py soft_droplets --prune makes the strip and the subset).\n"
    rows:
      - {label: frame 0, where: {dataset.frame: 0}, step: mc}
      - {label: frame 20, where: {dataset.frame: 20}, step: mc}
      - {label: frame 30, where: {dataset.frame: 30}, step: mc}
      - {label: frame 35, where: {dataset.frame: 35}, step: mc}
      - {label: frame 40, where: {dataset.frame: 40}, step: mc}
      - {label: frame 50, where: {dataset.frame: 50}, step: mc}
      - {label: frame 75, where: {dataset.frame: 75}, step: mc}
      - {label: frame 99, where: {dataset.frame: 99}, step: mc}
  - name: soft_droplets_time
    title: "§5.3.2: time per frame (field + surface + 200 x 200 image), seconds"
    unit: s
    scale: 0.001
    rows:
      - {label: "frame 50: field, marching cubes, topology, error, Embree render (ours) / field + DSR on a DEC 3000/400 (published)", where: {dataset.frame: 50}, column: total_ms, published: 2.0}
      - {label: "frame 50: direct surface rendering of the field, 200 x 200 (ours: dsr.render alone; the field takes ~0.1-0.5 ms more) / field + DSR on a DEC 3000/400 (published)", where: {dataset.frame: 50}, column: dsr.render_ms, published: 2.0}
quick:
  repeats: *7
  warmups: *8
  sweep.grid.dataset.frame: *6
  droplets.time_repeats: *1
  render.width: *2
  render.height: *3
  dsr.width: *4
  dsr.height: *5
