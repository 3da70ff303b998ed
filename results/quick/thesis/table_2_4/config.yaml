# voxlab: effective config (after quick: and --set) of configs/thesis/table_2_4.yaml
experiment: thesis/table_2_4
title: "Thesis Table 2.4: isosurface traversal methods"
datasets:
  ct12:
    stage: source.raw
    params: {path: ../../../shared/data/volumes/cthead/CThead.%d, dims: [256, 256, 113], type: uint16, endian: big, spacing: [1, 1, 2]}
  ct8: {stage: source.quantise, inputs: {volume: ct12}, params: {r: 0, s: 4080}}
  mri8: {stage: source.nifti, params: {path: ../../../shared/data/volumes/mni152_t1.nii.gz}}
  hydrogen_f: {stage: source.nrrd, params: {path: ../../../shared/data/volumes/hydrogen.nrrd}}
  hydrogen8: {stage: source.quantise, inputs: {volume: hydrogen_f}, params: {r: 0, s: 1}}
  lobster8: {stage: source.nrrd, params: {path: ../../../shared/data/volumes/neghip.nrrd}}
  cube_f: {stage: source.cube, params: {dims: &1 [40, 40, 40], half_size: &2 12}}
  cube8: {stage: source.quantise, inputs: {volume: cube_f}, params: {r: -40, s: 40}}
  sphere_f: {stage: source.sphere, params: {dims: &3 [40, 40, 40], radius: &4 16}}
  sphere8: {stage: source.quantise, inputs: {volume: sphere_f}, params: {r: -40, s: 40}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0, shell: true}}
  - {stage: iso.octree, label: oct, params: {threshold: 0, shell: true}}
  - {stage: iso.index, label: idx, params: {threshold: 0, shell: true, buckets: 256}}
  - {stage: iso.chain_of_cubes, label: chain, params: {threshold: 0, shell: true, seeds: ray}}
  - {stage: iso.fast, label: fast, params: {threshold: 0, shell: true}}
  - {stage: metric.mesh_topology, label: topo}
sweep:
  zip:
    dataset: [ct12, ct8, mri8, hydrogen8, lobster8, cube8, sphere8]
    mc.threshold: &5 [400, 25, 90, 128, 132, 128, 128]
    oct.threshold: *5
    idx.threshold: *5
    chain.threshold: *5
    fast.threshold: *5
repeats: &6 1
warmups: &7 0
outputs:
  meshes: false
  images: false
  chart: {x: fast.extract_ms, y: topo.boundary_edges, series: dataset}
tables:
  - name: table_2_4
    title: "Thesis Table 2.4 regenerated: isosurface traversal methods (seconds, MB)"
    notes: "Which of the thesis's conclusions (§2.6-2.7) hold on today's machine (2 vCPUs; timings on this VM\nvary by up to 2x between runs, so read ratios, not absolute times; `voxlab run\nconfigs/thesis/table_2_4.yaml` regenerates the table):\n\n- \"Marching cubes takes longer than all the other methods\": holds, but the margin has shrunk on the\n  large data sets. The thesis's DEC Alpha took 25-38 s per CThead/MRbrain surface; the same\n  brute-force traversal now takes about 0.05-0.07 s (some 400-500x faster), and the cell loop is\n  no longer the main cost: the shared tiling of the transverse cells (vertices, gradient normals,\n  triangles) is. On CThead the octree saves little per surface (between about 10 % and nothing in\n  our runs; the thesis measured 53 %); on the sparse data sets (hydrogen, cube, sphere) it still\n  saves 25-80 %.\n- \"The octree's pre-processing plus one surface costs about one marching cubes\": no longer true.\n  Building the BONO costs one to two marching cubes by itself, so the octree pays only\n  after several thresholds on CThead, and after 2-3 on the sparse data (\"for any more than one\n  isosurface extraction it is beneficial to use the octree\" holds only for sparse surfaces; see\n  results/thesis/threshold_sweep/).\n- \"The space required by the octree never exceeds the size of the data set\": holds (CThead 12 bit:\n  5.7 MB for 14.8 MB of data; the node counts equal the thesis's place[] formula, tested).\n- \"The index's pre-processing takes about double the octree's\": holds (about 2-3x).\n- \"The index is comparable in size to the octree\": does not hold here. voxlab stores one 32-bit\n  cell number per non-constant cell (CThead 8 bit: 22 MB against 3.7 MB for the octree; the thesis\n  reports 1.6 MB, a figure we cannot reproduce from its description - CT noise makes almost every\n  cell non-constant).\n- \"The index extracts faster than the octree, visiting exactly the transverse cells on 8-bit\n  data\": holds; full indexing gives candidates == transverse cells exactly (asserted in CI), and\n  its extraction is the fastest of the thesis's methods on every data set.\n- \"Chain of cubes is faster than marching cubes but slower than the octree and the index\" (cube,\n  sphere): holds.\n- Beyond the thesis, iso.fast (2 threads, row trimming, no pre-processing) is level with or faster\n  than the index query on the large data sets; on the tiny, sparse hydrogen volume the index and\n  octree queries win.\n- Stand-ins: MRbrain is not available (MNI152 T1, 8-bit, tau = 90, stands in for the 8-bit rows;\n  no 12-bit MR row can be run), neghip (tau = 132) stands in for the lobster. The thesis's cube and\n  sphere sizes are not stated; ours are 100^3 8-bit distance fields.\n"
    rows:
      - {label: CT head 12 bit · marching cubes · surface production s, where: {dataset: ct12}, column: mc.extract_ms, published: 28.6, scale: 0.001, unit: s}
      - {label: CT head 12 bit · octree · pre-processing s, where: {dataset: ct12}, column: oct.build_ms, published: 12.22, scale: 0.001, unit: s, baseline: CT head 12 bit · marching cubes · surface production s}
      - {label: CT head 12 bit · octree · surface production s, where: {dataset: ct12}, column: oct.extract_ms, published: 13.47, scale: 0.001, unit: s, baseline: CT head 12 bit · marching cubes · surface production s}
      - {label: CT head 12 bit · octree · space MB, where: {dataset: ct12}, column: oct.structure_bytes, published: 6.3, scale: 9.536743164e-07, unit: MB}
      - {label: CT head 12 bit · index · pre-processing s, where: {dataset: ct12}, column: idx.build_ms, scale: 0.001, unit: s, baseline: CT head 12 bit · marching cubes · surface production s}
      - {label: CT head 12 bit · index · surface production s, where: {dataset: ct12}, column: idx.extract_ms, scale: 0.001, unit: s, baseline: CT head 12 bit · marching cubes · surface production s}
      - {label: CT head 12 bit · index · space MB, where: {dataset: ct12}, column: idx.structure_bytes, scale: 9.536743164e-07, unit: MB}
      - {label: "CT head 12 bit · iso.fast (ours, beyond the thesis) · surface production s", where: {dataset: ct12}, column: fast.extract_ms, scale: 0.001, unit: s, baseline: CT head 12 bit · marching cubes · surface production s}
      - {label: CT head 8 bit · marching cubes · surface production s, where: {dataset: ct8}, column: mc.extract_ms, published: 25.45, scale: 0.001, unit: s}
      - {label: CT head 8 bit · octree · pre-processing s, where: {dataset: ct8}, column: oct.build_ms, published: 11.87, scale: 0.001, unit: s, baseline: CT head 8 bit · marching cubes · surface production s}
      - {label: CT head 8 bit · octree · surface production s, where: {dataset: ct8}, column: oct.extract_ms, published: 12.12, scale: 0.001, unit: s, baseline: CT head 8 bit · marching cubes · surface production s}
      - {label: CT head 8 bit · octree · space MB, where: {dataset: ct8}, column: oct.structure_bytes, published: 3.1, scale: 9.536743164e-07, unit: MB}
      - {label: CT head 8 bit · index · pre-processing s, where: {dataset: ct8}, column: idx.build_ms, published: 19.31, scale: 0.001, unit: s, baseline: CT head 8 bit · marching cubes · surface production s}
      - {label: CT head 8 bit · index · surface production s, where: {dataset: ct8}, column: idx.extract_ms, published: 11.68, scale: 0.001, unit: s, baseline: CT head 8 bit · marching cubes · surface production s}
      - {label: CT head 8 bit · index · space MB, where: {dataset: ct8}, column: idx.structure_bytes, published: 1.6, scale: 9.536743164e-07, unit: MB}
      - {label: "CT head 8 bit · iso.fast (ours, beyond the thesis) · surface production s", where: {dataset: ct8}, column: fast.extract_ms, scale: 0.001, unit: s, baseline: CT head 8 bit · marching cubes · surface production s}
      - {label: MR brain 12 bit · marching cubes · surface production s, where: {dataset: none}, column: mc.extract_ms, published: 38.32, scale: 0.001, unit: s}
      - {label: MR brain 12 bit · octree · pre-processing s, where: {dataset: none}, column: oct.build_ms, published: 11.85, scale: 0.001, unit: s, baseline: MR brain 12 bit · marching cubes · surface production s}
      - {label: MR brain 12 bit · octree · surface production s, where: {dataset: none}, column: oct.extract_ms, published: 23.53, scale: 0.001, unit: s, baseline: MR brain 12 bit · marching cubes · surface production s}
      - {label: MR brain 12 bit · octree · space MB, where: {dataset: none}, column: oct.structure_bytes, published: 6.1, scale: 9.536743164e-07, unit: MB}
      - {label: MR brain 8 bit (MNI152 T1 stands in) · marching cubes · surface production s, where: {dataset: mri8}, column: mc.extract_ms, published: 35.98, scale: 0.001, unit: s}
      - {label: MR brain 8 bit (MNI152 T1 stands in) · octree · pre-processing s, where: {dataset: mri8}, column: oct.build_ms, published: 11.32, scale: 0.001, unit: s, baseline: MR brain 8 bit (MNI152 T1 stands in) · marching cubes · surface production s}
      - {label: MR brain 8 bit (MNI152 T1 stands in) · octree · surface production s, where: {dataset: mri8}, column: oct.extract_ms, published: 23.98, scale: 0.001, unit: s, baseline: MR brain 8 bit (MNI152 T1 stands in) · marching cubes · surface production s}
      - {label: MR brain 8 bit (MNI152 T1 stands in) · octree · space MB, where: {dataset: mri8}, column: oct.structure_bytes, published: 3.0, scale: 9.536743164e-07, unit: MB}
      - {label: MR brain 8 bit (MNI152 T1 stands in) · index · pre-processing s, where: {dataset: mri8}, column: idx.build_ms, published: 22.18, scale: 0.001, unit: s, baseline: MR brain 8 bit (MNI152 T1 stands in) · marching cubes · surface production s}
      - {label: MR brain 8 bit (MNI152 T1 stands in) · index · surface production s, where: {dataset: mri8}, column: idx.extract_ms, published: 22.85, scale: 0.001, unit: s, baseline: MR brain 8 bit (MNI152 T1 stands in) · marching cubes · surface production s}
      - {label: MR brain 8 bit (MNI152 T1 stands in) · index · space MB, where: {dataset: mri8}, column: idx.structure_bytes, published: 3.6, scale: 9.536743164e-07, unit: MB}
      - {label: "MR brain 8 bit (MNI152 T1 stands in) · iso.fast (ours, beyond the thesis) · surface production s", where: {dataset: mri8}, column: fast.extract_ms, scale: 0.001, unit: s, baseline: MR brain 8 bit (MNI152 T1 stands in) · marching cubes · surface production s}
      - {label: Hydrogen · marching cubes · surface production s, where: {dataset: hydrogen8}, column: mc.extract_ms, published: 0.75, scale: 0.001, unit: s}
      - {label: Hydrogen · octree · pre-processing s, where: {dataset: hydrogen8}, column: oct.build_ms, published: 0.43, scale: 0.001, unit: s, baseline: Hydrogen · marching cubes · surface production s}
      - {label: Hydrogen · octree · surface production s, where: {dataset: hydrogen8}, column: oct.extract_ms, published: 0.23, scale: 0.001, unit: s, baseline: Hydrogen · marching cubes · surface production s}
      - {label: Hydrogen · octree · space MB, where: {dataset: hydrogen8}, column: oct.structure_bytes, published: 0.11, scale: 9.536743164e-07, unit: MB}
      - {label: Hydrogen · index · pre-processing s, where: {dataset: hydrogen8}, column: idx.build_ms, published: 0.97, scale: 0.001, unit: s, baseline: Hydrogen · marching cubes · surface production s}
      - {label: Hydrogen · index · surface production s, where: {dataset: hydrogen8}, column: idx.extract_ms, published: 0.22, scale: 0.001, unit: s, baseline: Hydrogen · marching cubes · surface production s}
      - {label: Hydrogen · index · space MB, where: {dataset: hydrogen8}, column: idx.structure_bytes, published: 0.84, scale: 9.536743164e-07, unit: MB}
      - {label: "Hydrogen · iso.fast (ours, beyond the thesis) · surface production s", where: {dataset: hydrogen8}, column: fast.extract_ms, scale: 0.001, unit: s, baseline: Hydrogen · marching cubes · surface production s}
      - {label: Lobster (neghip stands in) · marching cubes · surface production s, where: {dataset: lobster8}, column: mc.extract_ms, published: 2.53, scale: 0.001, unit: s}
      - {label: Lobster (neghip stands in) · octree · pre-processing s, where: {dataset: lobster8}, column: oct.build_ms, published: 0.81, scale: 0.001, unit: s, baseline: Lobster (neghip stands in) · marching cubes · surface production s}
      - {label: Lobster (neghip stands in) · octree · surface production s, where: {dataset: lobster8}, column: oct.extract_ms, published: 1.79, scale: 0.001, unit: s, baseline: Lobster (neghip stands in) · marching cubes · surface production s}
      - {label: Lobster (neghip stands in) · octree · space MB, where: {dataset: lobster8}, column: oct.structure_bytes, published: 0.21, scale: 9.536743164e-07, unit: MB}
      - {label: Lobster (neghip stands in) · index · pre-processing s, where: {dataset: lobster8}, column: idx.build_ms, published: 1.91, scale: 0.001, unit: s, baseline: Lobster (neghip stands in) · marching cubes · surface production s}
      - {label: Lobster (neghip stands in) · index · surface production s, where: {dataset: lobster8}, column: idx.extract_ms, published: 1.67, scale: 0.001, unit: s, baseline: Lobster (neghip stands in) · marching cubes · surface production s}
      - {label: Lobster (neghip stands in) · index · space MB, where: {dataset: lobster8}, column: idx.structure_bytes, published: 0.62, scale: 9.536743164e-07, unit: MB}
      - {label: "Lobster (neghip stands in) · iso.fast (ours, beyond the thesis) · surface production s", where: {dataset: lobster8}, column: fast.extract_ms, scale: 0.001, unit: s, baseline: Lobster (neghip stands in) · marching cubes · surface production s}
      - {label: Cube · marching cubes · surface production s, where: {dataset: cube8}, column: mc.extract_ms, published: 3.43, scale: 0.001, unit: s}
      - {label: Cube · octree · pre-processing s, where: {dataset: cube8}, column: oct.build_ms, published: 1.6, scale: 0.001, unit: s, baseline: Cube · marching cubes · surface production s}
      - {label: Cube · octree · surface production s, where: {dataset: cube8}, column: oct.extract_ms, published: 1.65, scale: 0.001, unit: s, baseline: Cube · marching cubes · surface production s}
      - {label: Cube · octree · space MB, where: {dataset: cube8}, column: oct.structure_bytes, published: 0.43, scale: 9.536743164e-07, unit: MB}
      - {label: Cube · index · pre-processing s, where: {dataset: cube8}, column: idx.build_ms, published: 3.94, scale: 0.001, unit: s, baseline: Cube · marching cubes · surface production s}
      - {label: Cube · index · surface production s, where: {dataset: cube8}, column: idx.extract_ms, published: 1.53, scale: 0.001, unit: s, baseline: Cube · marching cubes · surface production s}
      - {label: Cube · index · space MB, where: {dataset: cube8}, column: idx.structure_bytes, published: 3.17, scale: 9.536743164e-07, unit: MB}
      - {label: Cube · chain of cubes · surface production s, where: {dataset: cube8}, column: chain.extract_ms, published: 2.18, scale: 0.001, unit: s, baseline: Cube · marching cubes · surface production s}
      - {label: "Cube · iso.fast (ours, beyond the thesis) · surface production s", where: {dataset: cube8}, column: fast.extract_ms, scale: 0.001, unit: s, baseline: Cube · marching cubes · surface production s}
      - {label: Sphere · marching cubes · surface production s, where: {dataset: sphere8}, column: mc.extract_ms, published: 3.27, scale: 0.001, unit: s}
      - {label: Sphere · octree · pre-processing s, where: {dataset: sphere8}, column: oct.build_ms, published: 1.65, scale: 0.001, unit: s, baseline: Sphere · marching cubes · surface production s}
      - {label: Sphere · octree · surface production s, where: {dataset: sphere8}, column: oct.extract_ms, published: 1.47, scale: 0.001, unit: s, baseline: Sphere · marching cubes · surface production s}
      - {label: Sphere · octree · space MB, where: {dataset: sphere8}, column: oct.structure_bytes, published: 0.43, scale: 9.536743164e-07, unit: MB}
      - {label: Sphere · index · pre-processing s, where: {dataset: sphere8}, column: idx.build_ms, published: 4.5, scale: 0.001, unit: s, baseline: Sphere · marching cubes · surface production s}
      - {label: Sphere · index · surface production s, where: {dataset: sphere8}, column: idx.extract_ms, published: 1.37, scale: 0.001, unit: s, baseline: Sphere · marching cubes · surface production s}
      - {label: Sphere · index · space MB, where: {dataset: sphere8}, column: idx.structure_bytes, published: 3.12, scale: 9.536743164e-07, unit: MB}
      - {label: Sphere · chain of cubes · surface production s, where: {dataset: sphere8}, column: chain.extract_ms, published: 1.9, scale: 0.001, unit: s, baseline: Sphere · marching cubes · surface production s}
      - {label: "Sphere · iso.fast (ours, beyond the thesis) · surface production s", where: {dataset: sphere8}, column: fast.extract_ms, scale: 0.001, unit: s, baseline: Sphere · marching cubes · surface production s}
quick:
  repeats: *6
  warmups: *7
  cube_f.dims: *1
  cube_f.half_size: *2
  sphere_f.dims: *3
  sphere_f.radius: *4
