// OpenVDB FloatGrid export (sparse, tolerance-based activation) and import (dense over the
// active-voxel bounding box). The only translation unit that includes OpenVDB.
#include "io/vdb_io.h"
#include "io/vdb_grid.h"

#include <openvdb/openvdb.h>
#include <openvdb/io/Archive.h>
#include <openvdb/io/GridDescriptor.h>
#include <openvdb/tools/Dense.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <system_error>

#include "core/error.h"

namespace voxlab::io {

void initVdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

openvdb::math::Transform::Ptr volumeTransform(const Vec3& s, const Vec3& o) {
  // OpenVDB uses row vectors: world = index * M, translation in the last row.
  const openvdb::math::Mat4d m(s.x, 0.0, 0.0, 0.0,
                               0.0, s.y, 0.0, 0.0,
                               0.0, 0.0, s.z, 0.0,
                               o.x, o.y, o.z, 1.0);
  return openvdb::math::Transform::createLinearTransform(m);
}

void writeVdbGrids(const openvdb::GridPtrVec& grids, const std::string& path) {
  try {
    openvdb::io::File file(path);
    file.write(grids);
    file.close();
  } catch (const openvdb::Exception& e) {
    throw InputError(path + ": cannot write OpenVDB file (" + e.what() + ")");
  }
}

namespace {

void requireFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": file not found");
}

/// Gives access to the header and grid-descriptor readers OpenVDB keeps protected.
class VdbLayout : public openvdb::io::Archive {
 public:
  using Archive::inputHasGridOffsets;
  using Archive::readGridCount;
  using Archive::readHeader;
  using Archive::setDataCompression;
  using Archive::setFormatVersion;
  using Archive::setLibraryVersion;
};

/// Checks that every grid of a .vdb file ends inside the file before OpenVDB reads any grid:
/// a truncated file otherwise sends its readers through garbage block sizes (huge allocations,
/// minutes of work or megabytes of message). Files without grid offsets are left to OpenVDB.
void checkGridExtents(const std::string& path) {
  std::error_code ec;
  const int64_t size = int64_t(std::filesystem::file_size(path, ec));
  if (ec) return;
  std::ifstream is(path, std::ios::binary);
  VdbLayout layout;
  if (!layout.readHeader(is)) return;
  // Tag the stream as openvdb::io::File::open does: descriptors read differently by version.
  auto meta_ptr = std::make_shared<openvdb::io::StreamMetadata>();
  meta_ptr->setSeekable(true);
  openvdb::io::setStreamMetadataPtr(is, meta_ptr, /*transfer=*/false);
  layout.setFormatVersion(is);
  layout.setLibraryVersion(is);
  layout.setDataCompression(is);
  openvdb::MetaMap meta;
  meta.readMeta(is);
  if (!layout.inputHasGridOffsets()) return;
  const int32_t count = VdbLayout::readGridCount(is);
  if (!is || count < 0 || int64_t(count) > size)
    throw InputError(path + ": OpenVDB grid count " + std::to_string(count) + " is not plausible for a " +
                     std::to_string(size) + "-byte file");
  for (int32_t i = 0; i < count; ++i) {
    openvdb::io::GridDescriptor gd;
    gd.read(is);
    const int64_t here = int64_t(is.tellg());
    if (!is || gd.getEndPos() > size || gd.getEndPos() < here || gd.getGridPos() < here ||
        gd.getBlockPos() < gd.getGridPos() || gd.getEndPos() < gd.getBlockPos())
      throw InputError(path + ": grid " + std::to_string(i) + " '" + capMessage(gd.gridName(), 80) +
                       "' spans bytes " + std::to_string(gd.getGridPos()) + ".." + std::to_string(gd.getEndPos()) +
                       " of a " + std::to_string(size) + "-byte file (truncated or corrupt)");
    gd.seekToEnd(is);
  }
}

/// Opens a .vdb file, turning OpenVDB exceptions (and the allocations a corrupt file asks
/// for) into InputError with a bounded message.
void openFile(openvdb::io::File& file, const std::string& path) {
  requireFile(path);
  try {
    checkGridExtents(path);
    file.open();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot read OpenVDB file (" + capMessage(e.what(), 200) + ")");
  }
}

std::vector<VdbGridInfo> gridInfos(openvdb::io::File& file, const std::string& path) {
  std::vector<VdbGridInfo> out;
  openvdb::GridPtrVecPtr grids;
  try {
    grids = file.readAllGridMetadata();
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot read OpenVDB grid metadata (" + capMessage(e.what(), 200) + ")");
  }
  for (const auto& g : *grids) {
    VdbGridInfo info;
    info.name = g->getName();
    info.type = g->type();
    info.is_float = g->isType<openvdb::FloatGrid>();
    info.active_voxels = -1;
    if (auto m = g->getMetadata<openvdb::Int64Metadata>(openvdb::GridBase::META_FILE_VOXEL_COUNT))
      info.active_voxels = m->value();
    out.push_back(std::move(info));
  }
  return out;
}

std::string describe(const std::vector<VdbGridInfo>& grids, bool with_types) {
  if (grids.empty()) return "none";
  std::ostringstream os;
  for (size_t i = 0; i < grids.size(); ++i) {
    if (i) os << ", ";
    os << '\'' << grids[i].name << '\'';
    if (with_types) os << " (" << (grids[i].is_float ? "float" : grids[i].type) << ')';
  }
  return os.str();
}

}  // namespace

int64_t writeVdb(const Volume<float>& vol, const std::string& path, const std::string& grid_name,
                 float background, float tolerance, bool level_set) {
  initVdb();
  if (vol.empty()) throw InputError(path + ": cannot write an empty volume");
  const float* d = vol.data();
  for (size_t idx = 0; idx < vol.size(); ++idx) {
    if (std::isnan(d[idx])) {
      const int64_t nx = vol.nx(), ny = vol.ny(), i = int64_t(idx);
      std::ostringstream os;
      os << path << ": voxel (" << i % nx << ", " << (i / nx) % ny << ", " << i / (nx * ny)
         << ") is NaN; OpenVDB cannot store it (replace non-finite values first)";
      throw InputError(os.str());
    }
  }

  auto grid = openvdb::FloatGrid::create(background);
  grid->setName(grid_name);
  grid->setGridClass(level_set ? openvdb::GRID_LEVEL_SET : openvdb::GRID_FOG_VOLUME);
  grid->setTransform(volumeTransform(vol.spacing(), vol.origin()));

  const openvdb::CoordBBox bbox(openvdb::Coord(0, 0, 0),
                                openvdb::Coord(int(vol.nx() - 1), int(vol.ny() - 1), int(vol.nz() - 1)));
  // Dense only reads from the array in copyFromDense; the const_cast does not modify vol.
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(bbox, const_cast<float*>(vol.data()));
  openvdb::tools::copyFromDense(dense, *grid, tolerance);
  const int64_t active = int64_t(grid->activeVoxelCount());

  writeVdbGrids({grid}, path);
  return active;
}

Volume<float> readVdb(const std::string& path, const std::string& grid_name) {
  initVdb();
  openvdb::io::File file(path);
  openFile(file, path);
  const auto infos = gridInfos(file, path);

  std::string name = grid_name;
  if (name.empty()) {
    for (const auto& g : infos)
      if (g.is_float) {
        name = g.name;
        break;
      }
    if (name.empty()) throw InputError(path + ": no FloatGrid in the file (grids present: " + describe(infos, true) + ")");
  } else {
    const VdbGridInfo* found = nullptr;
    for (const auto& g : infos)
      if (g.name == name) {
        found = &g;
        break;
      }
    if (!found)
      throw InputError(path + ": no grid named '" + name + "' (grids present: " + describe(infos, false) + ")");
    if (!found->is_float)
      throw InputError(path + ": grid '" + name + "' has type " + found->type + ", expected a FloatGrid");
  }

  openvdb::FloatGrid::Ptr grid;
  try {
    grid = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid(name));
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot read grid '" + capMessage(name, 80) + "' (" + capMessage(e.what(), 200) + ")");
  }
  file.close();
  if (!grid) throw InputError(path + ": grid '" + name + "' is not a FloatGrid");
  if (grid->activeVoxelCount() == 0) throw InputError(path + ": grid '" + name + "' has no active voxels");
  if (!grid->transform().isLinear())
    throw InputError(path + ": grid '" + name + "' has a non-linear (frustum) transform, expected a linear one");

  const openvdb::CoordBBox bbox = grid->evalActiveVoxelBoundingBox();
  const openvdb::Coord dim = bbox.dim();
  const openvdb::Vec3d vs = grid->voxelSize();
  const openvdb::Vec3d wmin = grid->indexToWorld(bbox.min());
  checkedVolumeBytes(dim.x(), dim.y(), dim.z(), sizeof(float), path);
  Volume<float> vol(dim.x(), dim.y(), dim.z(), Vec3(vs.x(), vs.y(), vs.z()), Vec3(wmin.x(), wmin.y(), wmin.z()));
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(bbox, vol.data());
  openvdb::tools::copyToDense(*grid, dense);
  return vol;
}

std::vector<VdbGridInfo> listVdbGrids(const std::string& path) {
  initVdb();
  openvdb::io::File file(path);
  openFile(file, path);
  auto infos = gridInfos(file, path);
  file.close();
  return infos;
}

}  // namespace voxlab::io
