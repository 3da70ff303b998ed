// Direct surface rendering of a sparse narrow band against the dense render of a coarser one
// (issue 14: dsr.render reads sparse volumes directly). A plain program, one measurement per
// process, so that experiments/bench/dsr_sparse.sh can alternate modes and rounds on a shared
// machine and each line's peak RSS belongs to one mode:
//
//   build/bin/bench_dsr_sparse MODE N THREADS TRAVERSAL FRAMES [PNG]
//     MODE       sparse (the slot table of the tree, no dense copy) | dense (densify() of the grid,
//                the dense float box dsr.render reads without this change); the same N renders the
//                same image either way (image_hash)
//     N          level-set resolution: voxel size = the mesh's largest extent / N
//     THREADS    TBB threads
//     TRAVERSAL  plain | blocks
//     FRAMES     frames rendered (the median, min and max render time are printed)
//     PNG        optional: the last frame's image
//
// Scene: the narrow-band level set (half width 3 voxels) of ../shared/data/meshes/bunny.ply (the
// largest mesh there, 69,451 triangles; VOXLAB_SHARED_DATA) by openvdb::tools::meshToLevelSet;
// linear rule, 512 x 512 orthographic at view (0, 0, 0) (the bunny from the front), dsr.render's
// shading defaults. The scan is open (holes at the base), and meshToLevelSet's flood fill then
// finds almost no inside: at 128³ 179 of 233,699 active voxels are negative, so the band is in
// effect an unsigned distance and τ = 0 draws a few specks. The iso-value is therefore the shell
// at half a 256³ voxel from the scan (shellTau): the same world surface at both resolutions,
// inside both bands. Prints one line of key=value (negative_voxels: the active voxels < 0;
// peak_rss_levelset_mb: the peak before the render's structures exist, mostly meshToLevelSet's;
// rss_render_mb: the resident set after the frames, grid + render structures).
#include <openvdb/tools/MeshToVolume.h>
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_data.h"
#include "core/mesh.h"
#include "core/sparse_volume_vdb.h"
#include "core/stage.h"
#include "dsr/dsr.h"
#include "io/vdb_grid.h"

using namespace voxlab;

namespace {

/// Resident set now (VmRSS), MB: what the render holds once the level set's build is over.
double rssNowMb() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0;
  char line[256];
  double kb = 0;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "VmRSS: %lf", &kb) == 1) break;
  std::fclose(f);
  return kb / 1024.0;
}

/// FNV-1a of the image's float bytes: equal hashes, identical images.
uint64_t imageHash(const Image& im) {
  uint64_t h = 1469598103934665603ull;
  for (int y = 0; y < im.height(); ++y) {
    const auto* p = reinterpret_cast<const unsigned char*>(im.pixel(0, y));
    for (size_t b = 0; b < sizeof(float) * size_t(im.channels() * im.width()); ++b) h = (h ^ p[b]) * 1099511628211ull;
  }
  return h;
}

/// The mesh's largest extent (world units).
double largestExtent(const Mesh& m) {
  Vec3 lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
  for (size_t v = 0; v < m.positions.size() / 3; ++v)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], double(m.positions[3 * v + a]));
      hi[a] = std::max(hi[a], double(m.positions[3 * v + a]));
    }
  return std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
}

/// The iso-value drawn at every resolution: the shell half a 256³ voxel out from the scan (two
/// 1024³ voxels, inside both bands), the same world surface for both modes.
double shellTau(const Mesh& m) { return 0.5 * largestExtent(m) / 256; }

/// The level set of the mesh at `n` voxels along its largest extent.
openvdb::FloatGrid::Ptr levelSet(const Mesh& m, int n) {
  std::vector<openvdb::Vec3s> pts(m.positions.size() / 3);
  for (size_t v = 0; v < pts.size(); ++v)
    pts[v] = openvdb::Vec3s(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
  std::vector<openvdb::Vec3I> tris(m.numTriangles());
  for (size_t t = 0; t < tris.size(); ++t)
    tris[t] = openvdb::Vec3I(m.triangles[3 * t], m.triangles[3 * t + 1], m.triangles[3 * t + 2]);
  const auto xform = openvdb::math::Transform::createLinearTransform(largestExtent(m) / n);
  return openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*xform, pts, tris, 3.0f);
}

struct Frames {
  double median = 0, min = 0, max = 0;
  dsr::DsrStats st;
  dsr::RenderResult last;
};

template <class Source>
Frames renderFrames(const Source& src, const dsr::TransverseBits& bits, const Camera& cam, const dsr::DsrOptions& o,
                    int frames) {
  Frames f;
  std::vector<double> ms;
  for (int k = 0; k < frames; ++k) {
    Timer t;
    f.last = dsr::render(src, bits, cam, o, &f.st);
    ms.push_back(t.ms());
  }
  std::sort(ms.begin(), ms.end());
  f.median = ms[ms.size() / 2];
  f.min = ms.front();
  f.max = ms.back();
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: %s sparse|dense N THREADS plain|blocks FRAMES [PNG]\n", argv[0]);
    return 2;
  }
  const std::string mode = argv[1], trav = argv[4];
  const int n = std::atoi(argv[2]), threads = std::atoi(argv[3]), frames = std::max(1, std::atoi(argv[5]));
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(std::max(1, threads)));
  io::initVdb();
  const Mesh mesh = readMesh(bench::sharedData() + "/meshes/bunny.ply");
  Timer t;
  const auto grid = levelSet(mesh, n);
  const double levelset_ms = t.ms();
  const double rss_levelset = bench::peakRssMb();
  const auto sparse = std::make_shared<const SparseVolume>(wrapGrid(openvdb::FloatGrid::ConstPtr(grid)));
  int64_t negative = 0;  // the open scan's signs: see the header
  for (auto it = grid->cbeginValueOn(); it; ++it) negative += *it < 0;
  dsr::DsrOptions o;
  o.threshold = shellTau(mesh);
  o.traversal = trav == "blocks" ? dsr::Traversal::blocks : dsr::Traversal::plain;
  double prep_ms = 0, bits_ms = 0;
  int64_t prep_bytes = 0;
  Frames f;
  dsr::CellFrame frame;
  double rss_render = 0;
  if (mode == "sparse") {
    t.reset();
    const dsr::SparseCells cells = dsr::sparseCells(sparse);
    prep_ms = t.ms();
    prep_bytes = int64_t(cells.bytes());
    frame = cells.frame();
    t.reset();
    const dsr::TransverseBits bits(cells, {o.threshold}, o.traversal);
    bits_ms = t.ms();
    const Camera cam = Camera::fromAngles({0, 0, 0}, frame.worldMin(), frame.worldMax(), 512, 512);
    f = renderFrames(cells, bits, cam, o, frames);
    rss_render = rssNowMb();
  } else if (mode == "dense") {
    t.reset();
    const Volume<float> vol = toFloat(densify(*sparse));
    prep_ms = t.ms();
    prep_bytes = int64_t(vol.bytes());
    frame = dsr::frameOf(vol);
    t.reset();
    const dsr::TransverseBits bits(vol, {o.threshold}, o.traversal);
    bits_ms = t.ms();
    const Camera cam = Camera::fromAngles({0, 0, 0}, frame.worldMin(), frame.worldMax(), 512, 512);
    f = renderFrames(vol, bits, cam, o, frames);
    rss_render = rssNowMb();
  } else {
    std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
    return 2;
  }
  if (argc > 6) f.last.image.write(argv[6]);
  const dsr::DsrStats& s = f.st;
  std::printf(
      "mode=%s n=%d threads=%d traversal=%s tau=%.6g box=%lldx%lldx%lld active_voxels=%lld negative_voxels=%lld "
      "leaf_nodes=%lld grid_bytes=%lld "
      "levelset_ms=%.1f prep_ms=%.2f prep_bytes=%lld bits_ms=%.2f bit_volume_bytes=%llu render_median_ms=%.2f "
      "render_min_ms=%.2f render_max_ms=%.2f frames=%d hit_pixels=%llu cells_visited=%llu transverse_tested=%llu "
      "transverse_cells=%llu blocks_visited=%llu bit_blocks_examined=%llu peak_rss_levelset_mb=%.0f "
      "peak_rss_mb=%.0f rss_render_mb=%.0f image_hash=%016llx\n",
      mode.c_str(), n, threads, trav.c_str(), o.threshold, (long long)frame.n[0], (long long)frame.n[1],
      (long long)frame.n[2], (long long)sparse->activeVoxels(), (long long)negative, (long long)sparse->leafNodes(),
      (long long)sparse->bytes(), levelset_ms, prep_ms, (long long)prep_bytes, bits_ms,
      (unsigned long long)s.bit_volume_bytes, f.median, f.min, f.max, frames, (unsigned long long)s.hit_pixels,
      (unsigned long long)s.cells_visited, (unsigned long long)s.transverse_tested,
      (unsigned long long)s.transverse_cells, (unsigned long long)s.blocks_visited,
      (unsigned long long)s.bit_blocks_examined, rss_levelset, bench::peakRssMb(), rss_render,
      (unsigned long long)imageHash(f.last.image));
  return 0;
}
