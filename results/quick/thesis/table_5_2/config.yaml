# voxlab: effective config (after quick: and --set) of configs/thesis/table_5_2.yaml
experiment: thesis/table_5_2
title: "Thesis Table 5.2: voxelisation with the accelerations of §5.5"
datasets:
  king: {stage: source.mesh, params: {path: ../shared/data/meshes/bunny_lowres.obj}}
steps:
  - {stage: vox.distance, label: naive, inputs: {mesh: dataset}, params: {band: all, distance: 3d, cull: false, triangles: all, resolution: &1 24, sign: winding}}
  - {stage: metric.sdf_vs_mesh, label: err_naive, inputs: {volume: naive.volume, band: naive.band, mesh: dataset}, params: {sample_stride: 1}}
  - {stage: vox.distance, label: two, inputs: {mesh: dataset}, params: {band: narrow, distance: 2d, cull: false, triangles: all, resolution: &2 24, sign: winding}}
  - {stage: metric.sdf_vs_mesh, label: err_two, inputs: {volume: two.volume, band: two.band, mesh: dataset}, params: {sample_stride: 0}}
  - {stage: vox.distance, label: all3, inputs: {mesh: dataset}, params: {band: narrow, distance: 2d, cull: true, triangles: all, resolution: &3 24, sign: winding}}
  - {stage: metric.sdf_vs_mesh, label: err_all3, inputs: {volume: all3.volume, band: all3.band, mesh: dataset}, params: {sample_stride: 0}}
  - {stage: vox.distance, label: two3d, inputs: {mesh: dataset}, params: {band: narrow, distance: 3d, cull: false, triangles: all, resolution: &4 24, sign: winding}}
  - {stage: metric.sdf_vs_mesh, label: err_two3d, inputs: {volume: two3d.volume, band: two3d.band, mesh: dataset}, params: {sample_stride: 0}}
  - {stage: vox.distance, label: all3d, inputs: {mesh: dataset}, params: {band: narrow, distance: 3d, cull: true, triangles: all, resolution: &5 24, sign: winding}}
  - {stage: metric.sdf_vs_mesh, label: err_all3d, inputs: {volume: all3d.volume, band: all3d.band, mesh: dataset}, params: {sample_stride: 0}}
  - {stage: vox.distance, label: exact, inputs: {mesh: dataset}, params: {band: narrow, distance: exact, cull: true, triangles: all, resolution: &6 24, sign: winding}}
  - {stage: metric.sdf_vs_mesh, label: err_exact, inputs: {volume: exact.volume, band: exact.band, mesh: dataset}, params: {sample_stride: 0}}
  - {stage: vox.distance, label: binned, inputs: {mesh: dataset}, params: {band: narrow, distance: exact, cull: true, triangles: binned, resolution: &7 24, sign: winding}}
  - {stage: metric.sdf_vs_mesh, label: err_binned, inputs: {volume: binned.volume, band: binned.band, mesh: dataset}, params: {sample_stride: 0}}
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: false
  chart: {name: chart, x: [naive.time_ms, two.time_ms, all3.time_ms, two3d.time_ms, all3d.time_ms, exact.time_ms, binned.time_ms], y: [err_naive.max_abs_error_voxels, err_two.max_abs_error_voxels, err_all3.max_abs_error_voxels, err_two3d.max_abs_error_voxels, err_all3d.max_abs_error_voxels, err_exact.max_abs_error_voxels, err_binned.max_abs_error_voxels], labels: [naive, 5.5.1 + 2D, all three (2D), 5.5.1 + 3D, all three (3D), all three (exact), exact + bins], logx: true, logy: true, title: "bunny_lowres at 60^3: time against the largest band distance error (voxels)"}
tables:
  - name: table_5_2
    title: Thesis Table 5.2 regenerated (seconds; ratios to the naive method)
    unit: s
    notes: "bunny_lowres (3,674 triangles, closed) stands in for the King (3,080). The thesis's ordering is\nreproduced: the voxel reduction with the 2D distance takes 1.9-4.3 % of the naive time over our\nthree runs (thesis 4.8 %), all three methods 0.7-1.6 % (thesis 3.1 %); plane culling saves 55-65 %\n(thesis: \"about 50 %\"; its 144 -> 94 s is 35 %). The 2D method is the faster of the thesis's two, as\n§5.5.2 says: 3.4-7.4x faster than the 3D method without culling, 1.7-3.9x with it; the exact\nclosest-point routine (Ericson) runs between 0.8x and 1.8x the 2D method's time. These timings are\nsingle runs on 2 vCPUs shared with other jobs (they moved by 2x between our runs); the counters are\nexact and repeatable. Every variant is exact: the band distances agree with Embree to 8e-8 voxel,\nand the naive volume, measured at every voxel, to 1.3e-6 voxel (float rounding of distances up to\n~40 voxels) with no sign error. The bins of the last row (beyond the thesis: triangles listed per\n4^3-voxel brick within the cull radius, the previous voxel's nearest triangle tried first, and\nbounding-sphere and plane-distance lower bounds that skip triangles no nearer than the best so far) cut the closest-part computations to 0.025 % of the naive pairs (195,105; 434k before the\nseed and the plane bound) and the time well over an order of magnitude below all three.\n"
    rows:
      - {label: "naive method (every voxel x every triangle, 3D distance)", where: {dataset: king}, column: naive.time_ms, scale: 0.001, published: 3000.0}
      - {label: with voxel reduction (5.5.1) and the 2D distance (5.5.2), where: {dataset: king}, column: two.time_ms, scale: 0.001, published: 144.294, baseline: "naive method (every voxel x every triangle, 3D distance)"}
      - {label: "with all three methods (+ plane culling, 5.5.5)", where: {dataset: king}, column: all3.time_ms, scale: 0.001, published: 93.563, baseline: "naive method (every voxel x every triangle, 3D distance)"}
      - {label: "voxel reduction, 3D distance (for comparison)", where: {dataset: king}, column: two3d.time_ms, scale: 0.001, baseline: "naive method (every voxel x every triangle, 3D distance)"}
      - {label: all three with the 3D distance, where: {dataset: king}, column: all3d.time_ms, scale: 0.001, baseline: "naive method (every voxel x every triangle, 3D distance)"}
      - {label: all three with the exact closest-point routine, where: {dataset: king}, column: exact.time_ms, scale: 0.001, baseline: "naive method (every voxel x every triangle, 3D distance)"}
      - {label: "beyond the thesis: exact distance, 4^3 brick bins", where: {dataset: king}, column: binned.time_ms, scale: 0.001, baseline: "naive method (every voxel x every triangle, 3D distance)"}
  - name: table_5_2_work
    title: Work and accuracy of each variant (deterministic counters; errors against Embree)
    columns:
      - {header: distance computations, column: $.distance_computations}
      - {header: closest-part computations, column: $.closest_part_computations}
      - {header: voxels computed, column: $.band_voxels}
      - {header: max error voxels, column: err_$.max_abs_error_voxels}
      - {header: ms, column: $.time_ms}
    rows:
      - {label: "naive method (every voxel x every triangle, 3D distance)", where: {dataset: king}, step: naive}
      - {label: with voxel reduction (5.5.1) and the 2D distance (5.5.2), where: {dataset: king}, step: two}
      - {label: "with all three methods (+ plane culling, 5.5.5)", where: {dataset: king}, step: all3}
      - {label: "voxel reduction, 3D distance (for comparison)", where: {dataset: king}, step: two3d}
      - {label: all three with the 3D distance, where: {dataset: king}, step: all3d}
      - {label: all three with the exact closest-point routine, where: {dataset: king}, step: exact}
      - {label: "beyond the thesis: exact distance, 4^3 brick bins", where: {dataset: king}, step: binned}
quick:
  naive.resolution: *1
  two.resolution: *2
  all3.resolution: *3
  two3d.resolution: *4
  all3d.resolution: *5
  exact.resolution: *6
  binned.resolution: *7
