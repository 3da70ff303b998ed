#include "sources/noise.h"

#include <random>
#include <stdexcept>

namespace voxlab::sources {

Volume<float> noiseVolume(int64_t nx, int64_t ny, int64_t nz, uint32_t seed, int upsample, Vec3 spacing, Vec3 origin) {
  if (upsample < 1) throw std::invalid_argument("noise: upsample must be >= 1");
  const int64_t u = upsample;
  const int64_t cx = (nx - 1 + u - 1) / u + 1, cy = (ny - 1 + u - 1) / u + 1, cz = (nz - 1 + u - 1) / u + 1;
  Volume<float> coarse(cx, cy, cz);
  std::mt19937 rng(seed);
  // Uniform [0, 1) from 24 random bits: exact in float and identical on every platform
  // (std::uniform_real_distribution is not specified bit-for-bit).
  for (auto& v : coarse.values()) v = float(rng() >> 8) * (1.0f / 16777216.0f);
  if (u == 1) {
    coarse.setSpacing(spacing);
    coarse.setOrigin(origin);
    return coarse;
  }
  Volume<float> out(nx, ny, nz, spacing, origin);
  for (int64_t k = 0; k < nz; ++k)
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i)
        out.at(i, j, k) =
            float(coarse.sample(Vec3(double(i) / double(u), double(j) / double(u), double(k) / double(u))));
  return out;
}

}  // namespace voxlab::sources
