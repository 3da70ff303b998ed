// Canonical placement of axis-aligned volume files: detect the signed axis permutation of the
// index-to-world matrix and reorder the voxels so that i, j, k run along +x, +y, +z.
#include "io/orientation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace voxlab::io {

namespace {

std::string num(double v) {
  if (v == 0) v = 0;  // no "-0" from negated rows
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

double columnLength(const Affine& a, int c) {
  return std::sqrt(a.m[0][c] * a.m[0][c] + a.m[1][c] * a.m[1][c] + a.m[2][c] * a.m[2][c]);
}

std::string degrees(double rad) {
  std::ostringstream os;
  os.precision(3);
  os << rad * 180.0 / M_PI;
  return os.str();
}

/// Copies voxels from file order into canonical order: canonical (i, j, k) reads the file
/// voxel whose index on file axis file_axis[a] is i_a (or n - 1 - i_a when flipped).
template <class T>
Volume<T> reorder(const Volume<T>& src, const Orientation& o) {
  const Index3 fd = src.dims();
  const Index3& cd = o.canonical_dims;
  Volume<T> dst(cd[0], cd[1], cd[2], o.spacing(), o.origin());
  // File strides of each canonical axis (signed), and the file offset of canonical voxel 0.
  const int64_t file_stride[3] = {1, fd[0], fd[0] * fd[1]};
  int64_t step[3], start = 0;
  for (int a = 0; a < 3; ++a) {
    const int f = o.file_axis[size_t(a)];
    step[a] = o.flipped[size_t(a)] ? -file_stride[f] : file_stride[f];
    if (o.flipped[size_t(a)]) start += (fd[size_t(f)] - 1) * file_stride[f];
  }
  const T* in = src.data();
  T* out = dst.data();
  for (int64_t k = 0; k < cd[2]; ++k)
    for (int64_t j = 0; j < cd[1]; ++j) {
      int64_t at = start + k * step[2] + j * step[1];
      for (int64_t i = 0; i < cd[0]; ++i, at += step[0]) *out++ = in[at];
    }
  return dst;
}

/// Reverses flipped axes in place (no permutation): reversing both x and y of a slice is
/// reversing the slice's samples, x alone each row, y alone the order of the rows; z the order
/// of the slices. No second buffer, and every pass is sequential in memory.
template <class T>
void flipInPlace(Volume<T>& v, const std::array<bool, 3>& flip) {
  const size_t nx = size_t(v.nx()), ny = size_t(v.ny()), nz = size_t(v.nz()), slice = nx * ny;
  T* d = v.data();
  for (size_t k = 0; k < nz; ++k) {
    T* s = d + k * slice;
    if (flip[0] && flip[1]) {
      std::reverse(s, s + slice);
    } else if (flip[0]) {
      for (size_t j = 0; j < ny; ++j) std::reverse(s + j * nx, s + (j + 1) * nx);
    } else if (flip[1]) {
      for (size_t j = 0; j < ny / 2; ++j) std::swap_ranges(s + j * nx, s + (j + 1) * nx, s + (ny - 1 - j) * nx);
    }
  }
  if (flip[2])
    for (size_t k = 0; k < nz / 2; ++k) std::swap_ranges(d + k * slice, d + (k + 1) * slice, d + (nz - 1 - k) * slice);
}

}  // namespace

Affine toLps(const Affine& a, WorldSpace s) {
  Affine r = a;
  const bool flip_x = s == WorldSpace::RAS;
  const bool flip_y = s == WorldSpace::RAS || s == WorldSpace::LAS;
  for (int c = 0; c < 4; ++c) {
    if (flip_x) r.m[0][c] = -r.m[0][c];
    if (flip_y) r.m[1][c] = -r.m[1][c];
  }
  return r;
}

bool Orientation::reorders() const {
  for (int a = 0; a < 3; ++a)
    if (file_axis[size_t(a)] != a || flipped[size_t(a)]) return true;
  return false;
}

Orientation canonicalOrientation(const Affine& lps, const Index3& dims, const std::string& file) {
  Orientation o;
  o.file = lps;
  for (const auto& row : lps.m)
    for (double v : row)
      if (!std::isfinite(v)) throw InputError(file + ": index-to-world " + affineText(lps) + " has a non-finite entry");
  std::array<int, 3> axis_of_column{-1, -1, -1};
  for (int c = 0; c < 3; ++c) {
    const double len = columnLength(lps, c);
    if (len == 0)
      throw InputError(file + ": index-to-world " + affineText(lps) + ": axis " + std::to_string(c) +
                       " has a zero step (singular matrix)");
    int r = 0;
    for (int q = 1; q < 3; ++q)
      if (std::fabs(lps.m[q][c]) > std::fabs(lps.m[r][c])) r = q;
    for (int q = 0; q < 3; ++q)
      if (q != r && std::fabs(lps.m[q][c]) > kAxisAlignedTolerance * len)
        throw InputError(file + ": oblique orientation (index-to-world " + affineText(lps) + "): axis " +
                         std::to_string(c) + " is " + degrees(std::acos(std::min(1.0, std::fabs(lps.m[r][c]) / len))) +
                         "° off the nearest world axis; voxlab reads axis-aligned volumes only (resample the file "
                         "onto an axis-aligned grid first)");
    for (int p = 0; p < c; ++p)
      if (axis_of_column[size_t(p)] == r)
        throw InputError(file + ": index-to-world " + affineText(lps) + ": axes " + std::to_string(p) + " and " +
                         std::to_string(c) + " both run along world axis " + std::to_string(r) + " (singular matrix)");
    axis_of_column[size_t(c)] = r;
  }
  Affine canon;
  for (int c = 0; c < 3; ++c) {
    const int a = axis_of_column[size_t(c)];
    const double step = lps.m[a][c];
    o.file_axis[size_t(a)] = c;
    o.flipped[size_t(a)] = step < 0;
    o.canonical_dims[size_t(a)] = dims[size_t(c)];
    canon.m[a][a] = std::fabs(step);
    // World position of the canonical first voxel: the file's last voxel on a flipped axis.
    canon.m[a][3] = lps.m[a][3] + (step < 0 ? step * double(dims[size_t(c)] - 1) : 0.0);
  }
  o.canonical = canon;
  return o;
}

AnyVolume reorient(AnyVolume file_order, const Orientation& o) {
  return std::visit(
      [&](auto& v) -> AnyVolume {
        if (o.file_axis == std::array<int, 3>{0, 1, 2}) {  // flips at most: no copy
          flipInPlace(v, o.flipped);
          v.setSpacing(o.spacing());
          v.setOrigin(o.origin());
          return AnyVolume(std::move(v));
        }
        auto out = reorder(v, o);
        return AnyVolume(std::move(out));
      },
      file_order);
}

std::string affineText(const Affine& a) {
  std::string s = "[";
  for (int r = 0; r < 3; ++r) {
    s += "[";
    for (int c = 0; c < 4; ++c) s += num(a.m[r][c]) + (c < 3 ? "," : "]");
    s += ",";
  }
  return s + "[0,0,0,1]]";
}

}  // namespace voxlab::io
