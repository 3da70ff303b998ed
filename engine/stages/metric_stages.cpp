// metric.* stages: accuracy against ground truth (analytic fields, Embree) and mesh topology;
// metric.surface_image compares the geometry output of dsr.render / shade.* per pixel.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/camera.h"
#include "core/counters.h"
#include "core/error.h"
#include "core/image.h"
#include "core/keyed_cache.h"
#include "core/mesh.h"
#include "core/stage.h"
#include "core/view_params.h"
#include "metrics/embree_render.h"
#include "metrics/image_error.h"
#include "metrics/mesh_topology.h"
#include "metrics/surface_image.h"

namespace voxlab {

// What this file takes from the metrics (voxlab::metrics).
using metrics::compareImages;
using metrics::compareSurfaceImage;
using metrics::EmbreeScene;
using metrics::fieldTruth;
using metrics::ImageError;
using metrics::meshTopology;
using metrics::meshTruth;
using metrics::RenderOptions;
using metrics::renderScene;
using metrics::SurfaceImageStats;
using metrics::SurfaceTruth;
using metrics::TopologyReport;
using metrics::trilinearTruth;
namespace {

class ImageStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "metric.image";
    i.doc =
        "Image error of `image` against `reference` (same size): RMS, PSNR and largest channel difference over RGB "
        "(optionally alpha). E.g. a fast render against a reference render, or two renderers side by side.";
    i.thesis = "§3.4";
    i.params = {pBool("alpha", false, "include the alpha channel")};
    i.inputs = {{"image", DataKind::Image, false, "image to measure"},
                {"reference", DataKind::Image, false, "ground truth image"}};
    i.metrics = {{"rmse", "RMS channel difference (0..1)"},
                 {"psnr_db", "peak signal-to-noise ratio, dB (999 when identical)"},
                 {"max_error", "largest absolute channel difference"}};
    i.counters = counters().columns();
    return i;
  }
  static const CounterTable<ImageError>& counters() {
    static const CounterTable<ImageError> t = {{"pixels", "pixels compared", &ImageError::pixels}};
    return t;
  }
  void run(StageContext& ctx) override {
    const Image& a = ctx.image("image");
    const Image& b = ctx.image("reference");
    if (a.width() != b.width() || a.height() != b.height())
      throw InputError("metric.image: image is " + std::to_string(a.width()) + "x" + std::to_string(a.height()) +
                       " but reference is " + std::to_string(b.width()) + "x" + std::to_string(b.height()));
    const ImageError e = compareImages(a, b, ctx.params().getBool("alpha"));
    ctx.metric("rmse", e.rmse);
    ctx.metric("psnr_db", std::isfinite(e.psnr_db) ? e.psnr_db : 999.0);
    ctx.metric("max_error", e.max_abs);
    counters().report(ctx, e);
  }
};
VOXLAB_REGISTER_STAGE(ImageStage);

class MeshTopologyStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "metric.mesh_topology";
    i.doc =
        "Combinatorial topology of a mesh from its indexed triangle list (as the file stores it for source.mesh): "
        "boundary, non-manifold and inconsistently oriented edges, non-manifold vertices, connected components, "
        "Euler characteristic; 'where methods fail' counters (§2.2.1 properties). Edge and vertex counts are over "
        "the distinct non-degenerate triangles: a repeated face counts as a duplicate, not as a third sheet.";
    i.thesis = "§2.2.1";
    i.inputs = {{"mesh", DataKind::Mesh, false, "mesh to check"}};
    i.counters = counters().columns();
    return i;
  }
  static const CounterTable<TopologyReport>& counters() {
    using T = TopologyReport;
    static const CounterTable<T> t = {
        {"vertices", "referenced vertices V", &T::vertices},
        {"triangles", "all triangles, degenerate and duplicate ones included (F counts the distinct ones)",
         &T::triangles},
        {"edges", "undirected edges E", &T::edges},
        {"boundary_edges", "edges with one triangle (holes)", &T::boundary_edges},
        {"nonmanifold_edges", "edges with three or more triangles", &T::nonmanifold_edges},
        {"inconsistent_edges", "edges whose two triangles traverse them the same way (orientation flips)",
         &T::inconsistent_edges},
        {"nonmanifold_vertices", "vertices whose neighbourhood is no disc: bow-ties and the ends of non-manifold edges",
         &T::nonmanifold_vertices},
        {"components", "connected components", &T::components},
        {"degenerate_triangles", "triangles with a repeated vertex", &T::degenerate_triangles},
        {"duplicate_triangles", "triangles repeating another's vertex set", &T::duplicate_triangles},
        {"euler", "Euler characteristic V - E + F (2 for a sphere, 0 for a torus)", &T::euler},
        {"genus",
         "total genus components - euler / 2 of a watertight mesh (sum over its surfaces); -1 if not watertight",
         [](const T& r) { return r.watertight ? double(r.components) - double(r.euler) / 2 : -1.0; }},
        {"watertight", "1 if closed: no boundary or non-manifold edges, no duplicate triangles", &T::watertight},
        {"manifold", "1 if no non-manifold edges or vertices and no duplicate triangles", &T::manifold},
        {"oriented", "1 if every interior edge is used in both directions", &T::oriented}};
    return t;
  }
  void run(StageContext& ctx) override { counters().report(ctx, meshTopology(ctx.mesh())); }
};
VOXLAB_REGISTER_STAGE(MeshTopologyStage);

class MeshVsAnalyticStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "metric.mesh_vs_analytic";
    i.doc =
        "Distance of every mesh vertex to the exact surface f = tau of the analytic source the mesh was extracted "
        "from (exact for sphere, cube, torus; Newton projection otherwise). Voxel units divide by the smallest "
        "spacing of the volume. Skipped with a note when the data has no analytic field (e.g. CT scans).";
    i.params = {
        pDoubleOpt("threshold", -1e30, 1e30, "data units", "iso-value; unset = the mesh's extraction threshold")};
    i.inputs = {{"mesh", DataKind::Mesh, false, "extracted surface"},
                {"field", DataKind::Field, true, "analytic field (from a procedural source)", true},
                {"volume", DataKind::Volume, true, "the sampled volume, for the voxel size", true}};
    i.counters = counters().columns();
    i.metrics = {{"max_voxels", "largest vertex distance, voxels"},
                 {"mean_voxels", "mean vertex distance, voxels"},
                 {"rms_voxels", "root-mean-square vertex distance, voxels"},
                 {"max_world", "largest distance, world units"},
                 {"mean_world", "mean distance, world units"},
                 {"rms_world", "RMS distance, world units"},
                 {"exact", "1 if the distance is exact, 0 if by Newton projection"}};
    return i;
  }
  /// The distances of the mesh's vertices.
  struct Measured {
    std::vector<double> d;
  };
  static const CounterTable<Measured>& counters() {
    static const CounterTable<Measured> t = {{"vertices_measured", "vertices whose distance was computed",
                                              [](const Measured& m) { return double(m.d.size()); }}};
    return t;
  }
  void run(StageContext& ctx) override {
    FieldPtr f = ctx.field("field");
    if (!f) {
      ctx.warn("no analytic field for this dataset: distance metrics left empty");
      return;
    }
    const Mesh& m = ctx.mesh();
    double tau;
    if (ctx.params().has("threshold")) {
      tau = ctx.params().getDouble("threshold");
    } else {
      auto it = ctx.input("mesh").attrs.find("threshold");
      if (it == ctx.input("mesh").attrs.end())
        throw InputError("the mesh carries no extraction threshold: set 'threshold'");
      tau = it->second;
    }
    double voxel = 1.0;
    if (ctx.hasInput("volume")) {
      Vec3 s = std::visit([](const auto& v) { return v.spacing(); }, ctx.volume());
      voxel = std::min({s.x, s.y, s.z});
    }
    const size_t n = m.numVertices();
    Measured measured{std::vector<double>(n)};
    std::vector<double>& d = measured.d;
    tbb::parallel_for(size_t(0), n, [&](size_t i) { d[i] = f->distanceToSurface(m.vertex(i), tau); });
    // Summed in ascending order: the same sums whatever the thread count and whatever order the
    // extractor numbered the same vertices in (two extractors of one surface score alike).
    std::sort(d.begin(), d.end());
    double mx = 0, sum = 0, sq = 0;
    for (double x : d) {
      mx = std::max(mx, x);
      sum += x;
      sq += x * x;
    }
    const double mean = n ? sum / double(n) : 0, rms = n ? std::sqrt(sq / double(n)) : 0;
    counters().report(ctx, measured);
    ctx.metric("max_world", mx);
    ctx.metric("mean_world", mean);
    ctx.metric("rms_world", rms);
    ctx.metric("max_voxels", mx / voxel);
    ctx.metric("mean_voxels", mean / voxel);
    ctx.metric("rms_voxels", rms / voxel);
    ctx.metric("exact", f->exactDistance() ? 1 : 0);
  }
};
VOXLAB_REGISTER_STAGE(MeshVsAnalyticStage);

class MeshRenderStage : public BuildingStage<EmbreeScene> {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "metric.mesh_render";
    i.doc =
        "Reference render of a mesh by Embree ray casting (one ray per pixel, Phong headlight of §4.3.1, depth "
        "channel): previews of extracted surfaces and the ground truth image for surface renderers. The BVH is "
        "built once per mesh; view and image parameters are query parameters.";
    i.thesis = "§4.3.1";
    i.builds = true;
    i.params = viewParams(ViewDefaults{{45, 0, 45}, 300, 16384});
    i.params.push_back(pVec3("colour", {0.9, 0.85, 0.75}, "", "surface colour"));
    for (auto& q : i.params) q = query(q);
    i.inputs = {{"mesh", DataKind::Mesh, false, "mesh to render"},
                {"volume", DataKind::Volume, true,
                 "frames the view on this volume's box instead of the mesh's, so the render lines up with renders of "
                 "the volume",
                 true}};
    i.outputs = {{"image", DataKind::Image, false, "RGBA + depth"}};
    i.timings = {{"render_ms", "ray casting and shading"}};
    i.counters = counters().columns();
    return i;
  }
  struct Report {
    uint64_t rays = 0, hit_pixels = 0;
  };
  static const CounterTable<Report>& counters() {
    static const CounterTable<Report> t = {{"rays", "rays cast", &Report::rays},
                                           {"hit_pixels", "pixels whose ray hit the mesh", &Report::hit_pixels}};
    return t;
  }
  std::shared_ptr<const EmbreeScene> buildOnce(StageContext& ctx) override {
    return std::make_shared<const EmbreeScene>(ctx.mesh());
  }
  void runWith(StageContext& ctx, const EmbreeScene& scene) override {
    const Params& p = ctx.params();
    Vec3 lo, hi;
    if (ctx.hasInput("volume")) {
      std::tie(lo, hi) = worldBoundsOf(ctx.volume());
    } else {
      std::tie(lo, hi) = scene.mesh().bounds();
    }
    const Camera cam = cameraFromParams(p, lo, hi);
    RenderOptions ro;
    ro.colour = p.getVec3("colour");
    Timer t;
    Report rep;
    Image img = renderScene(scene, cam, ro, &rep.rays);
    ctx.timing("render_ms", t.ms());
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) rep.hit_pixels += img.pixel(x, y)[3] > 0 ? 1 : 0;
    counters().report(ctx, rep);
    ctx.outputImage("image", std::move(img));
  }
};
VOXLAB_REGISTER_STAGE(MeshRenderStage);

// --- metric.surface_image (engine/metrics/surface_image.h) ------------------------------------

/// Ground truth per pixel, cached for the last few (source, view, threshold) keys: every method
/// of one view compares with the same truth.
KeyedCache<SurfaceTruth>& truthCache() {
  static KeyedCache<SurfaceTruth> c;
  return c;
}

class SurfaceImageStage : public Stage {
 public:
  /// The ground truth a surface render is measured against.
  enum class Truth { field, trilinear, mesh };
  static const EnumNames<Truth>& truthNames() {
    static const EnumNames<Truth> n = {{"field", Truth::field}, {"trilinear", Truth::trilinear}, {"mesh", Truth::mesh}};
    return n;
  }
  static StageInfo info() {
    StageInfo i;
    i.name = "metric.surface_image";
    i.thesis = "§4.4.3";
    i.doc =
        "Per-pixel accuracy of a surface render (the `geometry` output of dsr.render, shade.*): depth error along "
        "the pixel's ray and normal angle error against ground truth - the analytic field behind the volume (exact "
        "ray-surface hit by marching the field along the ray in steps of `step` voxels and bisecting the first sign "
        "change of f - tau; normal -grad f), or, with truth: mesh, Embree hits on a mesh (angle against the "
        "geometric normal, unsigned; warns when that mesh is not closed). Only the volume's box of voxel centres "
        "counts. Holes: pixels the truth hits "
        "and the method misses; false hits: the reverse. Depth in voxels (the smallest spacing).";
    i.params = {pEnum("truth", Truth::field, truthNames(),
                      "ground truth: the analytic field; the trilinear interpolant of the volume (isolates the "
                      "intersection rule from the reconstruction error); or Embree on `mesh`"),
                pDoubleOpt("threshold", -1e30, 1e30, "data units", "iso-value; unset = the render's"),
                pDouble("step", 0.05, 0.001, 1, "voxels", "marching step of the analytic root search")};
    i.inputs = {
        {"geometry", DataKind::Image, false, "the render's geometry output"},
        {"field", DataKind::Field, true,
         "analytic field (procedural sources), for truth: field (without one the point warns and leaves the "
         "accuracy empty)",
         true},
        {"volume", DataKind::Volume, true, "the rendered volume, for truth: trilinear", true, "truth=trilinear"},
        {"mesh", DataKind::Mesh, true, "mesh for truth: mesh (no default: name it, e.g. mesh: dataset)", false,
         "truth=mesh"}};
    i.timings = {{"truth_ms", "ground truth (cached across methods for the same view)"}};
    i.counters = counters().columns();
    i.metrics = {{"depth_mean_voxels", "mean |depth - true depth|, voxels"},
                 {"depth_rms_voxels", "RMS depth error, voxels"},
                 {"depth_p95_voxels", "95th percentile depth error, voxels"},
                 {"depth_max_voxels", "largest depth error, voxels"},
                 {"normal_mean_deg", "mean angle between normal and true normal, degrees (a zero normal counts 90)"},
                 {"normal_p95_deg", "95th percentile normal angle error, degrees"},
                 {"normal_max_deg", "largest normal angle error, degrees"},
                 {"hole_fraction", "holes / truth hits"}};
    return i;
  }
  static const CounterTable<SurfaceImageStats>& counters() {
    using S = SurfaceImageStats;
    static const CounterTable<S> t = {{"pixels", "pixels", &S::pixels},
                                      {"truth_hits", "pixels whose ray meets the true surface", &S::truth_hits},
                                      {"method_hits", "pixels the method drew", &S::method_hits},
                                      {"compared", "pixels hit by both", &S::compared},
                                      {"holes", "truth hits the method missed", &S::holes},
                                      {"false_hits", "method hits where the truth has none", &S::false_hits},
                                      {"normals_compared", "pixels with a normal compared", &S::normals_compared}};
    return t;
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    const Item& gi = ctx.input("geometry");
    auto attr = [&](const char* k) {
      auto it = gi.attrs.find(k);
      if (it == gi.attrs.end())
        throw InputError(std::string("metric.surface_image: the geometry input has no '") + k +
                         "' attribute (connect the geometry output of dsr.render or shade.*)");
      return it->second;
    };
    const Vec3 lo{attr("lo_x"), attr("lo_y"), attr("lo_z")}, hi{attr("hi_x"), attr("hi_y"), attr("hi_z")};
    const int w = int(attr("width")), h = int(attr("height"));
    const bool persp = attr("perspective") != 0;
    const Camera cam =
        Camera::fromAngles({attr("view_x"), attr("view_y"), attr("view_z")}, lo, hi, w, h,
                           persp ? Projection::Perspective : Projection::Orthographic, attr("fov"), attr("zoom"));
    const double tau = p.has("threshold") ? p.getDouble("threshold") : attr("threshold");
    const double voxel = attr("voxel");
    const std::string& truth_kind = p.getString("truth");  // part of the truth cache key
    const Truth truth_of = p.getEnum("truth", truthNames());
    const bool use_mesh = truth_of == Truth::mesh;
    const double step = p.getDouble("step") * voxel;
    char keybuf[512];
    std::snprintf(keybuf, sizeof keybuf,
                  "%s|%d|%d|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g",
                  truth_kind.c_str(), w, h, attr("view_x"), attr("view_y"), attr("view_z"), attr("fov"), attr("zoom"),
                  lo.x, lo.y, lo.z, hi.x, hi.y, hi.z, tau, p.getDouble("step"), attr("perspective"));
    std::string key = keybuf;
    std::shared_ptr<const SurfaceTruth> truth;
    Timer t;
    if (use_mesh) {
      if (!ctx.hasInput("mesh")) throw InputError("metric.surface_image: truth: mesh needs a mesh input");
      const Item& mi = ctx.input("mesh");
      key += "|" + mi.id;
      // Holes in the truth mesh show as "holes" of the method: say so.
      static KeyedCache<TopologyReport> topologies(4);
      const auto topo =
          topologies.get(mi.id, [&] { return std::make_shared<const TopologyReport>(meshTopology(*mi.mesh)); });
      if (!topo->watertight)
        ctx.warn("the truth mesh is not closed (" + std::to_string(topo->boundary_edges) + " boundary, " +
                 std::to_string(topo->nonmanifold_edges) +
                 " non-manifold edges): pixels it misses through its holes count as false hits");
      truth = truthCache().get(key, [&] { return meshTruth(*mi.mesh, cam, lo, hi); });
    } else if (truth_of == Truth::trilinear) {
      if (!ctx.hasInput("volume")) throw InputError("metric.surface_image: truth: trilinear needs a volume input");
      const Item& vi = ctx.input("volume");
      key += "|" + vi.id + "|" + std::to_string(reinterpret_cast<uintptr_t>(vi.volume.get()));
      truth = truthCache().get(key, [&] { return trilinearTruth(toFloat(*vi.volume), tau, cam, lo, hi, step); });
    } else {
      FieldPtr f = ctx.field("field");
      if (!f) {
        ctx.warn("no analytic field for this dataset: surface accuracy left empty (use truth: mesh)");
        return;
      }
      key += "|" + std::to_string(reinterpret_cast<uintptr_t>(f.get()));
      truth = truthCache().get(key, [&] { return fieldTruth(*f, tau, cam, lo, hi, step); });
    }
    ctx.timing("truth_ms", t.ms());
    const SurfaceImageStats s = compareSurfaceImage(*gi.image, *truth, voxel, attr("has_normals") != 0, use_mesh);
    counters().report(ctx, s);
    ctx.metric("hole_fraction", s.hole_fraction);
    if (s.has_depth) {
      ctx.metric("depth_mean_voxels", s.depth_mean);
      ctx.metric("depth_p95_voxels", s.depth_p95);
      ctx.metric("depth_max_voxels", s.depth_max);
      ctx.metric("depth_rms_voxels", s.depth_rms);
    }
    if (s.has_normal) {
      ctx.metric("normal_mean_deg", s.normal_mean);
      ctx.metric("normal_p95_deg", s.normal_p95);
      ctx.metric("normal_max_deg", s.normal_max);
    }
  }
};
VOXLAB_REGISTER_STAGE(SurfaceImageStage);

}  // namespace
}  // namespace voxlab
