# voxlab: effective config (after quick: and --set) of configs/thesis/topology.yaml
experiment: thesis/topology
title: "Where methods fail: mesh topology per extractor"
datasets:
  noise: {stage: source.noise, params: {dims: [48, 48, 48], seed: 1}}
  noise_up: {stage: source.noise, params: {dims: [45, 45, 45], seed: 2, upsample: 4}}
  ct12:
    stage: source.raw
    params: {path: ../../../shared/data/volumes/cthead/CThead.%d, dims: [256, 256, 113], type: uint16, endian: big, spacing: [1, 1, 2]}
steps:
  - {stage: iso.marching_cubes, label: mcp, params: {threshold: 0, shell: true, table: thesis_printed}}
  - {stage: metric.mesh_topology, label: topo_mcp, inputs: {mesh: mcp}}
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0, shell: true, ambiguity: none}}
  - {stage: metric.mesh_topology, label: topo_mc, inputs: {mesh: mc}}
  - {stage: iso.marching_cubes, label: mcf, params: {threshold: 0, shell: true, ambiguity: facial}}
  - {stage: metric.mesh_topology, label: topo_mcf, inputs: {mesh: mcf}}
  - {stage: iso.marching_cubes, label: mca, params: {threshold: 0, shell: true, ambiguity: asymptotic}}
  - {stage: metric.mesh_topology, label: topo_mca, inputs: {mesh: mca}}
  - {stage: iso.marching_tetrahedra, label: mt5, params: {threshold: 0, shell: true, split: five}}
  - {stage: metric.mesh_topology, label: topo_mt5, inputs: {mesh: mt5}}
  - {stage: iso.marching_tetrahedra, label: mt6, params: {threshold: 0, shell: true, split: six}}
  - {stage: metric.mesh_topology, label: topo_mt6, inputs: {mesh: mt6}}
  - {stage: iso.mc33, label: mc33, params: {threshold: 0, shell: true}}
  - {stage: metric.mesh_topology, label: topo_mc33, inputs: {mesh: mc33}}
  - {stage: iso.fast, label: fast, params: {threshold: 0, shell: true}}
  - {stage: metric.mesh_topology, label: topo_fast, inputs: {mesh: fast}}
  - {stage: iso.fast, label: fast33, params: {threshold: 0, shell: true, ambiguity: mc33}}
  - {stage: metric.mesh_topology, label: topo_fast33, inputs: {mesh: fast33}}
sweep:
  zip:
    dataset: [noise, noise_up, ct12]
    mcp.threshold: &1 [0.5, 0.5, 400]
    mc.threshold: *1
    mcf.threshold: *1
    mca.threshold: *1
    mt5.threshold: *1
    mt6.threshold: *1
    mc33.threshold: *1
    fast.threshold: *1
    fast33.threshold: *1
repeats: 1
warmups: 0
outputs:
  meshes: false
  images: false
tables:
  - name: topology
    title: "Where methods fail: topology of each extractor's surface (virtual shell: correct surfaces are closed)"
    columns:
      - {header: boundary edges, column: topo_$.boundary_edges}
      - {header: non-manifold edges, column: topo_$.nonmanifold_edges}
      - {header: non-manifold vertices, column: topo_$.nonmanifold_vertices}
      - {header: inconsistent edges, column: topo_$.inconsistent_edges}
      - {header: components, column: topo_$.components}
      - {header: Euler, column: topo_$.euler}
      - {header: triangles, column: topo_$.triangles}
      - {header: degenerate, column: topo_$.degenerate_triangles}
      - {header: duplicates, column: topo_$.duplicate_triangles}
    notes: "With the virtual shell every correct surface is closed, so boundary edges are holes. The table\nderived from Table 2.3 exactly as printed leaves holes wherever an ambiguous face is split\ndifferently by its two cells (cases 61 and 111 join where the others separate; Figure 2.6):\nthousands of boundary edges on noise and 5,596 on CThead at tau = 400. The library's table (61 and\n111 re-tiled to separate) is closed everywhere but separates every ambiguous face, so it has the\nmost components. Facial average and asymptotic decider give closed manifold surfaces with other\ncomponent counts and Euler characteristics; MC33 (beyond the thesis) is topologically correct for\nthe trilinear interpolant (its counts agree with finer upsampling in tests) and is the reference\nfor the noise rows. Marching tetrahedra is always closed but has a different (diagonal-dependent)\ntopology and 2-3x the triangles. iso.fast reproduces marching cubes and MC33 exactly.\n"
    rows:
      - {label: "white noise 48^3 · marching cubes, Table 2.3 as printed", where: {dataset: noise}, step: mcp}
      - {label: "white noise 48^3 · marching cubes, plain table", where: {dataset: noise}, step: mc}
      - {label: "white noise 48^3 · marching cubes, facial average", where: {dataset: noise}, step: mcf}
      - {label: "white noise 48^3 · marching cubes, asymptotic decider", where: {dataset: noise}, step: mca}
      - {label: "white noise 48^3 · marching tetrahedra, 5 (alternating)", where: {dataset: noise}, step: mt5}
      - {label: "white noise 48^3 · marching tetrahedra, 6", where: {dataset: noise}, step: mt6}
      - {label: white noise 48^3 · MC33 (beyond the thesis), where: {dataset: noise}, step: mc33}
      - {label: "white noise 48^3 · iso.fast, plain table", where: {dataset: noise}, step: fast}
      - {label: "white noise 48^3 · iso.fast, MC33 tiling", where: {dataset: noise}, step: fast33}
      - {label: "noise 12^3 upsampled x4 (45^3) · marching cubes, Table 2.3 as printed", where: {dataset: noise_up}, step: mcp}
      - {label: "noise 12^3 upsampled x4 (45^3) · marching cubes, plain table", where: {dataset: noise_up}, step: mc}
      - {label: "noise 12^3 upsampled x4 (45^3) · marching cubes, facial average", where: {dataset: noise_up}, step: mcf}
      - {label: "noise 12^3 upsampled x4 (45^3) · marching cubes, asymptotic decider", where: {dataset: noise_up}, step: mca}
      - {label: "noise 12^3 upsampled x4 (45^3) · marching tetrahedra, 5 (alternating)", where: {dataset: noise_up}, step: mt5}
      - {label: "noise 12^3 upsampled x4 (45^3) · marching tetrahedra, 6", where: {dataset: noise_up}, step: mt6}
      - {label: noise 12^3 upsampled x4 (45^3) · MC33 (beyond the thesis), where: {dataset: noise_up}, step: mc33}
      - {label: "noise 12^3 upsampled x4 (45^3) · iso.fast, plain table", where: {dataset: noise_up}, step: fast}
      - {label: "noise 12^3 upsampled x4 (45^3) · iso.fast, MC33 tiling", where: {dataset: noise_up}, step: fast33}
      - {label: "CThead 12 bit · marching cubes, Table 2.3 as printed", where: {dataset: ct12}, step: mcp}
      - {label: "CThead 12 bit · marching cubes, plain table", where: {dataset: ct12}, step: mc}
      - {label: "CThead 12 bit · marching cubes, facial average", where: {dataset: ct12}, step: mcf}
      - {label: "CThead 12 bit · marching cubes, asymptotic decider", where: {dataset: ct12}, step: mca}
      - {label: "CThead 12 bit · marching tetrahedra, 5 (alternating)", where: {dataset: ct12}, step: mt5}
      - {label: "CThead 12 bit · marching tetrahedra, 6", where: {dataset: ct12}, step: mt6}
      - {label: CThead 12 bit · MC33 (beyond the thesis), where: {dataset: ct12}, step: mc33}
      - {label: "CThead 12 bit · iso.fast, plain table", where: {dataset: ct12}, step: fast}
      - {label: "CThead 12 bit · iso.fast, MC33 tiling", where: {dataset: ct12}, step: fast33}
quick:
  noise.dims: [24, 24, 24]
  noise_up.dims: [25, 25, 25]
