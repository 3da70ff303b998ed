// contour.* stages (thesis chapter 6): contour stacks from meshes and the Table 6.1 cases, the
// field volume (§6.9–6.10) that the iso.* tilers turn into the surface, and the accuracy metrics
// of a reconstruction against its ground-truth mesh.
#include <algorithm>
#include <cmath>
#include <vector>
#include <limits>

#include "contour/contour_io.h"
#include "contour/field.h"
#include "contour/phantoms.h"
#include "contour/slice_mesh.h"
#include "core/counters.h"
#include "core/error.h"
#include "core/keyed_cache.h"
#include "core/stage.h"
#include "metrics/embree_render.h"
#include "metrics/mesh_distance.h"
#include "metrics/mesh_topology.h"

namespace voxlab {

// What this file takes from the metrics (voxlab::metrics).
using metrics::EmbreeScene;
using metrics::meshTopology;
using metrics::meshVolume;
using metrics::Overlap;
using metrics::solidOverlap;
using metrics::SurfaceDistance;
using metrics::surfaceDistance;
namespace {

const CounterTable<ContourStack>& stackCounters() {
  using S = const ContourStack&;
  static const CounterTable<ContourStack> t = {
      {"slices", "contour slices", [](S s) { return double(s.slices.size()); }},
      {"contours", "contours over all slices", [](S s) { return double(s.numContours()); }},
      {"points", "contour points over all slices", [](S s) { return double(s.numPoints()); }}};
  return t;
}

void reportStack(StageContext& ctx, ContourStack st, std::map<std::string, double> attrs = {}) {
  stackCounters().report(ctx, st);
  ctx.outputContours("contours", std::move(st), std::move(attrs));
}

class SliceMeshStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "contour.slice_mesh";
    i.doc =
        "Contours made by cutting a closed mesh with the planes z = first + k * spacing (default: planes centred on "
        "the mesh's z range, leaving equal gaps at both ends), so the mesh is the ground truth of the "
        "reconstruction. An open cut (a mesh with holes) or a non-manifold one is an error naming the plane.";
    i.thesis = "§6.9 input, §6.13";
    i.params = {
        pDouble("spacing", 2.5, 1e-9, 1e9, "world units", "distance between the cutting planes"),
        pDoubleOpt("first", -1e12, 1e12, "world units", "z of one plane; unset = centred on the mesh's z range"),
        pFile("save_path", "also write the stack to this .contours file (atomic; empty: do not write)")};
    i.inputs = {{"mesh", DataKind::Mesh, false, "closed mesh to cut"}};
    i.outputs = {{"contours", DataKind::Contours, false, "one slice per plane that cuts the mesh"}};
    i.counters = stackCounters().columns();
    counters().appendTo(i.counters);
    return i;
  }
  struct Report {
    size_t dropped_loops = 0;
  };
  static const CounterTable<Report>& counters() {
    static const CounterTable<Report> t = {{"dropped_loops",
                                            "cut loops of fewer than 3 distinct points (tangent touches), dropped",
                                            &Report::dropped_loops}};
    return t;
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    Report rep;
    ContourStack st = contour::sliceMesh(ctx.mesh(), p.getDouble("spacing"), p.has("first"),
                                         p.has("first") ? p.getDouble("first") : 0.0, &rep.dropped_loops);
    counters().report(ctx, rep);
    if (!p.getString("save_path").empty()) contour::writeContourFile(st, p.getString("save_path"));
    reportStack(ctx, std::move(st), {{"spacing", p.getDouble("spacing")}});
  }
};
VOXLAB_REGISTER_STAGE(SliceMeshStage);

class SyntheticStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "contour.synthetic";
    i.doc =
        "The synthetic contour stacks of Table 6.1 (Figures 6.10-6.15), drawn in a resolution x resolution square "
        "(200, or 240 / 260 where the table says so) with slices 40 units apart: 1to2 (simple interface), "
        "1to2_complex (a zig-zag interface), 1to4, 3to5, 1_2_3 (a hole appears), s_to_o, c_hulls (thin slab, "
        "square, triangle, circle), spiral (two turns to a circle), offset (no overlap: two objects), overlap "
        "(one object), interior (a contour inside another on the middle slices: a cavity).";
    i.thesis = "§6.11, Table 6.1";
    std::vector<std::string> names = contour::syntheticCaseNames();
    i.params = {pEnum("case", "1to2", names, "the Table 6.1 case")};
    i.outputs = {{"contours", DataKind::Contours, false, "the case's contour stack"}};
    i.counters = stackCounters().columns();
    counters().appendTo(i.counters);
    return i;
  }
  static const CounterTable<contour::SyntheticCase>& counters() {
    using C = contour::SyntheticCase;
    static const CounterTable<C> t = {
        {"resolution", "side of the square the contours are drawn in (the table's contour resolution)", &C::resolution},
        {"grid", "the grid size NX = NY the thesis used for the case", &C::grid}};
    return t;
  }
  void run(StageContext& ctx) override {
    contour::SyntheticCase c = contour::syntheticCase(ctx.params().getString("case"));
    counters().report(ctx, c);
    reportStack(ctx, std::move(c.stack), {{"resolution", c.resolution}, {"grid", double(c.grid)}});
  }
};
VOXLAB_REGISTER_STAGE(SyntheticStage);

class PhantomStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "source.phantom";
    i.doc =
        "Ground-truth solids for the contour reconstruction as meshes: sphere (r 20), torus_z (R 20, r 8, axis z: "
        "holes in the slices), torus_x (axis x: slices branch 2 <-> 1), two_spheres (r 14 at x = +-12, merging), "
        "ellipsoid (24 x 16 x 10, tilted 30 deg about x and 20 deg about y). The mesh is marching cubes of the "
        "analytic field at `resolution` (vertex error about 1e-3 at 0.25); exact_volume is the solid's analytic "
        "volume.";
    i.thesis = "§6.13 (accuracy)";
    i.params = {pEnum("shape", "sphere", contour::phantomNames(), "the phantom"),
                pDouble("resolution", 0.25, 1e-3, 100, "world units", "grid spacing of the ground-truth mesh")};
    i.outputs = {{"mesh", DataKind::Mesh, false, "the phantom's surface"}};
    i.counters = counters().columns();
    i.metrics = {{"exact_volume", "analytic volume of the solid"}, {"mesh_volume", "volume enclosed by the mesh"}};
    return i;
  }
  struct Report {
    const contour::Phantom& ph;
    const Mesh& m;
  };
  static const CounterTable<Report>& counters() {
    using R = const Report&;
    static const CounterTable<Report> t = {
        {"vertices", "mesh vertices", [](R r) { return double(r.m.numVertices()); }},
        {"triangles", "mesh triangles", [](R r) { return double(r.m.numTriangles()); }},
        {"genus", "the solid's genus", [](R r) { return double(r.ph.genus); }}};
    return t;
  }
  void run(StageContext& ctx) override {
    contour::Phantom ph = contour::phantom(ctx.params().getString("shape"));
    Mesh m = contour::phantomMesh(ph, ctx.params().getDouble("resolution"));
    counters().report(ctx, {ph, m});
    ctx.metric("exact_volume", ph.exact_volume);
    ctx.metric("mesh_volume", meshVolume(m));
    ctx.outputMesh("mesh", std::move(m), {{"exact_volume", ph.exact_volume}});
  }
};
VOXLAB_REGISTER_STAGE(PhantomStage);

class FieldStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "contour.field";
    i.doc =
        "Volume construction from contour slices: an NX x NY grid on every slice, each point valued by the decision "
        "function (eq. 6.2) or the signed distance to the slice's contours (eq. 6.3), inside positive by the "
        "even-odd rule (nested contours give holes and interior objects); optional narrow band (eq. 6.4) and "
        "sector acceleration (§6.10); slice planes are volume planes (optionally subdivided, linear or monotone "
        "cubic between slices); end caps; zero-width keyhole channels cancelled; stored as a sparse OpenVDB grid "
        "(active = the band). Extract the surface with any iso.* stage at threshold 0. storage: sparse = that grid "
        "built plane by plane without the dense volume (the same value at every voxel; memory of the slice planes "
        "and the band, not of the box): a sparse output.";
    i.thesis = "§6.9-6.10";
    i.params = {
        pEnum("function", contour::FieldOptions::Function::distance, functionNames(),
              "field function: signed distance (eq. 6.3) or decision -1/0/1 (eq. 6.2)"),
        pBool("narrow_band", true, "distances only for the voxels the tiler needs (eq. 6.4); the rest get only a sign"),
        pInt("sectors", 16, 0, 4096, "", "S x S sectors per slice for the distance search (§6.10); 0 = every segment"),
        pIntList("grid", {}, 2, 1e5, "points", "NX, NY over the extent (the thesis's grid size); or give cell_size"),
        pDoubleOpt("cell_size", 1e-9, 1e9, "world units", "grid spacing instead of a grid size"),
        pDoubleList("extent", {}, "world units",
                    "x0, y0, x1, y1 of the grid; empty = the contours' bounding box plus the margin"),
        pDouble("margin_cells", 2, 0, 1e6, "cells", "margin around the contours' bounding box when extent is empty"),
        pEnum("between", contour::FieldOptions::Between::linear, betweenNames(),
              "values of planes between slices (z_subdivisions > 1): linear or monotone cubic"),
        pInt("z_subdivisions", 1, 1, 1000, "",
             "volume planes per slice gap (1 = the slice planes only, as the thesis)"),
        pEnum("caps", contour::FieldOptions::Caps::half, capsNames(),
              "end caps: open, flat in the last contour's plane, or a dome reaching half a slice gap beyond"),
        pBool("cancel_channels", true, "remove zero-width keyhole channels (segments covered twice)"),
        pBool("vdb", true, "store the field as a sparse OpenVDB grid and extract the dense volume from it"),
        pFile("vdb_path", "also save the grid to this .vdb file (empty: do not save)"),
        pEnum("storage", Storage::dense, storageParamNames(),
              "dense: the volume (through the grid when vdb); sparse: the grid itself, never a dense volume"),
    };
    i.inputs = {{"contours", DataKind::Contours, false, "the contour stack"}};
    i.outputs = {stored(Storage::either, {"volume", DataKind::Volume, false,
                                          "float field volume, inside positive; surface at 0 (sparse with storage: "
                                          "sparse)"})};
    i.timings = {{"volume_ms", "volume construction (the thesis's 'volume construction' column)"}};
    i.counters = counters().columns();
    return i;
  }
  static const EnumNames<contour::FieldOptions::Function>& functionNames() {
    using F = contour::FieldOptions::Function;
    static const EnumNames<F> n = {{"distance", F::distance}, {"decision", F::decision}};
    return n;
  }
  static const EnumNames<contour::FieldOptions::Between>& betweenNames() {
    using B = contour::FieldOptions::Between;
    static const EnumNames<B> n = {{"linear", B::linear}, {"cubic", B::cubic}};
    return n;
  }
  static const EnumNames<contour::FieldOptions::Caps>& capsNames() {
    using C = contour::FieldOptions::Caps;
    static const EnumNames<C> n = {{"none", C::none}, {"flat", C::flat}, {"half", C::half}};
    return n;
  }
  static const CounterTable<contour::FieldStats>& counters() {
    using S = contour::FieldStats;
    static const CounterTable<S> t = {
        {"slices", "input slices", &S::slices},
        {"planes", "z planes of the volume (caps and subdivisions included)", &S::planes},
        {"nx", "grid points along x", &S::nx},
        {"ny", "grid points along y", &S::ny},
        {"grid_points", "grid points on the slice and cap planes", &S::grid_points},
        {"segments", "contour segments after channel cancellation", &S::segments},
        {"segments_cancelled", "segments in collinear groups rewritten by channel cancellation",
         &S::segments_cancelled},
        {"distance_voxels", "grid points whose distance was computed", &S::distance_voxels},
        {"distance_computations", "point-segment distance evaluations", &S::distance_computations},
        {"percent_computed", "distance_voxels as a percentage of grid_points",
         [](const S& s) { return 100.0 * double(s.distance_voxels) / double(std::max<uint64_t>(s.grid_points, 1)); }},
        {"on_contour", "grid points exactly on a contour", &S::on_contour},
        {"vdb_active_voxels", "active voxels of the sparse grid", &S::vdb_active_voxels},
        {"vdb_bytes", "memory of the sparse grid", &S::vdb_bytes},
        {"dense_bytes", "memory of the dense volume", &S::dense_bytes}};
    return t;
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    contour::FieldOptions o;
    o.function = p.getEnum("function", functionNames());
    o.narrow_band = p.getBool("narrow_band");
    o.sectors = int(p.getInt("sectors"));
    auto grid = p.getIntList("grid");
    if (!grid.empty()) {
      if (grid.size() != 2) throw InputError("contour.field: grid must list two sizes NX, NY");
      o.nx = int(grid[0]), o.ny = int(grid[1]);
    }
    if (p.has("cell_size")) o.cell_size = p.getDouble("cell_size");
    auto ext = p.getDoubleList("extent");
    if (!ext.empty()) {
      if (ext.size() != 4 || !(ext[2] > ext[0] && ext[3] > ext[1]))
        throw InputError("contour.field: extent must be x0, y0, x1, y1 with x1 > x0 and y1 > y0");
      o.has_extent = true, o.x0 = ext[0], o.y0 = ext[1], o.x1 = ext[2], o.y1 = ext[3];
    }
    o.margin_cells = p.getDouble("margin_cells");
    o.between = p.getEnum("between", betweenNames());
    o.z_subdivisions = int(p.getInt("z_subdivisions"));
    o.caps = p.getEnum("caps", capsNames());
    o.cancel_channels = p.getBool("cancel_channels");
    o.vdb = p.getBool("vdb");
    o.vdb_path = p.getString("vdb_path");
    contour::FieldStats st;
    Timer t;
    if (p.getEnum("storage", storageParamNames()) == Storage::sparse) {
      SparseVolume v = contour::buildSparseField(ctx.contours(), o, &st);
      ctx.timing("volume_ms", t.ms());
      counters().report(ctx, st);
      ctx.outputSparse("volume", std::move(v));
      return;
    }
    Volume<float> v = contour::buildField(ctx.contours(), o, &st);
    ctx.timing("volume_ms", t.ms());
    counters().report(ctx, st);
    ctx.outputVolume("volume", AnyVolume(std::move(v)));
  }
};
VOXLAB_REGISTER_STAGE(FieldStage);

// --- metrics --------------------------------------------------------------------------------------

class MeshDistanceStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "metric.mesh_distance";
    i.doc =
        "A mesh against a reference mesh: symmetric surface distances by exact Embree point queries from vertices "
        "and area-weighted samples of each mesh to the other (mean, 95th percentile, Hausdorff max), volumes by "
        "the divergence theorem, and the Dice overlap of the two solids voxelised by ray parity on one grid. "
        "Volumes and Dice need closed surfaces: against an open (or non-manifold) reference, dice, "
        "reference_volume and volume_error_pct are NaN, and for an open mesh dice, volume and volume_error_pct, "
        "each with a warning; the distances are meaningful either way.";
    i.thesis = "§6.13 (accuracy, beyond the thesis)";
    i.params = {
        pDouble("dice_voxel", 0, 0, 1e9, "world units", "voxel size for Dice; 0 = the larger extent / 256"),
        pDoubleOpt("slice_spacing", 1e-12, 1e12, "world units", "slice spacing; reports max_over_spacing when set")};
    i.inputs = {{"mesh", DataKind::Mesh, false, "the mesh to measure (e.g. a reconstruction)"},
                {"reference", DataKind::Mesh, false, "the ground-truth mesh"}};
    i.counters = counters().columns();
    i.metrics = {{"mean", "mean symmetric surface distance (world units)"},
                 {"hd95", "95th percentile Hausdorff distance"},
                 {"max", "Hausdorff distance"},
                 {"mean_to_reference", "mean distance from the mesh to the reference"},
                 {"mean_from_reference", "mean distance from the reference to the mesh"},
                 {"max_over_spacing", "max / slice_spacing"},
                 {"dice", "Dice coefficient of the solids"},
                 {"volume", "volume enclosed by the mesh"},
                 {"reference_volume", "volume enclosed by the reference"},
                 {"volume_error_pct", "(volume - reference_volume) / reference_volume x 100"}};
    return i;
  }
  static const CounterTable<SurfaceDistance>& counters() {
    static const CounterTable<SurfaceDistance> t = {
        {"samples", "point queries, both directions", &SurfaceDistance::samples}};
    return t;
  }
  void run(StageContext& ctx) override {
    const Mesh& m = ctx.mesh("mesh");
    const Mesh& r = ctx.mesh("reference");
    if (m.empty()) throw InputError("metric.mesh_distance: the mesh is empty");
    if (r.empty()) throw InputError("metric.mesh_distance: the reference mesh is empty");
    // The reference's BVH is shared by every metric step measuring a mesh against it.
    static KeyedCache<EmbreeScene> references(4);
    const auto sr = references.get(ctx.input("reference").id, [&] { return std::make_shared<const EmbreeScene>(r); });
    EmbreeScene sm(m);
    SurfaceDistance d = surfaceDistance(m, sm, r, *sr);
    // An open surface encloses no solid: its parity voxelisation and divergence volume are artefacts.
    const bool m_closed = meshTopology(m).watertight, r_closed = meshTopology(r).watertight;
    if (!r_closed) ctx.warn("the reference mesh is not closed: dice, reference_volume and volume_error_pct are NaN");
    if (!m_closed) ctx.warn("the mesh is not closed: dice, volume and volume_error_pct are NaN");
    const double nan = std::nan("");
    Overlap o;
    o.dice = nan;
    if (m_closed && r_closed) o = solidOverlap(m, r, ctx.params().getDouble("dice_voxel"));
    const double v = m_closed ? meshVolume(m) : nan, vr = r_closed ? meshVolume(r) : nan;
    counters().report(ctx, d);
    ctx.metric("mean", d.mean);
    ctx.metric("hd95", d.hd95);
    ctx.metric("max", d.max);
    ctx.metric("mean_to_reference", d.mean_ab);
    ctx.metric("mean_from_reference", d.mean_ba);
    if (ctx.params().has("slice_spacing"))
      ctx.metric("max_over_spacing", d.max / ctx.params().getDouble("slice_spacing"));
    ctx.metric("dice", o.dice);
    ctx.metric("volume", v);
    ctx.metric("reference_volume", vr);
    ctx.metric("volume_error_pct", vr != 0 ? 100.0 * (v - vr) / vr : 0.0);  // NaN when either is
  }
};
VOXLAB_REGISTER_STAGE(MeshDistanceStage);

class ContourFidelityStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i;
    i.name = "metric.contour_fidelity";
    i.doc =
        "Contour fidelity (§6.7: 'the surface produced, when intersected by planes corresponding to the original "
        "contour slices, produces the original contours'): the mesh is cut at every input slice plane and the cut "
        "is compared with the input contours in the plane, both directions (vertices and edge midpoints).";
    i.thesis = "§6.7";
    i.inputs = {{"mesh", DataKind::Mesh, false, "the reconstructed surface"},
                {"contours", DataKind::Contours, false, "the input contour stack"}};
    i.params = {pDoubleOpt("cell", 1e-12, 1e12, "world units",
                           "the reconstruction's grid cell: counts the input contours smaller than it along both "
                           "axes, which the grid cannot represent (unset: not counted)")};
    i.counters = counters().columns();
    cellCounters().appendTo(i.counters);
    i.metrics = {{"max", "largest distance between the cut and the input contours (world units)"},
                 {"mean", "mean distance over both directions"},
                 {"p95", "95th percentile of the distances (world units)"},
                 {"worst_z", "z of the slice holding the largest distance (world units)"}};
    return i;
  }
  void run(StageContext& ctx) override {
    const Mesh& m = ctx.mesh();
    const ContourStack& st = ctx.contours();
    double mx = 0, sum = 0;
    uint64_t n = 0, compared = 0, without = 0;
    std::vector<double> all;
    size_t worst_slice = 0;
    Vec2d worst_point{0, 0};
    for (size_t si = 0; si < st.slices.size(); ++si) {
      const auto& s = st.slices[si];
      auto cut = contour::slicePlane(m, s.z);
      std::vector<contour::Segment> in = contour::sliceSegments(s, true);
      std::vector<contour::Segment> out;
      for (const auto& pl : cut)
        for (size_t k = 0; k + 1 < pl.points.size() + (pl.closed ? 1 : 0); ++k)
          out.push_back({pl.points[k], pl.points[(k + 1) % pl.points.size()]});
      if (out.empty() || in.empty()) {
        ++without;
        continue;
      }
      ++compared;
      auto measure = [&](const std::vector<contour::Segment>& from, const std::vector<contour::Segment>& to) {
        for (const auto& f : from)
          for (const Vec2d& p : {f.a, Vec2d{0.5 * (f.a.x + f.b.x), 0.5 * (f.a.y + f.b.y)}}) {
            double best = std::numeric_limits<double>::infinity();
            for (const auto& g : to) best = std::min(best, contour::segmentDistance2(p.x, p.y, g));
            best = std::sqrt(best);
            if (best > mx || n == 0) {
              mx = best;
              worst_slice = si;
              worst_point = p;
            }
            sum += best, ++n;
            all.push_back(best);
          }
      };
      measure(out, in);
      measure(in, out);
    }
    ctx.metric("max", mx);
    ctx.metric("mean", n ? sum / double(n) : 0.0);
    ctx.metric("p95", percentile95(all));
    ctx.metric("worst_z", st.slices.empty() ? 0.0 : st.slices[worst_slice].z);
    counters().report(ctx, {double(compared), double(without), double(worst_slice),
                            st.slices.empty() ? 0.0 : double(nearestContour(st.slices[worst_slice], worst_point))});
    if (ctx.params().has("cell"))
      cellCounters().report(ctx, {double(contoursBelow(st, ctx.params().getDouble("cell")))});
  }
  struct Report {
    double slices_compared, slices_without_cut, worst_slice, worst_contour;
  };
  static const CounterTable<Report>& counters() {
    static const CounterTable<Report> t = {
        {"slices_compared", "slices where the cut and the contours were compared", &Report::slices_compared},
        {"slices_without_cut", "slices the mesh does not cut (e.g. open ends)", &Report::slices_without_cut},
        {"worst_slice", "index of the slice (in z order) holding the largest distance", &Report::worst_slice},
        {"worst_contour", "index, within that slice, of the input contour nearest the worst point",
         &Report::worst_contour}};
    return t;
  }
  struct CellReport {
    double contours_below_cell;
  };
  static const CounterTable<CellReport>& cellCounters() {
    static const CounterTable<CellReport> t = {{"contours_below_cell",
                                                "with cell: input contours whose bounding box is smaller than a cell",
                                                &CellReport::contours_below_cell}};
    return t;
  }

 private:
  static double percentile95(std::vector<double>& v) {
    if (v.empty()) return 0;
    const size_t k = size_t(std::ceil(0.95 * double(v.size()))) - 1;  // nearest rank
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return v[k];
  }
  /// The contour of `s` with a segment nearest to p.
  static size_t nearestContour(const ContourSlice& s, const Vec2d& p) {
    size_t best_c = 0;
    double best = std::numeric_limits<double>::infinity();
    for (size_t c = 0; c < s.contours.size(); ++c) {
      const auto& pts = s.contours[c].points;
      for (size_t i = 0; i < pts.size(); ++i) {
        const double d = contour::segmentDistance2(p.x, p.y, {pts[i], pts[(i + 1) % pts.size()]});
        if (d < best) best = d, best_c = c;
      }
    }
    return best_c;
  }
  /// Contours narrower than `cell` along both axes: no grid of that cell size can hold them.
  static size_t contoursBelow(const ContourStack& st, double cell) {
    size_t k = 0;
    for (const auto& s : st.slices)
      for (const auto& c : s.contours) {
        if (c.points.empty()) continue;
        double x0 = c.points[0].x, x1 = x0, y0 = c.points[0].y, y1 = y0;
        for (const auto& q : c.points)
          x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
        k += (x1 - x0) < cell && (y1 - y0) < cell;
      }
    return k;
  }
};
VOXLAB_REGISTER_STAGE(ContourFidelityStage);

}  // namespace
}  // namespace voxlab
