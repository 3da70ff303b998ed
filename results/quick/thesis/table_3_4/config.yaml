# voxlab: effective config (after quick: and --set) of configs/thesis/table_3_4.yaml
experiment: thesis/table_3_4
title: "Thesis Table 3.4: CThead, sampling methods and adaptive termination"
datasets:
  ct12:
    stage: source.raw
    params: {path: ../shared/data/volumes/cthead/CThead.%d, dims: [256, 256, 113], type: uint16, endian: big, spacing: [1, 1, 2]}
steps:
  - {stage: vr.levoy, label: vr, params: {width: &1 64, height: &2 64, transfer: cthead, reference_step: 0.5}}
sweep:
  grid:
    dataset: [ct12]
    vr.view: [[45, 45, 45], [0, 90, 0], [45, 0, 45]]
    vr.epsilon: [0, 0.1]
    vr.sampling: [trilinear, jumps, bilinear]
repeats: &3 1
warmups: &4 0
outputs:
  meshes: false
  images: true
  chart: {x: vr.render_ms, y: vr.rmse, series: vr.sampling, logx: true, logy: false, title: "CThead 400 x 400: render time against RMS error to the reference"}
tables:
  - name: table_3_4
    title: "Thesis Table 3.4: CThead, sampling methods and adaptive termination (seconds; ratios to standard without termination)"
    unit: s
    scale: 0.001
    notes: "On CThead (the thesis's CT transfer function: skin alpha 0.12, bone alpha 0.8, mapped to our\n0..3272 data range) adaptive termination pays as in the thesis, though less (about half the time\nagainst the thesis's quarter): the opaque bone stops most rays. Bilinear sampling halves the\nnormal work exactly at 0,90,0 and about halves it elsewhere (second table); whether that still\nbuys the thesis's 30-40 % depends on the run - on this shared 2-vCPU VM the timings of one run\nvary by up to 2x (the CThead classification of 7.4 M voxels is part of every render's time), so\ncompare with table_3_3 and results/thesis/table_3_5_7 before concluding. The reference render\nhere uses step 0.5 (CThead at step 0.1 would take minutes per view).\nThe images of every row are tiled in table_3_4_sheet.png. This run (15 Dec 2026) was made on\nan otherwise idle machine; the ratios, counters and errors are what to read. For the same\nimage at a fraction of the cost see vr.fast in results/thesis/table_3_5_7 and\nresults/bench/RESULTS_volren.md.\n"
    rows:
      - {label: "45,45,45 · standard · no termination", where: {dataset: ct12, vr.view: "[45, 45, 45]", vr.epsilon: 0, vr.sampling: trilinear}, column: vr.render_ms, published: 365.85}
      - {label: "45,45,45 · jump · no termination", where: {dataset: ct12, vr.view: "[45, 45, 45]", vr.epsilon: 0, vr.sampling: jumps}, column: vr.render_ms, published: 276.57, baseline: "45,45,45 · standard · no termination"}
      - {label: "45,45,45 · bilinear · no termination", where: {dataset: ct12, vr.view: "[45, 45, 45]", vr.epsilon: 0, vr.sampling: bilinear}, column: vr.render_ms, published: 141.71, baseline: "45,45,45 · standard · no termination"}
      - {label: "45,45,45 · standard · adaptive termination", where: {dataset: ct12, vr.view: "[45, 45, 45]", vr.epsilon: 0.1, vr.sampling: trilinear}, column: vr.render_ms, published: 96.88, baseline: "45,45,45 · standard · no termination"}
      - {label: "45,45,45 · jump · adaptive termination", where: {dataset: ct12, vr.view: "[45, 45, 45]", vr.epsilon: 0.1, vr.sampling: jumps}, column: vr.render_ms, published: 84.4, baseline: "45,45,45 · standard · no termination"}
      - {label: "45,45,45 · bilinear · adaptive termination", where: {dataset: ct12, vr.view: "[45, 45, 45]", vr.epsilon: 0.1, vr.sampling: bilinear}, column: vr.render_ms, published: 54.61, baseline: "45,45,45 · standard · no termination"}
      - {label: "0,90,0 · standard · no termination", where: {dataset: ct12, vr.view: "[0, 90, 0]", vr.epsilon: 0, vr.sampling: trilinear}, column: vr.render_ms, published: 401.67}
      - {label: "0,90,0 · jump · no termination", where: {dataset: ct12, vr.view: "[0, 90, 0]", vr.epsilon: 0, vr.sampling: jumps}, column: vr.render_ms, published: 448.6, baseline: "0,90,0 · standard · no termination"}
      - {label: "0,90,0 · bilinear · no termination", where: {dataset: ct12, vr.view: "[0, 90, 0]", vr.epsilon: 0, vr.sampling: bilinear}, column: vr.render_ms, published: 244.36, baseline: "0,90,0 · standard · no termination"}
      - {label: "0,90,0 · standard · adaptive termination", where: {dataset: ct12, vr.view: "[0, 90, 0]", vr.epsilon: 0.1, vr.sampling: trilinear}, column: vr.render_ms, published: 103.23, baseline: "0,90,0 · standard · no termination"}
      - {label: "0,90,0 · jump · adaptive termination", where: {dataset: ct12, vr.view: "[0, 90, 0]", vr.epsilon: 0.1, vr.sampling: jumps}, column: vr.render_ms, published: 112.5, baseline: "0,90,0 · standard · no termination"}
      - {label: "0,90,0 · bilinear · adaptive termination", where: {dataset: ct12, vr.view: "[0, 90, 0]", vr.epsilon: 0.1, vr.sampling: bilinear}, column: vr.render_ms, published: 74.18, baseline: "0,90,0 · standard · no termination"}
      - {label: "45,0,45 · standard · no termination", where: {dataset: ct12, vr.view: "[45, 0, 45]", vr.epsilon: 0, vr.sampling: trilinear}, column: vr.render_ms, published: 344.49}
      - {label: "45,0,45 · jump · no termination", where: {dataset: ct12, vr.view: "[45, 0, 45]", vr.epsilon: 0, vr.sampling: jumps}, column: vr.render_ms, published: 351.67, baseline: "45,0,45 · standard · no termination"}
      - {label: "45,0,45 · bilinear · no termination", where: {dataset: ct12, vr.view: "[45, 0, 45]", vr.epsilon: 0, vr.sampling: bilinear}, column: vr.render_ms, published: 183.01, baseline: "45,0,45 · standard · no termination"}
      - {label: "45,0,45 · standard · adaptive termination", where: {dataset: ct12, vr.view: "[45, 0, 45]", vr.epsilon: 0.1, vr.sampling: trilinear}, column: vr.render_ms, published: 98.68, baseline: "45,0,45 · standard · no termination"}
      - {label: "45,0,45 · jump · adaptive termination", where: {dataset: ct12, vr.view: "[45, 0, 45]", vr.epsilon: 0.1, vr.sampling: jumps}, column: vr.render_ms, published: 100.98, baseline: "45,0,45 · standard · no termination"}
      - {label: "45,0,45 · bilinear · adaptive termination", where: {dataset: ct12, vr.view: "[45, 0, 45]", vr.epsilon: 0.1, vr.sampling: bilinear}, column: vr.render_ms, published: 64.68, baseline: "45,0,45 · standard · no termination"}
  - name: table_3_4_error
    title: "Thesis Table 3.4 rows: work and image error against the reference render"
    columns:
      - {header: samples, column: vr.samples}
      - {header: normals, column: vr.normals_computed}
      - {header: terminated rays, column: vr.terminated_rays}
      - {header: RMSE, column: vr.rmse}
      - {header: PSNR dB, column: vr.psnr_db}
    rows:
      - {label: "45,45,45 · standard · no termination", where: {dataset: ct12, vr.view: "[45, 45, 45]", vr.epsilon: 0, vr.sampling: trilinear}}
      - {label: "45,45,45 · jump · no termination", where: {dataset: ct12, vr.view: "[45, 45, 45]", vr.epsilon: 0, vr.sampling: jumps}}
      - {label: "45,45,45 · bilinear · no termination", where: {dataset: ct12, vr.view: "[45, 45, 45]", vr.epsilon: 0, vr.sampling: bilinear}}
      - {label: "45,45,45 · standard · adaptive termination", where: {dataset: ct12, vr.view: "[45, 45, 45]", vr.epsilon: 0.1, vr.sampling: trilinear}}
      - {label: "45,45,45 · jump · adaptive termination", where: {dataset: ct12, vr.view: "[45, 45, 45]", vr.epsilon: 0.1, vr.sampling: jumps}}
      - {label: "45,45,45 · bilinear · adaptive termination", where: {dataset: ct12, vr.view: "[45, 45, 45]", vr.epsilon: 0.1, vr.sampling: bilinear}}
      - {label: "0,90,0 · standard · no termination", where: {dataset: ct12, vr.view: "[0, 90, 0]", vr.epsilon: 0, vr.sampling: trilinear}}
      - {label: "0,90,0 · jump · no termination", where: {dataset: ct12, vr.view: "[0, 90, 0]", vr.epsilon: 0, vr.sampling: jumps}}
      - {label: "0,90,0 · bilinear · no termination", where: {dataset: ct12, vr.view: "[0, 90, 0]", vr.epsilon: 0, vr.sampling: bilinear}}
      - {label: "0,90,0 · standard · adaptive termination", where: {dataset: ct12, vr.view: "[0, 90, 0]", vr.epsilon: 0.1, vr.sampling: trilinear}}
      - {label: "0,90,0 · jump · adaptive termination", where: {dataset: ct12, vr.view: "[0, 90, 0]", vr.epsilon: 0.1, vr.sampling: jumps}}
      - {label: "0,90,0 · bilinear · adaptive termination", where: {dataset: ct12, vr.view: "[0, 90, 0]", vr.epsilon: 0.1, vr.sampling: bilinear}}
      - {label: "45,0,45 · standard · no termination", where: {dataset: ct12, vr.view: "[45, 0, 45]", vr.epsilon: 0, vr.sampling: trilinear}}
      - {label: "45,0,45 · jump · no termination", where: {dataset: ct12, vr.view: "[45, 0, 45]", vr.epsilon: 0, vr.sampling: jumps}}
      - {label: "45,0,45 · bilinear · no termination", where: {dataset: ct12, vr.view: "[45, 0, 45]", vr.epsilon: 0, vr.sampling: bilinear}}
      - {label: "45,0,45 · standard · adaptive termination", where: {dataset: ct12, vr.view: "[45, 0, 45]", vr.epsilon: 0.1, vr.sampling: trilinear}}
      - {label: "45,0,45 · jump · adaptive termination", where: {dataset: ct12, vr.view: "[45, 0, 45]", vr.epsilon: 0.1, vr.sampling: jumps}}
      - {label: "45,0,45 · bilinear · adaptive termination", where: {dataset: ct12, vr.view: "[45, 0, 45]", vr.epsilon: 0.1, vr.sampling: bilinear}}
quick:
  repeats: *3
  warmups: *4
  vr.width: *1
  vr.height: *2
