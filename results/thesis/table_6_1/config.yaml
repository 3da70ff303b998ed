# voxlab: effective config (after quick: and --set) of configs/thesis/table_6_1.yaml
experiment: thesis/table_6_1
title: "Table 6.1: surface construction from contour data"
datasets:
  1to2: {stage: contour.synthetic, params: {case: 1to2}}
  1to2_complex: {stage: contour.synthetic, params: {case: 1to2_complex}}
  1to4: {stage: contour.synthetic, params: {case: 1to4}}
  3to5: {stage: contour.synthetic, params: {case: 3to5}}
  1_2_3: {stage: contour.synthetic, params: {case: 1_2_3}}
  s_to_o: {stage: contour.synthetic, params: {case: s_to_o}}
  c_hulls: {stage: contour.synthetic, params: {case: c_hulls}}
  spiral: {stage: contour.synthetic, params: {case: spiral}}
  offset: {stage: contour.synthetic, params: {case: offset}}
  overlap: {stage: contour.synthetic, params: {case: overlap}}
  interior: {stage: contour.synthetic, params: {case: interior}}
steps:
  - {stage: contour.field, label: naive, params: {grid: [50, 50], extent: [0, 0, 200, 200], narrow_band: false, sectors: 0, vdb: false}}
  - {stage: contour.field, label: field, params: {grid: [50, 50], extent: [0, 0, 200, 200]}}
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}, inputs: {volume: field}}
  - {stage: contour.field, label: field_open, params: {grid: [50, 50], extent: [0, 0, 200, 200], caps: none, vdb: false}}
  - {stage: iso.marching_cubes, label: mc_open, params: {threshold: 0}, inputs: {volume: field_open}}
  - {stage: metric.mesh_topology, label: topo, inputs: {mesh: mc}}
  - {stage: metric.contour_fidelity, label: fid, inputs: {mesh: mc, contours: dataset}}
  - {stage: metric.mesh_render, label: img, inputs: {mesh: mc}, params: {view: [-70, 0, 30], width: 300, height: 300, zoom: 1.2}}
sweep:
  zip:
    dataset: [1to2, 1to2_complex, 1to4, 3to5, 1_2_3, s_to_o, c_hulls, spiral, offset, overlap, interior]
    naive.grid: &1 [[50, 50], [50, 50], [50, 50], [60, 60], [50, 50], [50, 50], [50, 50], [60, 60], [50, 50], [50, 50], [65, 65]]
    naive.extent: &2 [[0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 240, 240], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 240, 240], [0, 0, 200, 200], [0, 0, 200, 200], [0, 0, 260, 260]]
    field.grid: *1
    field.extent: *2
    field_open.grid: *1
    field_open.extent: *2
repeats: 5
warmups: 1
outputs:
  meshes: false
  images: true
  chart:
    - {name: chart, x: field.volume_ms, y: fid.max, series: dataset, logx: true, logy: false, title: Volume construction time against contour fidelity (max distance of the cut to the input contour)}
tables:
  - name: table_6_1
    title: "Thesis Table 6.1 regenerated: contour reconstruction (triangles; seconds)"
    notes: "What still holds of §6.11-6.12 on today's machine (2 vCPUs; `voxlab run configs/thesis/table_6_1.yaml`):\n\n- The method reconstructs every case without correspondence, user intervention or special tiling:\n  all eleven surfaces are watertight, consistently oriented, and have the topology the figures show\n  (CI asserts it): one component of genus 0 for the branchings 1->2, 1->4 and 3->5, S->O, the\n  convex hulls and the spiral; genus 1 for 1-2-3 (the middle contour of the top slice bridges the\n  two below, and the surface tiles around the hole, as §6.11 says); two objects for the offset\n  contours that do not overlap, one tube for those that do; and an outer surface with an interior\n  cavity for the nested contour (Figure 6.15: the even-odd rule makes the inner contour a hole).\n- \"Computationally inexpensive\": volume construction takes 0.5-4 ms per case (the thesis's DEC\n  Alpha 0.13-1.08 s, some 150-900x slower), surface construction 0.1-0.7 ms.\n- The narrow band (eq. 6.4) plus the sectors cut the distance computations by 13-37x against the\n  naive all-segments field (the \"distances (naive)\" column), and both leave the surface unchanged\n  (tested bit for bit: positions, normals and triangles).\n- Triangle counts: with open ends (no caps, the `triangles, open ends` rows) ours are within 10 % of\n  the published counts for 1 to 2, C-hulls, spiral and overlap, and within a factor of two\n  elsewhere except 3 to 5 (892 against 2892: the thesis's shapes are not given, and our five small\n  circles have short outlines), which suggests the thesis counted the surface between its slices. Our default closes the ends with a\n  dome half a slice gap beyond the outermost contours (`caps: half`), which adds the cap triangles\n  (`triangles, closed by caps`). The slice gap is not given in the thesis; ours is 0.2 x the contour\n  resolution (40 units), which changes the shapes' height but not the triangle counts.\n- Where it fails (\"fidelity max\", the largest distance between the surface's cut at an input plane\n  and the input contour): features below the grid's resolution are lost. The complex interface's\n  6-unit zig-zag channel is narrower than the 4.1-unit grid can separate, so the two contours of\n  that slice merge (10.2 units); the slab of the convex-hull case is 12 units thick and its corners,\n  like the spiral's 12-unit band, are rounded off (2-4 units). Elsewhere the cut lies within\n  0.13-0.5 units (0.03-0.12 cells) of the input contour.\n- The torso and lung rows (Figures 6.16-6.17) need the thesis's MRI contours, which are not\n  available; the RT Structure Set reader (`contour.rtstruct`) and configs/examples/contours.yaml\n  take such data, and configs/thesis/contour_phantoms.yaml measures accuracy on known solids.\n"
    rows:
      - {label: "6.10(a) 1 to 2 (200x200, 2 slices, grid 50x50) · triangles, open ends", where: {dataset: 1to2}, column: mc_open.triangles, published: 531, unit: triangles}
      - {label: "6.10(a) 1 to 2 (200x200, 2 slices, grid 50x50) · triangles, closed by caps", where: {dataset: 1to2}, column: mc.triangles, unit: triangles}
      - {label: "6.10(a) 1 to 2 (200x200, 2 slices, grid 50x50) · volume construction s", where: {dataset: 1to2}, column: field.volume_ms, published: 0.133, scale: 0.001, unit: s}
      - {label: "6.10(a) 1 to 2 (200x200, 2 slices, grid 50x50) · surface construction s", where: {dataset: 1to2}, column: mc.extract_ms, published: 0.02, scale: 0.001, unit: s}
      - {label: "6.10(b) 1 to 2 (complex interface) (200x200, 2 slices, grid 50x50) · triangles, open ends", where: {dataset: 1to2_complex}, column: mc_open.triangles, published: 694, unit: triangles}
      - {label: "6.10(b) 1 to 2 (complex interface) (200x200, 2 slices, grid 50x50) · triangles, closed by caps", where: {dataset: 1to2_complex}, column: mc.triangles, unit: triangles}
      - {label: "6.10(b) 1 to 2 (complex interface) (200x200, 2 slices, grid 50x50) · volume construction s", where: {dataset: 1to2_complex}, column: field.volume_ms, published: 0.183, scale: 0.001, unit: s}
      - {label: "6.10(b) 1 to 2 (complex interface) (200x200, 2 slices, grid 50x50) · surface construction s", where: {dataset: 1to2_complex}, column: mc.extract_ms, published: 0.03, scale: 0.001, unit: s}
      - {label: "6.11(a) 1 to 4 (200x200, 2 slices, grid 50x50) · triangles, open ends", where: {dataset: 1to4}, column: mc_open.triangles, published: 630, unit: triangles}
      - {label: "6.11(a) 1 to 4 (200x200, 2 slices, grid 50x50) · triangles, closed by caps", where: {dataset: 1to4}, column: mc.triangles, unit: triangles}
      - {label: "6.11(a) 1 to 4 (200x200, 2 slices, grid 50x50) · volume construction s", where: {dataset: 1to4}, column: field.volume_ms, published: 0.133, scale: 0.001, unit: s}
      - {label: "6.11(a) 1 to 4 (200x200, 2 slices, grid 50x50) · surface construction s", where: {dataset: 1to4}, column: mc.extract_ms, published: 0.02, scale: 0.001, unit: s}
      - {label: "6.11(b) 3 to 5 (240x240, 2 slices, grid 60x60) · triangles, open ends", where: {dataset: 3to5}, column: mc_open.triangles, published: 2892, unit: triangles}
      - {label: "6.11(b) 3 to 5 (240x240, 2 slices, grid 60x60) · triangles, closed by caps", where: {dataset: 3to5}, column: mc.triangles, unit: triangles}
      - {label: "6.11(b) 3 to 5 (240x240, 2 slices, grid 60x60) · volume construction s", where: {dataset: 3to5}, column: field.volume_ms, published: 1.0, scale: 0.001, unit: s}
      - {label: "6.11(b) 3 to 5 (240x240, 2 slices, grid 60x60) · surface construction s", where: {dataset: 3to5}, column: mc.extract_ms, published: 0.07, scale: 0.001, unit: s}
      - {label: "6.12(a) 1-2-3 (200x200, 3 slices, grid 50x50) · triangles, open ends", where: {dataset: 1_2_3}, column: mc_open.triangles, published: 889, unit: triangles}
      - {label: "6.12(a) 1-2-3 (200x200, 3 slices, grid 50x50) · triangles, closed by caps", where: {dataset: 1_2_3}, column: mc.triangles, unit: triangles}
      - {label: "6.12(a) 1-2-3 (200x200, 3 slices, grid 50x50) · volume construction s", where: {dataset: 1_2_3}, column: field.volume_ms, published: 0.15, scale: 0.001, unit: s}
      - {label: "6.12(a) 1-2-3 (200x200, 3 slices, grid 50x50) · surface construction s", where: {dataset: 1_2_3}, column: mc.extract_ms, published: 0.02, scale: 0.001, unit: s}
      - {label: "6.12(b) S to O (200x200, 2 slices, grid 50x50) · triangles, open ends", where: {dataset: s_to_o}, column: mc_open.triangles, published: 770, unit: triangles}
      - {label: "6.12(b) S to O (200x200, 2 slices, grid 50x50) · triangles, closed by caps", where: {dataset: s_to_o}, column: mc.triangles, unit: triangles}
      - {label: "6.12(b) S to O (200x200, 2 slices, grid 50x50) · volume construction s", where: {dataset: s_to_o}, column: field.volume_ms, published: 0.2, scale: 0.001, unit: s}
      - {label: "6.12(b) S to O (200x200, 2 slices, grid 50x50) · surface construction s", where: {dataset: s_to_o}, column: mc.extract_ms, published: 0.02, scale: 0.001, unit: s}
      - {label: "6.13(a) C-hulls (slab, square, triangle, circle) (200x200, 4 slices, grid 50x50) · triangles, open ends", where: {dataset: c_hulls}, column: mc_open.triangles, published: 2332, unit: triangles}
      - {label: "6.13(a) C-hulls (slab, square, triangle, circle) (200x200, 4 slices, grid 50x50) · triangles, closed by caps", where: {dataset: c_hulls}, column: mc.triangles, unit: triangles}
      - {label: "6.13(a) C-hulls (slab, square, triangle, circle) (200x200, 4 slices, grid 50x50) · volume construction s", where: {dataset: c_hulls}, column: field.volume_ms, published: 0.3, scale: 0.001, unit: s}
      - {label: "6.13(a) C-hulls (slab, square, triangle, circle) (200x200, 4 slices, grid 50x50) · surface construction s", where: {dataset: c_hulls}, column: mc.extract_ms, published: 0.05, scale: 0.001, unit: s}
      - {label: "6.13(b) Spiral to circle (240x240, 2 slices, grid 60x60) · triangles, open ends", where: {dataset: spiral}, column: mc_open.triangles, published: 2188, unit: triangles}
      - {label: "6.13(b) Spiral to circle (240x240, 2 slices, grid 60x60) · triangles, closed by caps", where: {dataset: spiral}, column: mc.triangles, unit: triangles}
      - {label: "6.13(b) Spiral to circle (240x240, 2 slices, grid 60x60) · volume construction s", where: {dataset: spiral}, column: field.volume_ms, published: 1.05, scale: 0.001, unit: s}
      - {label: "6.13(b) Spiral to circle (240x240, 2 slices, grid 60x60) · surface construction s", where: {dataset: spiral}, column: mc.extract_ms, published: 0.05, scale: 0.001, unit: s}
      - {label: "6.14(a) Offset (no overlap) (200x200, 2 slices, grid 50x50) · triangles, open ends", where: {dataset: offset}, column: mc_open.triangles, published: 1312, unit: triangles}
      - {label: "6.14(a) Offset (no overlap) (200x200, 2 slices, grid 50x50) · triangles, closed by caps", where: {dataset: offset}, column: mc.triangles, unit: triangles}
      - {label: "6.14(a) Offset (no overlap) (200x200, 2 slices, grid 50x50) · volume construction s", where: {dataset: offset}, column: field.volume_ms, published: 0.217, scale: 0.001, unit: s}
      - {label: "6.14(a) Offset (no overlap) (200x200, 2 slices, grid 50x50) · surface construction s", where: {dataset: offset}, column: mc.extract_ms, published: 0.03, scale: 0.001, unit: s}
      - {label: "6.14(b) Overlap (200x200, 2 slices, grid 50x50) · triangles, open ends", where: {dataset: overlap}, column: mc_open.triangles, published: 774, unit: triangles}
      - {label: "6.14(b) Overlap (200x200, 2 slices, grid 50x50) · triangles, closed by caps", where: {dataset: overlap}, column: mc.triangles, unit: triangles}
      - {label: "6.14(b) Overlap (200x200, 2 slices, grid 50x50) · volume construction s", where: {dataset: overlap}, column: field.volume_ms, published: 0.133, scale: 0.001, unit: s}
      - {label: "6.14(b) Overlap (200x200, 2 slices, grid 50x50) · surface construction s", where: {dataset: overlap}, column: mc.extract_ms, published: 0.02, scale: 0.001, unit: s}
      - {label: "6.15 Interior contour (260x260, 4 slices, grid 65x65) · triangles, open ends", where: {dataset: interior}, column: mc_open.triangles, published: 3768, unit: triangles}
      - {label: "6.15 Interior contour (260x260, 4 slices, grid 65x65) · triangles, closed by caps", where: {dataset: interior}, column: mc.triangles, unit: triangles}
      - {label: "6.15 Interior contour (260x260, 4 slices, grid 65x65) · volume construction s", where: {dataset: interior}, column: field.volume_ms, published: 1.083, scale: 0.001, unit: s}
      - {label: "6.15 Interior contour (260x260, 4 slices, grid 65x65) · surface construction s", where: {dataset: interior}, column: mc.extract_ms, published: 0.1, scale: 0.001, unit: s}
  - name: table_6_1_counters
    title: "Table 6.1 cases: work, topology and fidelity (deterministic; CI asserts the topology)"
    columns:
      - {header: segments, column: field.segments}
      - {header: distances (naive), column: naive.distance_computations}
      - {header: distances (band + sectors), column: field.distance_computations}
      - {header: "% voxels computed", column: field.percent_computed}
      - {header: watertight, column: topo.watertight}
      - {header: components, column: topo.components}
      - {header: genus, column: topo.genus}
      - {header: fidelity max, column: fid.max}
    rows:
      - {label: 6.10(a) 1 to 2, where: {dataset: 1to2}}
      - {label: 6.10(b) 1 to 2 (complex interface), where: {dataset: 1to2_complex}}
      - {label: 6.11(a) 1 to 4, where: {dataset: 1to4}}
      - {label: 6.11(b) 3 to 5, where: {dataset: 3to5}}
      - {label: 6.12(a) 1-2-3, where: {dataset: 1_2_3}}
      - {label: 6.12(b) S to O, where: {dataset: s_to_o}}
      - {label: "6.13(a) C-hulls (slab, square, triangle, circle)", where: {dataset: c_hulls}}
      - {label: 6.13(b) Spiral to circle, where: {dataset: spiral}}
      - {label: 6.14(a) Offset (no overlap), where: {dataset: offset}}
      - {label: 6.14(b) Overlap, where: {dataset: overlap}}
      - {label: 6.15 Interior contour, where: {dataset: interior}}
quick: {repeats: 1, warmups: 0}
