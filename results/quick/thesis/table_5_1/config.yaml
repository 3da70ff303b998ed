# voxlab: effective config (after quick: and --set) of configs/thesis/table_5_1.yaml
experiment: thesis/table_5_1
title: "Thesis Table 5.1: voxelisation timings at 60^3"
datasets:
  octahedron: {stage: source.polyhedron, params: {shape: octahedron}}
  dodecahedron: {stage: source.polyhedron, params: {shape: dodecahedron}}
  soccerball: {stage: source.polyhedron, params: {shape: truncated_icosahedron}}
  teapot: {stage: source.mesh, params: {path: ../../../shared/data/meshes/teapot.obj}}
  bunny_lowres: {stage: source.mesh, params: {path: ../../../shared/data/meshes/bunny_lowres.obj}}
  cow: {stage: source.mesh, params: {path: ../../../shared/data/meshes/cow.off}}
steps:
  - {stage: vox.distance, label: vox, params: {resolution: &1 30, sign: winding, band: narrow, distance: 2d, cull: true, triangles: all}}
  - {stage: metric.sdf_vs_mesh, label: err, inputs: {volume: vox.volume, band: vox.band}, params: {sign_truth: winding, sample_stride: 1}}
sweep:
  grid:
    dataset: [octahedron, dodecahedron, soccerball, teapot, bunny_lowres, cow]
repeats: &2 1
warmups: &3 0
outputs:
  meshes: false
  images: false
  chart: {x: vox.time_ms, y: err.max_abs_error_voxels, series: dataset, logx: true, logy: true, title: "Voxelisation at 60^3: time against the largest band distance error (voxels)"}
tables:
  - name: table_5_1
    title: "Thesis Table 5.1 regenerated: voxelisation at 60^3 (DEC 3000/400 seconds beside ours)"
    notes: "All three accelerations of §5.5 on every row (eq. 5.4 band, 2D distance, plane culling at 2√3\nvoxels), every triangle tested for every band voxel as in the thesis, signs by generalised winding\nnumber. \"distance computations\" counts the (voxel, triangle) pairs that enter the distance function\nincluding those the plane test then rejects, which is how the thesis's column reads: its values\nare band voxels × triangles to within a few per cent (King: 17,740,398 / 3,080 = 5,760 voxels =\n2.67 %, exactly its fourth column), and ours are exactly that product (tested). The pairs that\nsurvive the culling (\"closest-part computations\", second table) are 5-10x fewer.\nThe % of voxels calculated depends on how large the mesh is in the 60^3 grid, which the thesis\ndoes not state: we fit each mesh's bounding box into the grid with 3 voxels of padding. The\npolyhedra then land near the thesis's values (dodecahedron 17.3 % against 14.65 %, soccerball\n18.0 % against 15.24 %; the octahedron, 10.2 % against 5.12 %, was evidently smaller in the\nthesis's grid). The chess pieces are not available; bunny_lowres and cow (similar triangle\ncounts) fill the grid where the thesis's pieces were thin (the queen \"occupies an area of 15 voxels\nsquared at the base\"), hence 13 % and 5.7 % against 2.7-2.9 % and proportionally more distance\ncomputations. Our teapot (992 triangles, open at the spout and lid) is not the thesis's 252-triangle one.\nSeconds: the thesis ran on a DEC 3000/400 (1993); ours are 2 shared vCPUs (TBB, two threads) -\n70-440x faster, a hardware ratio more than an algorithmic one. Accuracy (second table): band\ndistances within 1.1e-7 voxel of Embree's exact double-precision closest point (the float storage\nof the volume), and not one sign error at any of the 216,000 voxels against the winding-number\ntruth (Embree rays on the mesh closed by caps, minus the caps' exact solid angle).\n"
    rows:
      - {label: Octahedron · triangles, where: {dataset: octahedron}, column: vox.triangles, published: 8, scale: 1, unit: count}
      - {label: Octahedron · distance computations, where: {dataset: octahedron}, column: vox.distance_computations, published: 99576, scale: 1, unit: count}
      - {label: Octahedron · % of voxels calculated, where: {dataset: octahedron}, column: vox.band_percent, published: 5.12, scale: 1, unit: "%"}
      - {label: Octahedron · seconds, where: {dataset: octahedron}, column: vox.time_ms, published: 0.817, scale: 0.001, unit: s}
      - {label: Dodecahedron · triangles, where: {dataset: dodecahedron}, column: vox.triangles, published: 36, scale: 1, unit: count}
      - {label: Dodecahedron · distance computations, where: {dataset: dodecahedron}, column: vox.distance_computations, published: 1170754, scale: 1, unit: count}
      - {label: Dodecahedron · % of voxels calculated, where: {dataset: dodecahedron}, column: vox.band_percent, published: 14.65, scale: 1, unit: "%"}
      - {label: Dodecahedron · seconds, where: {dataset: dodecahedron}, column: vox.time_ms, published: 4.316, scale: 0.001, unit: s}
      - {label: Soccerball · triangles, where: {dataset: soccerball}, column: vox.triangles, published: 116, scale: 1, unit: count}
      - {label: Soccerball · distance computations, where: {dataset: soccerball}, column: vox.distance_computations, published: 3850470, scale: 1, unit: count}
      - {label: Soccerball · % of voxels calculated, where: {dataset: soccerball}, column: vox.band_percent, published: 15.24, scale: 1, unit: "%"}
      - {label: Soccerball · seconds, where: {dataset: soccerball}, column: vox.time_ms, published: 12.699, scale: 0.001, unit: s}
      - {label: "Teapot (ours: 992 triangles, open) · triangles", where: {dataset: teapot}, column: vox.triangles, published: 252, scale: 1, unit: count}
      - {label: "Teapot (ours: 992 triangles, open) · distance computations", where: {dataset: teapot}, column: vox.distance_computations, published: 5717484, scale: 1, unit: count}
      - {label: "Teapot (ours: 992 triangles, open) · % of voxels calculated", where: {dataset: teapot}, column: vox.band_percent, published: 10.98, scale: 1, unit: "%"}
      - {label: "Teapot (ours: 992 triangles, open) · seconds", where: {dataset: teapot}, column: vox.time_ms, published: 20.166, scale: 0.001, unit: s}
      - {label: "King stand-in: bunny_lowres · triangles", where: {dataset: bunny_lowres}, column: vox.triangles, published: 3080, scale: 1, unit: count}
      - {label: "King stand-in: bunny_lowres · distance computations", where: {dataset: bunny_lowres}, column: vox.distance_computations, published: 17740398, scale: 1, unit: count}
      - {label: "King stand-in: bunny_lowres · % of voxels calculated", where: {dataset: bunny_lowres}, column: vox.band_percent, published: 2.67, scale: 1, unit: "%"}
      - {label: "King stand-in: bunny_lowres · seconds", where: {dataset: bunny_lowres}, column: vox.time_ms, published: 93.563, scale: 0.001, unit: s}
      - {label: "Queen stand-in: cow · triangles", where: {dataset: cow}, column: vox.triangles, published: 2600, scale: 1, unit: count}
      - {label: "Queen stand-in: cow · distance computations", where: {dataset: cow}, column: vox.distance_computations, published: 16378497, scale: 1, unit: count}
      - {label: "Queen stand-in: cow · % of voxels calculated", where: {dataset: cow}, column: vox.band_percent, published: 2.92, scale: 1, unit: "%"}
      - {label: "Queen stand-in: cow · seconds", where: {dataset: cow}, column: vox.time_ms, published: 85.297, scale: 0.001, unit: s}
  - name: table_5_1_accuracy
    title: Accuracy against Embree (band distances, voxels) and the winding-number sign (every voxel)
    columns:
      - {header: max error voxels, column: err.max_abs_error_voxels}
      - {header: mean error voxels, column: err.mean_abs_error_voxels}
      - {header: sign errors, column: err.sign_errors}
      - {header: closest-part computations, column: vox.closest_part_computations}
      - {header: band voxels, column: vox.band_voxels}
    rows:
      - {label: Octahedron, where: {dataset: octahedron}}
      - {label: Dodecahedron, where: {dataset: dodecahedron}}
      - {label: Soccerball, where: {dataset: soccerball}}
      - {label: "Teapot (ours: 992 triangles, open)", where: {dataset: teapot}}
      - {label: "King stand-in: bunny_lowres", where: {dataset: bunny_lowres}}
      - {label: "Queen stand-in: cow", where: {dataset: cow}}
quick:
  repeats: *2
  warmups: *3
  vox.resolution: *1
