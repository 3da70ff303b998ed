# voxlab: effective config (after quick: and --set) of configs/thesis/accuracy.yaml
experiment: thesis/accuracy
title: "Chapter 2 tilers: extraction time against vertex error on analytic fields"
datasets:
  sphere: {stage: source.sphere, params: {dims: [64, 64, 64]}}
  torus: {stage: source.torus, params: {dims: [64, 64, 64]}}
  hydrogen: {stage: source.hydrogen, params: {dims: [64, 64, 64]}}
  marschner_lobb: {stage: source.marschner_lobb, params: {dims: [64, 64, 64]}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0, shell: false}}
  - {stage: metric.mesh_vs_analytic, label: err_mc, inputs: {mesh: mc}}
  - {stage: iso.marching_cubes, label: mcf, params: {threshold: 0, shell: false, ambiguity: facial}}
  - {stage: metric.mesh_vs_analytic, label: err_mcf, inputs: {mesh: mcf}}
  - {stage: iso.marching_cubes, label: mca, params: {threshold: 0, shell: false, ambiguity: asymptotic}}
  - {stage: metric.mesh_vs_analytic, label: err_mca, inputs: {mesh: mca}}
  - {stage: iso.marching_tetrahedra, label: mt5, params: {threshold: 0, shell: false, split: five}}
  - {stage: metric.mesh_vs_analytic, label: err_mt5, inputs: {mesh: mt5}}
  - {stage: iso.marching_tetrahedra, label: mt6, params: {threshold: 0, shell: false, split: six}}
  - {stage: metric.mesh_vs_analytic, label: err_mt6, inputs: {mesh: mt6}}
  - {stage: iso.mc33, label: mc33, params: {threshold: 0, shell: false}}
  - {stage: metric.mesh_vs_analytic, label: err_mc33, inputs: {mesh: mc33}}
  - {stage: iso.fast, label: fast, params: {threshold: 0, shell: false}}
  - {stage: metric.mesh_vs_analytic, label: err_fast, inputs: {mesh: fast}}
  - {stage: iso.fast, label: fast33, params: {threshold: 0, shell: false, ambiguity: mc33}}
  - {stage: metric.mesh_vs_analytic, label: err_fast33, inputs: {mesh: fast33}}
sweep:
  grid:
    dataset.dims: &1 [[24, 24, 24]]
  zip:
    dataset: [sphere, torus, hydrogen, marschner_lobb]
    mc.threshold: &2 [0, 0, 0.05, 0.5]
    mcf.threshold: *2
    mca.threshold: *2
    mt5.threshold: *2
    mt6.threshold: *2
    mc33.threshold: *2
    fast.threshold: *2
    fast33.threshold: *2
repeats: &3 1
warmups: &4 0
outputs:
  meshes: false
  images: false
  chart:
    - {name: chart, x: [mc.extract_ms, mcf.extract_ms, mca.extract_ms, mt5.extract_ms, mt6.extract_ms, mc33.extract_ms, fast.extract_ms, fast33.extract_ms], y: [err_mc.rms_voxels, err_mcf.rms_voxels, err_mca.rms_voxels, err_mt5.rms_voxels, err_mt6.rms_voxels, err_mc33.rms_voxels, err_fast.rms_voxels, err_fast33.rms_voxels], labels: [marching cubes, MC facial average, MC asymptotic decider, tetrahedra (5), tetrahedra (6), MC33, iso.fast, iso.fast (MC33)], logx: true, logy: true, title: "Extraction time against RMS vertex error (voxels), all fields and resolutions"}
tables:
  - name: accuracy
    title: RMS / max vertex distance to the exact surface (voxels) and extraction time (ms)
    columns:
      - {header: RMS voxels, column: err_$.rms_voxels}
      - {header: max voxels, column: err_$.max_voxels}
      - {header: triangles, column: $.triangles}
      - {header: extract ms, column: $.extract_ms}
    notes: "Vertex distance to the exact surface of each analytic field, in voxels (distance fields: exact;\nhydrogen, Marschner-Lobb: damped Newton projection). Linear interpolation along edges puts\nmarching-cubes vertices within a few thousandths to hundredths of a voxel of smooth surfaces.\nThe ambiguity options and MC33 move no edge vertex: on smooth fields they equal marching cubes,\nand on Marschner-Lobb (the standard reconstruction test signal, detail near the Nyquist limit, the\nhard case for every tiler) their interior vertices (loop centres, MC33 rings) raise the RMS error\nby about 15 %. Marching tetrahedra's face- and body-diagonal vertices are less accurate (1.5-2x\nthe RMS error) and it makes 2.4-3x the triangles. iso.fast is the fastest at equal accuracy. No shell here: its\ncaps lie on the border, off the surface.\n"
    rows:
      - {label: sphere 32^3 · marching cubes, where: {dataset: sphere, dataset.dims: "[32, 32, 32]"}, step: mc}
      - {label: sphere 32^3 · MC facial average, where: {dataset: sphere, dataset.dims: "[32, 32, 32]"}, step: mcf}
      - {label: sphere 32^3 · MC asymptotic decider, where: {dataset: sphere, dataset.dims: "[32, 32, 32]"}, step: mca}
      - {label: sphere 32^3 · tetrahedra (5), where: {dataset: sphere, dataset.dims: "[32, 32, 32]"}, step: mt5}
      - {label: sphere 32^3 · tetrahedra (6), where: {dataset: sphere, dataset.dims: "[32, 32, 32]"}, step: mt6}
      - {label: sphere 32^3 · MC33, where: {dataset: sphere, dataset.dims: "[32, 32, 32]"}, step: mc33}
      - {label: sphere 32^3 · iso.fast, where: {dataset: sphere, dataset.dims: "[32, 32, 32]"}, step: fast}
      - {label: sphere 32^3 · iso.fast (MC33), where: {dataset: sphere, dataset.dims: "[32, 32, 32]"}, step: fast33}
      - {label: sphere 64^3 · marching cubes, where: {dataset: sphere, dataset.dims: "[64, 64, 64]"}, step: mc}
      - {label: sphere 64^3 · MC facial average, where: {dataset: sphere, dataset.dims: "[64, 64, 64]"}, step: mcf}
      - {label: sphere 64^3 · MC asymptotic decider, where: {dataset: sphere, dataset.dims: "[64, 64, 64]"}, step: mca}
      - {label: sphere 64^3 · tetrahedra (5), where: {dataset: sphere, dataset.dims: "[64, 64, 64]"}, step: mt5}
      - {label: sphere 64^3 · tetrahedra (6), where: {dataset: sphere, dataset.dims: "[64, 64, 64]"}, step: mt6}
      - {label: sphere 64^3 · MC33, where: {dataset: sphere, dataset.dims: "[64, 64, 64]"}, step: mc33}
      - {label: sphere 64^3 · iso.fast, where: {dataset: sphere, dataset.dims: "[64, 64, 64]"}, step: fast}
      - {label: sphere 64^3 · iso.fast (MC33), where: {dataset: sphere, dataset.dims: "[64, 64, 64]"}, step: fast33}
      - {label: sphere 128^3 · marching cubes, where: {dataset: sphere, dataset.dims: "[128, 128, 128]"}, step: mc}
      - {label: sphere 128^3 · MC facial average, where: {dataset: sphere, dataset.dims: "[128, 128, 128]"}, step: mcf}
      - {label: sphere 128^3 · MC asymptotic decider, where: {dataset: sphere, dataset.dims: "[128, 128, 128]"}, step: mca}
      - {label: sphere 128^3 · tetrahedra (5), where: {dataset: sphere, dataset.dims: "[128, 128, 128]"}, step: mt5}
      - {label: sphere 128^3 · tetrahedra (6), where: {dataset: sphere, dataset.dims: "[128, 128, 128]"}, step: mt6}
      - {label: sphere 128^3 · MC33, where: {dataset: sphere, dataset.dims: "[128, 128, 128]"}, step: mc33}
      - {label: sphere 128^3 · iso.fast, where: {dataset: sphere, dataset.dims: "[128, 128, 128]"}, step: fast}
      - {label: sphere 128^3 · iso.fast (MC33), where: {dataset: sphere, dataset.dims: "[128, 128, 128]"}, step: fast33}
      - {label: torus 32^3 · marching cubes, where: {dataset: torus, dataset.dims: "[32, 32, 32]"}, step: mc}
      - {label: torus 32^3 · MC facial average, where: {dataset: torus, dataset.dims: "[32, 32, 32]"}, step: mcf}
      - {label: torus 32^3 · MC asymptotic decider, where: {dataset: torus, dataset.dims: "[32, 32, 32]"}, step: mca}
      - {label: torus 32^3 · tetrahedra (5), where: {dataset: torus, dataset.dims: "[32, 32, 32]"}, step: mt5}
      - {label: torus 32^3 · tetrahedra (6), where: {dataset: torus, dataset.dims: "[32, 32, 32]"}, step: mt6}
      - {label: torus 32^3 · MC33, where: {dataset: torus, dataset.dims: "[32, 32, 32]"}, step: mc33}
      - {label: torus 32^3 · iso.fast, where: {dataset: torus, dataset.dims: "[32, 32, 32]"}, step: fast}
      - {label: torus 32^3 · iso.fast (MC33), where: {dataset: torus, dataset.dims: "[32, 32, 32]"}, step: fast33}
      - {label: torus 64^3 · marching cubes, where: {dataset: torus, dataset.dims: "[64, 64, 64]"}, step: mc}
      - {label: torus 64^3 · MC facial average, where: {dataset: torus, dataset.dims: "[64, 64, 64]"}, step: mcf}
      - {label: torus 64^3 · MC asymptotic decider, where: {dataset: torus, dataset.dims: "[64, 64, 64]"}, step: mca}
      - {label: torus 64^3 · tetrahedra (5), where: {dataset: torus, dataset.dims: "[64, 64, 64]"}, step: mt5}
      - {label: torus 64^3 · tetrahedra (6), where: {dataset: torus, dataset.dims: "[64, 64, 64]"}, step: mt6}
      - {label: torus 64^3 · MC33, where: {dataset: torus, dataset.dims: "[64, 64, 64]"}, step: mc33}
      - {label: torus 64^3 · iso.fast, where: {dataset: torus, dataset.dims: "[64, 64, 64]"}, step: fast}
      - {label: torus 64^3 · iso.fast (MC33), where: {dataset: torus, dataset.dims: "[64, 64, 64]"}, step: fast33}
      - {label: torus 128^3 · marching cubes, where: {dataset: torus, dataset.dims: "[128, 128, 128]"}, step: mc}
      - {label: torus 128^3 · MC facial average, where: {dataset: torus, dataset.dims: "[128, 128, 128]"}, step: mcf}
      - {label: torus 128^3 · MC asymptotic decider, where: {dataset: torus, dataset.dims: "[128, 128, 128]"}, step: mca}
      - {label: torus 128^3 · tetrahedra (5), where: {dataset: torus, dataset.dims: "[128, 128, 128]"}, step: mt5}
      - {label: torus 128^3 · tetrahedra (6), where: {dataset: torus, dataset.dims: "[128, 128, 128]"}, step: mt6}
      - {label: torus 128^3 · MC33, where: {dataset: torus, dataset.dims: "[128, 128, 128]"}, step: mc33}
      - {label: torus 128^3 · iso.fast, where: {dataset: torus, dataset.dims: "[128, 128, 128]"}, step: fast}
      - {label: torus 128^3 · iso.fast (MC33), where: {dataset: torus, dataset.dims: "[128, 128, 128]"}, step: fast33}
      - {label: hydrogen 32^3 · marching cubes, where: {dataset: hydrogen, dataset.dims: "[32, 32, 32]"}, step: mc}
      - {label: hydrogen 32^3 · MC facial average, where: {dataset: hydrogen, dataset.dims: "[32, 32, 32]"}, step: mcf}
      - {label: hydrogen 32^3 · MC asymptotic decider, where: {dataset: hydrogen, dataset.dims: "[32, 32, 32]"}, step: mca}
      - {label: hydrogen 32^3 · tetrahedra (5), where: {dataset: hydrogen, dataset.dims: "[32, 32, 32]"}, step: mt5}
      - {label: hydrogen 32^3 · tetrahedra (6), where: {dataset: hydrogen, dataset.dims: "[32, 32, 32]"}, step: mt6}
      - {label: hydrogen 32^3 · MC33, where: {dataset: hydrogen, dataset.dims: "[32, 32, 32]"}, step: mc33}
      - {label: hydrogen 32^3 · iso.fast, where: {dataset: hydrogen, dataset.dims: "[32, 32, 32]"}, step: fast}
      - {label: hydrogen 32^3 · iso.fast (MC33), where: {dataset: hydrogen, dataset.dims: "[32, 32, 32]"}, step: fast33}
      - {label: hydrogen 64^3 · marching cubes, where: {dataset: hydrogen, dataset.dims: "[64, 64, 64]"}, step: mc}
      - {label: hydrogen 64^3 · MC facial average, where: {dataset: hydrogen, dataset.dims: "[64, 64, 64]"}, step: mcf}
      - {label: hydrogen 64^3 · MC asymptotic decider, where: {dataset: hydrogen, dataset.dims: "[64, 64, 64]"}, step: mca}
      - {label: hydrogen 64^3 · tetrahedra (5), where: {dataset: hydrogen, dataset.dims: "[64, 64, 64]"}, step: mt5}
      - {label: hydrogen 64^3 · tetrahedra (6), where: {dataset: hydrogen, dataset.dims: "[64, 64, 64]"}, step: mt6}
      - {label: hydrogen 64^3 · MC33, where: {dataset: hydrogen, dataset.dims: "[64, 64, 64]"}, step: mc33}
      - {label: hydrogen 64^3 · iso.fast, where: {dataset: hydrogen, dataset.dims: "[64, 64, 64]"}, step: fast}
      - {label: hydrogen 64^3 · iso.fast (MC33), where: {dataset: hydrogen, dataset.dims: "[64, 64, 64]"}, step: fast33}
      - {label: hydrogen 128^3 · marching cubes, where: {dataset: hydrogen, dataset.dims: "[128, 128, 128]"}, step: mc}
      - {label: hydrogen 128^3 · MC facial average, where: {dataset: hydrogen, dataset.dims: "[128, 128, 128]"}, step: mcf}
      - {label: hydrogen 128^3 · MC asymptotic decider, where: {dataset: hydrogen, dataset.dims: "[128, 128, 128]"}, step: mca}
      - {label: hydrogen 128^3 · tetrahedra (5), where: {dataset: hydrogen, dataset.dims: "[128, 128, 128]"}, step: mt5}
      - {label: hydrogen 128^3 · tetrahedra (6), where: {dataset: hydrogen, dataset.dims: "[128, 128, 128]"}, step: mt6}
      - {label: hydrogen 128^3 · MC33, where: {dataset: hydrogen, dataset.dims: "[128, 128, 128]"}, step: mc33}
      - {label: hydrogen 128^3 · iso.fast, where: {dataset: hydrogen, dataset.dims: "[128, 128, 128]"}, step: fast}
      - {label: hydrogen 128^3 · iso.fast (MC33), where: {dataset: hydrogen, dataset.dims: "[128, 128, 128]"}, step: fast33}
      - {label: marschner_lobb 32^3 · marching cubes, where: {dataset: marschner_lobb, dataset.dims: "[32, 32, 32]"}, step: mc}
      - {label: marschner_lobb 32^3 · MC facial average, where: {dataset: marschner_lobb, dataset.dims: "[32, 32, 32]"}, step: mcf}
      - {label: marschner_lobb 32^3 · MC asymptotic decider, where: {dataset: marschner_lobb, dataset.dims: "[32, 32, 32]"}, step: mca}
      - {label: marschner_lobb 32^3 · tetrahedra (5), where: {dataset: marschner_lobb, dataset.dims: "[32, 32, 32]"}, step: mt5}
      - {label: marschner_lobb 32^3 · tetrahedra (6), where: {dataset: marschner_lobb, dataset.dims: "[32, 32, 32]"}, step: mt6}
      - {label: marschner_lobb 32^3 · MC33, where: {dataset: marschner_lobb, dataset.dims: "[32, 32, 32]"}, step: mc33}
      - {label: marschner_lobb 32^3 · iso.fast, where: {dataset: marschner_lobb, dataset.dims: "[32, 32, 32]"}, step: fast}
      - {label: marschner_lobb 32^3 · iso.fast (MC33), where: {dataset: marschner_lobb, dataset.dims: "[32, 32, 32]"}, step: fast33}
      - {label: marschner_lobb 64^3 · marching cubes, where: {dataset: marschner_lobb, dataset.dims: "[64, 64, 64]"}, step: mc}
      - {label: marschner_lobb 64^3 · MC facial average, where: {dataset: marschner_lobb, dataset.dims: "[64, 64, 64]"}, step: mcf}
      - {label: marschner_lobb 64^3 · MC asymptotic decider, where: {dataset: marschner_lobb, dataset.dims: "[64, 64, 64]"}, step: mca}
      - {label: marschner_lobb 64^3 · tetrahedra (5), where: {dataset: marschner_lobb, dataset.dims: "[64, 64, 64]"}, step: mt5}
      - {label: marschner_lobb 64^3 · tetrahedra (6), where: {dataset: marschner_lobb, dataset.dims: "[64, 64, 64]"}, step: mt6}
      - {label: marschner_lobb 64^3 · MC33, where: {dataset: marschner_lobb, dataset.dims: "[64, 64, 64]"}, step: mc33}
      - {label: marschner_lobb 64^3 · iso.fast, where: {dataset: marschner_lobb, dataset.dims: "[64, 64, 64]"}, step: fast}
      - {label: marschner_lobb 64^3 · iso.fast (MC33), where: {dataset: marschner_lobb, dataset.dims: "[64, 64, 64]"}, step: fast33}
      - {label: marschner_lobb 128^3 · marching cubes, where: {dataset: marschner_lobb, dataset.dims: "[128, 128, 128]"}, step: mc}
      - {label: marschner_lobb 128^3 · MC facial average, where: {dataset: marschner_lobb, dataset.dims: "[128, 128, 128]"}, step: mcf}
      - {label: marschner_lobb 128^3 · MC asymptotic decider, where: {dataset: marschner_lobb, dataset.dims: "[128, 128, 128]"}, step: mca}
      - {label: marschner_lobb 128^3 · tetrahedra (5), where: {dataset: marschner_lobb, dataset.dims: "[128, 128, 128]"}, step: mt5}
      - {label: marschner_lobb 128^3 · tetrahedra (6), where: {dataset: marschner_lobb, dataset.dims: "[128, 128, 128]"}, step: mt6}
      - {label: marschner_lobb 128^3 · MC33, where: {dataset: marschner_lobb, dataset.dims: "[128, 128, 128]"}, step: mc33}
      - {label: marschner_lobb 128^3 · iso.fast, where: {dataset: marschner_lobb, dataset.dims: "[128, 128, 128]"}, step: fast}
      - {label: marschner_lobb 128^3 · iso.fast (MC33), where: {dataset: marschner_lobb, dataset.dims: "[128, 128, 128]"}, step: fast33}
quick:
  repeats: *3
  warmups: *4
  sweep.grid.dataset.dims: *1
