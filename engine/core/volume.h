// Regular 3D grids of scalar samples (thesis §2.2.1, §3.2.2): Volume<T> for the voxel types the
// readers produce, index <-> world mapping, trilinear reconstruction and the central-difference
// gradient of eq. 2.4 / 3.3.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/vec.h"

namespace voxlab {

enum class VoxelType { u8, i16, u16, f32 };

/// Name used in configs and messages: "uint8", "int16", "uint16", "float".
const char* voxelTypeName(VoxelType t);
size_t voxelTypeBytes(VoxelType t);
/// Parses "uint8"/"u8", "int16"/"i16", "uint16"/"u16", "float"/"float32"/"f32"; throws otherwise.
VoxelType parseVoxelType(const std::string& s);

/// @brief Ceiling on the bytes of one dense volume (and of any buffer a reader sizes from a
/// header): a header or schema that claims more is refused before anything is allocated.
/// Default: half the physical memory; `voxlab run --max-bytes` changes it.
int64_t maxVolumeBytes();
/// Sets the ceiling; values <= 0 restore the default.
void setMaxVolumeBytes(int64_t bytes);

/// @brief Bytes of an nx × ny × nz grid of `elem_bytes`-byte samples, computed without overflow.
/// @param what  names the input in the message, e.g. "head.nrrd" or "source.sphere"
/// @throws InputError when a dimension is not positive, the product overflows, or it exceeds
///         maxVolumeBytes(), e.g. "source.sphere: a 4096×4096×4096 volume of 4-byte voxels needs
///         256 GiB, over the limit of 11.8 GiB (--max-bytes; default half the physical memory)".
int64_t checkedVolumeBytes(int64_t nx, int64_t ny, int64_t nz, size_t elem_bytes, const std::string& what);

template <class T>
struct VoxelTypeOf;
template <>
struct VoxelTypeOf<uint8_t> {
  static constexpr VoxelType value = VoxelType::u8;
};
template <>
struct VoxelTypeOf<int16_t> {
  static constexpr VoxelType value = VoxelType::i16;
};
template <>
struct VoxelTypeOf<uint16_t> {
  static constexpr VoxelType value = VoxelType::u16;
};
template <>
struct VoxelTypeOf<float> {
  static constexpr VoxelType value = VoxelType::f32;
};

/// @brief A dense regular grid, x fastest then y then z (the order of slice files).
///
/// Index space: voxel (i, j, k) sits at index position (i, j, k); world position is
/// origin + (i, j, k) * spacing. Samples outside the grid are clamped to the border.
template <class T>
class Volume {
 public:
  using value_type = T;

  Volume() = default;
  Volume(int64_t nx, int64_t ny, int64_t nz, Vec3 spacing = {1, 1, 1}, Vec3 origin = {0, 0, 0})
      : nx_(nx),
        ny_(ny),
        nz_(nz),
        spacing_(spacing),
        origin_(origin),
        data_(static_cast<size_t>(checkedVolumeBytes(nx, ny, nz, sizeof(T), "volume") / int64_t(sizeof(T))), T{}) {}

  int64_t nx() const { return nx_; }
  int64_t ny() const { return ny_; }
  int64_t nz() const { return nz_; }
  Index3 dims() const { return {nx_, ny_, nz_}; }
  size_t size() const { return data_.size(); }
  size_t bytes() const { return data_.size() * sizeof(T); }
  bool empty() const { return data_.empty(); }
  static constexpr VoxelType type() { return VoxelTypeOf<T>::value; }

  const Vec3& spacing() const { return spacing_; }
  const Vec3& origin() const { return origin_; }
  void setSpacing(const Vec3& s) { spacing_ = s; }
  void setOrigin(const Vec3& o) { origin_ = o; }

  size_t linear(int64_t i, int64_t j, int64_t k) const { return static_cast<size_t>((k * ny_ + j) * nx_ + i); }
  T& at(int64_t i, int64_t j, int64_t k) { return data_[linear(i, j, k)]; }
  const T& at(int64_t i, int64_t j, int64_t k) const { return data_[linear(i, j, k)]; }
  /// Clamped access: indices outside the grid read the nearest border voxel.
  T clampedAt(int64_t i, int64_t j, int64_t k) const {
    i = std::clamp<int64_t>(i, 0, nx_ - 1);
    j = std::clamp<int64_t>(j, 0, ny_ - 1);
    k = std::clamp<int64_t>(k, 0, nz_ - 1);
    return data_[linear(i, j, k)];
  }
  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  std::vector<T>& values() { return data_; }
  const std::vector<T>& values() const { return data_; }

  Vec3 indexToWorld(const Vec3& ijk) const { return origin_ + cmul(ijk, spacing_); }
  Vec3 worldToIndex(const Vec3& p) const { return cdiv(p - origin_, spacing_); }
  /// World-space bounding box of the voxel centres.
  Vec3 worldMin() const { return origin_; }
  Vec3 worldMax() const { return indexToWorld(Vec3(double(nx_ - 1), double(ny_ - 1), double(nz_ - 1))); }
  bool containsIndex(const Vec3& ijk) const {
    return ijk.x >= 0 && ijk.y >= 0 && ijk.z >= 0 && ijk.x <= nx_ - 1 && ijk.y <= ny_ - 1 && ijk.z <= nz_ - 1;
  }

  /// @brief Trilinear reconstruction at an index-space position (clamped to the grid).
  double sample(const Vec3& ijk) const {
    double fx = std::clamp(ijk.x, 0.0, double(nx_ - 1));
    double fy = std::clamp(ijk.y, 0.0, double(ny_ - 1));
    double fz = std::clamp(ijk.z, 0.0, double(nz_ - 1));
    int64_t i = std::min<int64_t>(int64_t(fx), std::max<int64_t>(nx_ - 2, 0));
    int64_t j = std::min<int64_t>(int64_t(fy), std::max<int64_t>(ny_ - 2, 0));
    int64_t k = std::min<int64_t>(int64_t(fz), std::max<int64_t>(nz_ - 2, 0));
    double u = fx - double(i), v = fy - double(j), w = fz - double(k);
    int64_t i1 = std::min(i + 1, nx_ - 1), j1 = std::min(j + 1, ny_ - 1), k1 = std::min(k + 1, nz_ - 1);
    auto f = [&](int64_t a, int64_t b, int64_t c) { return double(data_[linear(a, b, c)]); };
    double c00 = f(i, j, k) * (1 - u) + f(i1, j, k) * u;
    double c10 = f(i, j1, k) * (1 - u) + f(i1, j1, k) * u;
    double c01 = f(i, j, k1) * (1 - u) + f(i1, j, k1) * u;
    double c11 = f(i, j1, k1) * (1 - u) + f(i1, j1, k1) * u;
    double c0 = c00 * (1 - v) + c10 * v;
    double c1 = c01 * (1 - v) + c11 * v;
    return c0 * (1 - w) + c1 * w;
  }
  double sampleWorld(const Vec3& p) const { return sample(worldToIndex(p)); }

  /// @brief Central-difference gradient at voxel (i, j, k) in value units per world unit
  /// (eq. 2.4 with the spacing h of each axis: (f(x+h) - f(x-h)) / 2h). One-sided differences
  /// are used on the border.
  Vec3 gradient(int64_t i, int64_t j, int64_t k) const {
    auto d = [&](int axis) {
      int64_t lo[3] = {i, j, k}, hi[3] = {i, j, k};
      const int64_t n = axis == 0 ? nx_ : (axis == 1 ? ny_ : nz_);
      const int64_t c = axis == 0 ? i : (axis == 1 ? j : k);
      if (c > 0) lo[axis] = c - 1;
      if (c < n - 1) hi[axis] = c + 1;
      const double h = hi[axis] - lo[axis];
      if (h == 0) return 0.0;
      return (double(at(hi[0], hi[1], hi[2])) - double(at(lo[0], lo[1], lo[2]))) / (h * spacing_[axis]);
    };
    return {d(0), d(1), d(2)};
  }
  /// Gradient at an index-space position: trilinear blend of the eight corner gradients.
  Vec3 gradientAt(const Vec3& ijk) const {
    double fx = std::clamp(ijk.x, 0.0, double(nx_ - 1));
    double fy = std::clamp(ijk.y, 0.0, double(ny_ - 1));
    double fz = std::clamp(ijk.z, 0.0, double(nz_ - 1));
    int64_t i = std::min<int64_t>(int64_t(fx), std::max<int64_t>(nx_ - 2, 0));
    int64_t j = std::min<int64_t>(int64_t(fy), std::max<int64_t>(ny_ - 2, 0));
    int64_t k = std::min<int64_t>(int64_t(fz), std::max<int64_t>(nz_ - 2, 0));
    double u = fx - double(i), v = fy - double(j), w = fz - double(k);
    Vec3 g;
    for (int c = 0; c < 8; ++c) {
      int64_t a = std::min(i + (c & 1), nx_ - 1), b = std::min(j + ((c >> 1) & 1), ny_ - 1),
              e = std::min(k + ((c >> 2) & 1), nz_ - 1);
      double wt = ((c & 1) ? u : 1 - u) * (((c >> 1) & 1) ? v : 1 - v) * (((c >> 2) & 1) ? w : 1 - w);
      g += gradient(a, b, e) * wt;
    }
    return g;
  }

  /// Smallest and largest voxel value (NaN-free data assumed; readers reject NaN/Inf).
  std::pair<T, T> range() const {
    if (data_.empty()) return {T{}, T{}};
    auto mm = std::minmax_element(data_.begin(), data_.end());
    return {*mm.first, *mm.second};
  }

 private:
  int64_t nx_ = 0, ny_ = 0, nz_ = 0;
  Vec3 spacing_{1, 1, 1};
  Vec3 origin_{0, 0, 0};
  std::vector<T> data_;
};

/// Any of the supported voxel types; stages dispatch on it with std::visit.
using AnyVolume = std::variant<Volume<uint8_t>, Volume<int16_t>, Volume<uint16_t>, Volume<float>>;

inline VoxelType typeOf(const AnyVolume& v) {
  return std::visit([](const auto& vol) { return vol.type(); }, v);
}
inline Index3 dimsOf(const AnyVolume& v) {
  return std::visit([](const auto& vol) { return vol.dims(); }, v);
}
/// World positions of the first and the last voxel (the box a camera frames).
inline std::pair<Vec3, Vec3> worldBoundsOf(const AnyVolume& v) {
  return std::visit([](const auto& vol) { return std::make_pair(vol.worldMin(), vol.worldMax()); }, v);
}
/// Value range as doubles.
inline std::pair<double, double> rangeOf(const AnyVolume& v) {
  return std::visit(
      [](const auto& vol) {
        auto r = vol.range();
        return std::pair<double, double>(double(r.first), double(r.second));
      },
      v);
}

/// @brief Copies a volume into float (for algorithms that want one type).
template <class T>
Volume<float> toFloat(const Volume<T>& v) {
  Volume<float> out(v.nx(), v.ny(), v.nz(), v.spacing(), v.origin());
  std::transform(v.values().begin(), v.values().end(), out.values().begin(), [](T x) { return float(x); });
  return out;
}
Volume<float> toFloat(const AnyVolume& v);

}  // namespace voxlab
