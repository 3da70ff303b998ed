#include "core/field.h"
#include <algorithm>
#include <limits>

#include <cmath>

namespace voxlab {

Vec3 AnalyticField::gradient(const Vec3& p) const {
  const double h = 1e-5;
  return {(value(p + Vec3(h, 0, 0)) - value(p - Vec3(h, 0, 0))) / (2 * h),
          (value(p + Vec3(0, h, 0)) - value(p - Vec3(0, h, 0))) / (2 * h),
          (value(p + Vec3(0, 0, h)) - value(p - Vec3(0, 0, h))) / (2 * h)};
}

double AnalyticField::distanceToSurface(const Vec3& p, double tau) const {
  // Damped Newton projection onto f = tau: a step is accepted only if it reduces |f - tau|,
  // else halved (backtracking), so it cannot run off along a flat gradient. If it does not
  // converge, the first-order estimate |f - tau| / |grad f| at p is returned instead.
  Vec3 q = p;
  double r = value(q) - tau;
  const double r0 = std::fabs(r);
  const double tol = 1e-10 * std::max(1.0, std::fabs(tau));
  for (int it = 0; it < 100 && std::fabs(r) > tol; ++it) {
    const Vec3 g = gradient(q);
    const double g2 = dot(g, g);
    if (g2 < 1e-30) break;
    Vec3 step = g * (r / g2);
    bool improved = false;
    for (int h = 0; h < 40; ++h, step = step * 0.5) {
      const double rn = value(q - step) - tau;
      if (std::fabs(rn) < std::fabs(r)) {
        q -= step;
        r = rn;
        improved = true;
        break;
      }
    }
    if (!improved || length(step) < 1e-12) break;
  }
  if (std::fabs(r) <= std::max(tol, 1e-6 * r0)) return length(q - p);
  const Vec3 g = gradient(p);
  const double gl = length(g);
  return gl > 0 ? r0 / gl : std::numeric_limits<double>::infinity();
}

namespace {
class AffineField final : public AnalyticField {
 public:
  AffineField(FieldPtr f, double s, double o) : f_(std::move(f)), s_(s), o_(o) {}
  std::string name() const override { return f_->name(); }
  double value(const Vec3& p) const override { return s_ * f_->value(p) + o_; }
  Vec3 gradient(const Vec3& p) const override { return f_->gradient(p) * s_; }
  double distanceToSurface(const Vec3& p, double tau) const override {
    return f_->distanceToSurface(p, (tau - o_) / s_);
  }
  bool exactDistance() const override { return f_->exactDistance(); }

 private:
  FieldPtr f_;
  double s_, o_;
};
}  // namespace

FieldPtr affineField(FieldPtr inner, double scale, double offset) {
  return std::make_shared<AffineField>(std::move(inner), scale, offset);
}

}  // namespace voxlab
