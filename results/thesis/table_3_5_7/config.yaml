# voxlab: effective config (after quick: and --set) of configs/thesis/table_3_5_7.yaml
experiment: thesis/table_3_5_7
title: "Thesis Tables 3.5-3.7: viewing models and accelerations"
datasets:
  ct12:
    stage: source.raw
    params: {path: ../../../shared/data/volumes/cthead/CThead.%d, dims: [256, 256, 113], type: uint16, endian: big, spacing: [1, 1, 2]}
  hydrogen_f: {stage: source.nrrd, params: {path: ../../../shared/data/volumes/hydrogen.nrrd}}
  hydrogen8: {stage: source.quantise, inputs: {volume: hydrogen_f}, params: {r: 0, s: 1}}
  ironprot: {stage: source.nrrd, params: {path: ../../../shared/data/volumes/ironprot.nrrd}}
steps:
  - {stage: vr.levoy, label: std, params: {width: 400, height: 400}}
  - {stage: vr.levoy, label: std_t, params: {width: 400, height: 400, epsilon: 0.1}}
  - {stage: vr.unshaded, label: noshade_t, params: {width: 400, height: 400, epsilon: 0.1}}
  - {stage: vr.template, label: templ_t, params: {width: 400, height: 400, epsilon: 0.1}}
  - {stage: vr.levoy, label: bil_t, params: {width: 400, height: 400, sampling: bilinear, epsilon: 0.1}}
  - {stage: vr.levoy, label: jump_t, params: {width: 400, height: 400, sampling: jumps, epsilon: 0.1}}
  - {stage: vr.levoy, label: bil, params: {width: 400, height: 400, sampling: bilinear}}
  - {stage: vr.levoy, label: jump, params: {width: 400, height: 400, sampling: jumps}}
  - {stage: vr.xray, label: xray, params: {width: 400, height: 400}}
  - {stage: vr.mip, label: mip, params: {width: 400, height: 400}}
  - {stage: vr.depth_mip, label: dmip, params: {width: 400, height: 400}}
  - {stage: vr.sabella, label: sab, params: {width: 400, height: 400}}
  - {stage: vr.adaptive, label: adapt, params: {width: 400, height: 400, initial_size: 16, tolerance: 0.0275}}
  - {stage: vr.fast, label: fast_t, params: {width: 400, height: 400, epsilon: 0.1, compare_levoy: true}}
  - {stage: vr.levoy, label: post_t, params: {width: 400, height: 400, epsilon: 0.1, classification: post}}
  - {stage: vr.template, label: templ_p, params: {width: 400, height: 400, epsilon: 0.1, projection: perspective}}
  - {stage: vr.adaptive, label: adapt_x, params: {width: 400, height: 400, model: xray_trapezium, initial_size: 16, tolerance: 0.0275}}
sweep:
  zip:
    dataset: [ct12, hydrogen8, ironprot]
    std.transfer: [cthead, hydrogen, ranges]
    std.reference_step: [0.5, 0.1, 0.1]
    std.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    std_t.transfer: [cthead, hydrogen, ranges]
    std_t.reference_step: [0.5, 0.1, 0.1]
    std_t.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    noshade_t.transfer: [cthead, hydrogen, ranges]
    noshade_t.reference_step: [0.5, 0.1, 0.1]
    noshade_t.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    templ_t.transfer: [cthead, hydrogen, ranges]
    templ_t.reference_step: [0.5, 0.1, 0.1]
    templ_t.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    bil_t.transfer: [cthead, hydrogen, ranges]
    bil_t.reference_step: [0.5, 0.1, 0.1]
    bil_t.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    jump_t.transfer: [cthead, hydrogen, ranges]
    jump_t.reference_step: [0.5, 0.1, 0.1]
    jump_t.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    bil.transfer: [cthead, hydrogen, ranges]
    bil.reference_step: [0.5, 0.1, 0.1]
    bil.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    jump.transfer: [cthead, hydrogen, ranges]
    jump.reference_step: [0.5, 0.1, 0.1]
    jump.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    xray.transfer: [cthead, hydrogen, ranges]
    xray.reference_step: [0.5, 0.1, 0.1]
    xray.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    mip.transfer: [cthead, hydrogen, ranges]
    mip.reference_step: [0.5, 0.1, 0.1]
    mip.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    dmip.transfer: [cthead, hydrogen, ranges]
    dmip.reference_step: [0.5, 0.1, 0.1]
    dmip.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    sab.transfer: [cthead, hydrogen, ranges]
    sab.reference_step: [0.5, 0.1, 0.1]
    sab.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    adapt.transfer: [cthead, hydrogen, ranges]
    adapt.reference_step: [0.5, 0.1, 0.1]
    adapt.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    fast_t.transfer: [cthead, hydrogen, ranges]
    fast_t.reference_step: [0.5, 0.1, 0.1]
    fast_t.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    post_t.transfer: [cthead, hydrogen, ranges]
    post_t.reference_step: [0.5, 0.1, 0.1]
    post_t.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    templ_p.transfer: [cthead, hydrogen, ranges]
    templ_p.reference_step: [0.5, 0.1, 0.1]
    templ_p.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
    adapt_x.transfer: [cthead, hydrogen, ranges]
    adapt_x.reference_step: [0.5, 0.1, 0.1]
    adapt_x.ranges: [[], [], [60, 120, 1, 1, 1, 0.1, 120, 256, 1, 0.5, 0.2, 0.6]]
repeats: 2
warmups: 1
outputs:
  meshes: false
  images: true
  chart:
    - {name: chart, x: [std.render_ms, std_t.render_ms, noshade_t.render_ms, templ_t.render_ms, bil_t.render_ms, jump_t.render_ms, bil.render_ms], y: [std.rmse, std_t.rmse, noshade_t.rmse, templ_t.rmse, bil_t.rmse, jump_t.rmse, bil.rmse], labels: [Standard no, Standard yes (eps = 0.1), No shading yes (eps = 0.1), Template yes (eps = 0.1), Bilinear yes (eps = 0.1), Jumps yes (eps = 0.1), Bilinear no], logx: true, title: "Levoy-model variants: render time against RMS error to the reference (all three data sets)"}
tables:
  - name: table_3_5_7
    title: Thesis Tables 3.5-3.7 regenerated (seconds; ratios to Standard without termination)
    unit: s
    scale: 0.001
    notes: "Every method of the thesis's Tables 3.5-3.7 at 400 x 400, view 45,45,45, plus §3.5.1's adaptive\nrendering (rays traced in the second table; the thesis's 34,335 of 160,000 on hydrogen depends on\nits unstated framing - our default framing fits the whole bounding sphere, so far fewer pixels\nare covered; at zoom 2 the count is close, see tests/volren/test_adaptive_template.cpp).\nTemplate-based viewing (vr.template) samples voxels along one 26-connected template from the base\nplane and warps; it is the fastest Levoy-model variant on the small volumes as in the thesis, at\nan image error several times that of the standard render. The thesis's ordering mostly holds: the projections (X-ray, MIP,\nDepthmax) and Sabella cost a fraction of the shaded standard render, bilinear beats jumps, and\nadaptive termination saves most on CThead's opaque bone. It does not hold for \"No shading\" on\nhydrogen (thesis 0.15 of standard, ours about 1.0): the thesis's shading cost dominated its\ntimes, ours is cheap next to sampling and classification. ironprot stands in for the SOD map\nwith our own transfer function, so its row compares shapes of cost, not images. Timings on this\nshared 2-vCPU VM vary by up to 2x between runs; the samples, normals and errors (second table)\ndo not.\n\nRows marked \"beyond the thesis\" have no published time. All images are tiled in\ntable_3_5_7_sheet.png (and the adaptive rows in section_3_5_1_sheet.png). This run (15 Dec 2026)\nwas made on an otherwise idle machine.\n- vr.fast renders the image of \"Standard · yes (eps = 0.1)\" (largest channel difference to it\n  below 4e-5, the same RMSE to four digits, the same terminated rays) from a prepared volume:\n  classification, 16-bit voxel normals, an empty-space block map and cell occupancy bits are\n  built once per volume and transfer function (fast_t.build_ms: 0.4-0.8 s on CThead, 10-40 ms on\n  the 64^3 volumes; not in the table's time) and kept across frames, empty space is skipped\n  without changing the image, and interpolation is 4-wide float. Per frame, tracing packets of 8\n  rays in AVX2 lanes (bit-identical to one ray at a time), it is 13.6-14.7x faster than the\n  standard render with termination on CThead (17.9-19.7 against 262-267 ms, evaluating 2.4 M of\n  its 6.6 M samples), 9.4-10.0x on hydrogen and 6.6-7.6x on ironprot over the two idle runs of 15\n  Dec (one ray at a time, in four earlier runs at different loads: 8-12x and 2.4-6.3x).\n- Post-classification (vr.levoy classification: post - classify the interpolated value rather than\n  interpolate classified voxels) converges to its own reference like pre-classification: RMSE\n  0.017 against 0.017 on CThead, 0.005 against 0.002 on hydrogen (its step-function transfer\n  function gives sharp shells that step 1 samples less well), 0.009 against 0.007 on ironprot. It\n  is faster on CThead (no per-frame classification of 7.4 M voxels, one value interpolation\n  instead of four colour channels per sample).\n- Template viewing in perspective has no shared template (the rays diverge): each pixel's ray\n  follows its own 26-connected voxel path. It keeps the template's nearest-voxel sampling (RMSE\n  0.037 on CThead against 0.017 for the standard render) and loses part of its speed: 2-3.4x the\n  parallel template's time on hydrogen and ironprot (still 2-3.6x faster than jumps with\n  termination), not on CThead (0.55-1x the parallel template's time), where the per-frame classification of 7.4 M voxels\n  dominates both. The cost no longer depends on the base plane but on the image size.\n- Adaptive X-ray without a fixed scale (the tolerance test uses the scale of the initial lattice,\n  the image the largest traced integral) traces 7-16 % of the 160,000 rays at 400 x 400, at an\n  RMSE of at most 0.0023 against the full X-ray reference.\n"
    rows:
      - {label: CThead (Table 3.5) · Standard · no, where: {dataset: ct12}, column: std.render_ms, published: 731.37}
      - {label: CThead (Table 3.5) · Standard · yes (eps = 0.1), where: {dataset: ct12}, column: std_t.render_ms, published: 190.01, baseline: CThead (Table 3.5) · Standard · no}
      - {label: CThead (Table 3.5) · No shading · yes (eps = 0.1), where: {dataset: ct12}, column: noshade_t.render_ms, published: 81.09, baseline: CThead (Table 3.5) · Standard · no}
      - {label: CThead (Table 3.5) · Template · yes (eps = 0.1), where: {dataset: ct12}, column: templ_t.render_ms, published: 10.1, baseline: CThead (Table 3.5) · Standard · no}
      - {label: CThead (Table 3.5) · Bilinear · yes (eps = 0.1), where: {dataset: ct12}, column: bil_t.render_ms, published: 98.25, baseline: CThead (Table 3.5) · Standard · no}
      - {label: CThead (Table 3.5) · Jumps · yes (eps = 0.1), where: {dataset: ct12}, column: jump_t.render_ms, published: 140.93, baseline: CThead (Table 3.5) · Standard · no}
      - {label: CThead (Table 3.5) · Bilinear · no, where: {dataset: ct12}, column: bil.render_ms, published: 292.64, baseline: CThead (Table 3.5) · Standard · no}
      - {label: CThead (Table 3.5) · Jumps · no, where: {dataset: ct12}, column: jump.render_ms, published: 503.63, baseline: CThead (Table 3.5) · Standard · no}
      - {label: CThead (Table 3.5) · X-ray · n/a, where: {dataset: ct12}, column: xray.render_ms, published: 97.66, baseline: CThead (Table 3.5) · Standard · no}
      - {label: CThead (Table 3.5) · Maximum · n/a, where: {dataset: ct12}, column: mip.render_ms, published: 99.71, baseline: CThead (Table 3.5) · Standard · no}
      - {label: CThead (Table 3.5) · Depthmax · n/a, where: {dataset: ct12}, column: dmip.render_ms, published: 106.23, baseline: CThead (Table 3.5) · Standard · no}
      - {label: CThead (Table 3.5) · Sabella · n/a, where: {dataset: ct12}, column: sab.render_ms, published: 133.61, baseline: CThead (Table 3.5) · Standard · no}
      - {label: "CThead (Table 3.5) · Adaptive (§3.5.1, size 16, tol 0.0275) · no", where: {dataset: ct12}, column: adapt.render_ms, published: "-", baseline: CThead (Table 3.5) · Standard · no}
      - {label: CThead (Table 3.5) · vr.fast (beyond the thesis) · yes (eps = 0.1), where: {dataset: ct12}, column: fast_t.render_ms, published: "-", baseline: CThead (Table 3.5) · Standard · no}
      - {label: CThead (Table 3.5) · Post-classified (beyond the thesis) · yes (eps = 0.1), where: {dataset: ct12}, column: post_t.render_ms, published: "-", baseline: CThead (Table 3.5) · Standard · no}
      - {label: "CThead (Table 3.5) · Template, perspective (beyond the thesis) · yes (eps = 0.1)", where: {dataset: ct12}, column: templ_p.render_ms, published: "-", baseline: CThead (Table 3.5) · Standard · no}
      - {label: "CThead (Table 3.5) · Adaptive X-ray, no fixed scale (beyond the thesis) · n/a", where: {dataset: ct12}, column: adapt_x.render_ms, published: "-", baseline: CThead (Table 3.5) · Standard · no}
      - {label: Hydrogen (Table 3.6) · Standard · no, where: {dataset: hydrogen8}, column: std.render_ms, published: 202.32}
      - {label: Hydrogen (Table 3.6) · Standard · yes (eps = 0.1), where: {dataset: hydrogen8}, column: std_t.render_ms, published: 130.94, baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: Hydrogen (Table 3.6) · No shading · yes (eps = 0.1), where: {dataset: hydrogen8}, column: noshade_t.render_ms, published: 30.67, baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: Hydrogen (Table 3.6) · Template · yes (eps = 0.1), where: {dataset: hydrogen8}, column: templ_t.render_ms, published: 1.95, baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: Hydrogen (Table 3.6) · Bilinear · yes (eps = 0.1), where: {dataset: hydrogen8}, column: bil_t.render_ms, published: 55.0, baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: Hydrogen (Table 3.6) · Jumps · yes (eps = 0.1), where: {dataset: hydrogen8}, column: jump_t.render_ms, published: 104.45, baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: Hydrogen (Table 3.6) · Bilinear · no, where: {dataset: hydrogen8}, column: bil.render_ms, published: 69.88, baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: Hydrogen (Table 3.6) · Jumps · no, where: {dataset: hydrogen8}, column: jump.render_ms, published: 131.88, baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: Hydrogen (Table 3.6) · X-ray · n/a, where: {dataset: hydrogen8}, column: xray.render_ms, published: 26.76, baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: Hydrogen (Table 3.6) · Maximum · n/a, where: {dataset: hydrogen8}, column: mip.render_ms, published: 25.98, baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: Hydrogen (Table 3.6) · Depthmax · n/a, where: {dataset: hydrogen8}, column: dmip.render_ms, published: 29.87, baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: Hydrogen (Table 3.6) · Sabella · n/a, where: {dataset: hydrogen8}, column: sab.render_ms, published: 36.62, baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: "Hydrogen (Table 3.6) · Adaptive (§3.5.1, size 16, tol 0.0275) · no", where: {dataset: hydrogen8}, column: adapt.render_ms, published: 53.0, baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: Hydrogen (Table 3.6) · vr.fast (beyond the thesis) · yes (eps = 0.1), where: {dataset: hydrogen8}, column: fast_t.render_ms, published: "-", baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: Hydrogen (Table 3.6) · Post-classified (beyond the thesis) · yes (eps = 0.1), where: {dataset: hydrogen8}, column: post_t.render_ms, published: "-", baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: "Hydrogen (Table 3.6) · Template, perspective (beyond the thesis) · yes (eps = 0.1)", where: {dataset: hydrogen8}, column: templ_p.render_ms, published: "-", baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: "Hydrogen (Table 3.6) · Adaptive X-ray, no fixed scale (beyond the thesis) · n/a", where: {dataset: hydrogen8}, column: adapt_x.render_ms, published: "-", baseline: Hydrogen (Table 3.6) · Standard · no}
      - {label: ironprot for SOD (Table 3.7) · Standard · no, where: {dataset: ironprot}, column: std.render_ms, published: 108.8}
      - {label: ironprot for SOD (Table 3.7) · Standard · yes (eps = 0.1), where: {dataset: ironprot}, column: std_t.render_ms, published: 99.95, baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: ironprot for SOD (Table 3.7) · No shading · yes (eps = 0.1), where: {dataset: ironprot}, column: noshade_t.render_ms, published: 56.01, baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: ironprot for SOD (Table 3.7) · Template · yes (eps = 0.1), where: {dataset: ironprot}, column: templ_t.render_ms, published: 3.37, baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: ironprot for SOD (Table 3.7) · Bilinear · yes (eps = 0.1), where: {dataset: ironprot}, column: bil_t.render_ms, published: 51.68, baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: ironprot for SOD (Table 3.7) · Jumps · yes (eps = 0.1), where: {dataset: ironprot}, column: jump_t.render_ms, published: 73.55, baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: ironprot for SOD (Table 3.7) · Bilinear · no, where: {dataset: ironprot}, column: bil.render_ms, published: 49.81, baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: ironprot for SOD (Table 3.7) · Jumps · no, where: {dataset: ironprot}, column: jump.render_ms, published: 72.98, baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: ironprot for SOD (Table 3.7) · X-ray · n/a, where: {dataset: ironprot}, column: xray.render_ms, published: 43.79, baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: ironprot for SOD (Table 3.7) · Maximum · n/a, where: {dataset: ironprot}, column: mip.render_ms, published: 42.44, baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: ironprot for SOD (Table 3.7) · Depthmax · n/a, where: {dataset: ironprot}, column: dmip.render_ms, published: 47.83, baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: ironprot for SOD (Table 3.7) · Sabella · n/a, where: {dataset: ironprot}, column: sab.render_ms, published: 59.66, baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: "ironprot for SOD (Table 3.7) · Adaptive (§3.5.1, size 16, tol 0.0275) · no", where: {dataset: ironprot}, column: adapt.render_ms, published: "-", baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: ironprot for SOD (Table 3.7) · vr.fast (beyond the thesis) · yes (eps = 0.1), where: {dataset: ironprot}, column: fast_t.render_ms, published: "-", baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: ironprot for SOD (Table 3.7) · Post-classified (beyond the thesis) · yes (eps = 0.1), where: {dataset: ironprot}, column: post_t.render_ms, published: "-", baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: "ironprot for SOD (Table 3.7) · Template, perspective (beyond the thesis) · yes (eps = 0.1)", where: {dataset: ironprot}, column: templ_p.render_ms, published: "-", baseline: ironprot for SOD (Table 3.7) · Standard · no}
      - {label: "ironprot for SOD (Table 3.7) · Adaptive X-ray, no fixed scale (beyond the thesis) · n/a", where: {dataset: ironprot}, column: adapt_x.render_ms, published: "-", baseline: ironprot for SOD (Table 3.7) · Standard · no}
  - name: section_3_5_1
    title: "Section 3.5.1 adaptive rendering: rays traced of 160,000 (400 x 400, initial square 16, tolerance 0.0275)"
    rows:
      - {label: CThead (Table 3.5), where: {dataset: ct12}, column: adapt.rays, published: "-"}
      - {label: Hydrogen (Table 3.6), where: {dataset: hydrogen8}, column: adapt.rays, published: 34335}
      - {label: ironprot for SOD (Table 3.7), where: {dataset: ironprot}, column: adapt.rays, published: "-"}
  - name: table_3_5_7_error
    title: "Tables 3.5-3.7 rows: samples, normals and image error against each model's reference"
    columns:
      - {header: ms, column: $.render_ms}
      - {header: samples, column: $.samples}
      - {header: normals, column: $.normals_computed}
      - {header: terminated rays, column: $.terminated_rays}
      - {header: RMSE, column: $.rmse}
    rows:
      - {label: CThead (Table 3.5) · Standard · no, where: {dataset: ct12}, step: std}
      - {label: CThead (Table 3.5) · Standard · yes (eps = 0.1), where: {dataset: ct12}, step: std_t}
      - {label: CThead (Table 3.5) · No shading · yes (eps = 0.1), where: {dataset: ct12}, step: noshade_t}
      - {label: CThead (Table 3.5) · Template · yes (eps = 0.1), where: {dataset: ct12}, step: templ_t}
      - {label: CThead (Table 3.5) · Bilinear · yes (eps = 0.1), where: {dataset: ct12}, step: bil_t}
      - {label: CThead (Table 3.5) · Jumps · yes (eps = 0.1), where: {dataset: ct12}, step: jump_t}
      - {label: CThead (Table 3.5) · Bilinear · no, where: {dataset: ct12}, step: bil}
      - {label: CThead (Table 3.5) · Jumps · no, where: {dataset: ct12}, step: jump}
      - {label: CThead (Table 3.5) · X-ray · n/a, where: {dataset: ct12}, step: xray}
      - {label: CThead (Table 3.5) · Maximum · n/a, where: {dataset: ct12}, step: mip}
      - {label: CThead (Table 3.5) · Depthmax · n/a, where: {dataset: ct12}, step: dmip}
      - {label: CThead (Table 3.5) · Sabella · n/a, where: {dataset: ct12}, step: sab}
      - {label: "CThead (Table 3.5) · Adaptive (§3.5.1, size 16, tol 0.0275) · no", where: {dataset: ct12}, step: adapt}
      - {label: CThead (Table 3.5) · vr.fast (beyond the thesis) · yes (eps = 0.1), where: {dataset: ct12}, step: fast_t}
      - {label: CThead (Table 3.5) · Post-classified (beyond the thesis) · yes (eps = 0.1), where: {dataset: ct12}, step: post_t}
      - {label: "CThead (Table 3.5) · Template, perspective (beyond the thesis) · yes (eps = 0.1)", where: {dataset: ct12}, step: templ_p}
      - {label: "CThead (Table 3.5) · Adaptive X-ray, no fixed scale (beyond the thesis) · n/a", where: {dataset: ct12}, step: adapt_x}
      - {label: Hydrogen (Table 3.6) · Standard · no, where: {dataset: hydrogen8}, step: std}
      - {label: Hydrogen (Table 3.6) · Standard · yes (eps = 0.1), where: {dataset: hydrogen8}, step: std_t}
      - {label: Hydrogen (Table 3.6) · No shading · yes (eps = 0.1), where: {dataset: hydrogen8}, step: noshade_t}
      - {label: Hydrogen (Table 3.6) · Template · yes (eps = 0.1), where: {dataset: hydrogen8}, step: templ_t}
      - {label: Hydrogen (Table 3.6) · Bilinear · yes (eps = 0.1), where: {dataset: hydrogen8}, step: bil_t}
      - {label: Hydrogen (Table 3.6) · Jumps · yes (eps = 0.1), where: {dataset: hydrogen8}, step: jump_t}
      - {label: Hydrogen (Table 3.6) · Bilinear · no, where: {dataset: hydrogen8}, step: bil}
      - {label: Hydrogen (Table 3.6) · Jumps · no, where: {dataset: hydrogen8}, step: jump}
      - {label: Hydrogen (Table 3.6) · X-ray · n/a, where: {dataset: hydrogen8}, step: xray}
      - {label: Hydrogen (Table 3.6) · Maximum · n/a, where: {dataset: hydrogen8}, step: mip}
      - {label: Hydrogen (Table 3.6) · Depthmax · n/a, where: {dataset: hydrogen8}, step: dmip}
      - {label: Hydrogen (Table 3.6) · Sabella · n/a, where: {dataset: hydrogen8}, step: sab}
      - {label: "Hydrogen (Table 3.6) · Adaptive (§3.5.1, size 16, tol 0.0275) · no", where: {dataset: hydrogen8}, step: adapt}
      - {label: Hydrogen (Table 3.6) · vr.fast (beyond the thesis) · yes (eps = 0.1), where: {dataset: hydrogen8}, step: fast_t}
      - {label: Hydrogen (Table 3.6) · Post-classified (beyond the thesis) · yes (eps = 0.1), where: {dataset: hydrogen8}, step: post_t}
      - {label: "Hydrogen (Table 3.6) · Template, perspective (beyond the thesis) · yes (eps = 0.1)", where: {dataset: hydrogen8}, step: templ_p}
      - {label: "Hydrogen (Table 3.6) · Adaptive X-ray, no fixed scale (beyond the thesis) · n/a", where: {dataset: hydrogen8}, step: adapt_x}
      - {label: ironprot for SOD (Table 3.7) · Standard · no, where: {dataset: ironprot}, step: std}
      - {label: ironprot for SOD (Table 3.7) · Standard · yes (eps = 0.1), where: {dataset: ironprot}, step: std_t}
      - {label: ironprot for SOD (Table 3.7) · No shading · yes (eps = 0.1), where: {dataset: ironprot}, step: noshade_t}
      - {label: ironprot for SOD (Table 3.7) · Template · yes (eps = 0.1), where: {dataset: ironprot}, step: templ_t}
      - {label: ironprot for SOD (Table 3.7) · Bilinear · yes (eps = 0.1), where: {dataset: ironprot}, step: bil_t}
      - {label: ironprot for SOD (Table 3.7) · Jumps · yes (eps = 0.1), where: {dataset: ironprot}, step: jump_t}
      - {label: ironprot for SOD (Table 3.7) · Bilinear · no, where: {dataset: ironprot}, step: bil}
      - {label: ironprot for SOD (Table 3.7) · Jumps · no, where: {dataset: ironprot}, step: jump}
      - {label: ironprot for SOD (Table 3.7) · X-ray · n/a, where: {dataset: ironprot}, step: xray}
      - {label: ironprot for SOD (Table 3.7) · Maximum · n/a, where: {dataset: ironprot}, step: mip}
      - {label: ironprot for SOD (Table 3.7) · Depthmax · n/a, where: {dataset: ironprot}, step: dmip}
      - {label: ironprot for SOD (Table 3.7) · Sabella · n/a, where: {dataset: ironprot}, step: sab}
      - {label: "ironprot for SOD (Table 3.7) · Adaptive (§3.5.1, size 16, tol 0.0275) · no", where: {dataset: ironprot}, step: adapt}
      - {label: ironprot for SOD (Table 3.7) · vr.fast (beyond the thesis) · yes (eps = 0.1), where: {dataset: ironprot}, step: fast_t}
      - {label: ironprot for SOD (Table 3.7) · Post-classified (beyond the thesis) · yes (eps = 0.1), where: {dataset: ironprot}, step: post_t}
      - {label: "ironprot for SOD (Table 3.7) · Template, perspective (beyond the thesis) · yes (eps = 0.1)", where: {dataset: ironprot}, step: templ_p}
      - {label: "ironprot for SOD (Table 3.7) · Adaptive X-ray, no fixed scale (beyond the thesis) · n/a", where: {dataset: ironprot}, step: adapt_x}
quick:
  repeats: 1
  warmups: 0
  std.width: 48
  std.height: 48
  std_t.width: 48
  std_t.height: 48
  noshade_t.width: 48
  noshade_t.height: 48
  templ_t.width: 48
  templ_t.height: 48
  bil_t.width: 48
  bil_t.height: 48
  jump_t.width: 48
  jump_t.height: 48
  bil.width: 48
  bil.height: 48
  jump.width: 48
  jump.height: 48
  xray.width: 48
  xray.height: 48
  mip.width: 48
  mip.height: 48
  dmip.width: 48
  dmip.height: 48
  sab.width: 48
  sab.height: 48
  adapt.width: 48
  adapt.height: 48
  fast_t.width: 48
  fast_t.height: 48
  post_t.width: 48
  post_t.height: 48
  templ_p.width: 48
  templ_p.height: 48
  adapt_x.width: 48
  adapt_x.height: 48
