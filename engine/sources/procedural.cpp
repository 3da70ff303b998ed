// Procedural sources (thesis §4.4.3 test sphere, AVS Hydrogen stand-in, §5.2.1 Blinn blobs,
// Marschner–Lobb): analytic values, gradients, exact distances and grid sampling.
#include "sources/procedural.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/error.h"

namespace voxlab::sources {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void requireFinite(const Vec3& v, const char* what) {
  if (!finite(v)) {
    std::ostringstream os;
    os << what << ": expected a finite position, got " << v;
    throw InputError(os.str());
  }
}

void requirePositive(double x, const char* what) {
  if (!(x > 0) || !std::isfinite(x)) {
    std::ostringstream os;
    os << what << ": expected a finite value > 0, got " << x;
    throw InputError(os.str());
  }
}

double sgn(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

}  // namespace

// ------------------------------------------------------------------------------------- Sphere

Sphere::Sphere(Vec3 centre, double radius) : c_(centre), r_(radius) {
  requireFinite(centre, "sphere centre");
  requirePositive(radius, "sphere radius");
}

double Sphere::value(const Vec3& p) const { return r_ - length(p - c_); }

Vec3 Sphere::gradient(const Vec3& p) const {
  // -(p - c)/|p - c|; the centre is a cusp, where 0 is returned.
  return -normalize(p - c_);
}

double Sphere::distanceToSurface(const Vec3& p, double tau) const {
  const double rs = r_ - tau;  // radius of the surface f = tau
  if (rs < 0) return kInf;     // no surface
  return std::fabs(length(p - c_) - rs);
}

// --------------------------------------------------------------------------------------- Cube

Cube::Cube(Vec3 centre, Vec3 half_size) : c_(centre), h_(half_size) {
  requireFinite(centre, "cube centre");
  requirePositive(half_size.x, "cube half_size.x");
  requirePositive(half_size.y, "cube half_size.y");
  requirePositive(half_size.z, "cube half_size.z");
}

double Cube::boxSdf(const Vec3& q_local, const Vec3& h) {
  const Vec3 q{std::fabs(q_local.x) - h.x, std::fabs(q_local.y) - h.y, std::fabs(q_local.z) - h.z};
  const Vec3 out = vmax(q, Vec3(0, 0, 0));
  return length(out) + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0);
}

double Cube::value(const Vec3& p) const { return -boxSdf(p - c_, h_); }

Vec3 Cube::gradient(const Vec3& p) const {
  const Vec3 d = p - c_;
  const Vec3 q{std::fabs(d.x) - h_.x, std::fabs(d.y) - h_.y, std::fabs(d.z) - h_.z};
  const Vec3 s{sgn(d.x), sgn(d.y), sgn(d.z)};
  if (q.x > 0 || q.y > 0 || q.z > 0) {
    // Outside: the sdf is the distance to the nearest box point; its gradient is the unit
    // vector from there, componentwise max(q, 0) with the octant's signs.
    const Vec3 out = vmax(q, Vec3(0, 0, 0));
    const double l = length(out);
    return -cmul(out / l, s);
  }
  // Inside: sdf = max_i q_i; the gradient is the normal of the nearest face.
  int k = 0;
  if (q.y > q[k]) k = 1;
  if (q.z > q[k]) k = 2;
  Vec3 g{0, 0, 0};
  g[k] = -s[k];
  return g;
}

double Cube::distanceToSurface(const Vec3& p, double tau) const {
  const Vec3 d = p - c_;
  if (tau >= 0) {
    // f = tau  <=>  max_i(|d_i| - (h_i - tau)) = 0 inside the box: the shrunken box.
    const Vec3 hs = h_ - Vec3(tau, tau, tau);
    if (hs.x < 0 || hs.y < 0 || hs.z < 0) return kInf;  // no surface
    return std::fabs(boxSdf(d, hs));
  }
  // f = tau  <=>  sdf = L with L = -tau > 0: the offset surface of the convex box. The signed
  // distance is 1-Lipschitz and grows at unit rate along the outward normals, so the distance
  // to its level set L is |sdf - L|.
  return std::fabs(boxSdf(d, h_) + tau);
}

// -------------------------------------------------------------------------------------- Torus

Torus::Torus(Vec3 centre, double major, double minor) : c_(centre), R_(major), r_(minor) {
  requireFinite(centre, "torus centre");
  if (!(major >= 0) || !std::isfinite(major)) {
    std::ostringstream os;
    os << "torus major radius: expected a finite value >= 0, got " << major;
    throw InputError(os.str());
  }
  requirePositive(minor, "torus minor radius");
}

double Torus::value(const Vec3& p) const {
  const Vec3 d = p - c_;
  const double rho = std::hypot(d.x, d.y);
  return r_ - std::hypot(rho - R_, d.z);
}

Vec3 Torus::gradient(const Vec3& p) const {
  const Vec3 d = p - c_;
  const double rho = std::hypot(d.x, d.y);
  const double a = rho - R_;
  const double dc = std::hypot(a, d.z);  // distance to the core circle
  if (dc == 0) return {0, 0, 0};         // on the core circle (a ridge of f)
  // d(dc)/dx = a/dc * x/rho; on the axis (rho = 0) the radial direction is undefined: use 0.
  const double radial = rho > 0 ? a / (dc * rho) : 0.0;
  return {-radial * d.x, -radial * d.y, -d.z / dc};
}

double Torus::distanceToSurface(const Vec3& p, double tau) const {
  const double rs = r_ - tau;  // tube radius of the surface f = tau
  if (rs < 0) return kInf;
  // The surface is one of revolution, so the nearest point lies in p's meridian half-plane
  // (rho >= 0): there it is the circle of radius rs about (R, 0), restricted to rho >= 0.
  const Vec3 d = p - c_;
  const double rho = std::hypot(d.x, d.y);
  const double a = rho - R_, z = d.z;
  const double dc = std::hypot(a, z);
  if (dc == 0) return rs;  // every surface point is rs away
  const double rho_proj = R_ + rs * a / dc;
  if (rho_proj >= 0) return std::fabs(dc - rs);
  // Spindle torus (rs > R): the radial projection falls beyond the axis, so the nearest
  // surface point is an end of the arc, on the axis at z = +/- sqrt(rs^2 - R^2).
  const double e = std::sqrt(std::max(rs * rs - R_ * R_, 0.0));
  return std::min(std::hypot(rho, z - e), std::hypot(rho, z + e));
}

// ---------------------------------------------------------------------------- HydrogenOrbital

HydrogenOrbital::HydrogenOrbital(Vec3 centre, double bohr, const std::string& orbital)
    : c_(centre), a_(bohr), orbital_(orbital) {
  requireFinite(centre, "hydrogen centre");
  requirePositive(bohr, "hydrogen bohr radius");
  if (orbital == "1s") {
    kind_ = Kind::s1;
    max_ = 1.0;  // exp(-2t) at t = 0
  } else if (orbital == "2pz") {
    kind_ = Kind::p2z;
    max_ = 4.0 * std::exp(-2.0);  // t^2 e^-t peaks at t = 2 (cos^2 theta = 1)
  } else if (orbital == "3dz2") {
    kind_ = Kind::d3z2;
    // (3cos^2 theta - 1)^2 <= 4 (theta = 0); t^4 e^{-2t/3} peaks where 4t^3 = (2/3) t^4, t = 6.
    max_ = 4.0 * 1296.0 * std::exp(-4.0);
  } else {
    throw InputError("hydrogen orbital: expected \"1s\", \"2pz\" or \"3dz2\", got \"" + orbital + "\"");
  }
}

Vec3 HydrogenOrbital::argMax() const {
  switch (kind_) {
    case Kind::s1: return c_;
    case Kind::p2z: return c_ + Vec3(0, 0, 2 * a_);
    case Kind::d3z2: return c_ + Vec3(0, 0, 6 * a_);
  }
  return c_;
}

double HydrogenOrbital::value(const Vec3& p) const {
  const Vec3 d = p - c_;
  const double r = length(d);
  const double t = r / a_;
  switch (kind_) {
    case Kind::s1: return std::exp(-2 * t);
    case Kind::p2z: {
      const double zz = d.z / a_;
      return zz * zz * std::exp(-t) / max_;
    }
    case Kind::d3z2: {
      const double u = (3 * d.z * d.z - r * r) / (a_ * a_);
      return u * u * std::exp(-2 * t / 3) / max_;
    }
  }
  return 0;
}

Vec3 HydrogenOrbital::gradient(const Vec3& p) const {
  const Vec3 d = p - c_;
  const double r = length(d);
  if (r == 0) return {0, 0, 0};  // 1s: cusp; 2pz, 3dz2: a zero of the density
  const Vec3 rhat = d / r;
  const double t = r / a_;
  const double a2 = a_ * a_;
  switch (kind_) {
    case Kind::s1: return rhat * (-2.0 / a_ * std::exp(-2 * t));
    case Kind::p2z: {
      const double e = std::exp(-t) / max_;
      // grad (z^2/a^2) e^-t = e^-t (2z/a^2 zhat - z^2/a^3 rhat)
      return (Vec3(0, 0, 2 * d.z / a2) - rhat * (d.z * d.z / (a2 * a_))) * e;
    }
    case Kind::d3z2: {
      const double e = std::exp(-2 * t / 3) / max_;
      const double u = (3 * d.z * d.z - r * r) / a2;  // = (2z^2 - x^2 - y^2)/a^2
      const Vec3 gu = Vec3(-2 * d.x, -2 * d.y, 4 * d.z) / a2;
      // grad u^2 e^{-2t/3} = e^{-2t/3} (2u grad u - u^2 (2/(3a)) rhat)
      return (gu * (2 * u) - rhat * (u * u * 2.0 / (3.0 * a_))) * e;
    }
  }
  return {0, 0, 0};
}

// ------------------------------------------------------------------------------ MarschnerLobb

MarschnerLobb::MarschnerLobb(Vec3 bbox_min, Vec3 bbox_max, double fm, double alpha)
    : lo_(bbox_min), fm_(fm), alpha_(alpha) {
  requireFinite(bbox_min, "marschner_lobb bbox min");
  requireFinite(bbox_max, "marschner_lobb bbox max");
  const Vec3 ext = bbox_max - bbox_min;
  if (!(ext.x > 0 && ext.y > 0 && ext.z > 0)) {
    std::ostringstream os;
    os << "marschner_lobb: bounding box must have positive extent, got " << bbox_min << " to " << bbox_max;
    throw InputError(os.str());
  }
  if (!std::isfinite(fm)) throw InputError("marschner_lobb f_M: expected a finite value");
  if (!(alpha > -1) || !std::isfinite(alpha)) throw InputError("marschner_lobb alpha: expected a finite value > -1");
  scale_ = {2 / ext.x, 2 / ext.y, 2 / ext.z};
}

Vec3 MarschnerLobb::toUnit(const Vec3& p) const { return cmul(p - lo_, scale_) - Vec3(1, 1, 1); }

double MarschnerLobb::valueUnit(const Vec3& u) const {
  const double r = std::hypot(u.x, u.y);
  const double rho_r = std::cos(2 * kPi * fm_ * std::cos(kPi * r / 2));
  return (1 - std::sin(kPi * u.z / 2) + alpha_ * (1 + rho_r)) / (2 * (1 + alpha_));
}

double MarschnerLobb::value(const Vec3& p) const { return valueUnit(toUnit(p)); }

Vec3 MarschnerLobb::gradient(const Vec3& p) const {
  const Vec3 u = toUnit(p);
  const double r = std::hypot(u.x, u.y);
  const double k = 1 / (2 * (1 + alpha_));
  // rho_r'(r) = pi^2 f_M sin(pi r / 2) sin(2 pi f_M cos(pi r / 2))
  const double drho_r = kPi * kPi * fm_ * std::sin(kPi * r / 2) * std::sin(2 * kPi * fm_ * std::cos(kPi * r / 2));
  // d r / d(ux, uy) = (ux, uy)/r; drho_r / r stays bounded (-> pi^3 f_M/2 sin(2 pi f_M)) at r = 0.
  const double radial = r > 0 ? drho_r / r : kPi * kPi * kPi * fm_ / 2 * std::sin(2 * kPi * fm_);
  const Vec3 gu{k * alpha_ * radial * u.x, k * alpha_ * radial * u.y, -k * (kPi / 2) * std::cos(kPi * u.z / 2)};
  return cmul(gu, scale_);  // chain rule through u = (p - lo) * scale - 1
}

// -------------------------------------------------------------------------------------- Blobs

Blobs::Blobs(std::vector<Blob> blobs) : blobs_(std::move(blobs)) {
  if (blobs_.empty()) throw InputError("blobs: expected at least one blob");
  for (const Blob& b : blobs_) {
    requireFinite(b.centre, "blob centre");
    requirePositive(b.decay, "blob decay");
    if (!std::isfinite(b.strength)) throw InputError("blob strength: expected a finite value");
  }
}

double Blobs::value(const Vec3& p) const {
  double s = 0;
  for (const Blob& b : blobs_) {
    const Vec3 d = p - b.centre;
    s += b.strength * std::exp(-b.decay * dot(d, d));
  }
  return s;
}

Vec3 Blobs::gradient(const Vec3& p) const {
  Vec3 g{0, 0, 0};
  for (const Blob& b : blobs_) {
    const Vec3 d = p - b.centre;
    g += d * (-2 * b.decay * b.strength * std::exp(-b.decay * dot(d, d)));
  }
  return g;
}

// ----------------------------------------------------------------------------------- sampling

Volume<float> sampleField(const AnalyticField& f, int64_t nx, int64_t ny, int64_t nz, Vec3 spacing, Vec3 origin) {
  Volume<float> vol(nx, ny, nz, spacing, origin);
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, nz), [&](const tbb::blocked_range<int64_t>& rg) {
    for (int64_t k = rg.begin(); k != rg.end(); ++k)
      for (int64_t j = 0; j < ny; ++j)
        for (int64_t i = 0; i < nx; ++i)
          vol.at(i, j, k) = float(f.value(vol.indexToWorld(Vec3(double(i), double(j), double(k)))));
  });
  return vol;
}

Volume<float> sampleField(const AnalyticField& f, const ProceduralSpec& g) {
  return sampleField(f, g.nx, g.ny, g.nz, g.spacing, g.origin);
}

// ------------------------------------------------------------------------------------ factory

std::vector<std::string> proceduralKinds() {
  return {"sphere", "cube", "torus", "hydrogen", "marschner_lobb", "blobs"};
}

namespace {
std::string canonicalKind(const std::string& k) {
  if (k == "marschner-lobb" || k == "ml" || k == "marschnerlobb") return "marschner_lobb";
  for (const std::string& c : proceduralKinds())
    if (k == c) return c;
  std::string list;
  for (const std::string& c : proceduralKinds()) list += (list.empty() ? "" : ", ") + c;
  throw InputError("procedural source kind: expected one of " + list + ", got \"" + k + "\"");
}
}  // namespace

ProceduralSpec withDefaults(const ProceduralSpec& in) {
  ProceduralSpec s = in;
  s.kind = canonicalKind(in.kind);
  if (s.nx < 2 || s.ny < 2 || s.nz < 2) {
    std::ostringstream os;
    os << "procedural source: grid dimensions must be >= 2 on every axis, got " << s.nx << "x" << s.ny << "x" << s.nz;
    throw InputError(os.str());
  }
  requirePositive(s.spacing.x, "procedural source spacing.x");
  requirePositive(s.spacing.y, "procedural source spacing.y");
  requirePositive(s.spacing.z, "procedural source spacing.z");
  requireFinite(s.origin, "procedural source origin");

  const Vec3 ext = cmul(Vec3(double(s.nx - 1), double(s.ny - 1), double(s.nz - 1)), s.spacing);
  const double L = std::min(ext.x, std::min(ext.y, ext.z));
  const Vec3 C = s.origin + ext / 2;
  if (!finite(s.centre)) s.centre = C;
  if (std::isnan(s.radius)) s.radius = 0.35 * L;
  if (std::isnan(s.half_size)) s.half_size = 0.3 * L;
  if (std::isnan(s.major_radius)) s.major_radius = 0.25 * L;
  if (std::isnan(s.minor_radius)) s.minor_radius = 0.1 * L;
  if (s.kind == "hydrogen") {
    double k = 0;
    if (s.orbital == "1s") k = 3;
    else if (s.orbital == "2pz") k = 10;
    else if (s.orbital == "3dz2") k = 20;
    else throw InputError("hydrogen orbital: expected \"1s\", \"2pz\" or \"3dz2\", got \"" + s.orbital + "\"");
    if (std::isnan(s.bohr)) s.bohr = L / (2 * k);
  }
  if (s.kind == "blobs" && s.blobs.empty()) {
    const double decay = std::log(2.0) / ((0.2 * L) * (0.2 * L));
    s.blobs = {Blob{C - Vec3(0.15 * L, 0, 0), 1.0, decay}, Blob{C + Vec3(0.15 * L, 0, 0), 1.0, decay}};
  }
  return s;
}

FieldPtr makeField(const ProceduralSpec& spec) {
  const ProceduralSpec s = withDefaults(spec);
  if (s.kind == "sphere") return std::make_shared<Sphere>(s.centre, s.radius);
  if (s.kind == "cube") return std::make_shared<Cube>(s.centre, s.half_size);
  if (s.kind == "torus") return std::make_shared<Torus>(s.centre, s.major_radius, s.minor_radius);
  if (s.kind == "hydrogen") return std::make_shared<HydrogenOrbital>(s.centre, s.bohr, s.orbital);
  if (s.kind == "marschner_lobb") {
    const Vec3 hi = s.origin + cmul(Vec3(double(s.nx - 1), double(s.ny - 1), double(s.nz - 1)), s.spacing);
    return std::make_shared<MarschnerLobb>(s.origin, hi, s.ml_fm, s.ml_alpha);
  }
  return std::make_shared<Blobs>(s.blobs);  // "blobs" (canonicalKind rejected anything else)
}

}  // namespace voxlab::sources
