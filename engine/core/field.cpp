#include "core/field.h"

#include <cmath>

namespace voxlab {

Vec3 AnalyticField::gradient(const Vec3& p) const {
  const double h = 1e-5;
  return {(value(p + Vec3(h, 0, 0)) - value(p - Vec3(h, 0, 0))) / (2 * h),
          (value(p + Vec3(0, h, 0)) - value(p - Vec3(0, h, 0))) / (2 * h),
          (value(p + Vec3(0, 0, h)) - value(p - Vec3(0, 0, h))) / (2 * h)};
}

double AnalyticField::distanceToSurface(const Vec3& p, double tau) const {
  Vec3 q = p;
  for (int it = 0; it < 50; ++it) {
    double r = value(q) - tau;
    Vec3 g = gradient(q);
    double g2 = dot(g, g);
    if (g2 < 1e-30) break;
    Vec3 step = g * (r / g2);
    q -= step;
    if (length(step) < 1e-10) break;
  }
  return length(q - p);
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
