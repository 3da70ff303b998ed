// OpenVDB FloatGrid export (sparse, tolerance-based activation) and import (dense over the
// active-voxel bounding box). The only translation unit that includes OpenVDB.
#include "io/vdb_io.h"
#include "io/vdb_grid.h"

#include <openvdb/openvdb.h>
#include <openvdb/io/Archive.h>
#include <openvdb/io/DelayedLoadMetadata.h>
#include <openvdb/io/GridDescriptor.h>
#include <openvdb/tools/Dense.h>

#include <algorithm>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <system_error>

#include "core/error.h"
#include "core/sparse_volume_vdb.h"

namespace voxlab::io {

void initVdb() {
  static std::once_flag once;
  std::call_once(once, [] {
    openvdb::initialize();
    // uint8 sparse volumes (SparseVolume) are a tree type OpenVDB does not register itself.
    if (!UInt8Grid::isRegistered()) UInt8Grid::registerGrid();
  });
}

openvdb::math::Transform::Ptr volumeTransform(const Vec3& s, const Vec3& o) {
  // OpenVDB uses row vectors: world = index * M, translation in the last row.
  const openvdb::math::Mat4d m(s.x, 0.0, 0.0, 0.0, 0.0, s.y, 0.0, 0.0, 0.0, 0.0, s.z, 0.0, o.x, o.y, o.z, 1.0);
  return openvdb::math::Transform::createLinearTransform(m);
}

void writeVdbGrids(const openvdb::GridPtrVec& grids, const std::string& path) {
  try {
    openvdb::io::File file(path);
    file.write(grids);
    file.close();
  } catch (const openvdb::Exception& e) { throw InputError(path + ": cannot write OpenVDB file (" + e.what() + ")"); }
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
  using Archive::readHeader;
  using Archive::setFormatVersion;
};

/// Walks the length-prefixed parts of a .vdb file (the file metadata and the grid descriptors)
/// without allocating anything they claim, so a corrupt length is an error here rather than a
/// gigabyte string inside OpenVDB.
class VdbWalker {
 public:
  VdbWalker(std::istream& is, const std::string& path, int64_t size)
      : is_(is), path_(path), size_(size), limit_(size) {}
  /// Lengths claimed from here on must end before byte `limit` (a grid's section), or the file's end.
  void limit(int64_t limit) { limit_ = std::min(limit, size_); }
  template <class T>
  T get(const char* what) {
    T v{};
    is_.read(reinterpret_cast<char*>(&v), sizeof v);
    if (!is_) fail(std::string("ends inside ") + what);
    return v;
  }
  /// Skips `n` bytes that must lie inside the file; returns the first up to 80 of them.
  std::string skip(int64_t n, const char* what) {
    const int64_t here = int64_t(is_.tellg());
    if (n < 0 || n > limit_ - here)
      fail(std::string(what) + " claims " + std::to_string(n) + " bytes at byte " + std::to_string(here) +
           ", past the " +
           (limit_ < size_ ? "end of its grid (byte " + std::to_string(limit_) + ")" : std::string("end")));
    std::string head(size_t(std::min<int64_t>(n, 80)), '\0');
    is_.read(head.data(), std::streamsize(head.size()));
    is_.seekg(here + n);
    return head;
  }
  std::string string(const char* what) { return skip(int64_t(get<uint32_t>(what)), what); }
  int64_t pos() { return int64_t(is_.tellg()); }
  void seek(int64_t to) { is_.seekg(to); }
  [[noreturn]] void fail(const std::string& why) {
    throw InputError(path_ + ": OpenVDB file " + why + " of the " + std::to_string(size_) +
                     "-byte file (truncated or corrupt)");
  }

 private:
  std::istream& is_;
  const std::string& path_;
  int64_t size_, limit_;
};

/// One metadata entry's value as OpenVDB will read it: a typed value reads its type's own size
/// whatever the entry claims (so any other claim would move the reader off the file's layout), a
/// string the bytes claimed, and delayed-load data two arrays of a count it reads, plain or
/// blosc-compressed (whose header states the size it allocates): each must fit the bytes the
/// entry claims, and an unpacked size its count.
void checkMetadataValue(VdbWalker& w, const std::string& type, int64_t bytes, int64_t file_size) {
  const int64_t start = w.pos();
  w.skip(bytes, "a metadata value");  // inside the file (or grid) at all
  if (type == "string" || !openvdb::Metadata::isRegisteredType(type)) return;
  if (type != openvdb::io::DelayedLoadMetadata::staticTypeName()) {
    const int64_t own = int64_t(openvdb::Metadata::createMetadata(type)->size());
    if (bytes != own)
      w.fail("metadata of type " + capMessage(type, 40) + " claims " + std::to_string(bytes) + " bytes, its type has " +
             std::to_string(own));
    return;
  }
  if (bytes == 0) return;
  w.seek(start);
  const int64_t count = w.get<uint32_t>("a delayed-load count");
  if (count > file_size) w.fail("delayed-load count " + std::to_string(count) + " is not plausible");
  auto array = [&](int64_t element, const char* what) {
    const int64_t packed = w.get<uint32_t>(what);
    if (packed == 0xffffffff && element == 8) return;  // no compressed sizes stored
    if (packed == 0) {
      w.skip(count * element, what);
      return;
    }
    if (packed < 16) w.fail(std::string(what) + " of " + std::to_string(packed) + " bytes has no blosc header");
    const std::string head = w.skip(packed, what);
    uint32_t unpacked = 0;
    std::memcpy(&unpacked, head.data() + 4, 4);
    // OpenVDB reserves the unpacked size (its writers pad the array a little beyond the count).
    if (int64_t(unpacked) > count * element + 4096)
      w.fail(std::string(what) + " unpacks to " + std::to_string(unpacked) + " bytes for " + std::to_string(count) +
             " entries");
  };
  array(1, "a delayed-load mask array");
  array(8, "a delayed-load size array");
  if (w.pos() > start + bytes) w.fail("delayed-load data run past the " + std::to_string(bytes) + " bytes it claims");
  w.seek(start + bytes);
}

/// A metadata table (the file's or a grid's): a count, then per entry a name, a type name, a
/// byte count and the value.
void checkMetadata(VdbWalker& w, int64_t span, int64_t file_size, const char* whose) {
  const std::string count_what = std::string(whose) == "file" ? "the metadata count" : "a grid's metadata count";
  const int32_t entries = w.get<int32_t>(count_what.c_str());
  if (entries < 0 || int64_t(entries) > span)
    w.fail(std::string(whose) + " metadata count " + std::to_string(entries) + " is not plausible");
  for (int32_t e = 0; e < entries; ++e) {
    w.string("a metadata name");
    const std::string type = w.string("a metadata type");
    checkMetadataValue(w, type, int64_t(w.get<uint32_t>("a metadata size")), file_size);
  }
}

/// The length-prefixed parts at the start of grid `i`'s section [grid, block) that OpenVDB
/// reads with the grid's metadata: the compression flags, the metadata entries (name, type,
/// value bytes) and, from format 216, the transform's map type name; each must end inside it.
void checkGridHead(VdbWalker& w, std::istream& is, uint32_t version, int64_t grid, int64_t block, int64_t file_size) {
  is.seekg(grid);
  w.limit(block);
  if (version >= openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION) w.get<uint32_t>("a grid's compression flags");
  checkMetadata(w, block - grid, file_size, "grid");
  if (version >= openvdb::OPENVDB_FILE_VERSION_GRID_INSTANCING) w.string("a grid transform type");
  w.limit(std::numeric_limits<int64_t>::max());
}

/// Checks that every grid of a .vdb file ends inside the file before OpenVDB reads any grid:
/// a truncated file otherwise sends its readers through garbage block sizes (huge allocations,
/// minutes of work or megabytes of message).
void checkGridExtents(const std::string& path) {
  std::error_code ec;
  const int64_t size = int64_t(std::filesystem::file_size(path, ec));
  if (ec) return;
  std::ifstream is(path, std::ios::binary);
  VdbLayout layout;
  layout.readHeader(is);  // fixed-size fields only; false just means "the same UUID as before"
  auto meta_ptr = std::make_shared<openvdb::io::StreamMetadata>();
  openvdb::io::setStreamMetadataPtr(is, meta_ptr, /*transfer=*/false);
  layout.setFormatVersion(is);
  const uint32_t version = openvdb::io::getFormatVersion(is);
  VdbWalker w(is, path, size);
  // File metadata: count, then (name, type name, byte count, value) per entry.
  checkMetadata(w, size, size, "file");
  // Without grid offsets (formats before 212, 2012) the grids cannot be checked before reading.
  if (!layout.inputHasGridOffsets())
    throw InputError(path + ": OpenVDB file format " + std::to_string(version) +
                     " has no grid offsets; only format 212 and later is supported");
  const int32_t count = w.get<int32_t>("the grid count");
  if (count < 0 || int64_t(count) > size) w.fail("grid count " + std::to_string(count) + " is not plausible");
  for (int32_t i = 0; i < count; ++i) {
    const std::string name = w.string("a grid name");
    w.string("a grid type");
    if (version >= openvdb::OPENVDB_FILE_VERSION_GRID_INSTANCING) w.string("a grid instance parent");
    const int64_t here = w.pos();
    const int64_t grid = w.get<int64_t>("a grid descriptor"), block = w.get<int64_t>("a grid descriptor"),
                  end = w.get<int64_t>("a grid descriptor");
    if (grid < here || block < grid || end < block || end > size)
      w.fail("grid " + std::to_string(i) + " '" + capMessage(name, 60) + "' claims bytes " + std::to_string(grid) +
             ".." + std::to_string(end));
    checkGridHead(w, is, version, grid, block, size);
    is.seekg(end);
  }
}

/// Opens a .vdb file, turning OpenVDB exceptions (and the allocations a corrupt file asks
/// for) into InputError with a bounded message.
void openFile(openvdb::io::File& file, const std::string& path, bool delayed_load = true) {
  requireFile(path);
  try {
    checkGridExtents(path);
    file.open(delayed_load);
  } catch (const InputError&) { throw; } catch (const std::exception& e) {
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

int64_t writeVdb(const Volume<float>& vol, const std::string& path, const std::string& grid_name, float background,
                 float tolerance, bool level_set) {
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

namespace {
openvdb::FloatGrid::Ptr readFloatGrid(const std::string& path, const std::string& grid_name) {
  initVdb();
  openvdb::io::File file(path);
  // Leaf buffers loaded now (not mapped for later): the grid's memory is what it holds, and a
  // file changed or truncated after the read cannot fail a later stage.
  openFile(file, path, false);
  const auto infos = gridInfos(file, path);

  std::string name = grid_name;
  if (name.empty()) {
    for (const auto& g : infos)
      if (g.is_float) {
        name = g.name;
        break;
      }
    if (name.empty())
      throw InputError(path + ": no FloatGrid in the file (grids present: " + describe(infos, true) + ")");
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
  return grid;
}
}  // namespace

SparseVolume readSparseVdb(const std::string& path, const std::string& grid_name) {
  auto grid = readFloatGrid(path, grid_name);
  try {
    return wrapGrid(openvdb::FloatGrid::ConstPtr(grid));
  } catch (const InputError& e) { throw InputError(path + ": " + e.what()); }
}

void writeSparseVdb(const SparseVolume& v, const std::string& path, const std::string& grid_name) {
  initVdb();
  // A shallow copy (the tree is shared) whose metadata can carry the file's grid name.
  openvdb::GridBase::Ptr copy =
      std::visit([](const auto& g) { return openvdb::ConstPtrCast<openvdb::GridBase>(g->copyGrid()); }, v.impl().grid);
  copy->setName(grid_name);
  writeVdbGrids({copy}, path);
}

Volume<float> readVdb(const std::string& path, const std::string& grid_name) {
  const auto grid = readFloatGrid(path, grid_name);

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
