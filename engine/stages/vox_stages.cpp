// vox.* stages (mesh voxelisation, thesis §5.4–5.6), source.polyhedron (the Table 5.1 solids)
// and metric.sdf_vs_mesh (distance and sign accuracy against Embree ground truth).
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include "core/counters.h"
#include "core/error.h"
#include "core/mesh.h"
#include "core/sparse_reader.h"
#include "core/sparse_volume.h"
#include "core/stage.h"
#include "io/vdb_io.h"
#include "metrics/embree_render.h"
#include "stages/threshold_range.h"
#include "voxelise/polyhedra.h"
#include "voxelise/vdb_levelset.h"
#include "voxelise/voxelise.h"
#include "voxelise/winding.h"

namespace voxlab {

// What this file takes from the metrics (voxlab::metrics).
using metrics::EmbreeScene;
namespace {

using namespace voxelise;

const EnumNames<SignRule>& signNames() {
  static const EnumNames<SignRule> n = {{"parity", SignRule::Parity}, {"winding", SignRule::Winding}};
  return n;
}
const EnumNames<BandMode>& bandNames() {
  static const EnumNames<BandMode> n = {
      {"narrow", BandMode::Narrow}, {"all", BandMode::All}, {"dense", BandMode::Dense}};
  return n;
}
const EnumNames<DistanceMethod>& distanceNames() {
  static const EnumNames<DistanceMethod> n = {
      {"3d", DistanceMethod::ThreeD}, {"2d", DistanceMethod::TwoD}, {"exact", DistanceMethod::Exact}};
  return n;
}
const EnumNames<Candidates>& candidateNames() {
  static const EnumNames<Candidates> n = {{"all", Candidates::All}, {"binned", Candidates::Binned}};
  return n;
}
/// Which sign a signed distance volume gives the inside (vox.distance writes, metric.sdf_vs_mesh reads).
enum class Inside { positive, negative };

const EnumNames<Inside>& insideNames() {
  static const EnumNames<Inside> n = {{"positive", Inside::positive}, {"negative", Inside::negative}};
  return n;
}
/// metric.sdf_vs_mesh's inside/outside ground truth.
enum class SignTruth { winding, rays };
const EnumNames<SignTruth>& signTruthNames() {
  static const EnumNames<SignTruth> n = {{"winding", SignTruth::winding}, {"rays", SignTruth::rays}};
  return n;
}

class PolyhedronSource : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "source.polyhedron";
    i.doc =
        "A convex polyhedron from its exact vertex set (faces = convex hull facets, each polygon fanned from its "
        "first vertex): octahedron (8 triangles), dodecahedron (36), truncated_icosahedron = the soccer ball "
        "(116), plus tetrahedron, cube, icosahedron. The meshes of thesis Table 5.1.";
    i.thesis = "§5.6";
    i.params = {pEnum("shape", "octahedron", polyhedronNames(), "which polyhedron"),
                pDouble("radius", 1.0, 1e-9, 1e9, "world units", "circumradius"),
                pVec3("centre", {0, 0, 0}, "world units", "centre")};
    i.outputs = {{"mesh", DataKind::Mesh, false, "the polyhedron, outward counter-clockwise triangles"}};
    i.counters = counters().columns();
    return i;
  }
  static const CounterTable<Mesh>& counters() {
    static const CounterTable<Mesh> t = {
        {"vertices", "mesh vertices", [](const Mesh& m) { return double(m.numVertices()); }},
        {"triangles", "mesh triangles", [](const Mesh& m) { return double(m.numTriangles()); }}};
    return t;
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    Mesh m = polyhedron(p.getString("shape"), p.getDouble("radius"), p.getVec3("centre"));
    counters().report(ctx, m);
    ctx.outputMesh("mesh", std::move(m));
  }
};
VOXLAB_REGISTER_STAGE(PolyhedronSource);

class DistanceStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "vox.distance";
    i.doc =
        "Signed distance volume of a triangle mesh (eq. 5.3: inside positive, or inside negative). State field by "
        "scan conversion along x rows (sign: parity of crossings, the thesis's closed meshes; or the generalised "
        "winding number |w| >= 1/2, exact and robust to holes and non-manifold edges, either global orientation: rows "
        "count signed crossings of the mesh closed by cone caps over its chain boundary, minus the caps' exact solid "
        "angles where a bound says they matter, decided block by block near the caps). band: "
        "narrow = eq. 5.4 (distances only for voxels whose 27-sum or a 6-neighbour's 27-sum is not +-27), all = every "
        "voxel (with triangles: all and cull: false the naive baseline of Table 5.2), dense = narrow plus exact "
        "distances of every other voxel (4^3-voxel bricks traverse our own BVH together, voxelise/closest_packet.h). "
        "Distance by the 3D method (§5.5.3), the 2D method "
        "(§5.5.4) or an exact closest-point routine; cull skips triangles whose plane is farther than cull_voxels "
        "(§5.5.5; a voxel with nothing inside that radius is searched again without culling, so the result is "
        "exact). triangles: all = every triangle per voxel (the thesis), binned = 4^3-voxel bricks listing the "
        "triangles within the cull radius. Voxels outside the band hold +-far_voxels. Optional `like` volume: "
        "voxelise into its grid (dims, spacing, origin) instead of the cubic grid around the mesh. Optional vdb: "
        "write the band as an OpenVDB level set (inside negative, background far_voxels). storage: sparse = the "
        "narrow band straight into an OpenVDB tree, never a dense volume: only the 8^3 blocks that can hold band "
        "voxels are visited (those near the mesh's or caps' triangles, where the cap term may decide, in the +x "
        "shadow of odd edges for parity, inside at the grid border), each with a two-voxel halo, giving every "
        "voxel the dense path's state, band and distance; band voxels are active, the rest are tiles of +-far "
        "signed by flood fill. Memory follows the surface (2048^3 fits where the dense float volume is 32 GB); "
        "then only `volume` is produced (the band is its active set, the state its sign), state_ms is choosing "
        "the blocks, band_ms their states, band and distances, distance_ms the exact fallback queries.";
    i.thesis = "§5.4-5.6";
    i.params = {
        pInt("resolution", 60, 4, 4096, "voxels", "cubic grid n^3 around the mesh's bounding box (without `like`)"),
        pDouble("padding", 3, 0, 1e6, "voxels",
                "free voxels between the bounding box and the grid border (longest axis)"),
        pEnum("sign", SignRule::Winding, signNames(), "inside/outside rule of the state field"),
        pEnum("band", BandMode::Narrow, bandNames(), "which voxels get a distance"),
        pEnum("distance", DistanceMethod::TwoD, distanceNames(),
              "point-triangle distance: thesis 3D, thesis 2D, exact closest point"),
        pBool("cull", true, "reject triangles whose plane is farther than cull_voxels (§5.5.5)"),
        pDouble("cull_voxels", 2 * std::sqrt(3.0), 0.5, 1e6, "voxels", "cull radius (2√3: the farthest band voxel)"),
        pEnum("triangles", Candidates::Binned, candidateNames(),
              "candidate triangles per voxel: brick bins (the same exact distances, far fewer pairs: the default) or "
              "all (the thesis's loop over every triangle, Tables 5.1-5.2)"),
        pEnum("inside", Inside::positive, insideNames(), "sign of the inside (eq. 5.3: positive)"),
        pDouble("far_voxels", 3, 0, 1e9, "voxels", "|value| of voxels outside the band"),
        pFile("vdb", "write the narrow band as an OpenVDB level set to this .vdb path (empty: none)"),
        pEnum("storage", Storage::dense, storageParamNames(),
              "dense: three dense volumes; sparse: the band in an OpenVDB tree (band: narrow only)")};
    i.inputs = {{"mesh", DataKind::Mesh, false, "triangle mesh (world coordinates)"},
                {"like", DataKind::Volume, true, "voxelise into this volume's grid (dims, spacing, origin)"}};
    i.outputs = {
        {"band", DataKind::Volume, false, "uint8: 1 where the distance was computed (or the voxel is on the surface)"},
        {"state", DataKind::Volume, false, "uint8 state field: 0 outside, 1 on, 2 inside"},
        stored(Storage::either, {"volume", DataKind::Volume, false,
                                 "float signed distance (world units); sparse with storage: sparse"})};
    i.timings = {{"state_ms", "scan conversion of the state field"},
                 {"band_ms", "eq. 5.4 band selection"},
                 {"distance_ms", "distances of the band voxels"},
                 {"far_ms", "dense mode: exact distances outside the band"},
                 {"vdb_ms", "writing the .vdb"},
                 {"grid_ms", "storage sparse: the OpenVDB tree from the blocks, flood fill of the signs"}};
    i.counters = counters().columns();
    vdbCounters().appendTo(i.counters);
    return i;
  }
  static const CounterTable<VoxeliseStats>& counters() {
    using S = VoxeliseStats;
    static const CounterTable<S> t = {
        {"triangles", "mesh triangles (Table 5.1 column 2)", &S::triangles},
        {"degenerate_triangles", "zero-area triangles (distance to their edges)", &S::degenerate_triangles},
        {"voxels", "grid voxels", &S::voxels},
        {"distance_computations",
         "(voxel, triangle) pairs entering the distance function, plane tests of culled pairs included (Table 5.1 "
         "column 3)",
         &S::distance_computations},
        {"closest_part_computations", "pairs that passed the plane culling: closest part and distance computed",
         &S::closest_part_computations},
        {"band_voxels", "voxels whose distance was computed", &S::band_voxels},
        {"band_percent", "band_voxels / voxels x 100 (Table 5.1 column 4)",
         [](const S& s) { return 100.0 * double(s.band_voxels) / double(s.voxels); }},
        {"on_voxels", "voxels on the surface (state 0)", &S::on_voxels},
        {"inside_voxels", "voxels inside", &S::inside_voxels},
        {"fallback_voxels",
         "band voxels with no triangle within the cull radius (searched again: all triangles; binned: exact BVH query)",
         &S::fallback_voxels},
        {"far_queries", "dense mode: voxels outside the band whose exact distance was computed", &S::far_queries},
        {"far_nodes", "dense mode: BVH node visits of the far-field packet queries (4^3-voxel bricks)", &S::far_nodes},
        {"far_pair_tests",
         "dense mode: (far voxel, triangle) pairs met in BVH leaves and seeds (float lower bound tested)",
         &S::far_pair_tests},
        {"far_distances", "dense mode: exact (double) point-triangle distances of far voxels", &S::far_distances},
        {"crossings", "row-triangle crossings of the scan conversion (caps included)", &S::crossings},
        {"boundary_edges", "winding sign: directed boundary edges of the mesh (holes), with multiplicity",
         &S::boundary_edges},
        {"cap_triangles", "winding sign: cone triangles closing the boundary", &S::cap_triangles},
        {"exact_winding_voxels", "winding sign: voxels near a cap whose winding number was evaluated exactly",
         &S::exact_winding_voxels},
        {"winding_block_evaluations", "winding sign: exact cap evaluations at the centres of blocks of voxels",
         &S::winding_block_evaluations},
        {"winding_block_voxels", "winding sign: voxels near a cap decided by their block's gradient bound",
         &S::winding_block_voxels},
        {"sparse_blocks", "storage sparse: 8^3 blocks whose states were computed (those that may hold band voxels)",
         &S::sparse_blocks},
        {"sparse_leaves", "storage sparse: blocks holding band voxels (the tree's leaves)", &S::sparse_leaves}};
    return t;
  }
  /// The level set written to `vdb`, and the memory of the outputs.
  struct VdbReport {
    int64_t active_voxels = 0;
    int64_t volume_bytes = 0;
  };
  static const CounterTable<VdbReport>& vdbCounters() {
    static const CounterTable<VdbReport> t = {
        {"vdb_active_voxels", "active voxels of the written level set (0 without vdb)", &VdbReport::active_voxels},
        {"volume_bytes", "memory of the output volumes: dense, the three volumes; sparse, the tree",
         &VdbReport::volume_bytes}};
    return t;
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    const Mesh& mesh = ctx.mesh();
    if (mesh.empty()) throw InputError("vox.distance: the mesh has no triangles (empty mesh): nothing to voxelise");
    VoxeliseOptions o;
    if (ctx.hasInput("like")) {
      std::visit(
          [&](const auto& v) {
            o.dims = v.dims();
            o.spacing = v.spacing();
            o.origin = v.origin();
          },
          ctx.volume("like"));
    } else {
      cubicGridForMesh(mesh, p.getInt("resolution"), p.getDouble("padding"), o);
    }
    o.sign = p.getEnum("sign", signNames());
    o.band = p.getEnum("band", bandNames());
    o.method = p.getEnum("distance", distanceNames());
    o.cull = p.getBool("cull");
    o.cull_voxels = p.getDouble("cull_voxels");
    o.candidates = p.getEnum("triangles", candidateNames());
    o.inside_positive = p.getEnum("inside", insideNames()) == Inside::positive;
    o.far_voxels = p.getDouble("far_voxels");
    if (p.getEnum("storage", storageParamNames()) == Storage::sparse) return runSparse(ctx, mesh, o);
    VoxeliseResult r = voxeliseMesh(mesh, o);
    report(ctx, r.stats);
    VdbReport vdb_report;
    double vdb_ms = 0;
    const std::string vdb = p.getString("vdb");
    if (!vdb.empty()) {
      Timer t;
      const std::filesystem::path dir = std::filesystem::path(vdb).parent_path();
      if (!dir.empty()) std::filesystem::create_directories(dir);
      const double hmin = std::min({o.spacing.x, o.spacing.y, o.spacing.z});
      vdb_report.active_voxels = writeLevelSetVdb(r.sdf, r.band, o.inside_positive, float(o.far_voxels * hmin), vdb);
      vdb_ms = t.ms();
    }
    ctx.timing("vdb_ms", vdb_ms);
    vdb_report.volume_bytes = int64_t(r.sdf.size() * (sizeof(float) + 2));
    vdbCounters().report(ctx, vdb_report);
    ctx.outputVolume("band", std::move(r.band));
    ctx.outputVolume("state", std::move(r.state));
    ctx.outputVolume("volume", std::move(r.sdf));
  }

 private:
  static void report(StageContext& ctx, const VoxeliseStats& s) {
    ctx.timing("state_ms", s.state_ms);
    ctx.timing("band_ms", s.band_ms);
    ctx.timing("distance_ms", s.distance_ms);
    ctx.timing("far_ms", s.far_ms);
    ctx.timing("grid_ms", s.grid_ms);
    counters().report(ctx, s);
  }
  /// storage: sparse: the band straight into an OpenVDB tree; the .vdb is that tree.
  static void runSparse(StageContext& ctx, const Mesh& mesh, const VoxeliseOptions& o) {
    VoxeliseStats s;
    SparseVolume sdf = voxeliseMeshSparse(mesh, o, s);
    report(ctx, s);
    VdbReport vdb_report;
    Timer t;
    const std::string vdb = ctx.params().getString("vdb");
    if (!vdb.empty()) {
      const std::filesystem::path dir = std::filesystem::path(vdb).parent_path();
      if (!dir.empty()) std::filesystem::create_directories(dir);
      io::writeSparseVdb(sdf, vdb, "sdf");
      vdb_report.active_voxels = sdf.activeVoxels();
    }
    ctx.timing("vdb_ms", vdb.empty() ? 0 : t.ms());
    vdb_report.volume_bytes = sdf.bytes();
    vdbCounters().report(ctx, vdb_report);
    ctx.outputSparse("volume", std::move(sdf));
  }
};
VOXLAB_REGISTER_STAGE(DistanceStage);

class CompositeStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "vox.composite";
    i.doc =
        "Places a voxelised mesh into a scanned volume (Figure 5.7(b)): the union of the scan's object "
        "(value >= threshold) and the mesh's solid (signed distance inside positive) as one field "
        "max(scale * (value - threshold), sdf), whose zero isosurface shows both; extract it with iso.* at 0 or "
        "render it with vr.*. `sdf` must be on the volume's grid (vox.distance with like: the volume).";
    i.thesis = "§5.6 (Figure 5.7(b))";
    i.params = {pDouble("threshold", 400, -1e30, 1e30, "", "the scan's iso-value"),
                pDouble("scale", 0.01, 1e-12, 1e12, "world units per value unit", "slope given to the scan's values")};
    i.inputs = {{"volume", DataKind::Volume, false, "the scanned volume (e.g. CThead)"},
                {"sdf", DataKind::Volume, false, "signed distance on the same grid, inside positive (vox.distance)"}};
    i.outputs = {{"volume", DataKind::Volume, false, "float union field, zero at either surface"}};
    i.counters = counters().columns();
    return i;
  }
  struct Report {
    size_t mesh_voxels = 0;
  };
  static const CounterTable<Report>& counters() {
    static const CounterTable<Report> t = {
        {"mesh_voxels", "voxels where the mesh's distance is the larger term", &Report::mesh_voxels}};
    return t;
  }
  void run(StageContext& ctx) override {
    const Volume<float> ct = toFloat(ctx.volume("volume"));
    const auto* sdfp = std::get_if<Volume<float>>(&ctx.volume("sdf"));
    if (!sdfp) throw InputError("vox.composite: sdf must be a float volume (the output of vox.distance)");
    const Volume<float>& sdf = *sdfp;
    if (sdf.dims() != ct.dims())
      throw InputError("vox.composite: sdf grid differs from the volume's (voxelise with like: <the volume>)");
    const double tau = ctx.params().getDouble("threshold"), sc = ctx.params().getDouble("scale");
    const auto [lo, hi] = ct.range();
    warnThresholdRange(ctx, tau, lo, hi, "the scan contributes no surface to the composite");
    Volume<float> out(ct.nx(), ct.ny(), ct.nz(), ct.spacing(), ct.origin());
    Report rep;
    size_t& mesh_voxels = rep.mesh_voxels;
    for (size_t v = 0; v < out.size(); ++v) {
      const float a = float(sc * (double(ct.data()[v]) - tau)), b = sdf.data()[v];
      out.data()[v] = std::max(a, b);
      mesh_voxels += b > a;
    }
    counters().report(ctx, rep);
    ctx.outputVolume("volume", std::move(out));
  }
};
VOXLAB_REGISTER_STAGE(CompositeStage);

/// Majority of three values (the median when all differ).
int majority(int a, int b, int c) {
  if (a == b || a == c) return a;
  if (b == c) return b;
  return std::max(std::min(a, b), std::min(std::max(a, b), c));
}

class SdfVsMeshStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "metric.sdf_vs_mesh";
    i.doc =
        "Accuracy of a signed distance volume against its mesh. Distance: at every band voxel (the `band` input; "
        "without it every voxel) the exact distance to the mesh by Embree's rtcPointQuery (EmbreeScene::"
        "closestDistance, double); max and mean absolute error in voxels (of the smallest spacing). Sign: at every "
        "sample_stride-th voxel along each axis plus every band voxel, against the truth: winding = the "
        "generalised winding number |w| >= 1/2, computed as the signed crossing count of three Embree rays (majority) "
        "on "
        "the mesh closed by cone caps over its chain boundary minus the caps' exact solid angle (exact for any "
        "mesh); rays = the majority of three Embree ray parities on the mesh itself (closed meshes). Voxels on the "
        "surface (truth distance < 1e-6 voxels) are not sign-checked.";
    i.thesis = "§5.4-5.6";
    i.params = {pEnum("inside", Inside::positive, insideNames(), "sign convention of the volume"),
                pEnum("sign_truth", SignTruth::winding, signTruthNames(), "inside/outside ground truth"),
                pInt("sample_stride", 1, 0, 1024, "voxels",
                     "sign-check every n-th voxel along each axis and every band voxel (0: no sign check)")};
    i.inputs = {stored(Storage::either, {"volume", DataKind::Volume, false,
                                         "float signed distance (world units); a sparse one is read as it is, its "
                                         "active voxels being the band"}),
                {"mesh", DataKind::Mesh, false, "the mesh it was made from"},
                {"band", DataKind::Volume, true, "uint8 band mask (vox.distance's band output)"}};
    i.metrics = {{"max_abs_error_voxels", "largest |distance − exact| over the checked voxels (voxels)"},
                 {"mean_abs_error_voxels", "mean |distance − exact| (voxels)"},
                 {"sign_errors", "sign-checked voxels whose sign differs from the truth"},
                 {"sign_error_fraction", "sign_errors / sign-checked voxels"},
                 {"band_sign_errors", "sign errors among the band voxels"}};
    i.counters = counters().columns();
    i.timings = {{"truth_ms", "ground truth (Embree scenes and queries)"}};
    return i;
  }
  /// Sums over the checked voxels.
  struct Acc {
    double max_err = 0, sum_err = 0;
    uint64_t nd = 0, ns = 0, se = 0, bse = 0;
  };
  static const CounterTable<Acc>& counters() {
    static const CounterTable<Acc> t = {{"distance_voxels", "voxels whose distance was checked", &Acc::nd},
                                        {"sign_voxels", "voxels whose sign was checked", &Acc::ns}};
    return t;
  }
  void run(StageContext& ctx) override {
    Timer timer;
    const Mesh& mesh = ctx.mesh();
    if (mesh.empty()) throw InputError("metric.sdf_vs_mesh: the mesh has no triangles (empty mesh)");
    const Params& p = ctx.params();
    const Truth truth(mesh, p.getEnum("sign_truth", signTruthNames()) == SignTruth::winding);
    const double sgn = p.getEnum("inside", insideNames()) == Inside::positive ? 1.0 : -1.0;
    const int64_t stride = p.getInt("sample_stride");
    const Acc tot = ctx.isSparse("volume") ? sparse(ctx, truth, sgn, stride) : dense(ctx, truth, sgn, stride);
    ctx.metric("max_abs_error_voxels", tot.max_err);
    ctx.metric("mean_abs_error_voxels", tot.nd ? tot.sum_err / double(tot.nd) : 0.0);
    ctx.metric("sign_errors", double(tot.se));
    ctx.metric("sign_error_fraction", tot.ns ? double(tot.se) / double(tot.ns) : 0.0);
    ctx.metric("band_sign_errors", double(tot.bse));
    counters().report(ctx, tot);
    ctx.timing("truth_ms", timer.ms());
  }

 private:
  /// The ground truth: Embree's exact distance, and the sign by rays (winding: on the mesh
  /// closed by its caps, minus the caps' solid angle; parity: on the mesh itself).
  class Truth {
   public:
    Truth(const Mesh& mesh, bool winding) : scene_(mesh), winding_(winding) {
      if (!winding) return;
      caps_ = makeBoundaryCaps(mesh);
      closed_ = std::make_unique<EmbreeScene>(closeWithCaps(mesh, caps_));
    }
    double distance(const Vec3& p) const { return scene_.closestDistance(p); }
    bool inside(const Vec3& pw) const {
      static const Vec3 dirs[3] = {normalize({1, 0.3719, 0.1414}), normalize({-0.2718, 1, 0.5772}),
                                   normalize({0.1732, -0.4142, 1})};
      const EmbreeScene& rays = winding_ ? *closed_ : scene_;
      int votes[3];
      for (int d = 0; d < 3; ++d) {
        Ray ray;
        ray.origin = pw;
        ray.dir = dirs[d];
        ray.tmin = 0;
        ray.tmax = std::numeric_limits<double>::infinity();
        votes[d] = -rays.signedCrossings(ray);  // winding number of the closed chain
      }
      if (winding_) return std::fabs(double(majority(votes[0], votes[1], votes[2])) - caps_.winding(pw)) >= 0.5;
      return (std::abs(votes[0]) & 1) + (std::abs(votes[1]) & 1) + (std::abs(votes[2]) & 1) >= 2;
    }

   private:
    EmbreeScene scene_;
    bool winding_;
    BoundaryCaps caps_;
    std::unique_ptr<EmbreeScene> closed_;
  };

  /// One checked voxel at pw with value v: its distance error when in the band (into rmax,
  /// rsum), its sign against the truth when sign checks are on and it is off the surface.
  static void check(const Truth& truth, const Vec3& pw, double v, bool in_band, double sgn, int64_t stride, double h,
                    Acc& a, double& rmax, double& rsum) {
    const double d = truth.distance(pw);
    if (in_band) {
      const double e = std::fabs(std::fabs(v) - d) / h;
      rmax = std::max(rmax, e);
      rsum += e;
      ++a.nd;
    }
    if (stride == 0 || d < 1e-6 * h) return;  // no sign check, or on the surface
    ++a.ns;
    if ((sgn * v > 0) != truth.inside(pw)) {
      ++a.se;
      if (in_band) ++a.bse;
    }
  }

  /// Sums of per-part maxima and sums, added in part order (deterministic for any threads).
  static Acc combine(tbb::combinable<Acc>& acc, const std::vector<double>& part_max,
                     const std::vector<double>& part_sum) {
    Acc tot;
    acc.combine_each([&](const Acc& a) {
      tot.nd += a.nd;
      tot.ns += a.ns;
      tot.se += a.se;
      tot.bse += a.bse;
    });
    for (size_t q = 0; q < part_max.size(); ++q) {
      tot.max_err = std::max(tot.max_err, part_max[q]);
      tot.sum_err += part_sum[q];
    }
    return tot;
  }

  /// Every band voxel (the `band` input; without it every voxel) and every stride-th voxel.
  static Acc dense(StageContext& ctx, const Truth& truth, double sgn, int64_t stride) {
    const auto* sp = std::get_if<Volume<float>>(&ctx.volume("volume"));
    if (!sp) throw InputError("metric.sdf_vs_mesh: volume must be float (a signed distance volume)");
    const Volume<float>& sdf = *sp;
    const Volume<uint8_t>* band = nullptr;
    if (ctx.hasInput("band")) {
      band = std::get_if<Volume<uint8_t>>(&ctx.volume("band"));
      if (!band || band->dims() != sdf.dims())
        throw InputError("metric.sdf_vs_mesh: band must be a uint8 volume of the volume's size (vox.distance's band)");
    }
    const Vec3 sp3 = sdf.spacing();
    const double h = std::min({sp3.x, sp3.y, sp3.z});
    const int64_t nx = sdf.nx(), ny = sdf.ny(), nz = sdf.nz();
    tbb::combinable<Acc> acc;
    std::vector<double> row_max(size_t(ny * nz), 0.0), row_sum(size_t(ny * nz), 0.0);
    tbb::parallel_for(tbb::blocked_range<int64_t>(0, ny * nz), [&](const tbb::blocked_range<int64_t>& r) {
      Acc& a = acc.local();
      for (int64_t row = r.begin(); row != r.end(); ++row) {
        const int64_t j = row % ny, k = row / ny;
        for (int64_t i = 0; i < nx; ++i) {
          const bool in_band = band ? band->at(i, j, k) != 0 : true;
          const bool sampled = stride > 0 && (i % stride == 0 && j % stride == 0 && k % stride == 0);
          if (!in_band && !sampled) continue;
          const Vec3 pw = sdf.indexToWorld(Vec3(double(i), double(j), double(k)));
          check(truth, pw, sdf.at(i, j, k), in_band, sgn, stride, h, a, row_max[size_t(row)], row_sum[size_t(row)]);
        }
      }
    });
    return combine(acc, row_max, row_sum);
  }

  /// Sparse volume: its active voxels are the band (leaf by leaf), and every stride-th voxel of
  /// its active bounding box (as on the densified volume) that is not active. Never densified.
  static Acc sparse(StageContext& ctx, const Truth& truth, double sgn, int64_t stride) {
    if (ctx.hasInput("band"))
      throw InputError("metric.sdf_vs_mesh: a sparse volume's band is its active voxels; do not connect `band`");
    const SparseVolume& sv = ctx.sparse("volume");
    if (sv.type() != VoxelType::f32) throw InputError("metric.sdf_vs_mesh: volume must be float (a signed distance)");
    const Vec3 org = sv.origin(), sp3 = sv.spacing();
    const double h = std::min({sp3.x, sp3.y, sp3.z});
    auto world = [&](int64_t i, int64_t j, int64_t k) {
      return Vec3(org.x + double(i) * sp3.x, org.y + double(j) * sp3.y, org.z + double(k) * sp3.z);
    };
    const SparseLeaves leaves(sv);
    Index3 lo, hi;
    sv.activeBounds(lo, hi);
    const int64_t sy = stride > 0 ? (hi[1] - lo[1]) / stride + 1 : 0,
                  sz = stride > 0 ? (hi[2] - lo[2]) / stride + 1 : 0;
    const size_t parts = leaves.size() + size_t(sy * sz);  // leaves, then the sample rows
    tbb::combinable<Acc> acc;
    std::vector<double> part_max(parts, 0.0), part_sum(parts, 0.0);
    tbb::enumerable_thread_specific<SparseLeafVoxels> voxels_tls;
    tbb::enumerable_thread_specific<std::unique_ptr<SparseProbe>> probe_tls;
    tbb::parallel_for(size_t(0), parts, [&](size_t q) {
      Acc& a = acc.local();
      if (q < leaves.size()) {
        SparseLeafVoxels& vox = voxels_tls.local();
        leaves.activeVoxels(q, vox);
        for (size_t m = 0; m < vox.index.size(); ++m) {
          const auto& c = vox.index[m];
          check(truth, world(c[0], c[1], c[2]), vox.value[m], true, sgn, stride, h, a, part_max[q], part_sum[q]);
        }
        return;
      }
      auto& probe = probe_tls.local();
      if (!probe) probe = std::make_unique<SparseProbe>(sv);
      const int64_t row = int64_t(q - leaves.size()), j = lo[1] + (row % sy) * stride, k = lo[2] + (row / sy) * stride;
      for (int64_t i = lo[0]; i <= hi[0]; i += stride)
        if (!probe->isActive(i, j, k))
          check(truth, world(i, j, k), probe->value(i, j, k), false, sgn, stride, h, a, part_max[q], part_sum[q]);
    });
    return combine(acc, part_max, part_sum);
  }
};
VOXLAB_REGISTER_STAGE(SdfVsMeshStage);

}  // namespace
}  // namespace voxlab
