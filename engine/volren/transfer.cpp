// Transfer functions, LUTs and pre-classification (thesis §3.2.2, §3.2.4).
#include "volren/transfer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/error.h"

namespace voxlab::volren {

namespace {
void checkRange(double lo, double hi, const char* what) {
  if (std::isnan(lo) || std::isnan(hi) || !(lo < hi))
    throw InputError(std::string("TransferFunction::") + what + ": need lo < hi");
}
float clamp01(float x) { return std::clamp(x, 0.0f, 1.0f); }
RGBA clampC(RGBA c) { return {clamp01(c.r), clamp01(c.g), clamp01(c.b), clamp01(c.a)}; }
}  // namespace

TransferFunction& TransferFunction::addStep(double lo, double hi, RGBA c) {
  checkRange(lo, hi, "addStep");
  c = clampC(c);
  ranges_.push_back({lo, hi, c, c});
  return *this;
}

TransferFunction& TransferFunction::addRamp(double lo, double hi, RGBA c_lo, RGBA c_hi) {
  checkRange(lo, hi, "addRamp");
  if (!std::isfinite(lo) || !std::isfinite(hi)) throw InputError("TransferFunction::addRamp: ends must be finite");
  ranges_.push_back({lo, hi, clampC(c_lo), clampC(c_hi)});
  return *this;
}

TransferFunction& TransferFunction::setGradientScaling(double g_lo, double g_hi) {
  checkRange(g_lo, g_hi, "setGradientScaling");
  grad_enabled_ = true;
  g_lo_ = g_lo;
  g_hi_ = g_hi;
  return *this;
}

double TransferFunction::gradientFactor(double g) const {
  if (!grad_enabled_) return 1.0;
  return std::clamp((g - g_lo_) / (g_hi_ - g_lo_), 0.0, 1.0);
}

RGBA TransferFunction::evaluate(double v) const {
  for (size_t n = ranges_.size(); n-- > 0;) {
    const Range& r = ranges_[n];
    if (v >= r.lo && v < r.hi) {
      if (r.at_lo.r == r.at_hi.r && r.at_lo.g == r.at_hi.g && r.at_lo.b == r.at_hi.b && r.at_lo.a == r.at_hi.a)
        return r.at_lo;
      const float s = float((v - r.lo) / (r.hi - r.lo));
      auto mix = [s](float a, float b) { return a + (b - a) * s; };
      return {mix(r.at_lo.r, r.at_hi.r), mix(r.at_lo.g, r.at_hi.g), mix(r.at_lo.b, r.at_hi.b),
              mix(r.at_lo.a, r.at_hi.a)};
    }
  }
  return {};
}

TransferLut::TransferLut(const TransferFunction& tf, double lo, double hi, int n) {
  if (n < 2 || !(lo < hi)) throw InputError("TransferLut: need n >= 2 and lo < hi");
  table_.resize(size_t(n));
  const double step = (hi - lo) / double(n - 1);
  for (int i = 0; i < n; ++i) table_[size_t(i)] = tf.evaluate(i == n - 1 ? hi : lo + i * step);
  lo_ = lo;
  inv_step_ = 1.0 / step;
}

RGBA TransferLut::lookup(double v) const {
  double x = std::floor((v - lo_) * inv_step_ + 0.5);
  x = std::clamp(x, 0.0, double(table_.size() - 1));
  return table_[size_t(x)];
}

TransferFunction hydrogenTF(double scale) {
  if (!(scale > 0) || !std::isfinite(scale)) throw InputError("hydrogenTF: scale must be > 0");
  const double inf = std::numeric_limits<double>::infinity();
  const double above200 = std::nextafter(200.0 * scale, inf);
  TransferFunction tf;
  tf.addStep(50 * scale, 100 * scale, {1, 1, 1, 0.15f});
  tf.addStep(100 * scale, above200, {1, 0, 0, 0.15f});
  tf.addStep(above200, inf, {0, 0, 1, 0.8f});
  return tf;
}

TransferFunction ctheadTF(const CtMapping& map) {
  const double inf = std::numeric_limits<double>::infinity();
  TransferFunction tf;
  tf.addStep(map(-300), map(50), {1.0f, 0.79f, 0.6f, 0.12f});
  tf.addStep(map(300), inf, {1, 1, 1, 0.8f});
  return tf;
}

void classifyRows(const AnyVolume& any, const TransferFunction& tf,
                  const std::function<void(int64_t j, int64_t k, const RGBA* row)>& row) {
  std::visit(
      [&](const auto& vol) {
        using T = typename std::decay_t<decltype(vol)>::value_type;
        TransferLut lut;
        bool use_lut = false;
        if constexpr (std::is_integral_v<T>) {
          auto r = vol.range();
          if (r.second > r.first && double(r.second) - double(r.first) < 1 << 20) {
            lut = TransferLut(tf, double(r.first), double(r.second), int(r.second - r.first) + 1);
            use_lut = true;
          }
        }
        const int64_t nx = vol.nx(), ny = vol.ny();
        tbb::parallel_for(tbb::blocked_range<int64_t>(0, vol.nz()), [&](const tbb::blocked_range<int64_t>& zr) {
          std::vector<RGBA> buf(static_cast<size_t>(nx));
          for (int64_t k = zr.begin(); k != zr.end(); ++k)
            for (int64_t j = 0; j < ny; ++j) {
              for (int64_t i = 0; i < nx; ++i) {
                const double v = double(vol.data()[vol.linear(i, j, k)]);
                RGBA c = use_lut ? lut.lookup(v) : tf.evaluate(v);
                if (tf.gradientScaling() && c.a > 0)
                  c.a = float(c.a * tf.gradientFactor(length(vol.gradient(i, j, k))));
                buf[size_t(i)] = c;
              }
              row(j, k, buf.data());
            }
        });
      },
      any);
}

std::vector<RGBA> classifyVoxels(const AnyVolume& any, const TransferFunction& tf) {
  const Index3 n = dimsOf(any);
  std::vector<RGBA> out(size_t(n[0] * n[1] * n[2]));
  classifyRows(any, tf, [&](int64_t j, int64_t k, const RGBA* row) {
    std::copy(row, row + n[0], out.begin() + (k * n[1] + j) * n[0]);
  });
  return out;
}

}  // namespace voxlab::volren
