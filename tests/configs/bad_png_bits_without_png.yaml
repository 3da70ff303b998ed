experiment: tests/bad_png_bits_without_png
datasets:
  ball: {stage: source.sphere}
steps:
  - {stage: dsr.render, label: dsr, params: {threshold: 0}}
outputs: {images: exr, png_bits: 16}
