// Planar contour stacks (thesis chapter 6): closed polygons on parallel slices z = const.
// The data passed between the contour.* stages (a data kind, as Mesh and Volume are); the
// reconstruction is in contour/field.h, the readers in contour/contour_io.h and contour/rtstruct.h.
#pragma once

#include <string>
#include <vector>

namespace voxlab {

struct Vec2d {
  double x = 0, y = 0;
};

/// @brief One closed polygon in its slice plane, world units. The closing edge from the last
/// point back to the first is implicit (a repeated closing point is dropped on input). Any
/// orientation and start point.
struct Contour {
  std::vector<Vec2d> points;
  std::string name;    ///< where it came from (file:line, ROI item), for error messages
  bool closed = true;  ///< false for an open polyline (kept on input; validateContours rejects it)
};

/// @brief All contours of one slice z = const (outer boundaries, holes and islands alike:
/// inside is decided by the even-odd rule over all of them).
struct ContourSlice {
  double z = 0;
  std::vector<Contour> contours;
};

/// @brief A stack of slices, sorted by z on input (any input order is accepted).
struct ContourStack {
  std::string name;
  std::vector<ContourSlice> slices;

  size_t numContours() const {
    size_t n = 0;
    for (const auto& s : slices) n += s.contours.size();
    return n;
  }
  size_t numPoints() const {
    size_t n = 0;
    for (const auto& s : slices)
      for (const auto& c : s.contours) n += c.points.size();
    return n;
  }
  /// Sorts the slices by z and merges slices with equal z.
  void normalise();
};

}  // namespace voxlab
