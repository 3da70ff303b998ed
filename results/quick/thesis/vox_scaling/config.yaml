# voxlab: effective config (after quick: and --set) of configs/thesis/vox_scaling.yaml
experiment: thesis/vox_scaling
title: "Voxelisation from 64^3 to 256^3: time, work and error per distance method"
datasets:
  bunny: {stage: source.mesh, params: {path: ../../../shared/data/meshes/bunny.ply}}
  femur: {stage: source.mesh, params: {path: ../../../shared/data/meshes/femur.off}}
steps:
  - {stage: vox.distance, label: v3d, inputs: {mesh: dataset}, params: {resolution: 64, sign: winding, distance: 3d, cull: true, cull_voxels: 2.5, triangles: binned}}
  - {stage: metric.sdf_vs_mesh, label: err_v3d, inputs: {volume: v3d.volume, band: v3d.band, mesh: dataset}, params: {sample_stride: 0}}
  - {stage: vox.distance, label: v2d, inputs: {mesh: dataset}, params: {resolution: 64, sign: winding, distance: 2d, cull: true, cull_voxels: 2.5, triangles: binned}}
  - {stage: metric.sdf_vs_mesh, label: err_v2d, inputs: {volume: v2d.volume, band: v2d.band, mesh: dataset}, params: {sample_stride: 0}}
  - {stage: vox.distance, label: vex, inputs: {mesh: dataset}, params: {resolution: 64, sign: winding, distance: exact, cull: true, cull_voxels: 2.5, triangles: binned}}
  - {stage: metric.sdf_vs_mesh, label: err_vex, inputs: {volume: vex.volume, band: vex.band, mesh: dataset}, params: {sample_stride: 1}}
  - {stage: vox.distance, label: vpar, inputs: {mesh: dataset}, params: {resolution: 64, sign: parity, distance: exact, cull: true, cull_voxels: 2.5, triangles: binned}}
  - {stage: metric.sdf_vs_mesh, label: err_vpar, inputs: {volume: vpar.volume, band: vpar.band, mesh: dataset}, params: {sample_stride: 1}}
sweep:
  grid:
    dataset: [bunny, femur]
  zip:
    v3d.resolution: &1 [32, 48]
    v2d.resolution: *1
    vex.resolution: *1
    vpar.resolution: *1
    err_vex.sample_stride: &2 [2, 2]
    err_vpar.sample_stride: *2
repeats: &3 1
warmups: 0
outputs:
  meshes: false
  images: false
  chart:
    - {name: chart, x: [v3d.time_ms, v2d.time_ms, vex.time_ms], y: [err_v3d.max_abs_error_voxels, err_v2d.max_abs_error_voxels, err_vex.max_abs_error_voxels], labels: [thesis 3D, thesis 2D, exact], logx: true, logy: true, title: "64^3-256^3, bunny and femur: voxelisation time against the largest band distance error (voxels)"}
    - {name: chart_sign, x: [vex.time_ms, vpar.time_ms], y: [err_vex.sign_error_fraction, err_vpar.sign_error_fraction], labels: [winding number, parity], logx: true, logy: false, title: "Sign errors (fraction of checked voxels): winding number against parity"}
tables:
  - name: vox_scaling
    title: Voxelisation 64^3-256^3 per distance method (ms, counts, voxels)
    notes: "Every method is exact: the band distances of the thesis's 3D and 2D methods and of the exact\nroutine agree with Embree's double-precision closest point to better than 1e-6 voxel at every\nresolution (the float volume; bunny.ply's coordinates are ~0.1 world units, so its float rounding\nshows more), and they do the same work (the same band, the same candidates and culling; the\nclosest-part counts differ by well under 1 % because the nearest triangle carried from voxel to\nvoxel as the first candidate can differ where two triangles are equally near, and the 2D method's\ndistance computations by a few in 10^6 because its rotated x rounds differently at the cull\nradius), so the chart is a speed comparison at equal accuracy: the 2D method is the faster of the\nthesis's two (1.3-1.6x less distance time than the 3D method at 256^3) and the exact routine is\nlevel with it (faster on bunny, slower on femur, run to run). The band shrinks relative to the grid (bunny: 13.4 % of the voxels at\n64^3, 4.1 % at 256^3), so the work per voxel falls with resolution. Signs: the generalised\nwinding number has no sign error at any checked voxel (every n-th voxel per axis, n = 1..4, plus\nevery band voxel) on bunny.ply, whose base has five holes (223 boundary edges); parity, the\nthesis's rule for closed meshes, gets 0.3 % to 4.9 % of the checked voxels wrong there (rows\nthrough the holes), and both agree exactly on the closed femur. The winding sign costs extra time\nonly near the holes: of the 519,466 voxels near the caps at 256^3 (where the cheap bound on the\ncap's winding number reaches 1/4), 108,856 are evaluated exactly; between evaluations a walk along\neach row bounds how fast the winding number can change (Biot-Savart over the hole rims) and\ndecides the rest with the same result (tested against evaluating all of them). On closed meshes\nthe winding sign costs what parity costs. Timings are medians of 2\nruns on 2 shared vCPUs under load from other jobs.\n"
    columns:
      - {header: ms, column: $.time_ms}
      - {header: distance ms, column: $.distance_ms}
      - {header: distance computations, column: $.distance_computations}
      - {header: closest-part computations, column: $.closest_part_computations}
      - {header: band voxels, column: $.band_voxels}
      - {header: max error voxels, column: err_$.max_abs_error_voxels}
      - {header: mean error voxels, column: err_$.mean_abs_error_voxels}
    rows:
      - {label: bunny 64^3 · thesis 3D distance, where: {dataset: bunny, v3d.resolution: 64}, step: v3d}
      - {label: bunny 64^3 · thesis 2D distance, where: {dataset: bunny, v3d.resolution: 64}, step: v2d}
      - {label: bunny 64^3 · exact closest point, where: {dataset: bunny, v3d.resolution: 64}, step: vex}
      - {label: bunny 128^3 · thesis 3D distance, where: {dataset: bunny, v3d.resolution: 128}, step: v3d}
      - {label: bunny 128^3 · thesis 2D distance, where: {dataset: bunny, v3d.resolution: 128}, step: v2d}
      - {label: bunny 128^3 · exact closest point, where: {dataset: bunny, v3d.resolution: 128}, step: vex}
      - {label: bunny 192^3 · thesis 3D distance, where: {dataset: bunny, v3d.resolution: 192}, step: v3d}
      - {label: bunny 192^3 · thesis 2D distance, where: {dataset: bunny, v3d.resolution: 192}, step: v2d}
      - {label: bunny 192^3 · exact closest point, where: {dataset: bunny, v3d.resolution: 192}, step: vex}
      - {label: bunny 256^3 · thesis 3D distance, where: {dataset: bunny, v3d.resolution: 256}, step: v3d}
      - {label: bunny 256^3 · thesis 2D distance, where: {dataset: bunny, v3d.resolution: 256}, step: v2d}
      - {label: bunny 256^3 · exact closest point, where: {dataset: bunny, v3d.resolution: 256}, step: vex}
      - {label: femur 64^3 · thesis 3D distance, where: {dataset: femur, v3d.resolution: 64}, step: v3d}
      - {label: femur 64^3 · thesis 2D distance, where: {dataset: femur, v3d.resolution: 64}, step: v2d}
      - {label: femur 64^3 · exact closest point, where: {dataset: femur, v3d.resolution: 64}, step: vex}
      - {label: femur 128^3 · thesis 3D distance, where: {dataset: femur, v3d.resolution: 128}, step: v3d}
      - {label: femur 128^3 · thesis 2D distance, where: {dataset: femur, v3d.resolution: 128}, step: v2d}
      - {label: femur 128^3 · exact closest point, where: {dataset: femur, v3d.resolution: 128}, step: vex}
      - {label: femur 192^3 · thesis 3D distance, where: {dataset: femur, v3d.resolution: 192}, step: v3d}
      - {label: femur 192^3 · thesis 2D distance, where: {dataset: femur, v3d.resolution: 192}, step: v2d}
      - {label: femur 192^3 · exact closest point, where: {dataset: femur, v3d.resolution: 192}, step: vex}
      - {label: femur 256^3 · thesis 3D distance, where: {dataset: femur, v3d.resolution: 256}, step: v3d}
      - {label: femur 256^3 · thesis 2D distance, where: {dataset: femur, v3d.resolution: 256}, step: v2d}
      - {label: femur 256^3 · exact closest point, where: {dataset: femur, v3d.resolution: 256}, step: vex}
  - name: vox_scaling_sign
    title: "Sign errors: winding number (vex) against parity (vpar), every n-th voxel per axis plus the band"
    columns:
      - {header: checked, column: $.sign_voxels}
      - {header: sign errors, column: $.sign_errors}
      - {header: fraction, column: $.sign_error_fraction}
    rows:
      - {label: bunny 64^3 · winding, where: {dataset: bunny, v3d.resolution: 64}, step: err_vex}
      - {label: bunny 64^3 · parity, where: {dataset: bunny, v3d.resolution: 64}, step: err_vpar}
      - {label: bunny 128^3 · winding, where: {dataset: bunny, v3d.resolution: 128}, step: err_vex}
      - {label: bunny 128^3 · parity, where: {dataset: bunny, v3d.resolution: 128}, step: err_vpar}
      - {label: bunny 192^3 · winding, where: {dataset: bunny, v3d.resolution: 192}, step: err_vex}
      - {label: bunny 192^3 · parity, where: {dataset: bunny, v3d.resolution: 192}, step: err_vpar}
      - {label: bunny 256^3 · winding, where: {dataset: bunny, v3d.resolution: 256}, step: err_vex}
      - {label: bunny 256^3 · parity, where: {dataset: bunny, v3d.resolution: 256}, step: err_vpar}
      - {label: femur 64^3 · winding, where: {dataset: femur, v3d.resolution: 64}, step: err_vex}
      - {label: femur 64^3 · parity, where: {dataset: femur, v3d.resolution: 64}, step: err_vpar}
      - {label: femur 128^3 · winding, where: {dataset: femur, v3d.resolution: 128}, step: err_vex}
      - {label: femur 128^3 · parity, where: {dataset: femur, v3d.resolution: 128}, step: err_vpar}
      - {label: femur 192^3 · winding, where: {dataset: femur, v3d.resolution: 192}, step: err_vex}
      - {label: femur 192^3 · parity, where: {dataset: femur, v3d.resolution: 192}, step: err_vpar}
      - {label: femur 256^3 · winding, where: {dataset: femur, v3d.resolution: 256}, step: err_vex}
      - {label: femur 256^3 · parity, where: {dataset: femur, v3d.resolution: 256}, step: err_vpar}
quick:
  repeats: *3
  sweep.zip.v3d.resolution: [32, 48]
  sweep.zip.v2d.resolution: [32, 48]
  sweep.zip.vex.resolution: [32, 48]
  sweep.zip.vpar.resolution: *1
  sweep.zip.err_vex.sample_stride: [2, 2]
  sweep.zip.err_vpar.sample_stride: *2
