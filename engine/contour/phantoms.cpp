#include "contour/phantoms.h"

#include <tbb/parallel_for.h>

#include <cmath>

#include "core/error.h"
#include "isosurface/marching_cubes.h"

namespace voxlab::contour {
namespace {

constexpr double kPi = 3.14159265358979323846;

Contour circle(double cx, double cy, double r, int n = 64, double phase = 0) {
  Contour c;
  for (int i = 0; i < n; ++i) {
    double a = phase + 2 * kPi * i / n;
    c.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return c;
}
Contour ellipse(double cx, double cy, double a, double b, int n = 72) {
  Contour c;
  for (int i = 0; i < n; ++i) {
    double t = 2 * kPi * i / n;
    c.points.push_back({cx + a * std::cos(t), cy + b * std::sin(t)});
  }
  return c;
}
Contour poly(std::initializer_list<Vec2d> pts) {
  Contour c;
  c.points = pts;
  return c;
}
/// A band of half-width w around a centreline (flat ends): left side out, right side back.
Contour band(const std::vector<Vec2d>& line, double w) {
  Contour c;
  std::vector<Vec2d> right;
  for (size_t i = 0; i < line.size(); ++i) {
    Vec2d a = line[i > 0 ? i - 1 : i], b = line[i + 1 < line.size() ? i + 1 : i];
    double tx = b.x - a.x, ty = b.y - a.y, l = std::hypot(tx, ty);
    double nx = -ty / l, ny = tx / l;
    c.points.push_back({line[i].x + w * nx, line[i].y + w * ny});
    right.push_back({line[i].x - w * nx, line[i].y - w * ny});
  }
  for (size_t i = right.size(); i-- > 0;) c.points.push_back(right[i]);
  return c;
}
ContourSlice slice(double z, std::vector<Contour> cs) {
  ContourSlice s;
  s.z = z;
  s.contours = std::move(cs);
  return s;
}

}  // namespace

std::vector<std::string> syntheticCaseNames() {
  return {"1to2",    "1to2_complex", "1to4",   "3to5",    "1_2_3",   "s_to_o",
          "c_hulls", "spiral",       "offset", "overlap", "interior"};
}

SyntheticCase syntheticCase(const std::string& name) {
  SyntheticCase c;
  c.stack.name = name;
  auto& S = c.stack.slices;
  const double g = 40;  // slice gap: 0.2 x the contour resolution (the thesis does not give it)
  c.slice_gap = g;
  if (name == "1to2") {
    S = {slice(0, {ellipse(100, 100, 60, 35)}), slice(g, {circle(72, 100, 25), circle(128, 100, 25)})};
  } else if (name == "1to2_complex") {
    // Two shapes meeting along a zig-zag channel 6 units wide.
    auto zig = [](double y) {
      double u = (y - 70) / 12.0, f = u - std::floor(u);
      return 100 + 15 * (f < 0.5 ? 4 * f - 1 : 3 - 4 * f);
    };
    Contour left, right;
    left.points.push_back({30, 70});
    for (int k = 0; k <= 60; ++k) left.points.push_back({zig(70 + k) - 3, 70.0 + k});
    left.points.push_back({30, 130});
    right.points.push_back({170, 130});
    for (int k = 60; k >= 0; --k) right.points.push_back({zig(70 + k) + 3, 70.0 + k});
    right.points.push_back({170, 70});
    S = {slice(0, {ellipse(100, 100, 75, 40)}), slice(g, {left, right})};
  } else if (name == "1to4") {
    S = {slice(0, {circle(100, 100, 60)}),
         slice(g, {circle(70, 70, 22), circle(130, 70, 22), circle(70, 130, 22), circle(130, 130, 22)})};
  } else if (name == "3to5") {
    c.resolution = 240, c.grid = 60;
    S = {slice(0, {circle(60, 120, 28), circle(120, 120, 28), circle(180, 120, 28)}),
         slice(g, {circle(40, 120, 17), circle(80, 120, 17), circle(120, 120, 17), circle(160, 120, 17),
                   circle(200, 120, 17)})};
  } else if (name == "1_2_3") {
    S = {slice(0, {ellipse(100, 100, 75, 35)}), slice(g, {circle(65, 100, 25), circle(135, 100, 25)}),
         slice(2 * g, {circle(40, 100, 15), circle(100, 100, 20), circle(160, 100, 15)})};
  } else if (name == "s_to_o") {
    std::vector<Vec2d> line;
    for (int k = 0; k <= 80; ++k) {
      double t = k / 80.0;
      line.push_back({100 + 30 * std::sin(2 * kPi * t), 40 + 120 * t});
    }
    S = {slice(0, {band(line, 8)}), slice(g, {circle(100, 100, 50)})};
  } else if (name == "c_hulls") {
    double h = 120 * std::sqrt(3.0) / 2;
    S = {slice(0, {poly({{40, 94}, {160, 94}, {160, 106}, {40, 106}})}),
         slice(g, {poly({{50, 50}, {150, 50}, {150, 150}, {50, 150}})}),
         slice(2 * g, {poly({{40, 100 - h / 3}, {160, 100 - h / 3}, {100, 100 + 2 * h / 3}})}),
         slice(3 * g, {circle(100, 100, 50)})};
  } else if (name == "spiral") {
    c.resolution = 240, c.grid = 60;
    std::vector<Vec2d> line;
    const double b = 30 / (2 * kPi);
    for (int k = 0; k <= 200; ++k) {
      double th = 4 * kPi * k / 200.0, r = 15 + b * th;
      line.push_back({120 + r * std::cos(th), 120 + r * std::sin(th)});
    }
    S = {slice(0, {band(line, 6)}), slice(g, {circle(120, 120, 80)})};
  } else if (name == "offset") {
    S = {slice(0, {circle(70, 100, 30)}), slice(g, {circle(140, 100, 30)})};
  } else if (name == "overlap") {
    S = {slice(0, {circle(75, 100, 30)}), slice(g, {circle(125, 100, 30)})};
  } else if (name == "interior") {
    c.resolution = 260, c.grid = 65;
    S = {slice(0, {circle(130, 130, 100)}), slice(g, {circle(130, 130, 100), circle(130, 130, 35)}),
         slice(2 * g, {circle(130, 130, 100), circle(130, 130, 35)}), slice(3 * g, {circle(130, 130, 100)})};
  } else {
    std::string known;
    for (const auto& n : syntheticCaseNames()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown contour case '" + name + "' (known: " + known + ")");
  }
  for (auto& s : S)
    for (size_t i = 0; i < s.contours.size(); ++i)
      s.contours[i].name = name + " z=" + std::to_string(int(s.z)) + " #" + std::to_string(i);
  return c;
}

std::vector<std::string> phantomNames() { return {"sphere", "torus_z", "torus_x", "two_spheres", "ellipsoid"}; }

Phantom phantom(const std::string& shape) {
  Phantom p;
  p.shape = shape;
  if (shape == "sphere") {
    p.exact_volume = 4.0 / 3 * kPi * 20 * 20 * 20, p.lo = {-20, -20, -20}, p.hi = {20, 20, 20};
  } else if (shape == "torus_z") {
    p.exact_volume = 2 * kPi * kPi * 20 * 8 * 8, p.genus = 1, p.lo = {-28, -28, -8}, p.hi = {28, 28, 8};
  } else if (shape == "torus_x") {
    p.exact_volume = 2 * kPi * kPi * 20 * 8 * 8, p.genus = 1, p.lo = {-8, -28, -28}, p.hi = {8, 28, 28};
  } else if (shape == "two_spheres") {
    double r = 14, d = 24;
    p.exact_volume = 2 * (4.0 / 3 * kPi * r * r * r) - kPi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12;
    p.lo = {-26, -14, -14}, p.hi = {26, 14, 14};
  } else if (shape == "ellipsoid") {
    p.exact_volume = 4.0 / 3 * kPi * 24 * 16 * 10, p.lo = {-25, -25, -25}, p.hi = {25, 25, 25};
  } else {
    std::string known;
    for (const auto& n : phantomNames()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown phantom '" + shape + "' (known: " + known + ")");
  }
  return p;
}

double Phantom::value(const Vec3& q) const {
  if (shape == "sphere") return 20 - length(q);
  if (shape == "torus_z") return 8 - std::hypot(std::hypot(q.x, q.y) - 20, q.z);
  if (shape == "torus_x") return 8 - std::hypot(std::hypot(q.y, q.z) - 20, q.x);
  if (shape == "two_spheres") return std::max(14 - length(q - Vec3{-12, 0, 0}), 14 - length(q - Vec3{12, 0, 0}));
  // ellipsoid: p = Ry(20) Rx(30) q_local  =>  q_local = Rx(-30) Ry(-20) p
  const double ax = 30 * kPi / 180, ay = 20 * kPi / 180;
  double x1 = std::cos(ay) * q.x - std::sin(ay) * q.z, z1 = std::sin(ay) * q.x + std::cos(ay) * q.z, y1 = q.y;
  double y2 = std::cos(ax) * y1 + std::sin(ax) * z1, z2 = -std::sin(ax) * y1 + std::cos(ax) * z1;
  double s = std::sqrt((x1 / 24) * (x1 / 24) + (y2 / 16) * (y2 / 16) + (z2 / 10) * (z2 / 10));
  return 10 * (1 - s);  // zero set exact; about a distance near the surface's flattest side
}

Mesh phantomMesh(const Phantom& ph, double h) {
  if (!(h > 0)) throw InputError("phantom resolution must be positive");
  Vec3 lo = ph.lo - Vec3{2 * h, 2 * h, 2 * h}, hi = ph.hi + Vec3{2 * h, 2 * h, 2 * h};
  Index3 n;
  for (int a = 0; a < 3; ++a) n[a] = int64_t(std::ceil((hi[a] - lo[a]) / h)) + 1;
  if (double(n[0]) * n[1] * n[2] > 3e8) throw InputError("phantom resolution too fine");
  Volume<float> v(n[0], n[1], n[2], {h, h, h}, lo);
  tbb::parallel_for(int64_t(0), n[2], [&](int64_t k) {
    for (int64_t j = 0; j < n[1]; ++j)
      for (int64_t i = 0; i < n[0]; ++i)
        v.at(i, j, k) = float(ph.value(v.indexToWorld(Vec3(double(i), double(j), double(k)))));
  });
  return isosurface::marchingCubes(v, 0.0);
}

}  // namespace voxlab::contour
