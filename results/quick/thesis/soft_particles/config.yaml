# voxlab: effective config (after quick: and --set) of configs/thesis/soft_particles.yaml
experiment: thesis/soft_particles
title: "Thesis §5.3.3: explosion of blobs driven by a particle system, 160 frames"
datasets:
  explosion:
    stage: soft.particles
    params: {dims: [50, 50, 50], border: 5, particles: 15, position: [0, 0, 5], position_variation: [0, 0, 0], velocity: 30, velocity_variation: 10, gravity: -9.81, angle: 60, angle_variation: 10, duration: 8, dt: 0.05, retention: 1.0, seed: 1, primitive: soft, radius: 10, time_repeats: &1 1}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0.5}}
  - {stage: metric.mesh_topology, label: topo}
  - {stage: metric.mesh_vs_analytic, label: err}
  - {stage: metric.mesh_render, label: render, inputs: {mesh: mc, volume: dataset}, params: {view: [-75, 0, 25], width: &2 64, height: &3 64, zoom: 1.3, colour: [0.95, 0.6, 0.3]}}
  - {stage: dsr.render, label: dsr, params: {threshold: 0.5, view: [-75, 0, 25], width: &4 64, height: &5 64, zoom: 1.3, colour: [0.95, 0.6, 0.3]}, inputs: {volume: dataset}}
sweep:
  grid:
    dataset.frame: &6 [0, 80, 159]
repeats: &7 1
warmups: &8 0
outputs:
  meshes: false
  images: true
tables:
  - name: soft_particles
    title: "§5.3.3 explosion: selected frames (all 160 in summary.csv)"
    columns:
      - {header: t (s), column: source.time_s}
      - {header: bounces so far, column: source.bounces}
      - {header: outside, column: source.particles_outside}
      - {header: energy drift, column: source.energy_drift_max}
      - {header: components, column: topo.components}
      - {header: triangles, column: mc.triangles}
      - {header: primitive evaluations, column: source.primitive_evaluations}
      - {header: all pairs, column: source.all_pairs_evaluations}
      - {header: saved, column: source.saved_fraction}
      - {header: RMS error (voxels), column: err.rms_voxels}
      - {header: simulate ms, column: source.simulate_ms}
      - {header: field ms, column: source.field_ms}
      - {header: render ms, column: render.render_ms}
    notes: "What is the thesis's and what is ours (§5.3.3):\n- The input file, field by field: 50^3 volume, border 5, 15 particles, initial position 0 0 5 (x, y from\n  the centre of the data set, z = border) with no variation, speed 30 +/- 10, gravity -9.81, launch angle\n  60 +/- 10 degrees, 8 s in steps of 0.05 s (160 frames), fraction of velocity retained on a bounce 1.0.\n  Units: voxels and seconds (the thesis says metres; a voxel is a metre). Frame f is time f x 0.05 s,\n  f = 0 ... 159 (frame 0: all blobs at the centre of the base, Figure 5.3(a)).\n- Random draws: uniform speed and angle in their intervals from std::mt19937_64 (seed 1), 53 bits per draw\n  (portable, unlike the standard distributions). \"Neighbouring particles equally angularly spaced\":\n  particle i leaves at azimuth 2 pi i / 15.\n- Motion: the equations of motion the thesis gives (s = ut + at^2/2, v = u + at) are exact for constant\n  gravity, so each step follows the exact parabola; a wall is hit at the exact time of impact inside the\n  step, the component normal to the wall is reversed (the new launch angle from the horizontal and\n  vertical components and the wall), the velocity is scaled by the retention and the step continues. The\n  walls are the border box [5, 44]^3 (voxel coordinates; the volume is 0 ... 49).\n- Retention: the input file calls it the fraction of velocity retained, the text the fraction of energy;\n  retention_of: velocity (default) or energy. With the thesis's 1.0 both are the elastic bounce.\n- Blob per particle: the thesis does not give its blob parameters. We centre a Wyvill soft object on each\n  particle with R = 10, so an isolated blob has radius R/2 = 5 at tau = 0.5, the size of the border (the\n  reason for a border, we assume). primitive: blob gives Blinn's exponential blob instead.\n- Rendering: direct surface rendering of the field (dsr.render, chapter 4, as the thesis; `contact_strip_dsr.png`,\n  about 15 ms a frame against its \"about 4 seconds\") and marching cubes + Embree (metric.mesh_render; \n  `contact_strip.png`), both 200 x 200. Extracted surfaces near the walls are cut by the volume's faces (open there).\n\nMeasured (seed 1; 2 vCPUs shared, medians of 3 repetitions):\n- 88 wall impacts in 8 s; no particle ever leaves the border box (source.particles_outside = 0); the\n  mechanical energy |v|^2/2 - g z of every particle is conserved to 1.1e-15 relative over all 160 frames\n  and 88 bounces (retention 1.0).\n- Finite radius: 54,780-62,879 primitive evaluations per frame against 1,875,000 all pairs (15 x 125,000):\n  96.6-97.1 % saved; the field (typically 0.3-0.6 ms) is about 10x faster than the all-pairs direct\n  evaluation (identical values, source.direct_max_abs_diff = 0). Times: medians of 3 on 2 vCPUs shared\n  with other jobs, varying by 2x or more between runs.\n- Components: 1 while the blobs rise together (frames 0-20), then up to 9 as they spread and bounce,\n  \"sometimes coalescing with each other as they pass close\".\n- Accuracy against the exact field: RMS vertex distance 0.010-0.045 voxels; the largest single vertex\n  0.43 voxels (frame 60) at a neck between two passing blobs, where trilinear samples fit worst.\n- Time: the whole 160-frame simulation about 0.1 ms (the thesis: \"a few seconds\"); a frame (simulation,\n  field, marching cubes, topology, error, 200 x 200 Embree render) a few tens of milliseconds (table\n  below), against \"about 4 seconds\" per frame with DSR and about 2 minutes with POV-Ray.\n- Committed: every fourth frame (0, 4, ..., 156) and frame 159 under images/, and contact_strip.png (frames\n  0, 8, ..., 152, 159); a run of the config renders all 160\n  (python3 experiments/gen/soft_contact_strip.py soft_particles --prune).\n"
    rows:
      - {label: frame 0, where: {dataset.frame: 0}, step: mc}
      - {label: frame 5, where: {dataset.frame: 5}, step: mc}
      - {label: frame 10, where: {dataset.frame: 10}, step: mc}
      - {label: frame 20, where: {dataset.frame: 20}, step: mc}
      - {label: frame 40, where: {dataset.frame: 40}, step: mc}
      - {label: frame 60, where: {dataset.frame: 60}, step: mc}
      - {label: frame 80, where: {dataset.frame: 80}, step: mc}
      - {label: frame 120, where: {dataset.frame: 120}, step: mc}
      - {label: frame 159, where: {dataset.frame: 159}, step: mc}
  - name: soft_particles_time
    title: "§5.3.3: time per frame, seconds"
    unit: s
    scale: 0.001
    rows:
      - {label: "frame 80: simulation, field, marching cubes, topology, error, Embree render (ours) / field + DSR (published)", where: {dataset.frame: 80}, column: total_ms, published: 4.0}
      - {label: "frame 80: direct surface rendering of the field, 200 x 200 (ours: dsr.render alone; the field takes ~0.1-0.5 ms more) / field + DSR on a DEC 3000/400 (published)", where: {dataset.frame: 80}, column: dsr.render_ms, published: 4.0}
      - {label: "frame 80: the particle simulation of all 160 frames (ours) / of the 160 frames, 'a few seconds' (published)", where: {dataset.frame: 80}, column: source.simulate_ms}
quick:
  repeats: *7
  warmups: *8
  sweep.grid.dataset.frame: *6
  explosion.time_repeats: *1
  render.width: *2
  render.height: *3
  dsr.width: *4
  dsr.height: *5
