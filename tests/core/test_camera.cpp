// Tests for voxlab::Camera: the thesis angle convention, framing and primary rays.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/camera.h"
#include "core/error.h"

using namespace voxlab;

namespace {

void expectVec(const Vec3& a, const Vec3& b, double tol = 0) {
  EXPECT_NEAR(a.x, b.x, tol) << a << " vs " << b;
  EXPECT_NEAR(a.y, b.y, tol) << a << " vs " << b;
  EXPECT_NEAR(a.z, b.z, tol) << a << " vs " << b;
}

void expectOrthonormal(const Camera& c) {
  EXPECT_NEAR(length(c.forward()), 1, 1e-12);
  EXPECT_NEAR(length(c.right()), 1, 1e-12);
  EXPECT_NEAR(length(c.up()), 1, 1e-12);
  EXPECT_NEAR(dot(c.forward(), c.right()), 0, 1e-12);
  EXPECT_NEAR(dot(c.forward(), c.up()), 0, 1e-12);
  EXPECT_NEAR(dot(c.right(), c.up()), 0, 1e-12);
  expectVec(cross(c.right(), c.up()), -c.forward(), 1e-12);
}

const std::vector<Vec3> kAngleTriples = {{0, 0, 0},     {45, 0, 45},    {45, 45, 45},     {0, 90, 0},   {90, 0, 0},
                                         {30, 60, -20}, {17, 123, 301}, {180, 35.5, 270}, {-45, 10, 0}, {35.26, 45, 0}};

}  // namespace

TEST(Camera, ParseAngles) {
  EXPECT_EQ(parseAngles("45,0,45"), Vec3(45, 0, 45));
  EXPECT_EQ(parseAngles(" 0, 90 ,0 "), Vec3(0, 90, 0));
  EXPECT_EQ(parseAngles("-12.5,1e1,+3"), Vec3(-12.5, 10, 3));
  for (const char* bad : {"", "45,0", "1,2,3,4", "a,b,c", "1,,2", "nan,0,0", "1,2,3x", "45;0;45", "1,2,"}) {
    try {
      parseAngles(bad);
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("\"") + bad + "\""), std::string::npos) << e.what();
    }
  }
}

TEST(Camera, AxisAnglesGiveDocumentedFrames) {
  const Vec3 lo{-1, -1, -1}, hi{1, 1, 1};
  Camera c0 = Camera::fromAngles({0, 0, 0}, lo, hi, 32, 32);
  EXPECT_EQ(c0.forward(), Vec3(0, 0, -1));
  EXPECT_EQ(c0.right(), Vec3(1, 0, 0));
  EXPECT_EQ(c0.up(), Vec3(0, 1, 0));
  Camera cy = Camera::fromAngles({0, 90, 0}, lo, hi, 32, 32);
  EXPECT_EQ(cy.forward(), Vec3(1, 0, 0));
  EXPECT_EQ(cy.right(), Vec3(0, 0, 1));
  EXPECT_EQ(cy.up(), Vec3(0, 1, 0));
  Camera cx = Camera::fromAngles({90, 0, 0}, lo, hi, 32, 32);
  EXPECT_EQ(cx.forward(), Vec3(0, -1, 0));
  EXPECT_EQ(cx.right(), Vec3(1, 0, 0));
  EXPECT_EQ(cx.up(), Vec3(0, 0, -1));
  // rz is an image rotation: the view direction is unchanged and the volume turns
  // counter-clockwise in the image (its +x axis now points up).
  Camera cz = Camera::fromAngles({0, 0, 90}, lo, hi, 32, 32);
  EXPECT_EQ(cz.forward(), Vec3(0, 0, -1));
  EXPECT_EQ(cz.right(), Vec3(0, -1, 0));
  EXPECT_EQ(cz.up(), Vec3(1, 0, 0));
  // The eye sits in front of the centre, against the view direction.
  const Vec3 centre{0, 0, 0};
  EXPECT_GT(dot(centre - c0.eye(), c0.forward()), 0);
  for (const Vec3& a : kAngleTriples) expectOrthonormal(Camera::fromAngles(a, lo, hi, 32, 32));
  // 45,0,45 (worked by hand from R = Rz(45)·Rx(45)): the view direction of 45,0,0, the
  // image turned by 45 degrees.
  Camera c45 = Camera::fromAngles({45, 0, 45}, lo, hi, 32, 32);
  const double s = std::sqrt(0.5);
  expectVec(c45.forward(), {0, -s, -s}, 1e-15);
  expectVec(c45.right(), {s, -0.5, 0.5}, 1e-15);
  expectVec(c45.up(), {s, 0.5, -0.5}, 1e-15);
}

TEST(Camera, OrthographicRaysAreParallelAndBoundTheSphere) {
  const Vec3 lo{-1, -2, -3}, hi{4, 1, 2};
  const Vec3 centre = (lo + hi) * 0.5;
  const double r = 0.5 * length(hi - lo);
  for (const Vec3& a : kAngleTriples) {
    Camera cam = Camera::fromAngles(a, lo, hi, 40, 30);
    for (int py : {0, 7, 29})
      for (int px : {0, 13, 39}) {
        Ray ray = cam.ray(px, py);
        EXPECT_EQ(ray.dir, cam.forward());
        EXPECT_EQ(ray.tmin, 0);
        EXPECT_NEAR(dot(ray.origin - cam.eye(), cam.forward()), 0, 1e-12);  // one origin plane
        const double tc = dot(centre - ray.origin, ray.dir);                // closest approach
        EXPECT_GE(tc - r, 0.0);                                             // in front of the sphere
        EXPECT_GE(ray.tmax, (tc + r) * (1 - 1e-14));                        // reaches past it
      }
    // Neighbouring pixels are one pixel apart, along right / -up.
    expectVec(cam.ray(5, 3).origin - cam.ray(4, 3).origin, cam.right() * cam.pixelSize(), 1e-12);
    expectVec(cam.ray(4, 4).origin - cam.ray(4, 3).origin, -cam.up() * cam.pixelSize(), 1e-12);
  }
  // Square pixels: the shorter side spans the sphere's diameter; zoom magnifies.
  Camera cam = Camera::fromAngles({0, 0, 0}, lo, hi, 40, 30);
  EXPECT_NEAR(cam.pixelSize() * 30, 2 * r, 1e-12);
  EXPECT_NEAR(Camera::fromAngles({0, 0, 0}, lo, hi, 40, 30, Projection::Orthographic, 30, 2).pixelSize(),
              cam.pixelSize() / 2, 1e-15);
}

TEST(Camera, BoxCornersProjectInsideTheImage) {
  const Vec3 lo{-1, -2, -3}, hi{4, 1, 2};
  for (Projection p : {Projection::Orthographic, Projection::Perspective})
    for (auto [w, h] : std::vector<std::pair<int, int>>{{64, 48}, {48, 64}, {100, 100}})
      for (const Vec3& a : kAngleTriples) {
        Camera cam = Camera::fromAngles(a, lo, hi, w, h, p, 40);
        for (int k = 0; k < 8; ++k) {
          const Vec3 corner{k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z};
          const Vec3 q = cam.project(corner);
          EXPECT_GE(q.x, -1e-9) << cam.describe();
          EXPECT_LE(q.x, w + 1e-9) << cam.describe();
          EXPECT_GE(q.y, -1e-9) << cam.describe();
          EXPECT_LE(q.y, h + 1e-9) << cam.describe();
          EXPECT_GT(q.z, 0) << cam.describe();
          // The ray through the projected position passes through the corner, within [tmin, tmax].
          Ray ray = cam.ray(q.x - 0.5, q.y - 0.5);
          const Vec3 d = corner - ray.origin;
          const double t = dot(d, ray.dir);
          EXPECT_NEAR(length(d - ray.dir * t), 0, 1e-9);
          EXPECT_GE(t, ray.tmin);
          EXPECT_LE(t, ray.tmax);
        }
      }
}

TEST(Camera, PerspectiveRaysFanOutFromTheEye) {
  const Vec3 lo{0, 0, 0}, hi{2, 2, 2};
  Camera cam = Camera::fromAngles({45, 45, 45}, lo, hi, 41, 31, Projection::Perspective, 30);
  EXPECT_NEAR(cam.fovDegrees(), 30, 1e-12);
  Ray centre = cam.ray(20, 15);  // centre pixel of an odd-sized image
  expectVec(centre.dir, cam.forward(), 1e-15);
  EXPECT_EQ(centre.origin, cam.eye());
  // The sphere just fits the (smaller, vertical) fov: eye distance r / sin(15 deg).
  const double r = std::sqrt(3.0);
  EXPECT_NEAR(length(cam.eye() - Vec3(1, 1, 1)), r / std::sin(15 * M_PI / 180), 1e-12);
  Ray top = cam.ray(20, -0.5);  // upper image edge
  EXPECT_NEAR(std::acos(dot(top.dir, cam.forward())) * 180 / M_PI, 15, 1e-9);
  for (int py : {0, 30})
    for (int px : {0, 40}) EXPECT_NEAR(length(cam.ray(px, py).dir), 1, 1e-15);
  Camera zoomed = Camera::fromAngles({45, 45, 45}, lo, hi, 41, 31, Projection::Perspective, 30, 2);
  EXPECT_EQ(zoomed.eye(), cam.eye());
  EXPECT_NEAR(std::tan(zoomed.fovDegrees() * M_PI / 360), std::tan(15 * M_PI / 180) / 2, 1e-12);
}

TEST(Camera, LookAtGivesOrthonormalBasis) {
  Camera cam = Camera::lookAt({1, 2, 3}, {-2, 0.5, 4}, {0, 0, 1}, 64, 48);
  expectOrthonormal(cam);
  expectVec(cam.forward(), normalize(Vec3(-3, -1.5, 1)), 1e-15);
  EXPECT_GT(dot(cam.up(), Vec3(0, 0, 1)), 0);
  EXPECT_NEAR(dot(cam.right(), Vec3(0, 0, 1)), 0, 1e-15);
  Camera simple = Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 10, 10, Projection::Orthographic, 30, 4);
  EXPECT_EQ(simple.forward(), Vec3(0, 0, -1));
  EXPECT_EQ(simple.right(), Vec3(1, 0, 0));
  EXPECT_EQ(simple.up(), Vec3(0, 1, 0));
  EXPECT_DOUBLE_EQ(simple.pixelSize(), 0.4);
  expectVec(simple.ray(0, 0).origin, {-1.8, 1.8, 5}, 1e-15);
  EXPECT_TRUE(std::isinf(simple.ray(0, 0).tmax));
  EXPECT_THROW(Camera::lookAt({1, 1, 1}, {1, 1, 1}, {0, 1, 0}, 8, 8), InputError);
  EXPECT_THROW(Camera::lookAt({0, 0, 0}, {0, 2, 0}, {0, 1, 0}, 8, 8), InputError);
  EXPECT_THROW(Camera::lookAt({0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 0, 8), InputError);
}

TEST(Camera, DescribeAndValidation) {
  Camera cam = Camera::fromAngles({45, 0, 45}, {0, 0, 0}, {1, 1, 1}, 20, 10);
  const std::string d = cam.describe();
  EXPECT_NE(d.find("orthographic 20x10"), std::string::npos) << d;
  EXPECT_NE(d.find("angles=45,0,45"), std::string::npos) << d;
  EXPECT_NE(Camera::fromAngles({0, 0, 0}, {0, 0, 0}, {1, 1, 1}, 20, 10, Projection::Perspective)
                .describe()
                .find("perspective"),
            std::string::npos);
  EXPECT_THROW(Camera::fromAngles({0, 0, 0}, {0, 0, 0}, {1, 1, 1}, 0, 10), InputError);
  EXPECT_THROW(Camera::fromAngles({0, 0, 0}, {0, 0, 0}, {1, 1, 1}, 10, 10, Projection::Orthographic, 30, 0),
               InputError);
  EXPECT_THROW(Camera::fromAngles({0, 0, 0}, {0, 0, 0}, {1, 1, 1}, 10, 10, Projection::Perspective, 180), InputError);
  EXPECT_THROW(Camera::fromAngles({0, 0, 0}, {1, 0, 0}, {0, 1, 1}, 10, 10), InputError);
}
