# voxlab: effective config (after quick: and --set) of configs/thesis/table_3_3.yaml
experiment: thesis/table_3_3
title: "Thesis Table 3.3: hydrogen, sampling methods and adaptive termination"
datasets:
  hydrogen_f: {stage: source.nrrd, params: {path: ../shared/data/volumes/hydrogen.nrrd}}
  hydrogen8: {stage: source.quantise, inputs: {volume: hydrogen_f}, params: {r: 0, s: 1}}
steps:
  - {stage: vr.levoy, label: vr, params: {width: &1 64, height: &2 64, transfer: hydrogen}}
sweep:
  grid:
    dataset: [hydrogen8]
    vr.view: [[45, 45, 45], [0, 90, 0], [45, 0, 45]]
    vr.epsilon: [0, 0.1]
    vr.sampling: [trilinear, jumps, bilinear]
repeats: &3 1
warmups: &4 0
outputs:
  meshes: false
  images: true
  chart: {x: vr.render_ms, y: vr.rmse, series: vr.sampling, logx: true, logy: false, title: "hydrogen 400 x 400: render time against RMS error to the reference"}
tables:
  - name: table_3_3
    title: "Thesis Table 3.3: hydrogen, sampling methods and adaptive termination (seconds; ratios to standard without termination)"
    unit: s
    scale: 0.001
    notes: "Which conclusions of §3.4-3.5 hold on today's machine (2 vCPUs, TBB over 16 x 16 tiles; the VM's\ntimings vary by up to 2x between runs, so read ratios):\n- \"Bilinear sampling is much faster than standard\": holds. The thesis's \"gain\" (jump - bilinear) /\n  standard is about 25-41 % here against its 27-41 %: with cheap division and square roots the\n  saving of half the normal and interpolation work still shows, because the normals (central\n  differences at 4 voxels instead of 8, see the second table) dominate a shaded sample's cost.\n- \"Jumps save samples except along an axis\": holds (0,90,0: jump = standard, same samples).\n- At 0,90,0 bilinear gives the same image as jumps with exactly half the normals (every sample\n  already lies on a face).\n- \"Adaptive termination (epsilon = 0.1) saves 35-45 %\": does not hold here: with the thesis's\n  hydrogen transfer function (mostly alpha = 0.15) only about 2 % of the samples are saved, so the\n  times are within run-to-run noise. The termination rule is §3.5.3's (stop when the remaining\n  transparency < epsilon); how the thesis's own run saved more is not explained in the text.\n- Image error (second table, RMS against a trilinear step-0.1 reference): standard sampling\n  0.0013-0.004, jumps and bilinear about 0.009-0.011: the longer step, not the bilinear\n  interpolation, costs the accuracy.\n- The images of every row are tiled in table_3_3_sheet.png. This run (Dec 2026) was made while\n  four other jobs were compiling on the two vCPUs (load average 3-5): absolute times are about\n  1.5-2x an idle run's (0.11 s for the standard render at 45,45,45), the ratios less affected.\n"
    rows:
      - {label: "45,45,45 · standard · no termination", where: {dataset: hydrogen8, vr.view: "[45, 45, 45]", vr.epsilon: 0, vr.sampling: trilinear}, column: vr.render_ms, published: 113.16}
      - {label: "45,45,45 · jump · no termination", where: {dataset: hydrogen8, vr.view: "[45, 45, 45]", vr.epsilon: 0, vr.sampling: jumps}, column: vr.render_ms, published: 69.18, baseline: "45,45,45 · standard · no termination"}
      - {label: "45,45,45 · bilinear · no termination", where: {dataset: hydrogen8, vr.view: "[45, 45, 45]", vr.epsilon: 0, vr.sampling: bilinear}, column: vr.render_ms, published: 39.1, baseline: "45,45,45 · standard · no termination"}
      - {label: "45,45,45 · standard · adaptive termination", where: {dataset: hydrogen8, vr.view: "[45, 45, 45]", vr.epsilon: 0.1, vr.sampling: trilinear}, column: vr.render_ms, published: 73.18, baseline: "45,45,45 · standard · no termination"}
      - {label: "45,45,45 · jump · adaptive termination", where: {dataset: hydrogen8, vr.view: "[45, 45, 45]", vr.epsilon: 0.1, vr.sampling: jumps}, column: vr.render_ms, published: 54.3, baseline: "45,45,45 · standard · no termination"}
      - {label: "45,45,45 · bilinear · adaptive termination", where: {dataset: hydrogen8, vr.view: "[45, 45, 45]", vr.epsilon: 0.1, vr.sampling: bilinear}, column: vr.render_ms, published: 40.1, baseline: "45,45,45 · standard · no termination"}
      - {label: "0,90,0 · standard · no termination", where: {dataset: hydrogen8, vr.view: "[0, 90, 0]", vr.epsilon: 0, vr.sampling: trilinear}, column: vr.render_ms, published: 111.53}
      - {label: "0,90,0 · jump · no termination", where: {dataset: hydrogen8, vr.view: "[0, 90, 0]", vr.epsilon: 0, vr.sampling: jumps}, column: vr.render_ms, published: 113.78, baseline: "0,90,0 · standard · no termination"}
      - {label: "0,90,0 · bilinear · no termination", where: {dataset: hydrogen8, vr.view: "[0, 90, 0]", vr.epsilon: 0, vr.sampling: bilinear}, column: vr.render_ms, published: 65.73, baseline: "0,90,0 · standard · no termination"}
      - {label: "0,90,0 · standard · adaptive termination", where: {dataset: hydrogen8, vr.view: "[0, 90, 0]", vr.epsilon: 0.1, vr.sampling: trilinear}, column: vr.render_ms, published: 64.2, baseline: "0,90,0 · standard · no termination"}
      - {label: "0,90,0 · jump · adaptive termination", where: {dataset: hydrogen8, vr.view: "[0, 90, 0]", vr.epsilon: 0.1, vr.sampling: jumps}, column: vr.render_ms, published: 65.53, baseline: "0,90,0 · standard · no termination"}
      - {label: "0,90,0 · bilinear · adaptive termination", where: {dataset: hydrogen8, vr.view: "[0, 90, 0]", vr.epsilon: 0.1, vr.sampling: bilinear}, column: vr.render_ms, published: 50.5, baseline: "0,90,0 · standard · no termination"}
      - {label: "45,0,45 · standard · no termination", where: {dataset: hydrogen8, vr.view: "[45, 0, 45]", vr.epsilon: 0, vr.sampling: trilinear}, column: vr.render_ms, published: 114.46}
      - {label: "45,0,45 · jump · no termination", where: {dataset: hydrogen8, vr.view: "[45, 0, 45]", vr.epsilon: 0, vr.sampling: jumps}, column: vr.render_ms, published: 84.21, baseline: "45,0,45 · standard · no termination"}
      - {label: "45,0,45 · bilinear · no termination", where: {dataset: hydrogen8, vr.view: "[45, 0, 45]", vr.epsilon: 0, vr.sampling: bilinear}, column: vr.render_ms, published: 47.11, baseline: "45,0,45 · standard · no termination"}
      - {label: "45,0,45 · standard · adaptive termination", where: {dataset: hydrogen8, vr.view: "[45, 0, 45]", vr.epsilon: 0.1, vr.sampling: trilinear}, column: vr.render_ms, published: 73.73, baseline: "45,0,45 · standard · no termination"}
      - {label: "45,0,45 · jump · adaptive termination", where: {dataset: hydrogen8, vr.view: "[45, 0, 45]", vr.epsilon: 0.1, vr.sampling: jumps}, column: vr.render_ms, published: 61.93, baseline: "45,0,45 · standard · no termination"}
      - {label: "45,0,45 · bilinear · adaptive termination", where: {dataset: hydrogen8, vr.view: "[45, 0, 45]", vr.epsilon: 0.1, vr.sampling: bilinear}, column: vr.render_ms, published: 35.77, baseline: "45,0,45 · standard · no termination"}
  - name: table_3_3_error
    title: "Thesis Table 3.3 rows: work and image error against the reference render"
    columns:
      - {header: samples, column: vr.samples}
      - {header: normals, column: vr.normals_computed}
      - {header: terminated rays, column: vr.terminated_rays}
      - {header: RMSE, column: vr.rmse}
      - {header: PSNR dB, column: vr.psnr_db}
    rows:
      - {label: "45,45,45 · standard · no termination", where: {dataset: hydrogen8, vr.view: "[45, 45, 45]", vr.epsilon: 0, vr.sampling: trilinear}}
      - {label: "45,45,45 · jump · no termination", where: {dataset: hydrogen8, vr.view: "[45, 45, 45]", vr.epsilon: 0, vr.sampling: jumps}}
      - {label: "45,45,45 · bilinear · no termination", where: {dataset: hydrogen8, vr.view: "[45, 45, 45]", vr.epsilon: 0, vr.sampling: bilinear}}
      - {label: "45,45,45 · standard · adaptive termination", where: {dataset: hydrogen8, vr.view: "[45, 45, 45]", vr.epsilon: 0.1, vr.sampling: trilinear}}
      - {label: "45,45,45 · jump · adaptive termination", where: {dataset: hydrogen8, vr.view: "[45, 45, 45]", vr.epsilon: 0.1, vr.sampling: jumps}}
      - {label: "45,45,45 · bilinear · adaptive termination", where: {dataset: hydrogen8, vr.view: "[45, 45, 45]", vr.epsilon: 0.1, vr.sampling: bilinear}}
      - {label: "0,90,0 · standard · no termination", where: {dataset: hydrogen8, vr.view: "[0, 90, 0]", vr.epsilon: 0, vr.sampling: trilinear}}
      - {label: "0,90,0 · jump · no termination", where: {dataset: hydrogen8, vr.view: "[0, 90, 0]", vr.epsilon: 0, vr.sampling: jumps}}
      - {label: "0,90,0 · bilinear · no termination", where: {dataset: hydrogen8, vr.view: "[0, 90, 0]", vr.epsilon: 0, vr.sampling: bilinear}}
      - {label: "0,90,0 · standard · adaptive termination", where: {dataset: hydrogen8, vr.view: "[0, 90, 0]", vr.epsilon: 0.1, vr.sampling: trilinear}}
      - {label: "0,90,0 · jump · adaptive termination", where: {dataset: hydrogen8, vr.view: "[0, 90, 0]", vr.epsilon: 0.1, vr.sampling: jumps}}
      - {label: "0,90,0 · bilinear · adaptive termination", where: {dataset: hydrogen8, vr.view: "[0, 90, 0]", vr.epsilon: 0.1, vr.sampling: bilinear}}
      - {label: "45,0,45 · standard · no termination", where: {dataset: hydrogen8, vr.view: "[45, 0, 45]", vr.epsilon: 0, vr.sampling: trilinear}}
      - {label: "45,0,45 · jump · no termination", where: {dataset: hydrogen8, vr.view: "[45, 0, 45]", vr.epsilon: 0, vr.sampling: jumps}}
      - {label: "45,0,45 · bilinear · no termination", where: {dataset: hydrogen8, vr.view: "[45, 0, 45]", vr.epsilon: 0, vr.sampling: bilinear}}
      - {label: "45,0,45 · standard · adaptive termination", where: {dataset: hydrogen8, vr.view: "[45, 0, 45]", vr.epsilon: 0.1, vr.sampling: trilinear}}
      - {label: "45,0,45 · jump · adaptive termination", where: {dataset: hydrogen8, vr.view: "[45, 0, 45]", vr.epsilon: 0.1, vr.sampling: jumps}}
      - {label: "45,0,45 · bilinear · adaptive termination", where: {dataset: hydrogen8, vr.view: "[45, 0, 45]", vr.epsilon: 0.1, vr.sampling: bilinear}}
quick:
  repeats: *3
  warmups: *4
  vr.width: *1
  vr.height: *2
