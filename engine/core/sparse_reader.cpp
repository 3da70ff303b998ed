// SparseLeaves and SparseProbe (core/sparse_reader.h) over the OpenVDB tree.
#include "core/sparse_reader.h"

#include <variant>

#include "core/sparse_volume_vdb.h"

namespace voxlab {

struct SparseLeaves::Impl {
  std::vector<const openvdb::FloatTree::LeafNodeType*> f;
  std::vector<const UInt8Tree::LeafNodeType*> u;
};

SparseLeaves::SparseLeaves(const SparseVolume& v) : impl_(std::make_unique<Impl>()) {
  std::visit(
      [&](const auto& g) {
        for (auto it = g->tree().cbeginLeaf(); it; ++it) {
          if constexpr (std::is_same_v<std::decay_t<decltype(*g)>, openvdb::FloatGrid>) impl_->f.push_back(&*it);
          else impl_->u.push_back(&*it);
        }
      },
      v.impl().grid);
}
SparseLeaves::~SparseLeaves() = default;

size_t SparseLeaves::size() const { return impl_->f.size() + impl_->u.size(); }

namespace {
template <class Leaf>
void collect(const Leaf& leaf, SparseLeafVoxels& out) {
  for (auto it = leaf.cbeginValueOn(); it; ++it) {
    const openvdb::Coord c = it.getCoord();
    out.index.push_back({c.x(), c.y(), c.z()});
    out.value.push_back(double(*it));
  }
}
}  // namespace

void SparseLeaves::activeVoxels(size_t q, SparseLeafVoxels& out) const {
  out.index.clear();
  out.value.clear();
  if (!impl_->f.empty()) collect(*impl_->f[q], out);
  else collect(*impl_->u[q], out);
}

struct SparseProbe::Impl {
  std::variant<openvdb::FloatGrid::ConstAccessor, UInt8Grid::ConstAccessor> acc;
};

SparseProbe::SparseProbe(const SparseVolume& v)
    : impl_(std::visit([](const auto& g) { return std::make_unique<Impl>(Impl{g->getConstAccessor()}); },
                       v.impl().grid)) {}
SparseProbe::~SparseProbe() = default;

double SparseProbe::value(int64_t i, int64_t j, int64_t k) {
  const openvdb::Coord c{int(i), int(j), int(k)};
  return std::visit([&](auto& a) { return double(a.getValue(c)); }, impl_->acc);
}
bool SparseProbe::isActive(int64_t i, int64_t j, int64_t k) {
  const openvdb::Coord c{int(i), int(j), int(k)};
  return std::visit([&](auto& a) { return a.isValueOn(c); }, impl_->acc);
}

}  // namespace voxlab
