// FieldGrid and storeThroughVdb (contour/field_vdb.h).
#include "contour/field_vdb.h"

#include <openvdb/tools/Dense.h>
#include <openvdb/tools/Prune.h>

#include "core/error.h"
#include "core/sparse_volume_vdb.h"
#include "io/vdb_grid.h"

namespace voxlab::contour {

struct FieldGrid::Impl {
  openvdb::FloatGrid::Ptr grid;
  openvdb::FloatGrid::Accessor acc;
  int64_t nx, ny;
  float band;
};

FieldGrid::FieldGrid(Vec3 spacing, Vec3 origin, int64_t nx, int64_t ny, float band) {
  io::initVdb();
  auto grid = openvdb::FloatGrid::create(-band);  // background: outside
  grid->setName("contour_field");
  grid->setTransform(io::volumeTransform(spacing, origin));
  impl_.reset(new Impl{grid, grid->getAccessor(), nx, ny, band});
}
FieldGrid::~FieldGrid() = default;

void FieldGrid::addPlane(int64_t k, const float* d, const char* active) {
  auto& acc = impl_->acc;
  for (int64_t j = 0; j < impl_->ny; ++j)
    for (int64_t i = 0; i < impl_->nx; ++i) {
      const size_t v = size_t(j * impl_->nx + i);
      const openvdb::Coord c{int(i), int(j), int(k)};
      if (active[v]) acc.setValueOn(c, d[v]);
      else if (d[v] >= 0) acc.setValueOff(c, d[v] == 0 ? 0.f : impl_->band);  // inside, outside the band: only the sign
    }
}

void FieldGrid::prune() {
  impl_->acc.clear();  // the accessor may cache nodes the pruning frees
  openvdb::tools::prune(impl_->grid->tree());
}

VdbFieldInfo FieldGrid::info() {
  prune();
  return {impl_->grid->activeVoxelCount(), impl_->grid->memUsage()};
}

void FieldGrid::toDense(Volume<float>& vol) {
  const openvdb::CoordBBox bbox(openvdb::Coord(0, 0, 0),
                                openvdb::Coord(int(vol.nx() - 1), int(vol.ny() - 1), int(vol.nz() - 1)));
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(bbox, vol.data());
  openvdb::tools::copyToDense(*impl_->grid, dense);
}

SparseVolume FieldGrid::finish(const std::string& path) {
  info();
  if (!path.empty()) io::writeVdbGrids({impl_->grid}, path);
  return wrapGrid(openvdb::FloatGrid::ConstPtr(impl_->grid));
}

VdbFieldInfo storeThroughVdb(Volume<float>& vol, const std::vector<char>& active, float band, const std::string& path) {
  FieldGrid g(vol.spacing(), vol.origin(), vol.nx(), vol.ny(), band);
  const size_t plane = size_t(vol.nx() * vol.ny());
  for (int64_t k = 0; k < vol.nz(); ++k)
    g.addPlane(k, vol.data() + size_t(k) * plane, active.data() + size_t(k) * plane);
  const VdbFieldInfo info = g.info();
  g.toDense(vol);
  if (!path.empty()) g.finish(path);
  return info;
}

}  // namespace voxlab::contour
