// Image comparison metrics and contact sheets.
#include "metrics/image_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace voxlab::metrics {

ImageError compareImages(const Image& a, const Image& ref, bool alpha) {
  if (a.width() != ref.width() || a.height() != ref.height())
    throw InputError("compareImages: size mismatch, image is " + std::to_string(a.width()) + "x" +
                     std::to_string(a.height()) + " but reference is " + std::to_string(ref.width()) + "x" +
                     std::to_string(ref.height()));
  const int nc = alpha ? 4 : 3;
  ImageError e;
  e.pixels = uint64_t(a.width()) * uint64_t(a.height());
  double sum = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const float* p = a.pixel(x, y);
      const float* q = ref.pixel(x, y);
      for (int c = 0; c < nc; ++c) {
        double d = double(p[c]) - double(q[c]);
        sum += d * d;
        e.max_abs = std::max(e.max_abs, std::fabs(d));
      }
    }
  const double n = double(e.pixels) * nc;
  e.rmse = n > 0 ? std::sqrt(sum / n) : 0.0;
  e.psnr_db = e.rmse > 0 ? 20.0 * std::log10(1.0 / e.rmse) : std::numeric_limits<double>::infinity();
  return e;
}

Image contactSheet(const std::vector<const Image*>& images, int columns) {
  if (columns < 1) throw InputError("contactSheet: columns must be >= 1, got " + std::to_string(columns));
  int cw = 0, ch = 0;
  for (const Image* im : images)
    if (im) {
      cw = std::max(cw, im->width());
      ch = std::max(ch, im->height());
    }
  const int n = int(images.size());
  const int cols = std::min(columns, std::max(n, 1));
  const int rows = (n + columns - 1) / columns;
  if (n == 0 || cw == 0 || ch == 0) return Image(0, 0);
  Image sheet(cols * cw, rows * ch);
  for (int i = 0; i < n; ++i) {
    const Image* im = images[size_t(i)];
    if (!im) continue;
    const int ox = (i % columns) * cw, oy = (i / columns) * ch;
    for (int y = 0; y < im->height(); ++y)
      for (int x = 0; x < im->width(); ++x) {
        const float* s = im->pixel(x, y);
        sheet.setRGBA(ox + x, oy + y, s[0], s[1], s[2], s[3]);
      }
  }
  return sheet;
}

}  // namespace voxlab::metrics
