// Data the benchmark binaries share: where ../shared/data is, and the CThead slice stack.
#pragma once

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>
#include <variant>

#include "core/contours.h"
#include "core/mesh.h"
#include "core/volume.h"
#include "io/raw_reader.h"

namespace voxlab::bench {

/// VOXLAB_SHARED_DATA, else ../shared/data (run the benchmarks from the repository root).
inline std::string sharedData() {
  const char* env = std::getenv("VOXLAB_SHARED_DATA");
  return env && *env ? std::string(env) : std::string("../shared/data");
}

/// The 113 big-endian uint16 CThead slices (256 x 256, spacing 1, 1, 2); throws if absent.
inline Volume<uint16_t> readCthead() {
  io::RawOptions o;
  o.path = sharedData() + "/volumes/cthead/CThead.%d";
  o.nx = 256;
  o.ny = 256;
  o.nz = 113;
  o.type = VoxelType::u16;
  o.big_endian = true;
  o.spacing = {1, 1, 2};
  return std::get<Volume<uint16_t>>(io::readRaw(o));
}

/// Peak resident memory of this process so far (MB; getrusage's ru_maxrss is in KiB on Linux):
/// the benchmarks run one method per process so that it is that method's own.
inline double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

/// Every triangle split in four at its edge midpoints (midpoints shared between neighbours): the
/// surface is unchanged, the triangle count grows fourfold (bunny.ply 69,451 -> 277,804).
inline Mesh subdivide(const Mesh& m) {
  Mesh out;
  out.positions = m.positions;
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
  auto midpoint = [&](uint32_t a, uint32_t b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    const uint32_t v = uint32_t(out.numVertices());
    out.addVertex((m.vertex(a) + m.vertex(b)) * 0.5);
    mid.emplace(key, v);
    return v;
  };
  for (size_t t = 0; t < m.numTriangles(); ++t) {
    const uint32_t a = m.triangles[3 * t], b = m.triangles[3 * t + 1], c = m.triangles[3 * t + 2];
    const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    out.addTriangle(a, ab, ca);
    out.addTriangle(ab, b, bc);
    out.addTriangle(ca, bc, c);
    out.addTriangle(ab, bc, ca);
  }
  return out;
}

/// An organ-like contour stack: 100 slices 2.5 units apart, on each one closed contour of
/// `points` points, a wobbly ellipse whose size and orientation vary along z (about 60 x 40
/// units times `scale` at its widest, like an organ outline in an RT Structure Set).
inline ContourStack organStack(double scale = 1, int points = 50) {
  ContourStack st;
  const double pi = 3.14159265358979323846;
  for (int k = 0; k < 100; ++k) {
    ContourSlice s;
    s.z = 2.5 * k;
    const double t = k / 99.0;
    const double a = scale * (10 + 20 * std::sin(pi * (0.1 + 0.8 * t)));
    const double b = scale * (8 + 12 * std::sin(pi * (0.05 + 0.9 * t))), rot = 0.8 * t;
    Contour c;
    for (int i = 0; i < points; ++i) {
      const double u = 2 * pi * i / points, w = 1 + 0.08 * std::sin(5 * u + 3 * t);
      const double x = a * w * std::cos(u), y = b * w * std::sin(u);
      c.points.push_back({std::cos(rot) * x - std::sin(rot) * y, std::sin(rot) * x + std::cos(rot) * y});
    }
    s.contours.push_back(std::move(c));
    st.slices.push_back(std::move(s));
  }
  return st;
}

}  // namespace voxlab::bench
