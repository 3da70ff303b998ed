experiment: tests/bad_image_outputs
datasets:
  ball: {stage: source.sphere}
steps:
  - {stage: dsr.render, label: dsr, params: {threshold: 0}}
outputs:
  images: tiff
  png_bits: 12
