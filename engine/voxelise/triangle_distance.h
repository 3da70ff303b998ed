// Point–triangle distance (thesis §5.5.2–5.5.4) in three forms, each with its per-triangle
// precomputation: the thesis's 3D method (projection onto the plane, angle-bisector regions,
// projection onto the edge: eqs. 5.5–5.17), the thesis's 2D method (rotate the triangle into the
// yz plane, edge equations, eq. 5.18) and a modern exact closest-point routine (Ericson,
// Real-Time Collision Detection §5.1.5, Voronoi regions by barycentric dot products).
// All in double precision. Header-only so the voxel loops inline them.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/triangle.h"
#include "core/vec.h"

namespace voxlab::voxelise {

enum class DistanceMethod { ThreeD, TwoD, Exact };

/// Distance from p to segment ab (used for degenerate triangles by every method).
inline double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = dot(ab, ab);
  double t = l2 > 0 ? dot(p - a, ab) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return length(p - (a + ab * t));
}

/// @brief One triangle with the precomputed quantities of all three methods.
///
/// `plane_n` (unit normal) and `plane_d` give the signed plane distance dot(n, p) - d used by
/// the culling of §5.5.5 (for the 2D method it is the rotated x coordinate, the same value).
struct PreparedTriangle {
  Vec3 p1, p2, p3;
  bool degenerate = false;  ///< zero area: distance to the three edges
  // plane (all methods)
  Vec3 plane_n;
  double plane_d = 0;
  // 3D method (eqs. 5.5, 5.10 precomputed)
  Vec3 Np;          ///< P1P2 × P1P3
  Vec3 V1, V2, V3;  ///< angle bisectors at P1, P2, P3
  // 2D method: rows of the rotation (ex = normal, ey, ez = P1P2 direction), P2 = (0, L),
  // P3 = (c_y, c_z) in the (y, z) plane.
  Vec3 ex, ey, ez;
  double L = 0, cy = 0, cz = 0;
  // Bounding sphere (for the lower bound |p - centre| - radius of the binned search)
  Vec3 centre;
  double radius = 0;

  static PreparedTriangle make(const Vec3& a, const Vec3& b, const Vec3& c) {
    PreparedTriangle t;
    t.p1 = a;
    t.p2 = b;
    t.p3 = c;
    t.Np = cross(b - a, c - a);
    t.centre = (a + b + c) / 3.0;
    t.radius = std::max({length(a - t.centre), length(b - t.centre), length(c - t.centre)}) * (1 + 1e-12);
    const double nl = length(t.Np);
    const double scale = std::max({length(b - a), length(c - a), length(c - b)});
    t.degenerate = !(nl > 1e-14 * scale * scale) || scale == 0;
    if (t.degenerate) return t;
    t.plane_n = t.Np / nl;
    t.plane_d = dot(t.plane_n, a);
    auto unit = [](const Vec3& v) { return v / length(v); };
    t.V1 = unit(b - a) + unit(c - a);
    t.V2 = unit(c - b) + unit(a - b);
    t.V3 = unit(a - c) + unit(b - c);
    t.ez = unit(b - a);
    t.ex = t.plane_n;
    t.ey = cross(t.ex, t.ez);  // ex, ey, ez right-handed; P3 has y > 0
    t.L = length(b - a);
    t.cy = dot(c - a, t.ey);
    t.cz = dot(c - a, t.ez);
    return t;
  }
  double planeDistance(const Vec3& p) const { return dot(plane_n, p) - plane_d; }
  double degenerateDistance(const Vec3& p) const {
    return std::min({segmentDistance(p, p1, p2), segmentDistance(p, p2, p3), segmentDistance(p, p3, p1)});
  }
};

/// @brief Thesis §5.5.3, eqs. 5.5–5.17, as written: project P0 onto the plane (P0'), locate P0'
/// against the angle bisectors V1, V2, V3, test the edge of that region (eq. 5.11), and if
/// outside project P0' onto the edge line (eqs. 5.12–5.16) and clamp with t (eq. 5.17).
inline double distance3D(const PreparedTriangle& T, const Vec3& P0) {
  if (T.degenerate) return T.degenerateDistance(P0);
  const Vec3& Np = T.Np;
  const double nl = length(Np);
  // eqs. 5.6–5.9: |P0P0'| = |P0P1| cos(alpha), alpha between Np and P1P0 (signed here).
  const Vec3 P1P0 = P0 - T.p1;
  const double l10 = length(P1P0);
  const double cos_a = l10 > 0 ? dot(P1P0, Np) / (l10 * nl) : 0.0;
  const double h = l10 * cos_a;         // signed height above the plane
  const Vec3 P0p = P0 - Np * (h / nl);  // P0' (eq. 5.9 with eq. 5.8)
  // Which bisector region: f_i = (V_i × P_iP0') · Np > 0 when P0' is anticlockwise of V_i.
  const double f1 = dot(cross(T.V1, P0p - T.p1), Np);
  const double f2 = dot(cross(T.V2, P0p - T.p2), Np);
  const double f3 = dot(cross(T.V3, P0p - T.p3), Np);
  // Region of edge P1P2: clockwise of V1 (towards P2 from the bisector at P1) and anticlockwise of V2.
  const Vec3* A;
  const Vec3* B;
  if (f1 <= 0 && f2 >= 0) {
    A = &T.p1;
    B = &T.p2;
  } else if (f2 <= 0 && f3 >= 0) {
    A = &T.p2;
    B = &T.p3;
  } else {
    A = &T.p3;
    B = &T.p1;
  }
  // eq. 5.11: outside the triangle if (P0'A × P0'B) · Np < 0.
  const Vec3 QA = *A - P0p, QB = *B - P0p;
  if (dot(cross(QA, QB), Np) >= 0) return std::fabs(h);
  // eqs. 5.12–5.16: R = (P0'B × P0'A) × AB points from P0' towards the edge line.
  const Vec3 AB = *B - *A;
  const Vec3 R = cross(cross(QB, QA), AB);
  const double rl = length(R), qal = length(QA);
  Vec3 P0pp = P0p;
  double e = 0;  // |P0'P0''|
  if (rl > 0 && qal > 0) {
    const double cos_g = dot(QA, R) / (qal * rl);
    e = qal * cos_g;
    P0pp = P0p + R * (e / rl);
  }
  // eq. 5.17: t = (P0'' - A) / (B - A), along the edge.
  const double t = dot(P0pp - *A, AB) / dot(AB, AB);
  if (t < 0) return length(*A - P0);
  if (t > 1) return length(*B - P0);
  return std::sqrt(e * e + h * h);
}

/// @brief Thesis §5.5.4: rotate P0 into the triangle's frame (P1 at the origin, P2 on the z axis,
/// P3 in the yz plane); x is the plane distance, (y, z) the projection P0'. The closest vertex or
/// edge is found with edge equations (eq. 5.18) against the edges and the lines at right angles
/// to them through the vertices (P1P11, P1P12, ...), all precomputed.
/// (x, y, z) are P0 in the rotated frame; x is the plane distance the culling of §5.5.5 uses.
inline double distance2DFromLocal(const PreparedTriangle& T, double x, double y, double z) {
  // 2D triangle A = (0, 0), B = (0, L), C = (cy, cz) with cy > 0 (anticlockwise in (y, z)).
  // Edge equation of a line through (X, Y) with direction (dX, dY): E = (x - X) dY - (y - Y) dX.
  const double L = T.L, cy = T.cy, cz = T.cz;
  // Perpendicular lines at the vertices, as dot products along the edges (signs of E of the
  // perpendicular line): sAB = projection along AB from A, etc.
  const double sAB = z;                                // (q - A) · (B - A) / L
  const double sBA = L - z;                            // (q - B) · (A - B) / L
  const double sAC = y * cy + z * cz;                  // (q - A) · (C - A)
  const double sCA = (cy - y) * cy + (cz - z) * cz;    // (q - C) · (A - C)
  const double bcy = cy, bcz = cz - L;                 // C - B
  const double sBC = y * bcy + (z - L) * bcz;          // (q - B) · (C - B)
  const double sCB = (cy - y) * bcy + (cz - z) * bcz;  // (q - C) · (B - C)
  auto d2 = [&](double dy, double dz) { return std::sqrt(x * x + dy * dy + dz * dz); };
  // Vertex regions: beyond both perpendiculars through the vertex (e.g. right of P1P11 and
  // left of P1P12).
  if (sAB <= 0 && sAC <= 0) return d2(y, z);
  if (sBA <= 0 && sBC <= 0) return d2(y, z - L);
  if (sCA <= 0 && sCB <= 0) return d2(y - cy, z - cz);
  // Edge equations of the edges, signed so that the opposite vertex is positive: a point is
  // outside an edge when its E < 0, and closest to that edge when also between the two
  // perpendiculars through its ends.
  const double eAB = y;                                    // A -> B, C has y > 0
  const double eBC = y * bcz - (z - L) * bcy;              // B -> C, E(A) = L cy > 0
  const double eCA = (y - cy) * (-cz) - (z - cz) * (-cy);  // C -> A, E(B) = L cy > 0
  if (eAB < 0 && sAB > 0 && sBA > 0) return std::sqrt(x * x + y * y);
  if (eBC < 0 && sBC > 0 && sCB > 0) return std::sqrt(x * x + eBC * eBC / (bcy * bcy + bcz * bcz));
  if (eCA < 0 && sCA > 0 && sAC > 0) return std::sqrt(x * x + eCA * eCA / (cy * cy + cz * cz));
  return std::fabs(x);  // inside: the plane distance
}

inline double distance2D(const PreparedTriangle& T, const Vec3& P0) {
  if (T.degenerate) return T.degenerateDistance(P0);
  const Vec3 q = P0 - T.p1;
  return distance2DFromLocal(T, dot(T.ex, q), dot(T.ey, q), dot(T.ez, q));
}

/// Closest point on triangle abc to p (Ericson §5.1.5), double precision.
inline Vec3 closestPointExact(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return closestPointOnTriangle(p, a, b, c);
}

inline double distanceExact(const PreparedTriangle& T, const Vec3& p) {
  if (T.degenerate) return T.degenerateDistance(p);
  return length(p - closestPointExact(p, T.p1, T.p2, T.p3));
}

inline double triangleDistance(DistanceMethod m, const PreparedTriangle& T, const Vec3& p) {
  switch (m) {
    case DistanceMethod::ThreeD: return distance3D(T, p);
    case DistanceMethod::TwoD: return distance2D(T, p);
    default: return distanceExact(T, p);
  }
}

}  // namespace voxlab::voxelise
