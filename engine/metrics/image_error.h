// Image comparison (RMSE / PSNR / max error) and contact sheets for side-by-side figures.
#pragma once

#include <cstdint>
#include <vector>

#include "core/image.h"

namespace voxlab::metrics {

/// @brief Differences between an image and a reference, over the colour channels.
struct ImageError {
  double rmse = 0;      ///< sqrt(mean of squared channel differences)
  double psnr_db = 0;   ///< 20 log10(1 / rmse) for a peak value of 1; +inf for identical images
  double max_abs = 0;   ///< largest absolute channel difference
  uint64_t pixels = 0;  ///< pixels compared (width * height)
};

/// @brief Compares `a` against `ref` channel by channel over R, G, B (and A when `alpha`),
/// on raw float values (no clamping, no colour conversion; depth is ignored).
/// @param a image under test
/// @param ref reference image
/// @param alpha include the alpha channel
/// @throws InputError when the sizes differ
ImageError compareImages(const Image& a, const Image& ref, bool alpha = false);

/// @brief Tiles images left to right, top to bottom into `columns` columns. Every cell is as
/// large as the largest image; images sit at the top-left of their cell; uncovered pixels
/// (and null entries, which leave an empty cell) are transparent black. No depth channel.
/// @param images the tiles (null pointers allowed)
/// @param columns tiles per row (>= 1)
/// @throws InputError when columns < 1
Image contactSheet(const std::vector<const Image*>& images, int columns);

}  // namespace voxlab::metrics
