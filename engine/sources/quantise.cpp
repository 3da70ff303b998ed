// 8-bit quantisation g : [r, s] -> {0, ..., 255} (thesis §2.5.2, pre-processing for full indexing).
#include "sources/quantise.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>
#include <variant>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/error.h"

namespace voxlab::sources {

uint8_t QuantiseMap::apply(double v) const {
  if (!(s > r)) return v > r ? 255 : 0;  // degenerate interval
  if (v <= r) return 0;
  if (v >= s) return 255;
  // Thesis §2.5.2: V'_ijk = g(V_ijk), g : [r, s] -> {0, ..., 255}; here linear with rounding
  // (halves round up; the argument is positive so lround's away-from-zero is the same).
  const long q = std::lround(255.0 * (v - r) / (s - r));
  return uint8_t(std::clamp(q, 0L, 255L));
}

Volume<uint8_t> quantise(const AnyVolume& any, double r, double s, QuantiseMap* used) {
  return std::visit(
      [&](const auto& v) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        if constexpr (std::is_floating_point_v<T>) {
          for (T x : v.values())
            if (std::isnan(x)) throw InputError("quantise: the volume contains NaN voxels");
        }
        if (std::isnan(r) || std::isnan(s)) {
          const auto mm = v.range();
          if (std::isnan(r)) r = double(mm.first);
          if (std::isnan(s)) s = double(mm.second);
        }
        if (!std::isfinite(r) || !std::isfinite(s)) {
          std::ostringstream os;
          os << "quantise: interval [r, s] must be finite, got [" << r << ", " << s << "]";
          throw InputError(os.str());
        }
        if (r > s) {
          std::ostringstream os;
          os << "quantise: expected r <= s, got r = " << r << ", s = " << s;
          throw InputError(os.str());
        }
        const QuantiseMap map{r, s};
        if (used) *used = map;
        Volume<uint8_t> out(v.nx(), v.ny(), v.nz(), v.spacing(), v.origin());
        const int64_t slice = v.nx() * v.ny();
        const T* src = v.data();
        uint8_t* dst = out.data();
        tbb::parallel_for(tbb::blocked_range<int64_t>(0, v.nz()), [&](const tbb::blocked_range<int64_t>& rg) {
          for (int64_t i = rg.begin() * slice; i < rg.end() * slice; ++i) dst[i] = map.apply(double(src[i]));
        });
        return out;
      },
      any);
}

FieldPtr quantiseField(FieldPtr f, const QuantiseMap& map) {
  if (!(map.s > map.r)) {
    std::ostringstream os;
    os << "quantiseField: expected r < s, got r = " << map.r << ", s = " << map.s;
    throw InputError(os.str());
  }
  return affineField(std::move(f), map.scale(), map.offset());
}

}  // namespace voxlab::sources
