// Soft-object fields and their finite-radius sampling (thesis §5.2.1).
#include "soft/soft_field.h"
#include "soft/soft_field_internal.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace voxlab::soft {
namespace {

void requirePos(double x, size_t i, const char* what) {
  if (!(x > 0) || !std::isfinite(x)) {
    std::ostringstream os;
    os << "primitive " << i << ": " << what << " must be a finite value > 0, got " << x;
    throw InputError(os.str());
  }
}

using soft_internal::voxelCentre;

}  // namespace

PrimitiveKind parsePrimitiveKind(const std::string& s, const std::string& param) {
  if (s == "blob") return PrimitiveKind::Blob;
  if (s == "soft") return PrimitiveKind::Soft;
  if (s == "superquadric") return PrimitiveKind::Superquadric;
  throw InputError(param + ": unknown primitive kind '" + s + "' (expected blob, soft or superquadric)");
}

const char* primitiveKindName(PrimitiveKind k) {
  switch (k) {
    case PrimitiveKind::Blob: return "blob";
    case PrimitiveKind::Soft: return "soft";
    case PrimitiveKind::Superquadric: return "superquadric";
  }
  return "?";
}

SoftField::SoftField(std::vector<Primitive> prims, SoftCoefficients coef, BlobDistance blob)
    : prims_(std::move(prims)), coef_(coef), blob_(blob) {
  if (prims_.empty()) throw InputError("soft field: expected at least one primitive");
  if (!std::isfinite(coef_.a) || !std::isfinite(coef_.b) || !std::isfinite(coef_.c))
    throw InputError("soft field: coefficients a, b, c must be finite");
  for (size_t i = 0; i < prims_.size(); ++i) {
    const Primitive& q = prims_[i];
    if (!std::isfinite(q.centre.x) || !std::isfinite(q.centre.y) || !std::isfinite(q.centre.z)) {
      std::ostringstream os;
      os << "primitive " << i << ": centre must be finite, got " << q.centre;
      throw InputError(os.str());
    }
    if (!std::isfinite(q.strength)) {
      std::ostringstream os;
      os << "primitive " << i << ": strength must be finite, got " << q.strength;
      throw InputError(os.str());
    }
    switch (q.kind) {
      case PrimitiveKind::Soft: requirePos(q.radius, i, "radius"); break;
      case PrimitiveKind::Superquadric:
        requirePos(q.e1, i, "exponent e1");
        requirePos(q.e2, i, "exponent e2");
        requirePos(q.decay, i, "decay");
        break;
      case PrimitiveKind::Blob: requirePos(q.decay, i, "decay"); break;
    }
  }
}

double SoftField::contribution(const Primitive& q, const Vec3& p) const {
  const Vec3 d = p - q.centre;
  switch (q.kind) {
    case PrimitiveKind::Soft: {
      const double r2 = dot(d, d), R2 = q.radius * q.radius;
      return r2 < R2 ? q.strength * wyvill(r2 / R2) : 0.0;
    }
    case PrimitiveKind::Blob: {
      const double r2 = dot(d, d);
      return q.strength * std::exp(-q.decay * (blob_ == BlobDistance::Squared ? r2 : std::sqrt(r2)));
    }
    case PrimitiveKind::Superquadric: {
      const double r =
          std::pow(std::pow(std::fabs(d.x), 2.0 / q.e2) + std::pow(std::fabs(d.y), 2.0 / q.e2), q.e2 / q.e1) +
          std::pow(std::fabs(d.z), 2.0 / q.e1);
      return q.strength * std::exp(-q.decay * r);
    }
  }
  return 0.0;
}

double SoftField::value(const Vec3& p) const {
  double s = 0.0;
  for (const Primitive& q : prims_) s += contribution(q, p);
  return s;
}

Vec3 SoftField::gradient(const Vec3& p) const {
  Vec3 g{0, 0, 0};
  bool numeric = false;
  for (const Primitive& q : prims_) {
    const Vec3 d = p - q.centre;
    const double r2 = dot(d, d);
    switch (q.kind) {
      case PrimitiveKind::Soft: {
        const double R2 = q.radius * q.radius;
        if (r2 < R2) {
          const double s = r2 / R2;
          g += d * (q.strength * ((3 * coef_.a * s + 2 * coef_.b) * s + coef_.c) * 2.0 / R2);
        }
        break;
      }
      case PrimitiveKind::Blob:
        if (blob_ == BlobDistance::Squared) {
          g += d * (-2.0 * q.decay * q.strength * std::exp(-q.decay * r2));
        } else if (r2 > 0) {
          const double r = std::sqrt(r2);
          g += d * (-q.decay * q.strength * std::exp(-q.decay * r) / r);
        }
        break;
      case PrimitiveKind::Superquadric: numeric = true; break;
    }
  }
  if (numeric) {  // superquadric terms by central differences
    const double h = 1e-5;
    for (int a = 0; a < 3; ++a) {
      Vec3 e{0, 0, 0};
      e[a] = h;
      double s = 0;
      for (const Primitive& q : prims_)
        if (q.kind == PrimitiveKind::Superquadric) s += contribution(q, p + e) - contribution(q, p - e);
      g[a] += s / (2 * h);
    }
  }
  return g;
}

Volume<float> sampleSoftField(const SoftField& f, int64_t nx, int64_t ny, int64_t nz, Vec3 spacing, Vec3 origin,
                              SampleStats* stats) {
  if (nx < 1 || ny < 1 || nz < 1) throw InputError("soft field: dims must be positive");
  if (!(spacing.x > 0 && spacing.y > 0 && spacing.z > 0)) throw InputError("soft field: spacing must be positive");
  Volume<float> vol(nx, ny, nz, spacing, origin);
  const auto& prims = f.primitives();
  const size_t np = prims.size();
  std::vector<soft_internal::VoxelBox> boxes(np);
  for (size_t q = 0; q < np; ++q)
    if (prims[q].kind == PrimitiveKind::Soft)
      boxes[q] = soft_internal::voxelBox(prims[q], {nx, ny, nz}, spacing, origin);
  std::vector<uint64_t> evals(size_t(nz), 0), tested(size_t(nz), 0);
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, nz), [&](const tbb::blocked_range<int64_t>& r) {
    std::vector<double> acc(size_t(nx * ny));
    for (int64_t k = r.begin(); k != r.end(); ++k) {
      std::fill(acc.begin(), acc.end(), 0.0);
      uint64_t ev = 0, te = 0;
      for (size_t qi = 0; qi < np; ++qi) {
        const Primitive& q = prims[qi];
        if (q.kind != PrimitiveKind::Soft) {
          for (int64_t j = 0; j < ny; ++j)
            for (int64_t i = 0; i < nx; ++i)
              acc[size_t(j * nx + i)] += f.contribution(q, voxelCentre(origin, spacing, i, j, k));
          ev += uint64_t(nx * ny);
          continue;
        }
        const soft_internal::VoxelBox& b = boxes[qi];
        if (k < b.lo[2] || k > b.hi[2] || b.lo[0] > b.hi[0] || b.lo[1] > b.hi[1]) continue;
        const double R2 = q.radius * q.radius;
        for (int64_t j = b.lo[1]; j <= b.hi[1]; ++j) {
          for (int64_t i = b.lo[0]; i <= b.hi[0]; ++i) {
            const Vec3 d = voxelCentre(origin, spacing, i, j, k) - q.centre;
            const double r2 = dot(d, d);
            ++te;
            if (r2 < R2) {  // the same expression as SoftField::contribution
              acc[size_t(j * nx + i)] += q.strength * f.wyvill(r2 / R2);
              ++ev;
            }
          }
        }
      }
      float* out = &vol.at(0, 0, k);
      for (size_t x = 0; x < acc.size(); ++x) out[x] = float(acc[x]);
      evals[size_t(k)] = ev;
      tested[size_t(k)] = te;
    }
  });
  if (stats) {
    *stats = {};
    stats->voxels = uint64_t(nx * ny * nz);
    stats->all_pairs = stats->voxels * np;
    for (int64_t k = 0; k < nz; ++k) {
      stats->primitive_evaluations += evals[size_t(k)];
      stats->box_voxels += tested[size_t(k)];
    }
  }
  return vol;
}

Volume<float> sampleDirect(const SoftField& f, int64_t nx, int64_t ny, int64_t nz, Vec3 spacing, Vec3 origin) {
  Volume<float> vol(nx, ny, nz, spacing, origin);
  tbb::parallel_for(int64_t(0), nz, [&](int64_t k) {
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i) vol.at(i, j, k) = float(f.value(voxelCentre(origin, spacing, i, j, k)));
  });
  return vol;
}

double softIsoRadius(const SoftCoefficients& coef, double R, double strength, double tau) {
  if (!(R > 0)) throw InputError("radius: must be > 0");
  if (!(tau > 0 && tau < strength))
    throw InputError("tau: the threshold must lie in (0, strength) for a soft object to have a surface");
  SoftField one({Primitive{PrimitiveKind::Soft, {0, 0, 0}, strength, 1.0, R}}, coef);
  double lo = 0, hi = R;  // value(lo) >= tau > value(hi) = 0 (C decreasing on [0, R])
  for (int it = 0; it < 200 && hi - lo > 1e-14 * R; ++it) {
    const double mid = 0.5 * (lo + hi);
    (one.value({mid, 0, 0}) >= tau ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

namespace soft_internal {

VoxelBox voxelBox(const Primitive& q, const std::array<int64_t, 3>& n, const Vec3& spacing, const Vec3& origin) {
  VoxelBox b;
  for (int a = 0; a < 3; ++a) {
    const double R = q.radius;
    double lo = std::ceil((q.centre[a] - R - origin[a]) / spacing[a]) - 1;
    double hi = std::floor((q.centre[a] + R - origin[a]) / spacing[a]) + 1;
    lo = std::min(std::max(lo, 0.0), double(n[a]));  // clamped before the integer conversion
    hi = std::max(std::min(hi, double(n[a] - 1)), -1.0);
    b.lo[a] = int64_t(lo);
    b.hi[a] = hi < lo ? int64_t(lo) - 1 : int64_t(hi);
  }
  return b;
}

}  // namespace soft_internal
}  // namespace voxlab::soft
