// Camera construction (thesis rotation angles or eye/target/up), primary rays and projection.
#include "core/camera.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "core/error.h"

namespace voxlab {

namespace {

constexpr double kPi = 3.14159265358979323846;
double radians(double deg) { return deg * kPi / 180.0; }

void checkSize(int w, int h, const char* who) {
  if (w < 1 || h < 1)
    throw InputError(std::string(who) + ": image size " + std::to_string(w) + "x" + std::to_string(h) +
                     " must be at least 1x1");
}

void checkFov(double fov_deg, const char* who) {
  if (!(fov_deg > 0 && fov_deg < 180))
    throw InputError(std::string(who) + ": field of view " + std::to_string(fov_deg) + " degrees must lie in (0, 180)");
}

/// Row-major 3x3 matrix product.
struct Mat3 {
  double m[3][3];
  Mat3 operator*(const Mat3& o) const {
    Mat3 r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double s = 0;
        for (int k = 0; k < 3; ++k) s += m[i][k] * o.m[k][j];
        r.m[i][j] = s;
      }
    return r;
  }
  Vec3 row(int i) const { return {m[i][0], m[i][1], m[i][2]}; }
};

/// cos/sin with exact values at multiples of 90 degrees (so axis views give exact vectors).
void cosSin(double deg, double& c, double& s) {
  double q = deg / 90.0;
  if (q == std::floor(q) && std::fabs(q) < 1e9) {
    static const double cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    long k = ((long(q) % 4) + 4) % 4;
    c = cs[k][0];
    s = cs[k][1];
    return;
  }
  c = std::cos(radians(deg));
  s = std::sin(radians(deg));
}

Mat3 rotX(double deg) {
  double c, s;
  cosSin(deg, c, s);
  return Mat3{{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
}
Mat3 rotY(double deg) {
  double c, s;
  cosSin(deg, c, s);
  return Mat3{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
}
Mat3 rotZ(double deg) {
  double c, s;
  cosSin(deg, c, s);
  return Mat3{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

}  // namespace

Camera Camera::fromAngles(Vec3 angles_deg, Vec3 bbox_min, Vec3 bbox_max, int w, int h, Projection p, double fov_deg,
                          double zoom) {
  checkSize(w, h, "Camera::fromAngles");
  if (!(zoom > 0) || !std::isfinite(zoom))
    throw InputError("Camera::fromAngles: zoom " + std::to_string(zoom) + " must be positive");
  if (p == Projection::Perspective) checkFov(fov_deg, "Camera::fromAngles");
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(angles_deg[i]) || !std::isfinite(bbox_min[i]) || !std::isfinite(bbox_max[i]) ||
        bbox_min[i] > bbox_max[i])
      throw InputError("Camera::fromAngles: invalid angles or bounding box");

  // Volume rotation R = Rz·Ry·Rx in the viewer frame (x right, y up, looking along -z); the
  // camera axes in volume coordinates are the rows of R (R^T applied to the viewer axes).
  const Mat3 R = rotZ(angles_deg.z) * rotY(angles_deg.y) * rotX(angles_deg.x);
  Camera cam;
  cam.projection_ = p;
  cam.width_ = w;
  cam.height_ = h;
  cam.right_ = R.row(0);
  cam.up_ = R.row(1);
  cam.forward_ = -R.row(2);
  cam.has_angles_ = true;
  cam.angles_deg_ = angles_deg;

  const Vec3 centre = (bbox_min + bbox_max) * 0.5;
  double r = 0.5 * length(bbox_max - bbox_min);
  if (!(r > 0)) r = 1;  // a point "box": frame a unit sphere around it
  if (p == Projection::Orthographic) {
    cam.pixel_size_ = 2.0 * r / (double(std::min(w, h)) * zoom);
    cam.eye_ = centre - cam.forward_ * (2.0 * r);
    cam.tmax_ = 3.0 * r;
  } else {
    const double half_v = 0.5 * radians(fov_deg);
    const double half_h = std::atan(std::tan(half_v) * double(w) / double(h));
    const double d = r / std::sin(std::min(half_v, half_h));
    cam.eye_ = centre - cam.forward_ * d;
    cam.pixel_size_ = 2.0 * std::tan(half_v) / zoom / double(h);
    cam.tmax_ = d + r;
  }
  return cam;
}

Camera Camera::lookAt(Vec3 eye, Vec3 target, Vec3 up, int w, int h, Projection p, double fov_deg, double ortho_height) {
  checkSize(w, h, "Camera::lookAt");
  const Vec3 view = target - eye;
  const double dist = length(view);
  if (!(dist > 0)) throw InputError("Camera::lookAt: eye and target coincide");
  Camera cam;
  cam.projection_ = p;
  cam.width_ = w;
  cam.height_ = h;
  cam.eye_ = eye;
  cam.forward_ = view / dist;
  Vec3 rt = cross(cam.forward_, up);
  if (!(length(rt) > 1e-12 * length(up))) throw InputError("Camera::lookAt: up is parallel to the view direction");
  cam.right_ = normalize(rt);
  cam.up_ = normalize(cross(cam.right_, cam.forward_));
  cam.tmax_ = std::numeric_limits<double>::infinity();
  if (p == Projection::Perspective) {
    checkFov(fov_deg, "Camera::lookAt");
    cam.pixel_size_ = 2.0 * std::tan(0.5 * radians(fov_deg)) / double(h);
  } else {
    if (!(ortho_height > 0)) {
      checkFov(fov_deg, "Camera::lookAt");
      ortho_height = 2.0 * dist * std::tan(0.5 * radians(fov_deg));
    }
    if (!std::isfinite(ortho_height)) throw InputError("Camera::lookAt: orthographic extent must be finite");
    cam.pixel_size_ = ortho_height / double(h);
  }
  return cam;
}

Ray Camera::ray(double px, double py) const {
  const double u = (px + 0.5 - 0.5 * width_) * pixel_size_;
  const double v = (0.5 * height_ - (py + 0.5)) * pixel_size_;
  Ray r;
  r.tmin = 0;
  r.tmax = tmax_;
  if (projection_ == Projection::Orthographic) {
    r.origin = eye_ + right_ * u + up_ * v;
    r.dir = forward_;
  } else {
    r.origin = eye_;
    r.dir = normalize(forward_ + right_ * u + up_ * v);
  }
  return r;
}

Vec3 Camera::project(const Vec3& p_world) const {
  const Vec3 d = p_world - eye_;
  const double z = dot(d, forward_);
  double s = pixel_size_;
  if (projection_ == Projection::Perspective) s *= z;
  return {dot(d, right_) / s + 0.5 * width_, 0.5 * height_ - dot(d, up_) / s, z};
}

double Camera::fovDegrees() const {
  if (projection_ != Projection::Perspective) return 0;
  return 2.0 * std::atan(0.5 * pixel_size_ * height_) * 180.0 / kPi;
}

std::string Camera::describe() const {
  std::ostringstream os;
  os.precision(6);
  os << (projection_ == Projection::Orthographic ? "orthographic " : "perspective ") << width_ << "x" << height_;
  if (has_angles_) os << " angles=" << angles_deg_.x << "," << angles_deg_.y << "," << angles_deg_.z;
  os << " eye=" << eye_ << " forward=" << forward_ << " up=" << up_;
  if (projection_ == Projection::Orthographic)
    os << " pixel=" << pixel_size_ << " extent=" << pixel_size_ * width_ << "x" << pixel_size_ * height_;
  else os << " fov=" << fovDegrees() << "deg";
  return os.str();
}

Vec3 parseAngles(const std::string& text) {
  auto fail = [&]() -> InputError {
    return InputError("view angles \"" + text +
                      "\": expected three comma-separated numbers in degrees (rx,ry,rz), e.g. \"45,0,45\"");
  };
  Vec3 out;
  size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    size_t end = text.find(',', start);
    if ((i < 2) != (end != std::string::npos)) throw fail();
    std::string part = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const char* b = part.c_str();
    char* e = nullptr;
    errno = 0;
    double v = std::strtod(b, &e);
    if (e == b || errno == ERANGE || !std::isfinite(v)) throw fail();
    while (*e == ' ' || *e == '\t') ++e;
    if (*e != '\0') throw fail();
    out[i] = v;
    start = end + 1;
  }
  return out;
}

}  // namespace voxlab
