# voxlab: effective config (after quick: and --set) of configs/thesis/dsr_accuracy.yaml
experiment: thesis/dsr_accuracy
title: "Direct surface rendering and voxel shading: depth and normal error against analytic truth"
datasets:
  sphere: {stage: source.sphere, params: {dims: [64, 64, 64]}}
  torus: {stage: source.torus, params: {dims: [64, 64, 64]}}
  thin_torus: {stage: source.torus, params: {dims: [64, 64, 64], major_radius: 20, minor_radius: 1.2}}
  marschner_lobb: {stage: source.marschner_lobb, params: {dims: [64, 64, 64]}}
  sphere8: {stage: source.quantise, inputs: {volume: sphere}, params: {r: -40, s: 40}}
steps:
  - {stage: dsr.render, label: dsr, params: {threshold: 0, width: &1 64, height: &2 64}}
  - {stage: metric.surface_image, label: err_dsr, inputs: {geometry: dsr.geometry}}
  - {stage: dsr.render, label: dsrx, params: {intersection: exact, threshold: 0, width: &3 64, height: &4 64}}
  - {stage: metric.surface_image, label: err_dsrx, inputs: {geometry: dsrx.geometry}}
  - {stage: shade.depth, label: depth, params: {threshold: 0, width: &5 64, height: &6 64}}
  - {stage: metric.surface_image, label: err_depth, inputs: {geometry: depth.geometry}}
  - {stage: shade.zgradient, label: zgc, params: {difference: central, threshold: 0, width: &7 64, height: &8 64}}
  - {stage: metric.surface_image, label: err_zgc, inputs: {geometry: zgc.geometry}}
  - {stage: shade.zgradient, label: zgf, params: {difference: forward, threshold: 0, width: &9 64, height: &10 64}}
  - {stage: metric.surface_image, label: err_zgf, inputs: {geometry: zgf.geometry}}
  - {stage: shade.zgradient, label: zgb, params: {difference: backward, threshold: 0, width: &11 64, height: &12 64}}
  - {stage: metric.surface_image, label: err_zgb, inputs: {geometry: zgb.geometry}}
  - {stage: shade.constant, label: const, params: {threshold: 0, width: &13 64, height: &14 64}}
  - {stage: metric.surface_image, label: err_const, inputs: {geometry: const.geometry}}
  - {stage: shade.contextual, label: ctx, params: {threshold: 0, width: &15 64, height: &16 64}}
  - {stage: metric.surface_image, label: err_ctx, inputs: {geometry: ctx.geometry}}
  - {stage: shade.grey6, label: g6, params: {threshold: 0, width: &17 64, height: &18 64}}
  - {stage: metric.surface_image, label: err_g6, inputs: {geometry: g6.geometry}}
  - {stage: shade.grey26, label: g26, params: {threshold: 0, width: &19 64, height: &20 64}}
  - {stage: metric.surface_image, label: err_g26, inputs: {geometry: g26.geometry}}
  - {stage: shade.adaptive, label: adapt, params: {threshold: 0, width: &21 64, height: &22 64}}
  - {stage: metric.surface_image, label: err_adapt, inputs: {geometry: adapt.geometry}}
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
  - {stage: metric.surface_image, label: tri_dsr, inputs: {geometry: dsr.geometry, volume: dataset}, params: {truth: trilinear, step: 0.02}}
  - {stage: metric.surface_image, label: tri_dsrx, inputs: {geometry: dsrx.geometry, volume: dataset}, params: {truth: trilinear, step: 0.02}}
  - {stage: metric.surface_image, label: mesh_dsr, inputs: {geometry: dsr.geometry, mesh: mc}, params: {truth: mesh}}
  - {stage: metric.surface_image, label: mesh_dsrx, inputs: {geometry: dsrx.geometry, mesh: mc}, params: {truth: mesh}}
  - {stage: metric.surface_image, label: mesh_g6, inputs: {geometry: g6.geometry, mesh: mc}, params: {truth: mesh}}
sweep:
  zip:
    - {dataset: [sphere, torus, thin_torus, marschner_lobb, sphere8], dsr.threshold: [0, 0, 0, 0.5, 128], dsrx.threshold: [0, 0, 0, 0.5, 128], depth.threshold: [0, 0, 0, 0.5, 128], zgc.threshold: [0, 0, 0, 0.5, 128], zgf.threshold: [0, 0, 0, 0.5, 128], zgb.threshold: [0, 0, 0, 0.5, 128], const.threshold: [0, 0, 0, 0.5, 128], ctx.threshold: [0, 0, 0, 0.5, 128], g6.threshold: [0, 0, 0, 0.5, 128], g26.threshold: [0, 0, 0, 0.5, 128], adapt.threshold: [0, 0, 0, 0.5, 128], mc.threshold: [0, 0, 0, 0.5, 128]}
    - {dsr.view: [[30, 20, 0], [0, 0, 0]], dsrx.view: [[30, 20, 0], [0, 0, 0]], depth.view: [[30, 20, 0], [0, 0, 0]], zgc.view: [[30, 20, 0], [0, 0, 0]], zgf.view: [[30, 20, 0], [0, 0, 0]], zgb.view: [[30, 20, 0], [0, 0, 0]], const.view: [[30, 20, 0], [0, 0, 0]], ctx.view: [[30, 20, 0], [0, 0, 0]], g6.view: [[30, 20, 0], [0, 0, 0]], g26.view: [[30, 20, 0], [0, 0, 0]], adapt.view: [[30, 20, 0], [0, 0, 0]]}
repeats: &23 1
warmups: &24 0
outputs:
  meshes: false
  images: false
  chart:
    - {name: chart, x: [dsr.render_ms, dsrx.render_ms, depth.render_ms, zgc.render_ms, zgf.render_ms, zgb.render_ms, const.render_ms, ctx.render_ms, g6.render_ms, g26.render_ms, adapt.render_ms], y: [err_dsr.depth_mean_voxels, err_dsrx.depth_mean_voxels, err_depth.depth_mean_voxels, err_zgc.depth_mean_voxels, err_zgf.depth_mean_voxels, err_zgb.depth_mean_voxels, err_const.depth_mean_voxels, err_ctx.depth_mean_voxels, err_g6.depth_mean_voxels, err_g26.depth_mean_voxels, err_adapt.depth_mean_voxels], labels: [DSR linear (eq. 4.14), DSR exact (cubic root), depth only (§4.3.2), Z-gradient central (§4.3.3), Z-gradient forward, Z-gradient backward, constant / face (§4.3.4), contextual (§4.3.5), grey-level 6 (eq. 4.11), grey-level 26 (eq. 4.12), adaptive grey-level (§4.3.6)], logx: true, logy: true, title: "Render time (ms) against mean depth error (voxels), every field and view"}
    - {name: chart_normals, x: [dsr.render_ms, dsrx.render_ms, zgc.render_ms, zgf.render_ms, zgb.render_ms, const.render_ms, ctx.render_ms, g6.render_ms, g26.render_ms, adapt.render_ms], y: [err_dsr.normal_mean_deg, err_dsrx.normal_mean_deg, err_zgc.normal_mean_deg, err_zgf.normal_mean_deg, err_zgb.normal_mean_deg, err_const.normal_mean_deg, err_ctx.normal_mean_deg, err_g6.normal_mean_deg, err_g26.normal_mean_deg, err_adapt.normal_mean_deg], labels: [DSR linear (eq. 4.14), DSR exact (cubic root), Z-gradient central (§4.3.3), Z-gradient forward, Z-gradient backward, constant / face (§4.3.4), contextual (§4.3.5), grey-level 6 (eq. 4.11), grey-level 26 (eq. 4.12), adaptive grey-level (§4.3.6)], logx: true, logy: true, title: "Render time (ms) against mean normal error (degrees), every field and view"}
tables:
  - name: dsr_accuracy
    title: Depth error (voxels), normal error (degrees), holes and render time (ms) against the analytic surface
    columns:
      - {header: depth mean, column: err_$.depth_mean_voxels}
      - {header: depth p95, column: err_$.depth_p95_voxels}
      - {header: depth max, column: err_$.depth_max_voxels}
      - {header: normal mean, column: err_$.normal_mean_deg}
      - {header: normal p95, column: err_$.normal_p95_deg}
      - {header: normal max, column: err_$.normal_max_deg}
      - {header: holes, column: err_$.holes}
      - {header: false hits, column: err_$.false_hits}
      - {header: truth pixels, column: err_$.truth_hits}
      - {header: render ms, column: $.render_ms}
    notes: "Ground truth per pixel: the pixel's ray is clipped to the box of voxel centres and the analytic\nfield is marched in steps of 0.05 voxel to the first sign change of f - tau, then bisected (60\nsteps); the true normal is -grad f there. Depth error = |method depth - true depth| along the ray,\nin voxels; normal error = angle to the true normal (a method's zero normal counts 90 degrees;\ndepth-only shading has no normal). Holes: the true surface covers the pixel and the method\nmisses it; false hits: the reverse. All methods see the same rays. The voxel methods find the\nfirst voxel above tau (cuberille voxels, Hohne et al.) and take the depth of the face entered, so\ntheir depth error is the half-voxel staircase (mean 0.3-0.45 voxel on the smooth fields, up to\nseveral voxels at grazing silhouettes) whatever normal they use; DSR places the surface on the\ntrilinear interpolant: mean 0.015 voxel on the sphere (30x less), normals within 0.04 degree\n(mean) against 1.5 degrees for the best voxel method (grey-level gradients) and 25-41 degrees\nfor Z-buffer gradients and face normals (13 degrees for the contextual normals of §4.3.5, 25\norientations), with no holes and no false hits. This is the thesis'\nclaim of §4.4.3 (\"a perfect image\" of the sphere) in numbers. Grey-level 6, 26 and adaptive\ngradients are within a few percent of each other on smooth fields; on the thin torus (tube radius\n1.2 voxels) and Marschner-Lobb (detail near the Nyquist limit) every method degrades, DSR least.\n\nLinear (eq. 4.14) against exact (cubic root): against the analytic surface both are dominated by\nthe reconstruction error of the trilinear interpolant, so their means agree to 1 % (the linear\nrule's chord error sometimes cancels part of it). The table `dsr_rule` isolates the rule: against\nthe exact roots of the trilinear interpolant itself (truth: trilinear, marching step 0.02 voxel),\nthe exact rule is at float precision (2e-6 voxel; on Marschner-Lobb one pixel where the 0.02-voxel\nmarch of the reference misses a thin crossing the exact rule finds raises the mean to 0.002 and\nthe max to 9 voxels) while eq. 4.14 errs by up to 0.08-0.2 voxel on oblique rays (zero on axis-aligned rays, where the interpolant is linear along the ray), and on\nMarschner-Lobb the linear rule misses crossings (holes) whose entry and exit values are on the\nsame side of tau; the exact rule finds them. CI asserts (quick variant, 64 x 64): DSR's mean depth\nerror on the sphere < 0.05 voxel and max < 0.25 voxel, mean normal error < 0.1 degree, below every\nvoxel method; the exact rule never less accurate than the linear one against the interpolant\n(mean, max, holes) and never more holes against the analytic surface.\n\nThresholds at data values (sphere8: the sphere quantised to 8 bits, tau = 128 a data value, voxels\nequal to tau outside by eq. 4.13): at 256 x 256 the linear rule leaves 4 holes at grazing spans\nwhose ends both tie or stay below tau, the exact rule none; both show 16 false hits where the\nquantised surface lies outside the true sphere. Quantisation raises DSR's depth error to 0.08\nvoxel and its normal error to about 2 degrees, where the 26-neighbour gradient (a smoothing\nfilter) is as good or slightly better on normals than the interpolated 6-neighbour gradients DSR\nuses (as the thesis remarks for 4.12(a): smoother, at the cost of thin detail).\n\nAgainst Embree on the marching-cubes mesh (dsr_vs_embree): DSR hits lie within 0.003 voxel\n(mean) of the mesh on the sphere; the normal difference (about 1 degree) is the mesh's facets,\nnot DSR. The render times are for 256 x 256 on two shared cores and are noisy.\n"
    rows:
      - {label: "sphere 30,20,0 · DSR linear (eq. 4.14)", where: {dataset: sphere, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "sphere 30,20,0 · DSR exact (cubic root)", where: {dataset: sphere, dsrx.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "sphere 30,20,0 · depth only (§4.3.2)", where: {dataset: sphere, depth.view: "[30, 20, 0]"}, step: depth}
      - {label: "sphere 30,20,0 · Z-gradient central (§4.3.3)", where: {dataset: sphere, zgc.view: "[30, 20, 0]"}, step: zgc}
      - {label: "sphere 30,20,0 · Z-gradient forward", where: {dataset: sphere, zgf.view: "[30, 20, 0]"}, step: zgf}
      - {label: "sphere 30,20,0 · Z-gradient backward", where: {dataset: sphere, zgb.view: "[30, 20, 0]"}, step: zgb}
      - {label: "sphere 30,20,0 · constant / face (§4.3.4)", where: {dataset: sphere, const.view: "[30, 20, 0]"}, step: const}
      - {label: "sphere 30,20,0 · contextual (§4.3.5)", where: {dataset: sphere, ctx.view: "[30, 20, 0]"}, step: ctx}
      - {label: "sphere 30,20,0 · grey-level 6 (eq. 4.11)", where: {dataset: sphere, g6.view: "[30, 20, 0]"}, step: g6}
      - {label: "sphere 30,20,0 · grey-level 26 (eq. 4.12)", where: {dataset: sphere, g26.view: "[30, 20, 0]"}, step: g26}
      - {label: "sphere 30,20,0 · adaptive grey-level (§4.3.6)", where: {dataset: sphere, adapt.view: "[30, 20, 0]"}, step: adapt}
      - {label: "sphere 0,0,0 · DSR linear (eq. 4.14)", where: {dataset: sphere, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "sphere 0,0,0 · DSR exact (cubic root)", where: {dataset: sphere, dsrx.view: "[0, 0, 0]"}, step: dsrx}
      - {label: "sphere 0,0,0 · depth only (§4.3.2)", where: {dataset: sphere, depth.view: "[0, 0, 0]"}, step: depth}
      - {label: "sphere 0,0,0 · Z-gradient central (§4.3.3)", where: {dataset: sphere, zgc.view: "[0, 0, 0]"}, step: zgc}
      - {label: "sphere 0,0,0 · Z-gradient forward", where: {dataset: sphere, zgf.view: "[0, 0, 0]"}, step: zgf}
      - {label: "sphere 0,0,0 · Z-gradient backward", where: {dataset: sphere, zgb.view: "[0, 0, 0]"}, step: zgb}
      - {label: "sphere 0,0,0 · constant / face (§4.3.4)", where: {dataset: sphere, const.view: "[0, 0, 0]"}, step: const}
      - {label: "sphere 0,0,0 · contextual (§4.3.5)", where: {dataset: sphere, ctx.view: "[0, 0, 0]"}, step: ctx}
      - {label: "sphere 0,0,0 · grey-level 6 (eq. 4.11)", where: {dataset: sphere, g6.view: "[0, 0, 0]"}, step: g6}
      - {label: "sphere 0,0,0 · grey-level 26 (eq. 4.12)", where: {dataset: sphere, g26.view: "[0, 0, 0]"}, step: g26}
      - {label: "sphere 0,0,0 · adaptive grey-level (§4.3.6)", where: {dataset: sphere, adapt.view: "[0, 0, 0]"}, step: adapt}
      - {label: "torus 30,20,0 · DSR linear (eq. 4.14)", where: {dataset: torus, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "torus 30,20,0 · DSR exact (cubic root)", where: {dataset: torus, dsrx.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "torus 30,20,0 · depth only (§4.3.2)", where: {dataset: torus, depth.view: "[30, 20, 0]"}, step: depth}
      - {label: "torus 30,20,0 · Z-gradient central (§4.3.3)", where: {dataset: torus, zgc.view: "[30, 20, 0]"}, step: zgc}
      - {label: "torus 30,20,0 · Z-gradient forward", where: {dataset: torus, zgf.view: "[30, 20, 0]"}, step: zgf}
      - {label: "torus 30,20,0 · Z-gradient backward", where: {dataset: torus, zgb.view: "[30, 20, 0]"}, step: zgb}
      - {label: "torus 30,20,0 · constant / face (§4.3.4)", where: {dataset: torus, const.view: "[30, 20, 0]"}, step: const}
      - {label: "torus 30,20,0 · contextual (§4.3.5)", where: {dataset: torus, ctx.view: "[30, 20, 0]"}, step: ctx}
      - {label: "torus 30,20,0 · grey-level 6 (eq. 4.11)", where: {dataset: torus, g6.view: "[30, 20, 0]"}, step: g6}
      - {label: "torus 30,20,0 · grey-level 26 (eq. 4.12)", where: {dataset: torus, g26.view: "[30, 20, 0]"}, step: g26}
      - {label: "torus 30,20,0 · adaptive grey-level (§4.3.6)", where: {dataset: torus, adapt.view: "[30, 20, 0]"}, step: adapt}
      - {label: "torus 0,0,0 · DSR linear (eq. 4.14)", where: {dataset: torus, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "torus 0,0,0 · DSR exact (cubic root)", where: {dataset: torus, dsrx.view: "[0, 0, 0]"}, step: dsrx}
      - {label: "torus 0,0,0 · depth only (§4.3.2)", where: {dataset: torus, depth.view: "[0, 0, 0]"}, step: depth}
      - {label: "torus 0,0,0 · Z-gradient central (§4.3.3)", where: {dataset: torus, zgc.view: "[0, 0, 0]"}, step: zgc}
      - {label: "torus 0,0,0 · Z-gradient forward", where: {dataset: torus, zgf.view: "[0, 0, 0]"}, step: zgf}
      - {label: "torus 0,0,0 · Z-gradient backward", where: {dataset: torus, zgb.view: "[0, 0, 0]"}, step: zgb}
      - {label: "torus 0,0,0 · constant / face (§4.3.4)", where: {dataset: torus, const.view: "[0, 0, 0]"}, step: const}
      - {label: "torus 0,0,0 · contextual (§4.3.5)", where: {dataset: torus, ctx.view: "[0, 0, 0]"}, step: ctx}
      - {label: "torus 0,0,0 · grey-level 6 (eq. 4.11)", where: {dataset: torus, g6.view: "[0, 0, 0]"}, step: g6}
      - {label: "torus 0,0,0 · grey-level 26 (eq. 4.12)", where: {dataset: torus, g26.view: "[0, 0, 0]"}, step: g26}
      - {label: "torus 0,0,0 · adaptive grey-level (§4.3.6)", where: {dataset: torus, adapt.view: "[0, 0, 0]"}, step: adapt}
      - {label: "thin_torus 30,20,0 · DSR linear (eq. 4.14)", where: {dataset: thin_torus, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "thin_torus 30,20,0 · DSR exact (cubic root)", where: {dataset: thin_torus, dsrx.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "thin_torus 30,20,0 · depth only (§4.3.2)", where: {dataset: thin_torus, depth.view: "[30, 20, 0]"}, step: depth}
      - {label: "thin_torus 30,20,0 · Z-gradient central (§4.3.3)", where: {dataset: thin_torus, zgc.view: "[30, 20, 0]"}, step: zgc}
      - {label: "thin_torus 30,20,0 · Z-gradient forward", where: {dataset: thin_torus, zgf.view: "[30, 20, 0]"}, step: zgf}
      - {label: "thin_torus 30,20,0 · Z-gradient backward", where: {dataset: thin_torus, zgb.view: "[30, 20, 0]"}, step: zgb}
      - {label: "thin_torus 30,20,0 · constant / face (§4.3.4)", where: {dataset: thin_torus, const.view: "[30, 20, 0]"}, step: const}
      - {label: "thin_torus 30,20,0 · contextual (§4.3.5)", where: {dataset: thin_torus, ctx.view: "[30, 20, 0]"}, step: ctx}
      - {label: "thin_torus 30,20,0 · grey-level 6 (eq. 4.11)", where: {dataset: thin_torus, g6.view: "[30, 20, 0]"}, step: g6}
      - {label: "thin_torus 30,20,0 · grey-level 26 (eq. 4.12)", where: {dataset: thin_torus, g26.view: "[30, 20, 0]"}, step: g26}
      - {label: "thin_torus 30,20,0 · adaptive grey-level (§4.3.6)", where: {dataset: thin_torus, adapt.view: "[30, 20, 0]"}, step: adapt}
      - {label: "thin_torus 0,0,0 · DSR linear (eq. 4.14)", where: {dataset: thin_torus, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "thin_torus 0,0,0 · DSR exact (cubic root)", where: {dataset: thin_torus, dsrx.view: "[0, 0, 0]"}, step: dsrx}
      - {label: "thin_torus 0,0,0 · depth only (§4.3.2)", where: {dataset: thin_torus, depth.view: "[0, 0, 0]"}, step: depth}
      - {label: "thin_torus 0,0,0 · Z-gradient central (§4.3.3)", where: {dataset: thin_torus, zgc.view: "[0, 0, 0]"}, step: zgc}
      - {label: "thin_torus 0,0,0 · Z-gradient forward", where: {dataset: thin_torus, zgf.view: "[0, 0, 0]"}, step: zgf}
      - {label: "thin_torus 0,0,0 · Z-gradient backward", where: {dataset: thin_torus, zgb.view: "[0, 0, 0]"}, step: zgb}
      - {label: "thin_torus 0,0,0 · constant / face (§4.3.4)", where: {dataset: thin_torus, const.view: "[0, 0, 0]"}, step: const}
      - {label: "thin_torus 0,0,0 · contextual (§4.3.5)", where: {dataset: thin_torus, ctx.view: "[0, 0, 0]"}, step: ctx}
      - {label: "thin_torus 0,0,0 · grey-level 6 (eq. 4.11)", where: {dataset: thin_torus, g6.view: "[0, 0, 0]"}, step: g6}
      - {label: "thin_torus 0,0,0 · grey-level 26 (eq. 4.12)", where: {dataset: thin_torus, g26.view: "[0, 0, 0]"}, step: g26}
      - {label: "thin_torus 0,0,0 · adaptive grey-level (§4.3.6)", where: {dataset: thin_torus, adapt.view: "[0, 0, 0]"}, step: adapt}
      - {label: "marschner_lobb 30,20,0 · DSR linear (eq. 4.14)", where: {dataset: marschner_lobb, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "marschner_lobb 30,20,0 · DSR exact (cubic root)", where: {dataset: marschner_lobb, dsrx.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "marschner_lobb 30,20,0 · depth only (§4.3.2)", where: {dataset: marschner_lobb, depth.view: "[30, 20, 0]"}, step: depth}
      - {label: "marschner_lobb 30,20,0 · Z-gradient central (§4.3.3)", where: {dataset: marschner_lobb, zgc.view: "[30, 20, 0]"}, step: zgc}
      - {label: "marschner_lobb 30,20,0 · Z-gradient forward", where: {dataset: marschner_lobb, zgf.view: "[30, 20, 0]"}, step: zgf}
      - {label: "marschner_lobb 30,20,0 · Z-gradient backward", where: {dataset: marschner_lobb, zgb.view: "[30, 20, 0]"}, step: zgb}
      - {label: "marschner_lobb 30,20,0 · constant / face (§4.3.4)", where: {dataset: marschner_lobb, const.view: "[30, 20, 0]"}, step: const}
      - {label: "marschner_lobb 30,20,0 · contextual (§4.3.5)", where: {dataset: marschner_lobb, ctx.view: "[30, 20, 0]"}, step: ctx}
      - {label: "marschner_lobb 30,20,0 · grey-level 6 (eq. 4.11)", where: {dataset: marschner_lobb, g6.view: "[30, 20, 0]"}, step: g6}
      - {label: "marschner_lobb 30,20,0 · grey-level 26 (eq. 4.12)", where: {dataset: marschner_lobb, g26.view: "[30, 20, 0]"}, step: g26}
      - {label: "marschner_lobb 30,20,0 · adaptive grey-level (§4.3.6)", where: {dataset: marschner_lobb, adapt.view: "[30, 20, 0]"}, step: adapt}
      - {label: "marschner_lobb 0,0,0 · DSR linear (eq. 4.14)", where: {dataset: marschner_lobb, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "marschner_lobb 0,0,0 · DSR exact (cubic root)", where: {dataset: marschner_lobb, dsrx.view: "[0, 0, 0]"}, step: dsrx}
      - {label: "marschner_lobb 0,0,0 · depth only (§4.3.2)", where: {dataset: marschner_lobb, depth.view: "[0, 0, 0]"}, step: depth}
      - {label: "marschner_lobb 0,0,0 · Z-gradient central (§4.3.3)", where: {dataset: marschner_lobb, zgc.view: "[0, 0, 0]"}, step: zgc}
      - {label: "marschner_lobb 0,0,0 · Z-gradient forward", where: {dataset: marschner_lobb, zgf.view: "[0, 0, 0]"}, step: zgf}
      - {label: "marschner_lobb 0,0,0 · Z-gradient backward", where: {dataset: marschner_lobb, zgb.view: "[0, 0, 0]"}, step: zgb}
      - {label: "marschner_lobb 0,0,0 · constant / face (§4.3.4)", where: {dataset: marschner_lobb, const.view: "[0, 0, 0]"}, step: const}
      - {label: "marschner_lobb 0,0,0 · contextual (§4.3.5)", where: {dataset: marschner_lobb, ctx.view: "[0, 0, 0]"}, step: ctx}
      - {label: "marschner_lobb 0,0,0 · grey-level 6 (eq. 4.11)", where: {dataset: marschner_lobb, g6.view: "[0, 0, 0]"}, step: g6}
      - {label: "marschner_lobb 0,0,0 · grey-level 26 (eq. 4.12)", where: {dataset: marschner_lobb, g26.view: "[0, 0, 0]"}, step: g26}
      - {label: "marschner_lobb 0,0,0 · adaptive grey-level (§4.3.6)", where: {dataset: marschner_lobb, adapt.view: "[0, 0, 0]"}, step: adapt}
      - {label: "sphere8 30,20,0 · DSR linear (eq. 4.14)", where: {dataset: sphere8, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "sphere8 30,20,0 · DSR exact (cubic root)", where: {dataset: sphere8, dsrx.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "sphere8 30,20,0 · depth only (§4.3.2)", where: {dataset: sphere8, depth.view: "[30, 20, 0]"}, step: depth}
      - {label: "sphere8 30,20,0 · Z-gradient central (§4.3.3)", where: {dataset: sphere8, zgc.view: "[30, 20, 0]"}, step: zgc}
      - {label: "sphere8 30,20,0 · Z-gradient forward", where: {dataset: sphere8, zgf.view: "[30, 20, 0]"}, step: zgf}
      - {label: "sphere8 30,20,0 · Z-gradient backward", where: {dataset: sphere8, zgb.view: "[30, 20, 0]"}, step: zgb}
      - {label: "sphere8 30,20,0 · constant / face (§4.3.4)", where: {dataset: sphere8, const.view: "[30, 20, 0]"}, step: const}
      - {label: "sphere8 30,20,0 · contextual (§4.3.5)", where: {dataset: sphere8, ctx.view: "[30, 20, 0]"}, step: ctx}
      - {label: "sphere8 30,20,0 · grey-level 6 (eq. 4.11)", where: {dataset: sphere8, g6.view: "[30, 20, 0]"}, step: g6}
      - {label: "sphere8 30,20,0 · grey-level 26 (eq. 4.12)", where: {dataset: sphere8, g26.view: "[30, 20, 0]"}, step: g26}
      - {label: "sphere8 30,20,0 · adaptive grey-level (§4.3.6)", where: {dataset: sphere8, adapt.view: "[30, 20, 0]"}, step: adapt}
      - {label: "sphere8 0,0,0 · DSR linear (eq. 4.14)", where: {dataset: sphere8, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "sphere8 0,0,0 · DSR exact (cubic root)", where: {dataset: sphere8, dsrx.view: "[0, 0, 0]"}, step: dsrx}
      - {label: "sphere8 0,0,0 · depth only (§4.3.2)", where: {dataset: sphere8, depth.view: "[0, 0, 0]"}, step: depth}
      - {label: "sphere8 0,0,0 · Z-gradient central (§4.3.3)", where: {dataset: sphere8, zgc.view: "[0, 0, 0]"}, step: zgc}
      - {label: "sphere8 0,0,0 · Z-gradient forward", where: {dataset: sphere8, zgf.view: "[0, 0, 0]"}, step: zgf}
      - {label: "sphere8 0,0,0 · Z-gradient backward", where: {dataset: sphere8, zgb.view: "[0, 0, 0]"}, step: zgb}
      - {label: "sphere8 0,0,0 · constant / face (§4.3.4)", where: {dataset: sphere8, const.view: "[0, 0, 0]"}, step: const}
      - {label: "sphere8 0,0,0 · contextual (§4.3.5)", where: {dataset: sphere8, ctx.view: "[0, 0, 0]"}, step: ctx}
      - {label: "sphere8 0,0,0 · grey-level 6 (eq. 4.11)", where: {dataset: sphere8, g6.view: "[0, 0, 0]"}, step: g6}
      - {label: "sphere8 0,0,0 · grey-level 26 (eq. 4.12)", where: {dataset: sphere8, g26.view: "[0, 0, 0]"}, step: g26}
      - {label: "sphere8 0,0,0 · adaptive grey-level (§4.3.6)", where: {dataset: sphere8, adapt.view: "[0, 0, 0]"}, step: adapt}
  - name: dsr_vs_embree
    title: DSR and grey-level 6 against Embree hits on the marching-cubes mesh of the same volume
    columns:
      - {header: depth mean, column: mesh_$.depth_mean_voxels}
      - {header: depth max, column: mesh_$.depth_max_voxels}
      - {header: normal mean, column: mesh_$.normal_mean_deg}
      - {header: normal max, column: mesh_$.normal_max_deg}
      - {header: holes, column: mesh_$.holes}
      - {header: false hits, column: mesh_$.false_hits}
    rows:
      - {label: "sphere 30,20,0 · DSR linear", where: {dataset: sphere, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "sphere 30,20,0 · DSR exact", where: {dataset: sphere, dsr.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "sphere 30,20,0 · grey-level 6", where: {dataset: sphere, dsr.view: "[30, 20, 0]"}, step: g6}
      - {label: "sphere 0,0,0 · DSR linear", where: {dataset: sphere, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "sphere 0,0,0 · DSR exact", where: {dataset: sphere, dsr.view: "[0, 0, 0]"}, step: dsrx}
      - {label: "sphere 0,0,0 · grey-level 6", where: {dataset: sphere, dsr.view: "[0, 0, 0]"}, step: g6}
      - {label: "torus 30,20,0 · DSR linear", where: {dataset: torus, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "torus 30,20,0 · DSR exact", where: {dataset: torus, dsr.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "torus 30,20,0 · grey-level 6", where: {dataset: torus, dsr.view: "[30, 20, 0]"}, step: g6}
      - {label: "torus 0,0,0 · DSR linear", where: {dataset: torus, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "torus 0,0,0 · DSR exact", where: {dataset: torus, dsr.view: "[0, 0, 0]"}, step: dsrx}
      - {label: "torus 0,0,0 · grey-level 6", where: {dataset: torus, dsr.view: "[0, 0, 0]"}, step: g6}
      - {label: "thin_torus 30,20,0 · DSR linear", where: {dataset: thin_torus, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "thin_torus 30,20,0 · DSR exact", where: {dataset: thin_torus, dsr.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "thin_torus 30,20,0 · grey-level 6", where: {dataset: thin_torus, dsr.view: "[30, 20, 0]"}, step: g6}
      - {label: "thin_torus 0,0,0 · DSR linear", where: {dataset: thin_torus, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "thin_torus 0,0,0 · DSR exact", where: {dataset: thin_torus, dsr.view: "[0, 0, 0]"}, step: dsrx}
      - {label: "thin_torus 0,0,0 · grey-level 6", where: {dataset: thin_torus, dsr.view: "[0, 0, 0]"}, step: g6}
      - {label: "marschner_lobb 30,20,0 · DSR linear", where: {dataset: marschner_lobb, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "marschner_lobb 30,20,0 · DSR exact", where: {dataset: marschner_lobb, dsr.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "marschner_lobb 30,20,0 · grey-level 6", where: {dataset: marschner_lobb, dsr.view: "[30, 20, 0]"}, step: g6}
      - {label: "marschner_lobb 0,0,0 · DSR linear", where: {dataset: marschner_lobb, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "marschner_lobb 0,0,0 · DSR exact", where: {dataset: marschner_lobb, dsr.view: "[0, 0, 0]"}, step: dsrx}
      - {label: "marschner_lobb 0,0,0 · grey-level 6", where: {dataset: marschner_lobb, dsr.view: "[0, 0, 0]"}, step: g6}
      - {label: "sphere8 30,20,0 · DSR linear", where: {dataset: sphere8, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "sphere8 30,20,0 · DSR exact", where: {dataset: sphere8, dsr.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "sphere8 30,20,0 · grey-level 6", where: {dataset: sphere8, dsr.view: "[30, 20, 0]"}, step: g6}
      - {label: "sphere8 0,0,0 · DSR linear", where: {dataset: sphere8, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "sphere8 0,0,0 · DSR exact", where: {dataset: sphere8, dsr.view: "[0, 0, 0]"}, step: dsrx}
      - {label: "sphere8 0,0,0 · grey-level 6", where: {dataset: sphere8, dsr.view: "[0, 0, 0]"}, step: g6}
  - name: dsr_rule
    title: "The intersection rule alone: DSR linear (eq. 4.14) and exact against the exact roots of the trilinear interpolant"
    columns:
      - {header: depth mean, column: tri_$.depth_mean_voxels}
      - {header: depth max, column: tri_$.depth_max_voxels}
      - {header: normal mean, column: tri_$.normal_mean_deg}
      - {header: normal max, column: tri_$.normal_max_deg}
      - {header: holes, column: tri_$.holes}
      - {header: false hits, column: tri_$.false_hits}
      - {header: transverse tested, column: $.transverse_tested}
      - {header: render ms, column: $.render_ms}
    rows:
      - {label: "sphere 30,20,0 · DSR linear", where: {dataset: sphere, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "sphere 30,20,0 · DSR exact", where: {dataset: sphere, dsr.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "sphere 0,0,0 · DSR linear", where: {dataset: sphere, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "sphere 0,0,0 · DSR exact", where: {dataset: sphere, dsr.view: "[0, 0, 0]"}, step: dsrx}
      - {label: "torus 30,20,0 · DSR linear", where: {dataset: torus, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "torus 30,20,0 · DSR exact", where: {dataset: torus, dsr.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "torus 0,0,0 · DSR linear", where: {dataset: torus, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "torus 0,0,0 · DSR exact", where: {dataset: torus, dsr.view: "[0, 0, 0]"}, step: dsrx}
      - {label: "thin_torus 30,20,0 · DSR linear", where: {dataset: thin_torus, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "thin_torus 30,20,0 · DSR exact", where: {dataset: thin_torus, dsr.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "thin_torus 0,0,0 · DSR linear", where: {dataset: thin_torus, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "thin_torus 0,0,0 · DSR exact", where: {dataset: thin_torus, dsr.view: "[0, 0, 0]"}, step: dsrx}
      - {label: "marschner_lobb 30,20,0 · DSR linear", where: {dataset: marschner_lobb, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "marschner_lobb 30,20,0 · DSR exact", where: {dataset: marschner_lobb, dsr.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "marschner_lobb 0,0,0 · DSR linear", where: {dataset: marschner_lobb, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "marschner_lobb 0,0,0 · DSR exact", where: {dataset: marschner_lobb, dsr.view: "[0, 0, 0]"}, step: dsrx}
      - {label: "sphere8 30,20,0 · DSR linear", where: {dataset: sphere8, dsr.view: "[30, 20, 0]"}, step: dsr}
      - {label: "sphere8 30,20,0 · DSR exact", where: {dataset: sphere8, dsr.view: "[30, 20, 0]"}, step: dsrx}
      - {label: "sphere8 0,0,0 · DSR linear", where: {dataset: sphere8, dsr.view: "[0, 0, 0]"}, step: dsr}
      - {label: "sphere8 0,0,0 · DSR exact", where: {dataset: sphere8, dsr.view: "[0, 0, 0]"}, step: dsrx}
quick:
  repeats: *23
  warmups: *24
  dsr.width: *1
  dsr.height: *2
  dsrx.width: *3
  dsrx.height: *4
  depth.width: *5
  depth.height: *6
  zgc.width: *7
  zgc.height: *8
  zgf.width: *9
  zgf.height: *10
  zgb.width: *11
  zgb.height: *12
  const.width: *13
  const.height: *14
  ctx.width: *15
  ctx.height: *16
  g6.width: *17
  g6.height: *18
  g26.width: *19
  g26.height: *20
  adapt.width: *21
  adapt.height: *22
