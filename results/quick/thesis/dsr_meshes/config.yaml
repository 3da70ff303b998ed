# voxlab: effective config (after quick: and --set) of configs/thesis/dsr_meshes.yaml
experiment: thesis/dsr_meshes
title: DSR on voxelised meshes against Embree hits on the mesh
datasets:
  bunny: {stage: source.mesh, params: {path: ../shared/data/meshes/bunny_lowres.obj}}
  cow: {stage: source.mesh, params: {path: ../shared/data/meshes/cow.off}}
  femur: {stage: source.mesh, params: {path: ../shared/data/meshes/femur.off}}
  torus3: {stage: source.mesh, params: {path: ../shared/data/meshes/3torus.off}}
steps:
  - {stage: vox.distance, label: sdf, params: {resolution: &1 32, triangles: binned}, inputs: {mesh: dataset}}
  - {stage: dsr.render, label: dsr, params: {threshold: 0, view: [60, 20, 0], width: &2 96, height: &3 96}, inputs: {volume: sdf.volume}}
  - {stage: dsr.render, label: dsrx, params: {threshold: 0, view: [60, 20, 0], width: &4 96, height: &5 96, intersection: exact}, inputs: {volume: sdf.volume}}
  - {stage: shade.grey26, label: g26, params: {threshold: 0, view: [60, 20, 0], width: &6 96, height: &7 96}, inputs: {volume: sdf.volume}}
  - {stage: metric.surface_image, label: err_dsr, inputs: {geometry: dsr.geometry, mesh: dataset}, params: {truth: mesh}}
  - {stage: metric.surface_image, label: err_dsrx, inputs: {geometry: dsrx.geometry, mesh: dataset}, params: {truth: mesh}}
  - {stage: metric.surface_image, label: err_g26, inputs: {geometry: g26.geometry, mesh: dataset}, params: {truth: mesh}}
sweep:
  grid:
    sdf.resolution:
      - *1
repeats: &8 1
outputs:
  meshes: false
  images: true
  chart:
    - {name: chart, x: [dsr.render_ms, dsrx.render_ms, g26.render_ms], y: [err_dsr.depth_mean_voxels, err_dsrx.depth_mean_voxels, err_g26.depth_mean_voxels], labels: ["DSR, eq. 4.14", "DSR, exact root", "grey-level gradient, 26 neighbours"], logx: true, logy: true, title: Render time against mean hit-distance error (voxels) on voxelised meshes}
tables:
  - name: dsr_meshes
    title: Voxelised meshes rendered by DSR and by the 26-neighbour voxel method, against Embree on the mesh
    columns:
      - {header: depth mean (voxels), column: err_$.depth_mean_voxels}
      - {header: depth max, column: err_$.depth_max_voxels}
      - {header: normal mean (deg), column: err_$.normal_mean_deg}
      - {header: holes, column: err_$.holes}
      - {header: false hits, column: err_$.false_hits}
      - {header: render ms, column: $.render_ms}
    notes: "The meshes are voxelised by `vox.distance` (winding-number signs, narrow band, binned triangles) on a\ngrid of 64 or 128 voxels along their longest side; every renderer draws the zero surface of that\nvolume, and `metric.surface_image` (truth: mesh) compares each pixel with Embree's hit on the source\nmesh along the same ray. `voxlab run configs/thesis/dsr_meshes.yaml` regenerates the table.\n\n- DSR is the most accurate here too: its mean hit-distance error is 3-21x lower than the best voxel\n  shading method's on the smooth meshes (0.03-0.15 voxel against 0.43-0.63) and 1.7-1.9x on the\n  all-crease 3-torus, its mean normal error 25-41 % smaller, and it draws at most one false hit per\n  image (the voxel method: 113-433).\n- Where it fails: DSR leaves holes (38-324 pixels of 65,536) where a silhouette is thinner than the\n  grid can hold - the trilinear surface of the sampled distance rounds off sharp creases and thin\n  parts (the 46-triangle 3-torus has nothing but creases, so its error stays at 0.4 voxel at both\n  resolutions). The voxel method fills those pixels with its blocky surface, which is why it has\n  fewer holes and many false hits. The large maxima are silhouette pixels where the ray grazes past\n  the rounded crease and hits a farther part of the surface.\n- Exact root against eq. 4.14: within a few per cent of each other, in both directions - against the\n  mesh, the volume's reconstruction dominates the error, as on the analytic fields (dsr_accuracy).\n"
    rows:
      - {label: "bunny_lowres (3,674 triangles) · 64^3 · DSR, eq. 4.14", where: {dataset: bunny, sdf.resolution: 64}, step: dsr}
      - {label: "bunny_lowres (3,674 triangles) · 64^3 · DSR, exact root", where: {dataset: bunny, sdf.resolution: 64}, step: dsrx}
      - {label: "bunny_lowres (3,674 triangles) · 64^3 · grey-level gradient, 26 neighbours", where: {dataset: bunny, sdf.resolution: 64}, step: g26}
      - {label: "cow (5,804) · 64^3 · DSR, eq. 4.14", where: {dataset: cow, sdf.resolution: 64}, step: dsr}
      - {label: "cow (5,804) · 64^3 · DSR, exact root", where: {dataset: cow, sdf.resolution: 64}, step: dsrx}
      - {label: "cow (5,804) · 64^3 · grey-level gradient, 26 neighbours", where: {dataset: cow, sdf.resolution: 64}, step: g26}
      - {label: "femur (7,798, genus 2) · 64^3 · DSR, eq. 4.14", where: {dataset: femur, sdf.resolution: 64}, step: dsr}
      - {label: "femur (7,798, genus 2) · 64^3 · DSR, exact root", where: {dataset: femur, sdf.resolution: 64}, step: dsrx}
      - {label: "femur (7,798, genus 2) · 64^3 · grey-level gradient, 26 neighbours", where: {dataset: femur, sdf.resolution: 64}, step: g26}
      - {label: "3torus (46, genus 3) · 64^3 · DSR, eq. 4.14", where: {dataset: torus3, sdf.resolution: 64}, step: dsr}
      - {label: "3torus (46, genus 3) · 64^3 · DSR, exact root", where: {dataset: torus3, sdf.resolution: 64}, step: dsrx}
      - {label: "3torus (46, genus 3) · 64^3 · grey-level gradient, 26 neighbours", where: {dataset: torus3, sdf.resolution: 64}, step: g26}
      - {label: "bunny_lowres (3,674 triangles) · 128^3 · DSR, eq. 4.14", where: {dataset: bunny, sdf.resolution: 128}, step: dsr}
      - {label: "bunny_lowres (3,674 triangles) · 128^3 · DSR, exact root", where: {dataset: bunny, sdf.resolution: 128}, step: dsrx}
      - {label: "bunny_lowres (3,674 triangles) · 128^3 · grey-level gradient, 26 neighbours", where: {dataset: bunny, sdf.resolution: 128}, step: g26}
      - {label: "cow (5,804) · 128^3 · DSR, eq. 4.14", where: {dataset: cow, sdf.resolution: 128}, step: dsr}
      - {label: "cow (5,804) · 128^3 · DSR, exact root", where: {dataset: cow, sdf.resolution: 128}, step: dsrx}
      - {label: "cow (5,804) · 128^3 · grey-level gradient, 26 neighbours", where: {dataset: cow, sdf.resolution: 128}, step: g26}
      - {label: "femur (7,798, genus 2) · 128^3 · DSR, eq. 4.14", where: {dataset: femur, sdf.resolution: 128}, step: dsr}
      - {label: "femur (7,798, genus 2) · 128^3 · DSR, exact root", where: {dataset: femur, sdf.resolution: 128}, step: dsrx}
      - {label: "femur (7,798, genus 2) · 128^3 · grey-level gradient, 26 neighbours", where: {dataset: femur, sdf.resolution: 128}, step: g26}
      - {label: "3torus (46, genus 3) · 128^3 · DSR, eq. 4.14", where: {dataset: torus3, sdf.resolution: 128}, step: dsr}
      - {label: "3torus (46, genus 3) · 128^3 · DSR, exact root", where: {dataset: torus3, sdf.resolution: 128}, step: dsrx}
      - {label: "3torus (46, genus 3) · 128^3 · grey-level gradient, 26 neighbours", where: {dataset: torus3, sdf.resolution: 128}, step: g26}
quick: {repeats: *8, sdf.resolution: *1, dsr.width: *2, dsr.height: *3, dsrx.width: *4, dsrx.height: *5, g26.width: *6, g26.height: *7}
