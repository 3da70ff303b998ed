// SparseVolume over OpenVDB trees; densify / sparsify through openvdb::tools::Dense.
#include "core/sparse_volume.h"
#include "core/sparse_volume_vdb.h"

#include <openvdb/tools/Dense.h>

#include <chrono>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "io/vdb_grid.h"

namespace voxlab {
namespace {

template <class F>
decltype(auto) visitGrid(const SparseVolume::Impl& impl, F&& f) {
  return std::visit([&](const auto& g) -> decltype(auto) { return f(*g); }, impl.grid);
}

/// Spacing and origin from a linear, axis-aligned transform (what Volume can express).
void checkTransform(const openvdb::GridBase& g) {
  const auto& t = g.transform();
  if (!t.isLinear()) throw InputError("sparse volume '" + g.getName() + "': non-linear (frustum) transform");
  const openvdb::Mat4d m = t.baseMap()->getAffineMap()->getMat4();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (r != c && std::fabs(m(r, c)) > 1e-9 * std::fabs(m(r, r)))
        throw InputError("sparse volume '" + g.getName() +
                         "': rotated or sheared index-to-world transform (only axis-aligned voxels are supported)");
}

double nowMs() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

template <class T, class GridT>
Volume<T> toDense(const GridT& g) {
  const openvdb::CoordBBox box = g.evalActiveVoxelBoundingBox();
  if (box.empty()) throw InputError("sparse volume '" + g.getName() + "' has no active voxels");
  const openvdb::Coord d = box.dim();
  const openvdb::Vec3d vs = g.voxelSize(), w = g.indexToWorld(box.min());
  checkedVolumeBytes(d.x(), d.y(), d.z(), sizeof(T), "densify of sparse volume '" + g.getName() + "'");
  Volume<T> v(d.x(), d.y(), d.z(), Vec3(vs.x(), vs.y(), vs.z()), Vec3(w.x(), w.y(), w.z()));
  openvdb::tools::Dense<T, openvdb::tools::LayoutXYZ> dense(box, v.data());
  openvdb::tools::copyToDense(g, dense);
  return v;
}

template <class GridT, class T>
typename GridT::Ptr fromDense(const Volume<T>& v, typename GridT::ValueType bg, typename GridT::ValueType tol) {
  auto g = GridT::create(bg);
  g->setTransform(io::volumeTransform(v.spacing(), v.origin()));
  const openvdb::CoordBBox box(openvdb::Coord(0, 0, 0),
                               openvdb::Coord(int(v.nx() - 1), int(v.ny() - 1), int(v.nz() - 1)));
  // Dense only reads from the array in copyFromDense; the const_cast does not modify v.
  openvdb::tools::Dense<T, openvdb::tools::LayoutXYZ> dense(box, const_cast<T*>(v.data()));
  openvdb::tools::copyFromDense(dense, *g, tol);
  return g;
}

}  // namespace

SparseVolume::SparseVolume(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

VoxelType SparseVolume::type() const {
  return std::holds_alternative<openvdb::FloatGrid::ConstPtr>(impl_->grid) ? VoxelType::f32 : VoxelType::u8;
}

Vec3 SparseVolume::spacing() const {
  return visitGrid(*impl_, [](const auto& g) {
    const openvdb::Vec3d s = g.voxelSize();
    return Vec3(s.x(), s.y(), s.z());
  });
}

Vec3 SparseVolume::origin() const {
  return visitGrid(*impl_, [](const auto& g) {
    const openvdb::Vec3d o = g.indexToWorld(openvdb::Coord(0, 0, 0));
    return Vec3(o.x(), o.y(), o.z());
  });
}

double SparseVolume::background() const {
  return visitGrid(*impl_, [](const auto& g) { return double(g.background()); });
}

bool SparseVolume::isLevelSet() const {
  return visitGrid(*impl_, [](const auto& g) { return g.getGridClass() == openvdb::GRID_LEVEL_SET; });
}

int64_t SparseVolume::activeVoxels() const {
  return visitGrid(*impl_, [](const auto& g) { return int64_t(g.activeVoxelCount()); });
}

int64_t SparseVolume::leafNodes() const {
  return visitGrid(*impl_, [](const auto& g) { return int64_t(g.tree().leafCount()); });
}

int64_t SparseVolume::bytes() const {
  return visitGrid(*impl_, [](const auto& g) { return int64_t(g.memUsage()); });
}

void SparseVolume::activeBounds(Index3& lo, Index3& hi) const {
  visitGrid(*impl_, [&](const auto& g) {
    const openvdb::CoordBBox b = g.evalActiveVoxelBoundingBox();
    lo = {b.min().x(), b.min().y(), b.min().z()};
    hi = {b.max().x(), b.max().y(), b.max().z()};
  });
}

std::pair<double, double> SparseVolume::range() const {
  return visitGrid(*impl_, [](const auto& g) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (auto it = g.cbeginValueOn(); it; ++it) {
      lo = std::min(lo, double(*it));
      hi = std::max(hi, double(*it));
    }
    if (!(lo <= hi)) return std::pair<double, double>(0, 0);
    const openvdb::CoordBBox b = g.evalActiveVoxelBoundingBox();
    if (int64_t(g.activeVoxelCount()) < int64_t(b.volume())) {
      lo = std::min(lo, double(g.background()));
      hi = std::max(hi, double(g.background()));
    }
    return std::pair<double, double>(lo, hi);
  });
}

SparseVolume wrapGrid(openvdb::FloatGrid::ConstPtr grid) {
  checkTransform(*grid);
  auto impl = std::make_shared<SparseVolume::Impl>();
  impl->grid = std::move(grid);
  return SparseVolume(std::move(impl));
}

SparseVolume wrapGrid(UInt8Grid::ConstPtr grid) {
  checkTransform(*grid);
  auto impl = std::make_shared<SparseVolume::Impl>();
  impl->grid = std::move(grid);
  return SparseVolume(std::move(impl));
}

openvdb::FloatGrid::ConstPtr floatGrid(const SparseVolume& s) {
  const auto* g = std::get_if<openvdb::FloatGrid::ConstPtr>(&s.impl().grid);
  return g ? *g : nullptr;
}

AnyVolume densify(const SparseVolume& s, ConversionStats* stats) {
  const double t0 = nowMs();
  AnyVolume out = std::visit(
      [](const auto& g) -> AnyVolume {
        using GridT = std::decay_t<decltype(*g)>;
        if constexpr (std::is_same_v<GridT, openvdb::FloatGrid>) return toDense<float>(*g);
        else return toDense<uint8_t>(*g);
      },
      s.impl().grid);
  if (stats) {
    stats->ms = nowMs() - t0;
    stats->bytes = std::visit([](const auto& v) { return int64_t(v.bytes()); }, out);
  }
  return out;
}

SparseVolume sparsify(const AnyVolume& any, double background, double tolerance, bool level_set,
                      ConversionStats* stats) {
  io::initVdb();
  const double t0 = nowMs();
  SparseVolume out = std::visit(
      [&](const auto& v) -> SparseVolume {
        using T = typename std::decay_t<decltype(v)>::value_type;
        if constexpr (std::is_same_v<T, uint8_t>) {
          auto g = fromDense<UInt8Grid>(v, uint8_t(std::clamp(background, 0.0, 255.0)),
                                        uint8_t(std::clamp(tolerance, 0.0, 255.0)));
          return wrapGrid(UInt8Grid::ConstPtr(g));
        } else {
          const Volume<float> f = std::is_same_v<T, float> ? Volume<float>() : toFloat(AnyVolume(v));
          const Volume<float>& src = [&]() -> const Volume<float>& {
            if constexpr (std::is_same_v<T, float>) return v;
            else return f;
          }();
          const float* d = src.data();
          for (size_t i = 0; i < src.size(); ++i)
            if (std::isnan(d[i])) {
              std::ostringstream os;
              const int64_t nx = src.nx(), ny = src.ny(), n = int64_t(i);
              os << "voxel (" << n % nx << ", " << (n / nx) % ny << ", " << n / (nx * ny)
                 << ") is NaN: a sparse grid cannot store it (replace non-finite values first)";
              throw InputError(os.str());
            }
          auto g = fromDense<openvdb::FloatGrid>(src, float(background), float(tolerance));
          g->setGridClass(level_set ? openvdb::GRID_LEVEL_SET : openvdb::GRID_FOG_VOLUME);
          return wrapGrid(openvdb::FloatGrid::ConstPtr(g));
        }
      },
      any);
  if (stats) {
    stats->ms = nowMs() - t0;
    stats->bytes = out.bytes();
  }
  return out;
}

}  // namespace voxlab
