# voxlab: effective config (after quick: and --set) of configs/thesis/soft_field.yaml
experiment: thesis/soft_field
title: "§5.2.1 soft objects: evaluations and time against all pairs, per primitive kind"
datasets:
  soft_8: {stage: soft.field, params: {dims: [64, 64, 64], time_repeats: &1 1, kinds: [soft], radii: [12], centres: [36.29, 40.93, 43.01, 48.76, 40.86, 47.97, 13.13, 30.16, 48.79, 37.31, 47.14, 16.42, 30.29, 21.62, 33.21, 34.38, 12.51, 20.45, 22.9, 47.74, 41.86, 18.22, 43.09, 17.41]}}
  soft_32: {stage: soft.field, params: {dims: [64, 64, 64], time_repeats: &2 1, kinds: [soft], radii: [12], centres: [36.29, 40.93, 43.01, 48.76, 40.86, 47.97, 13.13, 30.16, 48.79, 37.31, 47.14, 16.42, 30.29, 21.62, 33.21, 34.38, 12.51, 20.45, 22.9, 47.74, 41.86, 18.22, 43.09, 17.41, 36.08, 16.94, 12.07, 45.98, 20.17, 20.4, 50.31, 46.02, 23.28, 49.5, 33.03, 38.44, 19.99, 48.7, 38.94, 49.7, 46.86, 23.65, 26.09, 18.47, 17.68, 14.54, 23.75, 35.52, 12.13, 38.44, 25.18, 24.09, 43.92, 30.75, 24.32, 30.77, 39.48, 14.22, 50.03, 12.89, 41.24, 44.95, 12.7, 42.72, 26.28, 34.56, 12.35, 13.82, 19.06, 49.25, 19.66, 41.47, 48.26, 48.74, 25.43, 25.84, 32.46, 42.25, 16.21, 41.19, 43.09, 45.53, 13.43, 48.89, 15.56, 25.29, 35.82, 47.81, 25.26, 48.04, 33.26, 24.19, 24.36, 18.92, 15.05, 17.81]}}
  soft_128: {stage: soft.field, params: {dims: [64, 64, 64], time_repeats: &3 1, kinds: [soft], radii: [12], centres: [36.29, 40.93, 43.01, 48.76, 40.86, 47.97, 13.13, 30.16, 48.79, 37.31, 47.14, 16.42, 30.29, 21.62, 33.21, 34.38, 12.51, 20.45, 22.9, 47.74, 41.86, 18.22, 43.09, 17.41, 36.08, 16.94, 12.07, 45.98, 20.17, 20.4, 50.31, 46.02, 23.28, 49.5, 33.03, 38.44, 19.99, 48.7, 38.94, 49.7, 46.86, 23.65, 26.09, 18.47, 17.68, 14.54, 23.75, 35.52, 12.13, 38.44, 25.18, 24.09, 43.92, 30.75, 24.32, 30.77, 39.48, 14.22, 50.03, 12.89, 41.24, 44.95, 12.7, 42.72, 26.28, 34.56, 12.35, 13.82, 19.06, 49.25, 19.66, 41.47, 48.26, 48.74, 25.43, 25.84, 32.46, 42.25, 16.21, 41.19, 43.09, 45.53, 13.43, 48.89, 15.56, 25.29, 35.82, 47.81, 25.26, 48.04, 33.26, 24.19, 24.36, 18.92, 15.05, 17.81, 38.88, 50.87, 18.3, 13.89, 50.48, 32.81, 27.83, 21.26, 35.16, 44.23, 29.77, 28.45, 14.17, 47.73, 13.28, 31.25, 44.7, 17.09, 40.53, 49.04, 36.59, 42.73, 16.16, 28.95, 17.82, 44.94, 23.5, 29.67, 50.97, 45.24, 50.06, 29.69, 31.04, 40.45, 30.68, 23.35, 27.75, 17.71, 26.7, 50.55, 49.43, 36.45, 31.47, 25.2, 15.48, 22.62, 42.5, 45.83, 26.09, 42.65, 42.22, 39.09, 37.9, 41.63, 26.17, 39.47, 22.95, 30.94, 42.02, 38.94, 23.46, 48.88, 37.34, 34.65, 12.45, 33.33, 21.78, 38.19, 30.05, 43.85, 37.25, 43.11, 25.57, 37.12, 40.78, 44.3, 25.65, 44.87, 45.93, 38.85, 50.07, 49.3, 32.21, 32.64, 18.48, 44.63, 48.56, 30.61, 38.97, 40.07, 40.48, 18.7, 42.43, 34.65, 37.96, 28.41, 36.33, 42.21, 36.84, 40.1, 13.08, 18.24, 29.2, 37.35, 20.54, 38.75, 36.6, 13.63, 30.39, 20.82, 14.11, 17.21, 24.38, 19.08, 19.54, 13.39, 30.15, 26.83, 35.86, 35.02, 21.28, 47.22, 12.03, 27.81, 22.86, 27.99, 16.49, 44.42, 26.58, 13.41, 35.93, 15.7, 33.26, 25.24, 34.65, 49.37, 43.92, 28.34, 43.71, 37.05, 26.41, 17.54, 35.24, 33.99, 49.33, 49.75, 35.74, 25.69, 46.85, 12.04, 16.21, 34.07, 35.99, 17.49, 36.55, 46.76, 26.66, 28.84, 20.83, 23.37, 49.93, 26.81, 49.48, 47.64, 35.24, 22.13, 50.26, 31.36, 28.2, 24.45, 50.39, 31.18, 23.17, 30.6, 16.75, 36.25, 29.3, 23.43, 42.49, 44.25, 12.51, 32.77, 22.68, 48.47, 42.49, 21.58, 22.44, 18.04, 50.56, 23.43, 35.71, 30.51, 37.15, 35.55, 41, 16.61, 41.66, 23.73, 32.81, 25.11, 23.58, 32.66, 30.11, 26.08, 41.06, 35.04, 13.42, 21.84, 29.77, 47.75, 46.63, 33.28, 12.57, 42.36, 28.68, 34.45, 39.62, 36.66, 30.79, 47.56, 27.03, 27.28, 45.22, 19.66, 23.56, 44.37, 14.58, 44.61, 39.09, 28.88, 23.17, 42.45, 47.52, 17.56, 30.66, 33.41, 31.41, 24.9, 17.99, 34.85, 43.66, 14.67, 20.97, 43.96, 42.88, 37.88, 13, 40.18, 50.17, 50.94, 39.35, 13.91, 44.84, 20.55, 37.18, 49.14, 39.79, 17.25, 23.41, 47.8, 17.84, 35.81, 28.14, 18.29, 36.27, 13.7, 16.22, 26.79, 14.81, 14.24, 34.43, 40.95, 46.26, 17.24, 28.84, 24.27, 35.41, 31.09, 48.6, 26.59, 14.17, 39.19, 17.89, 36.62, 31.73, 47.51, 33.64, 36.21]}}
  blob_32: {stage: soft.field, params: {dims: [64, 64, 64], time_repeats: &4 1, kinds: [blob], decays: [0.23105], centres: [36.29, 40.93, 43.01, 48.76, 40.86, 47.97, 13.13, 30.16, 48.79, 37.31, 47.14, 16.42, 30.29, 21.62, 33.21, 34.38, 12.51, 20.45, 22.9, 47.74, 41.86, 18.22, 43.09, 17.41, 36.08, 16.94, 12.07, 45.98, 20.17, 20.4, 50.31, 46.02, 23.28, 49.5, 33.03, 38.44, 19.99, 48.7, 38.94, 49.7, 46.86, 23.65, 26.09, 18.47, 17.68, 14.54, 23.75, 35.52, 12.13, 38.44, 25.18, 24.09, 43.92, 30.75, 24.32, 30.77, 39.48, 14.22, 50.03, 12.89, 41.24, 44.95, 12.7, 42.72, 26.28, 34.56, 12.35, 13.82, 19.06, 49.25, 19.66, 41.47, 48.26, 48.74, 25.43, 25.84, 32.46, 42.25, 16.21, 41.19, 43.09, 45.53, 13.43, 48.89, 15.56, 25.29, 35.82, 47.81, 25.26, 48.04, 33.26, 24.19, 24.36, 18.92, 15.05, 17.81]}}
  gauss_32: {stage: soft.field, params: {dims: [64, 64, 64], time_repeats: &5 1, kinds: [blob], decays: [0.019254], blob_exponent: squared, centres: [36.29, 40.93, 43.01, 48.76, 40.86, 47.97, 13.13, 30.16, 48.79, 37.31, 47.14, 16.42, 30.29, 21.62, 33.21, 34.38, 12.51, 20.45, 22.9, 47.74, 41.86, 18.22, 43.09, 17.41, 36.08, 16.94, 12.07, 45.98, 20.17, 20.4, 50.31, 46.02, 23.28, 49.5, 33.03, 38.44, 19.99, 48.7, 38.94, 49.7, 46.86, 23.65, 26.09, 18.47, 17.68, 14.54, 23.75, 35.52, 12.13, 38.44, 25.18, 24.09, 43.92, 30.75, 24.32, 30.77, 39.48, 14.22, 50.03, 12.89, 41.24, 44.95, 12.7, 42.72, 26.28, 34.56, 12.35, 13.82, 19.06, 49.25, 19.66, 41.47, 48.26, 48.74, 25.43, 25.84, 32.46, 42.25, 16.21, 41.19, 43.09, 45.53, 13.43, 48.89, 15.56, 25.29, 35.82, 47.81, 25.26, 48.04, 33.26, 24.19, 24.36, 18.92, 15.05, 17.81]}}
  superquadric_32: {stage: soft.field, params: {dims: [64, 64, 64], time_repeats: &6 1, kinds: [superquadric], decays: [0.019254], exponents: [0.5, 1], centres: [36.29, 40.93, 43.01, 48.76, 40.86, 47.97, 13.13, 30.16, 48.79, 37.31, 47.14, 16.42, 30.29, 21.62, 33.21, 34.38, 12.51, 20.45, 22.9, 47.74, 41.86, 18.22, 43.09, 17.41, 36.08, 16.94, 12.07, 45.98, 20.17, 20.4, 50.31, 46.02, 23.28, 49.5, 33.03, 38.44, 19.99, 48.7, 38.94, 49.7, 46.86, 23.65, 26.09, 18.47, 17.68, 14.54, 23.75, 35.52, 12.13, 38.44, 25.18, 24.09, 43.92, 30.75, 24.32, 30.77, 39.48, 14.22, 50.03, 12.89, 41.24, 44.95, 12.7, 42.72, 26.28, 34.56, 12.35, 13.82, 19.06, 49.25, 19.66, 41.47, 48.26, 48.74, 25.43, 25.84, 32.46, 42.25, 16.21, 41.19, 43.09, 45.53, 13.43, 48.89, 15.56, 25.29, 35.82, 47.81, 25.26, 48.04, 33.26, 24.19, 24.36, 18.92, 15.05, 17.81]}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0.5}}
  - {stage: metric.mesh_topology, label: topo}
  - {stage: metric.mesh_vs_analytic, label: err}
  - {stage: metric.mesh_render, label: render, inputs: {mesh: mc, volume: dataset}, params: {view: [-60, 0, 30], width: &7 32, height: &8 32, zoom: 1.4}}
repeats: &9 1
warmups: &10 0
outputs:
  meshes: false
  images: true
tables:
  - name: soft_field
    title: "§5.2.1: primitive evaluations against all pairs, field and direct evaluation time, surface error"
    columns:
      - {header: primitives, column: source.primitives}
      - {header: evaluations, column: source.primitive_evaluations}
      - {header: all pairs, column: source.all_pairs_evaluations}
      - {header: saved, column: source.saved_fraction}
      - {header: field ms, column: source.field_ms}
      - {header: direct ms, column: source.direct_ms}
      - {header: max diff, column: source.direct_max_abs_diff}
      - {header: triangles, column: mc.triangles}
      - {header: components, column: topo.components}
      - {header: RMS error (voxels), column: err.rms_voxels}
    notes: "§5.2.1's claim: soft objects, whose field vanishes beyond the radius of influence R, \"only require the\nfield to be calculated for those primitives by which they are influenced\", where the blobby model needs\nevery primitive at every voxel. Here the same 32 centres (Python random, seed 5, inside [12, 51]^3 of a\n64^3 grid) as soft objects (R = 12), Blinn blobs (b e^{-a r} as eq. 5.1 prints it, and Blinn's Gaussian\nb e^{-a r^2}) and superquadrics (e1 = 0.5, e2 = 1), plus 8 and 128 soft objects.\n- Evaluations: every soft object is evaluated at the about 7,237 voxels within R (4/3 pi 12^3 = 7,238), so\n  2.8 % of all pairs whatever the count (97.2 % saved); blobs and superquadrics at all 262,144 voxels each.\n- Time (fastest of 3 samplings; 2 vCPUs shared with other jobs): the finite-radius field is 3-5x (8\n  primitives) and 10-20x (32 and 128) faster than the all-pairs direct evaluation of the same field, and\n  identical to it (max diff 0). Blobs and superquadrics gain nothing (the sampler visits them at every\n  voxel, no faster than the direct loop); superquadrics cost most, four pow() calls per pair.\n- The surfaces at tau = 0.5 are within 0.01-0.03 voxels RMS of the exact field (metric.mesh_vs_analytic,\n  Newton projection onto the analytic SoftField the stage attaches to its volume).\n"
    rows:
      - {label: soft_8, where: {dataset: soft_8}, step: mc}
      - {label: soft_32, where: {dataset: soft_32}, step: mc}
      - {label: soft_128, where: {dataset: soft_128}, step: mc}
      - {label: blob_32, where: {dataset: blob_32}, step: mc}
      - {label: gauss_32, where: {dataset: gauss_32}, step: mc}
      - {label: superquadric_32, where: {dataset: superquadric_32}, step: mc}
quick:
  repeats: *9
  warmups: *10
  soft_8.time_repeats: *1
  soft_32.time_repeats: *2
  soft_128.time_repeats: *3
  blob_32.time_repeats: *4
  gauss_32.time_repeats: *5
  superquadric_32.time_repeats: *6
  render.width: *7
  render.height: *8
