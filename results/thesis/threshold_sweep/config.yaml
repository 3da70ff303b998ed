# voxlab: effective config (after quick: and --set) of configs/thesis/threshold_sweep.yaml
experiment: thesis/threshold_sweep
title: "Threshold sweep: build once, query many"
datasets:
  ct12:
    stage: source.raw
    params: {path: ../../../shared/data/volumes/cthead/CThead.%d, dims: [256, 256, 113], type: uint16, endian: big, spacing: [1, 1, 2]}
  ct8: {stage: source.quantise, inputs: {volume: ct12}, params: {r: 0, s: 4080}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0, shell: true}}
  - {stage: iso.octree, label: oct, params: {threshold: 0, shell: true}}
  - {stage: iso.index, label: idx, params: {threshold: 0, shell: true, buckets: 256}}
  - {stage: iso.fast, label: fast, params: {threshold: 0, shell: true}}
sweep:
  zip:
    dataset: [ct12, ct12, ct12, ct12, ct12, ct12, ct12, ct12, ct12, ct12, ct12, ct12, ct8, ct8, ct8, ct8, ct8, ct8, ct8, ct8, ct8, ct8, ct8, ct8]
    mc.threshold: &1 [100, 200, 300, 400, 600, 800, 1000, 1200, 1500, 2000, 2500, 3000, 6, 12, 19, 25, 38, 50, 62, 75, 94, 125, 156, 188]
    oct.threshold: *1
    idx.threshold: *1
    fast.threshold: *1
repeats: 3
warmups: 1
outputs:
  meshes: false
  images: false
  chart:
    - {name: time_per_threshold_12bit, x: mc.threshold, y: [mc.extract_ms, oct.extract_ms, idx.extract_ms, fast.extract_ms], lines: true, logx: false, logy: true, where: {dataset: ct12}, title: "CThead 12 bit: extraction time per threshold (build once, query many)"}
    - {name: time_per_threshold_8bit, x: mc.threshold, y: [mc.extract_ms, oct.extract_ms, idx.extract_ms, fast.extract_ms], lines: true, logx: false, logy: true, where: {dataset: ct8}, title: "CThead 8 bit: extraction time per threshold (build once, query many)"}
tables:
  - name: threshold_sweep
    title: "Extraction per threshold on CThead: brute force, octree and index queries, iso.fast (ms; cells)"
    columns:
      - {header: MC ms, column: mc.extract_ms}
      - {header: octree ms, column: oct.extract_ms}
      - {header: index ms, column: idx.extract_ms}
      - {header: iso.fast ms, column: fast.extract_ms}
      - {header: transverse cells, column: mc.transverse_cells}
      - {header: octree candidates, column: oct.candidate_cells}
      - {header: index candidates, column: idx.candidate_cells}
      - {header: octree build ms, column: oct.build_ms}
      - {header: index build ms, column: idx.build_ms}
    notes: "The octree (BONO) and the index are built once per data set (the build columns repeat the one\nbuild's time) and then queried at every threshold; marching cubes and iso.fast extract from\nscratch each time. On this machine a query is roughly as expensive as brute force where the\nsurface is large (tau <= 600 on 12-bit CThead: the tiling of 0.3-0.9 M transverse cells\ndominates), and 2-10x cheaper where it is small (tau >= 2500: the skull's dense bone). The index\nis the faster query everywhere; on 8-bit data its candidates are exactly the transverse cells\n(asserted in CI), while the octree hands the tiler about 1.7-1.9x the transverse cells. iso.fast\n(2 threads) beats both queries except on the smallest surfaces, so on today's hardware an\nacceleration structure pays for interactive threshold exploration of sparse surfaces, not for\nCThead's skin. Timings on this VM vary by up to 2x between runs; the candidate counts do not.\n"
    rows:
      - {label: CThead 12 bit tau = 100, where: {dataset: ct12, mc.threshold: 100}}
      - {label: CThead 12 bit tau = 200, where: {dataset: ct12, mc.threshold: 200}}
      - {label: CThead 12 bit tau = 300, where: {dataset: ct12, mc.threshold: 300}}
      - {label: CThead 12 bit tau = 400, where: {dataset: ct12, mc.threshold: 400}}
      - {label: CThead 12 bit tau = 600, where: {dataset: ct12, mc.threshold: 600}}
      - {label: CThead 12 bit tau = 800, where: {dataset: ct12, mc.threshold: 800}}
      - {label: CThead 12 bit tau = 1000, where: {dataset: ct12, mc.threshold: 1000}}
      - {label: CThead 12 bit tau = 1200, where: {dataset: ct12, mc.threshold: 1200}}
      - {label: CThead 12 bit tau = 1500, where: {dataset: ct12, mc.threshold: 1500}}
      - {label: CThead 12 bit tau = 2000, where: {dataset: ct12, mc.threshold: 2000}}
      - {label: CThead 12 bit tau = 2500, where: {dataset: ct12, mc.threshold: 2500}}
      - {label: CThead 12 bit tau = 3000, where: {dataset: ct12, mc.threshold: 3000}}
      - {label: CThead 8 bit tau = 6, where: {dataset: ct8, mc.threshold: 6}}
      - {label: CThead 8 bit tau = 12, where: {dataset: ct8, mc.threshold: 12}}
      - {label: CThead 8 bit tau = 19, where: {dataset: ct8, mc.threshold: 19}}
      - {label: CThead 8 bit tau = 25, where: {dataset: ct8, mc.threshold: 25}}
      - {label: CThead 8 bit tau = 38, where: {dataset: ct8, mc.threshold: 38}}
      - {label: CThead 8 bit tau = 50, where: {dataset: ct8, mc.threshold: 50}}
      - {label: CThead 8 bit tau = 62, where: {dataset: ct8, mc.threshold: 62}}
      - {label: CThead 8 bit tau = 75, where: {dataset: ct8, mc.threshold: 75}}
      - {label: CThead 8 bit tau = 94, where: {dataset: ct8, mc.threshold: 94}}
      - {label: CThead 8 bit tau = 125, where: {dataset: ct8, mc.threshold: 125}}
      - {label: CThead 8 bit tau = 156, where: {dataset: ct8, mc.threshold: 156}}
      - {label: CThead 8 bit tau = 188, where: {dataset: ct8, mc.threshold: 188}}
quick:
  repeats: 1
  warmups: 0
