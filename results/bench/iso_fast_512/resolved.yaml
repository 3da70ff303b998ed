experiment: bench/iso_fast_512
title: "iso.fast at 512^3: stage time beyond the extraction"
datasets:
  h:
    stage: source.hydrogen
    params:
      dims: [512, 512, 512]
      spacing: [1, 1, 1]
      origin: [0, 0, 0]
      centre: [nan, nan, nan]
      orbital: 3dz2
      bohr: ~
steps:
  - stage: iso.fast
    label: fast
    params:
      threshold: 0.05
      shell: false
      normals: gradient
      ambiguity: none
      table: library
      chunk_slabs: 8
    default_inputs:
      volume: dataset
repeats: 5
warmups: 0
outputs:
  meshes: false
  images: none
  volumes: none
run:
  git_revision: 5ba186e890a1-dirty
  compiler: gcc 12.2.0
  cpu: AMD EPYC
  threads: 1
  config_file: configs/bench/iso_fast_512.yaml
  config_key: 547b9941399e41b2
  quick: false
  shard: 0/1
  hosts:
    - vm
  builds: 0
