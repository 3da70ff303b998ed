# voxlab: effective config (after quick: and --set) of configs/thesis/table_4_1.yaml
experiment: thesis/table_4_1
title: "Thesis Table 4.1: direct surface rendering and real-time cutting"
datasets:
  ct12:
    stage: source.raw
    params: {path: ../../../shared/data/volumes/cthead/CThead.%d, dims: [256, 256, 113], type: uint16, endian: big, spacing: [1, 1, 2]}
  mri8: {stage: source.nifti, params: {path: ../../../shared/data/volumes/mni152_t1.nii.gz}}
  hydrogen_f: {stage: source.nrrd, params: {path: ../../../shared/data/volumes/hydrogen.nrrd}}
  hydrogen8: {stage: source.quantise, inputs: {volume: hydrogen_f}, params: {r: 0, s: 1}}
steps:
  - {stage: dsr.render, label: dsr, params: {threshold: 0, width: 300, height: 300}}
  - {stage: cut.planes, label: cut, params: {thresholds: [0], width: 300, height: 300}}
  - {stage: dsr.render, label: dsrcut, params: {threshold: 0, width: 300, height: 300}}
  - {stage: metric.image, label: same, inputs: {image: cut.image, reference: dsrcut.image}, params: {alpha: true}}
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
sweep:
  zip:
    dataset: [ct12, ct12, ct12, ct12, mri8, mri8, mri8, mri8, hydrogen8, hydrogen8, hydrogen8, hydrogen8]
    dsr.threshold: [400, 400, 400, 400, 90, 90, 90, 90, 64, 64, 64, 64]
    dsrcut.threshold: [400, 400, 400, 400, 90, 90, 90, 90, 64, 64, 64, 64]
    mc.threshold: [400, 400, 400, 400, 90, 90, 90, 90, 64, 64, 64, 64]
    cut.thresholds: [[400], [400], [400], [400], [90], [90], [90], [90], [64], [64], [64], [64]]
    dsr.view: [[-90, 0, 180], [-90, 0, 180], [-90, 0, 180], [-90, 0, 180], [90, 0, 180], [90, 0, 180], [90, 0, 180], [90, 0, 180], [30, 20, 0], [30, 20, 0], [30, 20, 0], [30, 20, 0]]
    dsr.zoom: [1.3, 1.3, 1.3, 1.3, 1.5, 1.5, 1.5, 1.5, 1.6, 1.6, 1.6, 1.6]
    cut.view: [[-90, 0, 180], [-90, 0, 180], [-90, 0, 180], [-90, 0, 180], [90, 0, 180], [90, 0, 180], [90, 0, 180], [90, 0, 180], [30, 20, 0], [30, 20, 0], [30, 20, 0], [30, 20, 0]]
    cut.zoom: [1.3, 1.3, 1.3, 1.3, 1.5, 1.5, 1.5, 1.5, 1.6, 1.6, 1.6, 1.6]
    dsrcut.view: [[-90, 0, 180], [-90, 0, 180], [-90, 0, 180], [-90, 0, 180], [90, 0, 180], [90, 0, 180], [90, 0, 180], [90, 0, 180], [30, 20, 0], [30, 20, 0], [30, 20, 0], [30, 20, 0]]
    dsrcut.zoom: [1.3, 1.3, 1.3, 1.3, 1.5, 1.5, 1.5, 1.5, 1.6, 1.6, 1.6, 1.6]
    cut.planes: [[0, -1, 0, 0.05], [0, -1, -1, 0.1], [0, -1, 0, 0.05, 1, 0, 0, 0], [0, -1, 0, -0.1, 0, 0, 1, 0.2], [0, 1, 0, 0.1], [0, 1, 0, 0], [0, 1, 0, -0.1], [0, 1, 1, 0.1], [0, 0, 1, 0.1, 0, 0, -1, 0.1], [1, 0, 0, 0.1, -1, 0, 0, 0.1], [0, 1, 1, 0.1, 0, -1, -1, 0.1], [0, 0, 1, 0.1]]
    dsrcut.planes: [[0, -1, 0, 0.05], [0, -1, -1, 0.1], [0, -1, 0, 0.05, 1, 0, 0, 0], [0, -1, 0, -0.1, 0, 0, 1, 0.2], [0, 1, 0, 0.1], [0, 1, 0, 0], [0, 1, 0, -0.1], [0, 1, 1, 0.1], [0, 0, 1, 0.1, 0, 0, -1, 0.1], [1, 0, 0, 0.1, -1, 0, 0, 0.1], [0, 1, 1, 0.1, 0, -1, -1, 0.1], [0, 0, 1, 0.1]]
repeats: 3
warmups: 1
outputs:
  meshes: false
  images: true
tables:
  - name: table_4_1
    title: "Thesis Table 4.1: times (seconds; the thesis on a DEC Alpha 3000/400, ours on today's CPU)"
    unit: s
    scale: 0.001
    notes: "Times: the thesis used a DEC Alpha 3000/400 (1993); ours are medians of 3 runs on two shared\ncores of a 2020s Xeon, so only ratios within a column mean anything. Our cast image is one\ndsr.render (linear rule, the transverse-cell bit volume built once per threshold and reported\nseparately as dsr.bits_ms); cast buffer traces every ray to its exit. Extract image is measured\ninside the stage including the allocation of a fresh RGBA + Z float image (20 bytes a pixel);\nthe depth buffers (eq. 4.15) are reported separately (cut.depth_buffers_ms). See\nresults/bench/RESULTS_dsr.md for extraction into a reused frame at 512 x 512.\n\nBuffer size: ours stores 16 bytes per intersection (depth, intensity, a 3 x 16-bit normal so\nlights can move, and the surface index) plus a 4-byte offset per pixel; the \"thesis layout\" row\nis the same intersections counted as in Figure 4.14 (k per pixel, depth and intensity per\nintersection, 4 bytes each). On CThead at tau = 400 that gives 2.20 MB against the published\n2.13 MB, so our ray set and threshold see about the same surface. MNI152 (a skull-stripped,\naveraged brain template) is a simpler surface than the UNC MRbrain scan, hence a smaller buffer\nand mesh. Mesh bytes are our in-memory mesh (float positions and normals, 32-bit indices).\n\nPlane sets (the thesis does not give them): CThead and MNI152 cut away the face side of a\ncoronal plane at several depths (and an oblique plane; for CThead also a second plane); hydrogen\nkeeps bands between pairs of parallel planes (Figure 4.15(c)). Every point re-renders with the\nsame planes (dsrcut) and the extraction is pixel-identical (re-render max diff 0, asserted in CI).\n"
    rows:
      - {label: CThead · cast image, where: {dataset: ct12, cut.planes: "[0, -1, 0, 0.05]"}, column: dsr.render_ms, published: 21.35}
      - {label: CThead · cast buffer, where: {dataset: ct12, cut.planes: "[0, -1, 0, 0.05]"}, column: cut.cast_buffer_ms, published: 43.5}
      - {label: CThead · extract image 4.15(a), where: {dataset: ct12, cut.planes: "[0, -1, 0, 0.05]"}, column: cut.extract_ms, published: 0.057}
      - {label: CThead · extract image top right, where: {dataset: ct12, cut.planes: "[0, -1, -1, 0.1]"}, column: cut.extract_ms, published: 0.087}
      - {label: CThead · extract image bottom left, where: {dataset: ct12, cut.planes: "[0, -1, 0, 0.05, 1, 0, 0, 0]"}, column: cut.extract_ms, published: 0.093}
      - {label: CThead · extract image bottom right, where: {dataset: ct12, cut.planes: "[0, -1, 0, -0.1, 0, 0, 1, 0.2]"}, column: cut.extract_ms, published: 0.093}
      - {label: CThead · marching cubes, where: {dataset: ct12, cut.planes: "[0, -1, 0, 0.05]"}, column: mc.extract_ms, published: 29.28}
      - {label: MRbrain (MNI152 T1) · cast image, where: {dataset: mri8, cut.planes: "[0, 1, 0, 0.1]"}, column: dsr.render_ms, published: 18.98}
      - {label: MRbrain (MNI152 T1) · cast buffer, where: {dataset: mri8, cut.planes: "[0, 1, 0, 0.1]"}, column: cut.cast_buffer_ms, published: 49.86}
      - {label: MRbrain (MNI152 T1) · extract image 4.15(b), where: {dataset: mri8, cut.planes: "[0, 1, 0, 0.1]"}, column: cut.extract_ms, published: 0.06}
      - {label: MRbrain (MNI152 T1) · extract image top right, where: {dataset: mri8, cut.planes: "[0, 1, 0, 0]"}, column: cut.extract_ms, published: 0.12}
      - {label: MRbrain (MNI152 T1) · extract image bottom left, where: {dataset: mri8, cut.planes: "[0, 1, 0, -0.1]"}, column: cut.extract_ms, published: 0.15}
      - {label: MRbrain (MNI152 T1) · extract image bottom right, where: {dataset: mri8, cut.planes: "[0, 1, 1, 0.1]"}, column: cut.extract_ms, published: 0.13}
      - {label: MRbrain (MNI152 T1) · marching cubes, where: {dataset: mri8, cut.planes: "[0, 1, 0, 0.1]"}, column: mc.extract_ms, published: 39.2}
      - {label: Hydrogen · cast image, where: {dataset: hydrogen8, cut.planes: "[0, 0, 1, 0.1, 0, 0, -1, 0.1]"}, column: dsr.render_ms, published: 12.35}
      - {label: Hydrogen · cast buffer, where: {dataset: hydrogen8, cut.planes: "[0, 0, 1, 0.1, 0, 0, -1, 0.1]"}, column: cut.cast_buffer_ms, published: 14.07}
      - {label: Hydrogen · extract image 4.15(c), where: {dataset: hydrogen8, cut.planes: "[0, 0, 1, 0.1, 0, 0, -1, 0.1]"}, column: cut.extract_ms, published: 0.03}
      - {label: Hydrogen · extract image top right, where: {dataset: hydrogen8, cut.planes: "[1, 0, 0, 0.1, -1, 0, 0, 0.1]"}, column: cut.extract_ms, published: 0.06}
      - {label: Hydrogen · extract image bottom left, where: {dataset: hydrogen8, cut.planes: "[0, 1, 1, 0.1, 0, -1, -1, 0.1]"}, column: cut.extract_ms, published: 0.056}
      - {label: Hydrogen · extract image bottom right, where: {dataset: hydrogen8, cut.planes: "[0, 0, 1, 0.1]"}, column: cut.extract_ms, published: 0.033}
      - {label: Hydrogen · marching cubes, where: {dataset: hydrogen8, cut.planes: "[0, 0, 1, 0.1, 0, 0, -1, 0.1]"}, column: mc.extract_ms, published: 0.8}
  - name: table_4_1_sizes
    title: "Thesis Table 4.1: buffer and mesh sizes (MB = 10^6 bytes)"
    unit: MB
    scale: 0.000001
    rows:
      - {label: "CThead · intersection buffer (ours: 16 B per entry with normal)", where: {dataset: ct12, cut.planes: "[0, -1, 0, 0.05]"}, column: cut.buffer_bytes, published: 2.13}
      - {label: "CThead · intersection buffer, thesis layout (k, depth, intensity)", where: {dataset: ct12, cut.planes: "[0, -1, 0, 0.05]"}, column: cut.thesis_buffer_bytes, published: 2.13}
      - {label: CThead · marching cubes mesh, where: {dataset: ct12, cut.planes: "[0, -1, 0, 0.05]"}, column: mc.mesh_bytes, published: 12.37}
      - {label: "MRbrain (MNI152 T1) · intersection buffer (ours: 16 B per entry with normal)", where: {dataset: mri8, cut.planes: "[0, 1, 0, 0.1]"}, column: cut.buffer_bytes, published: 3.96}
      - {label: "MRbrain (MNI152 T1) · intersection buffer, thesis layout (k, depth, intensity)", where: {dataset: mri8, cut.planes: "[0, 1, 0, 0.1]"}, column: cut.thesis_buffer_bytes, published: 3.96}
      - {label: MRbrain (MNI152 T1) · marching cubes mesh, where: {dataset: mri8, cut.planes: "[0, 1, 0, 0.1]"}, column: mc.mesh_bytes, published: 24.68}
      - {label: "Hydrogen · intersection buffer (ours: 16 B per entry with normal)", where: {dataset: hydrogen8, cut.planes: "[0, 0, 1, 0.1, 0, 0, -1, 0.1]"}, column: cut.buffer_bytes, published: 0.56}
      - {label: "Hydrogen · intersection buffer, thesis layout (k, depth, intensity)", where: {dataset: hydrogen8, cut.planes: "[0, 0, 1, 0.1, 0, 0, -1, 0.1]"}, column: cut.thesis_buffer_bytes, published: 0.56}
      - {label: Hydrogen · marching cubes mesh, where: {dataset: hydrogen8, cut.planes: "[0, 0, 1, 0.1, 0, 0, -1, 0.1]"}, column: mc.mesh_bytes, published: 0.24}
  - name: table_4_1_work
    title: "Table 4.1 rows: work counters and the re-render check"
    columns:
      - {header: planes, column: cut.plane_count}
      - {header: entries, column: cut.entries}
      - {header: max per ray, column: cut.max_entries}
      - {header: comparisons, column: cut.comparisons}
      - {header: drawn pixels, column: cut.drawn_pixels}
      - {header: depth buffers ms, column: cut.depth_buffers_ms}
      - {header: extract ms, column: cut.extract_ms}
      - {header: re-render ms, column: dsrcut.render_ms}
      - {header: re-render max diff, column: same.max_error}
      - {header: triangles, column: mc.triangles}
    rows:
      - {label: CThead · 4.15(a), where: {dataset: ct12, cut.planes: "[0, -1, 0, 0.05]"}}
      - {label: CThead · top right, where: {dataset: ct12, cut.planes: "[0, -1, -1, 0.1]"}}
      - {label: CThead · bottom left, where: {dataset: ct12, cut.planes: "[0, -1, 0, 0.05, 1, 0, 0, 0]"}}
      - {label: CThead · bottom right, where: {dataset: ct12, cut.planes: "[0, -1, 0, -0.1, 0, 0, 1, 0.2]"}}
      - {label: MRbrain (MNI152 T1) · 4.15(b), where: {dataset: mri8, cut.planes: "[0, 1, 0, 0.1]"}}
      - {label: MRbrain (MNI152 T1) · top right, where: {dataset: mri8, cut.planes: "[0, 1, 0, 0]"}}
      - {label: MRbrain (MNI152 T1) · bottom left, where: {dataset: mri8, cut.planes: "[0, 1, 0, -0.1]"}}
      - {label: MRbrain (MNI152 T1) · bottom right, where: {dataset: mri8, cut.planes: "[0, 1, 1, 0.1]"}}
      - {label: Hydrogen · 4.15(c), where: {dataset: hydrogen8, cut.planes: "[0, 0, 1, 0.1, 0, 0, -1, 0.1]"}}
      - {label: Hydrogen · top right, where: {dataset: hydrogen8, cut.planes: "[1, 0, 0, 0.1, -1, 0, 0, 0.1]"}}
      - {label: Hydrogen · bottom left, where: {dataset: hydrogen8, cut.planes: "[0, 1, 1, 0.1, 0, -1, -1, 0.1]"}}
      - {label: Hydrogen · bottom right, where: {dataset: hydrogen8, cut.planes: "[0, 0, 1, 0.1]"}}
quick:
  repeats: 1
  warmups: 0
  dsr.width: 64
  dsr.height: 64
  cut.width: 64
  cut.height: 64
  dsrcut.width: 64
  dsrcut.height: 64
