// iso.* stages: isosurface extraction (thesis chapter 2). All traversals share the tiler of
// isosurface/tiler_impl.h and the parameters threshold / shell / normals / ambiguity, so that,
// as in the thesis, only the traversal differs; every stage reports the same core counters.
#include <cmath>
#include <memory>

#include "core/counters.h"
#include "core/error.h"
#include "core/mesh.h"
#include "core/stage.h"
#include "isosurface/cell_index.h"
#include "isosurface/chain_of_cubes.h"
#include "isosurface/fast.h"
#include "isosurface/marching_cubes.h"
#include "isosurface/marching_tetrahedra.h"
#include "isosurface/mc33.h"
#include "isosurface/octree.h"
#include "isosurface/sparse_extract.h"
#include "stages/threshold_range.h"

namespace voxlab {
namespace {

using isosurface::McOptions;
using isosurface::McStats;

/// Threshold outside the data: a warning and an empty mesh, not a failure.
/// The threshold-range warning for an extracted mesh: a mesh with a triangle has samples on
/// both sides of tau, so only an empty one needs the scan of the volume's range (a full pass
/// over the samples: at 512^3 as long as a tenth of the extraction).
void warnRange(StageContext& ctx, double tau, const Mesh& m) {
  if (m.numTriangles() > 0) return;
  auto [lo, hi] = rangeOf(ctx.volume());
  warnThresholdRange(ctx, tau, lo, hi, "the surface is empty");
}

ParamSpec thresholdParam() {
  auto tau = pDoubleOpt("threshold", -1e30, 1e30, "data units", "iso-value tau; a sample >= tau is inside");
  tau.required = true;
  return query(tau);
}
ParamSpec shellParam() {
  return pBool("shell", false, "pad with a virtual one-voxel shell below tau so surfaces touching the border close");
}
const EnumNames<McOptions::Normals>& normalsNames() {
  static const EnumNames<McOptions::Normals> n = {{"gradient", McOptions::Normals::gradient},
                                                  {"mesh", McOptions::Normals::mesh}};
  return n;
}
const EnumNames<McOptions::Ambiguity>& ambiguityNames() {
  using A = McOptions::Ambiguity;
  static const EnumNames<A> n = {
      {"none", A::none}, {"facial", A::facial}, {"asymptotic", A::asymptotic}, {"mc33", A::mc33}};
  return n;
}
const EnumNames<McOptions::Table>& tableNames() {
  using T = McOptions::Table;
  static const EnumNames<T> n = {{"library", T::library}, {"thesis_printed", T::thesis_printed}};
  return n;
}
/// Whether the normals parameter asks for area-weighted mesh normals.
bool meshNormals(const Params& p) { return p.getEnum("normals", normalsNames()) == McOptions::Normals::mesh; }

ParamSpec normalsParam() {
  return query(
      pEnum("normals", McOptions::Normals::gradient, normalsNames(),
            "vertex normals from the grey-level gradient (eq. 2.4, interpolated) or area-weighted from the mesh"));
}
ParamSpec ambiguityParam() {
  return query(pEnum("ambiguity", McOptions::Ambiguity::none, ambiguityNames(),
                     "ambiguous cells: plain case table (every ambiguous face separated), facial average sub-cases "
                     "(§2.2.4), the Nielson-Hamann asymptotic decider (§2.3.2), or MC33 (face and interior tests, "
                     "topologically correct for the trilinear interpolant; beyond the thesis)"));
}

/// Threshold, shell, normals, ambiguity: the parameters every traversal shares.
ParamSpec tableParam() {
  return query(pEnum("table", McOptions::Table::library, tableNames(),
                     "case table: the library's (Table 2.3 with cases 61 and 111 re-tiled so every face is consistent) "
                     "or the one derived from Table 2.3 as printed (inconsistent ambiguous faces: holes, Fig. 2.6)"));
}

std::vector<ParamSpec> tilingParams() {
  return {thresholdParam(), shellParam(), normalsParam(), ambiguityParam(), tableParam()};
}

McOptions mcOptions(const Params& p) {
  McOptions o;
  o.shell = p.getBool("shell");
  o.normals = p.getEnum("normals", normalsNames());
  o.ambiguity = p.getEnum("ambiguity", ambiguityNames());
  o.table = p.getEnum("table", tableNames());
  return o;
}

/// What every tiling stage reports: the tiler's stats, the mesh's size and the working memory
/// the stage holds beyond the tiler's own (its structure or bit volumes).
struct TilingReport : McStats {
  uint64_t mesh_bytes = 0;
  uint64_t extra_bytes = 0;
};

const CounterTable<TilingReport>& tilingCounters() {
  static const CounterTable<TilingReport> t = {
      {"cells_visited", "cells examined by the tiler (case computed)", &McStats::cells_visited},
      {"transverse_cells", "cells with case neither 0 nor 255", &McStats::transverse_cells},
      {"ambiguous_cells",
       "transverse cells with an ambiguous face (0 unless ambiguity != none; mc33: cells that needed a face or "
       "interior test)",
       &McStats::ambiguous_cells},
      {"interior_vertices", "vertices inside cells (sub-case loop centres, MC33 interior vertices)",
       &McStats::interior_vertices},
      {"triangles", "triangles produced", &McStats::triangles},
      {"vertices", "vertices produced (one per transverse edge, plus loop centres of ambiguity sub-cases)",
       &McStats::vertices},
      {"mesh_bytes", "bytes of positions, normals and indices", &TilingReport::mesh_bytes},
      {"peak_extra_bytes",
       "working memory beyond input and output: the tiler's edge caches and slab flags (iso.fast: its inside bits "
       "and row tables), plus the stage's structure and bit volumes",
       [](const TilingReport& r) { return double(r.work_bytes + r.extra_bytes); }}};
  return t;
}

/// The counters of the sparse path (iso.marching_cubes and iso.fast on a sparse input; 0 on a
/// dense one): how many bricks the tree made candidates, skipped and tiled.
const CounterTable<isosurface::SparseExtractStats>& sparseCounters() {
  using S = isosurface::SparseExtractStats;
  static const CounterTable<S> t = {
      {"sparse_bricks",
       "sparse input: candidate bricks of cells (next to a leaf, a tile face with values across tau, the shell)",
       &S::bricks_candidate},
      {"sparse_bricks_skipped", "sparse input: candidates whose corner values provably lie on one side of tau",
       &S::bricks_skipped},
      {"sparse_bricks_visited", "sparse input: bricks densified with their halo and tiled", &S::bricks_visited},
      {"sparse_merged_vertices", "sparse input: duplicate vertices on brick faces removed by edge key",
       &S::merged_vertices}};
  return t;
}

/// A tiling stage that reads sparse input directly: the volume port takes either storage and
/// the sparse counters follow the stage's own.
StageInfo sparseAware(StageInfo i) {
  i.inputs[0].storage = Storage::either;
  i.inputs[0].doc = "scalar volume, dense or sparse (sparse: extracted brick by brick, never densified whole)";
  sparseCounters().appendTo(i.counters);
  return i;
}

/// The sparse path of iso.marching_cubes and iso.fast: the range warning of the dense path on
/// the samples densify() would give, then sparseExtract() reported like the dense extraction.
void runSparse(StageContext& ctx, bool parallel) {
  const SparseVolume& sv = ctx.sparse();
  const double tau = ctx.params().getDouble("threshold");
  if (sv.activeVoxels() == 0) ctx.warn("the sparse volume has no active voxels: the surface is empty");
  else {
    const auto [lo, hi] = isosurface::sparseSampleRange(sv);
    warnThresholdRange(ctx, tau, lo, hi, "the surface is empty");
  }
  isosurface::SparseExtractOptions o;
  o.mc = mcOptions(ctx.params());
  o.parallel = parallel;
  o.trim = parallel;
  isosurface::SparseExtractStats ss;
  Timer t;
  Mesh m = isosurface::sparseExtract(sv, tau, o, &ss);
  ctx.timing("extract_ms", t.ms());
  TilingReport st;
  static_cast<McStats&>(st) = ss.mc;
  st.mesh_bytes = m.bytes();
  st.extra_bytes = ss.brick_bytes;
  tilingCounters().report(ctx, st);
  sparseCounters().report(ctx, ss);
  ctx.outputMesh("mesh", std::move(m), {{"threshold", tau}});
}

/// Stages without a build phase have no query/build split: their parameters are plain.
StageInfo plainParams(StageInfo i) {
  for (auto& p : i.params) p.query = false;
  return i;
}

/// The run every tiling stage shares: threshold (with the range warning), timed extraction by
/// `extract(tau, options, stats)`, then `extra(stats)` for the stage's own counters (it returns
/// the working bytes the stage holds beyond the tiler's), the shared counters and the mesh output.
template <class Extract, class Extra>
void runTiling(StageContext& ctx, Extract&& extract, Extra&& extra) {
  const double tau = ctx.params().getDouble("threshold");
  TilingReport st;
  Timer t;
  Mesh m = extract(tau, mcOptions(ctx.params()), static_cast<McStats&>(st));
  ctx.timing("extract_ms", t.ms());
  warnRange(ctx, tau, m);
  st.mesh_bytes = m.bytes();
  st.extra_bytes = extra(static_cast<const McStats&>(st));
  tilingCounters().report(ctx, st);
  ctx.outputMesh("mesh", std::move(m), {{"threshold", tau}});
}

/// The schema every isosurface stage shares: a volume in, a mesh out, extract_ms.
StageInfo isoInfo(const char* name, const char* thesis, std::string doc, std::vector<ParamSpec> params,
                  std::vector<ColumnSpec> counters, const char* extract_doc) {
  StageInfo i;
  i.name = name;
  i.thesis = thesis;
  i.doc = std::move(doc);
  i.params = std::move(params);
  i.inputs = {{"volume", DataKind::Volume, false, "scalar volume"}};
  i.outputs = {{"mesh", DataKind::Mesh, false, "isosurface in world coordinates with unit vertex normals"}};
  i.timings = {{"extract_ms", extract_doc}};
  i.counters = std::move(counters);
  return i;
}

StageInfo tilingInfo(const char* name, const char* thesis, std::string doc) {
  return isoInfo(name, thesis, std::move(doc), tilingParams(), tilingCounters().columns(),
                 "surface production time (traversal, vertices, normals, triangles)");
}

class MarchingCubesStage : public Stage {
 public:
  static StageInfo info() {
    return sparseAware(plainParams(tilingInfo(
        "iso.marching_cubes", "§2.2",
        "Marching cubes: brute-force traversal of every cell in z, y, x order, case table derived from the 20 base "
        "cases of Table 2.3 by the rotations and transpositions of Tables 2.1-2.2; a sample is inside iff value >= "
        "threshold (eq. 2.5, 'inside or on'); one shared vertex per transverse edge; triangles counter-clockwise "
        "seen from outside; optional virtual shell of outside values so surfaces close at the border; ambiguous "
        "faces by the plain table, facial average or asymptotic decider. A sparse input is extracted over the "
        "bricks of cells next to its leaves and value changes only (the same triangles as on the densified "
        "volume).")));
  }
  void run(StageContext& ctx) override {
    if (ctx.isSparse()) return runSparse(ctx, /*parallel=*/false);
    sparseCounters().report(ctx, {});
    runTiling(
        ctx,
        [&](double tau, const McOptions& o, McStats& st) {
          return isosurface::marchingCubes(ctx.volume(), tau, o, &st);
        },
        [](const McStats&) { return uint64_t(0); });
  }
};
VOXLAB_REGISTER_STAGE(MarchingCubesStage);

class OctreeStage : public BuildingStage<isosurface::BonoOctree> {
 public:
  static StageInfo info() {
    StageInfo i = tilingInfo(
        "iso.octree", "§2.4.2",
        "Branch-On-Need octree (Wilhelms & Van Gelder) built as the thesis's pseudo-code: levels by the place[] "
        "loop, branch codes from bit k of the ranges, child ranges and origins by eqs. 2.6-2.7, min/max per node. "
        "Built once per volume and shell (pre-processing = build_ms); each threshold walks the tree, pruning "
        "nodes with no sample on each side of tau, and the shared tiler tiles the cells of the selected leaves "
        "in marching-cubes order (output identical to iso.marching_cubes).");
    i.builds = true;
    builtCounters().appendTo(i.counters);
    queryCounters().appendTo(i.counters);
    return i;
  }
  static const CounterTable<isosurface::BonoOctree>& builtCounters() {
    static const CounterTable<isosurface::BonoOctree> t = {
        {"nodes", "octree nodes (equals the thesis's place[] count)",
         [](const isosurface::BonoOctree& o) { return double(o.numNodes()); }},
        {"depth", "octree levels including the root",
         [](const isosurface::BonoOctree& o) { return double(o.depth()); }},
        {"structure_bytes", "space required: min/max per node in the voxel type, branch code, child index",
         [](const isosurface::BonoOctree& o) { return double(o.bytes()); }}};
    return t;
  }
  static const CounterTable<isosurface::OctreeQueryStats>& queryCounters() {
    using Q = isosurface::OctreeQueryStats;
    static const CounterTable<Q> t = {{"nodes_visited", "nodes whose min/max was tested", &Q::nodes_visited},
                                      {"leaves_selected", "leaves straddling the threshold", &Q::leaves_selected},
                                      {"candidate_cells", "cells of the selected leaves", &Q::candidate_cells}};
    return t;
  }
  std::shared_ptr<const isosurface::BonoOctree> buildOnce(StageContext& ctx) override {
    auto tree = std::make_shared<const isosurface::BonoOctree>(
        isosurface::BonoOctree::build(ctx.volume(), ctx.params().getBool("shell")));
    builtCounters().report(ctx, *tree);
    return tree;
  }
  void runWith(StageContext& ctx, const isosurface::BonoOctree& tree) override {
    isosurface::OctreeQueryStats qs;
    runTiling(
        ctx,
        [&](double tau, const McOptions& o, McStats& st) {
          return isosurface::extractOctree(tree, ctx.volume(), tau, o, &st, &qs);
        },
        [&](const McStats&) {
          queryCounters().report(ctx, qs);
          return uint64_t(tree.bytes() + qs.mask_bytes);
        });
  }
};
VOXLAB_REGISTER_STAGE(OctreeStage);

class IndexStage : public BuildingStage<isosurface::CellIndex> {
 public:
  static StageInfo info() {
    StageInfo i = tilingInfo(
        "iso.index", "§2.5",
        "The thesis's 2D (min, max) index: each non-constant cell listed once in bucket (p, q) of its minimum and "
        "maximum; a threshold reads the buckets p <= P(tau) <= q into a bit volume, tiled in marching-cubes order. "
        "Integer data whose range fits in `buckets` is fully indexed (candidates are exactly the transverse "
        "cells); otherwise n x n buckets over the data range (eq. of §2.5.2). Built once per volume, shell and "
        "buckets (pre-processing = build_ms).");
    i.builds = true;
    i.params.push_back(pInt("buckets", 256, 1, 4096, "",
                            "index size n (n x n buckets); integer data with at most n "
                            "distinct levels is fully indexed"));
    builtCounters().appendTo(i.counters);
    queryCounters().appendTo(i.counters);
    return i;
  }
  static const CounterTable<isosurface::CellIndex>& builtCounters() {
    using I = isosurface::CellIndex;
    static const CounterTable<I> t = {
        {"index_size", "buckets per side actually used (n)", [](const I& x) { return double(x.buckets()); }},
        {"full_index", "1 if fully indexed (gamma = 1)", [](const I& x) { return x.full() ? 1.0 : 0.0; }},
        {"listed_cells", "cells in the index (not constant)", [](const I& x) { return double(x.numListed()); }},
        {"structure_bytes", "space required: bucket offsets plus a 32-bit cell number per listed cell",
         [](const I& x) { return double(x.bytes()); }}};
    return t;
  }
  static const CounterTable<isosurface::IndexQueryStats>& queryCounters() {
    using Q = isosurface::IndexQueryStats;
    static const CounterTable<Q> t = {{"buckets_visited", "non-empty buckets read", &Q::buckets_visited},
                                      {"candidate_cells", "cells listed in them", &Q::candidate_cells}};
    return t;
  }
  std::shared_ptr<const isosurface::CellIndex> buildOnce(StageContext& ctx) override {
    auto idx = std::make_shared<const isosurface::CellIndex>(
        isosurface::CellIndex::build(ctx.volume(), ctx.params().getBool("shell"), int(ctx.params().getInt("buckets"))));
    builtCounters().report(ctx, *idx);
    return idx;
  }
  void runWith(StageContext& ctx, const isosurface::CellIndex& idx) override {
    isosurface::IndexQueryStats qs;
    runTiling(
        ctx,
        [&](double tau, const McOptions& o, McStats& st) {
          return isosurface::extractIndexed(idx, ctx.volume(), tau, o, &st, &qs);
        },
        [&](const McStats&) {
          queryCounters().report(ctx, qs);
          return uint64_t(idx.bytes() + qs.mask_bytes);
        });
  }
};
VOXLAB_REGISTER_STAGE(IndexStage);

class ChainOfCubesStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i = tilingInfo(
        "iso.chain_of_cubes", "§2.4.3",
        "Surface tracking by the chain of cubes: from seed cells, follow every face neighbour sharing a "
        "transverse face (a stack of cells still to follow) into a bit volume of transverse cells, then tile it "
        "in marching-cubes order with the shared tiler. Finds only the components holding a seed; "
        "missed_cells / missed_components report what it did not reach (a brute-force diagnostic outside the "
        "timing).");
    i.params.push_back(
        query(pEnum("seeds", isosurface::ChainOptions::Seeds::ray, seedNames(),
                    "ray: first transverse cell from the volume centre along +x; given: the cell `seed`; "
                    "scan: every cell examined, a track from each unreached transverse cell")));
    i.params.push_back(query(pIntList("seed", {}, 0, 1e9, "cell",
                                      "seed cell [i, j, k] for seeds: given (grid cells; "
                                      "with the shell, cell 0 is the shell cell)")));
    i.params.push_back(
        query(pBool("report_missed", true, "compute missed_cells / missed_components (brute force, untimed)")));
    chainCounters().appendTo(i.counters);
    missedCounters().appendTo(i.counters);
    i.timings.push_back({"report_missed_ms", "diagnostic: the brute-force missed_cells search (not in time_ms)"});
    return plainParams(i);
  }
  static const EnumNames<isosurface::ChainOptions::Seeds>& seedNames() {
    using S = isosurface::ChainOptions::Seeds;
    static const EnumNames<S> n = {{"ray", S::ray}, {"given", S::given}, {"scan", S::scan}};
    return n;
  }
  static const CounterTable<isosurface::ChainStats>& chainCounters() {
    using C = isosurface::ChainStats;
    static const CounterTable<C> t = {
        {"cells_examined", "cells whose case was computed while seeding and tracking", &C::cells_examined},
        {"seed_cells", "seeds that started a track", &C::seed_cells},
        {"tracked_cells", "transverse cells reached", &C::tracked_cells},
        {"stack_peak", "largest stack of cells still to follow", &C::stack_peak}};
    return t;
  }
  static const CounterTable<isosurface::MissedReport>& missedCounters() {
    using M = isosurface::MissedReport;
    static const CounterTable<M> t = {
        {"missed_cells", "transverse cells not reached (report_missed)", &M::missed_cells},
        {"missed_components", "face-connected components of transverse cells not reached", &M::missed_components}};
    return t;
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    isosurface::ChainOptions co;
    co.seed_mode = p.getEnum("seeds", seedNames());
    if (co.seed_mode == isosurface::ChainOptions::Seeds::given) {
      const auto s = p.getIntList("seed");
      if (s.size() != 3) throw InputError("iso.chain_of_cubes: seeds: given needs seed: [i, j, k]");
      co.seeds.push_back({s[0], s[1], s[2]});
    }
    isosurface::ChainStats cs;
    runTiling(
        ctx,
        [&](double tau, const McOptions& o, McStats& st) {
          return isosurface::extractChain(ctx.volume(), tau, o, co, &st, &cs);
        },
        [&](const McStats&) {
          chainCounters().report(ctx, cs);
          const uint64_t extra_bytes = 2 * cs.mask_bytes + cs.stack_peak * 3 * sizeof(int64_t);
          if (!p.getBool("report_missed")) return extra_bytes;
          Timer diag;
          const double tau = p.getDouble("threshold");
          const bool shell = p.getBool("shell");
          const isosurface::CellMask reached = isosurface::trackSurface(ctx.volume(), tau, shell, co);
          const auto rep = isosurface::missedByTracking(ctx.volume(), tau, shell, reached);
          missedCounters().report(ctx, rep);
          ctx.diagnostic("report_missed_ms", diag.ms());
          if (rep.missed_components > 0)
            ctx.warn(std::to_string(rep.missed_components) + " surface component(s) (" +
                     std::to_string(rep.missed_cells) + " transverse cells) were not reached from the seeds");
          return extra_bytes;
        });
  }
};
VOXLAB_REGISTER_STAGE(ChainOfCubesStage);

class MarchingTetrahedraStage : public Stage {
 public:
  static StageInfo info() {
    return plainParams(isoInfo(
        "iso.marching_tetrahedra", "§2.3.2",
        "Marching tetrahedra (Payne & Toga): every cell split into five tetrahedra with alternating orientation "
        "(the mirror-image patterns of Fig. 2.1) or six around the main diagonal; each tetrahedron tiled with "
        "0, 1 or 2 triangles (Fig. 2.8). No ambiguous cases; many more triangles than marching cubes.",
        {thresholdParam(), shellParam(), normalsParam(),
         pEnum("split", isosurface::MtOptions::Split::five, splitNames(),
               "cell subdivision: five (alternating) or six tetrahedra")},
        counters().columns(), "surface production time"));
  }
  static const EnumNames<isosurface::MtOptions::Split>& splitNames() {
    using S = isosurface::MtOptions::Split;
    static const EnumNames<S> n = {{"five", S::five}, {"six", S::six}};
    return n;
  }
  struct Report : isosurface::MtStats {
    uint64_t mesh_bytes = 0;
  };
  static const CounterTable<Report>& counters() {
    using S = isosurface::MtStats;
    static const CounterTable<Report> t = {
        {"cells_visited", "cells examined", &S::cells_visited},
        {"tetrahedra_visited", "tetrahedra examined", &S::tetrahedra_visited},
        {"transverse_tetrahedra", "tetrahedra with samples on both sides of tau", &S::transverse_tetrahedra},
        {"triangles", "triangles produced", &S::triangles},
        {"vertices", "vertices produced (one per transverse segment)", &S::vertices},
        {"mesh_bytes", "bytes of positions, normals and indices", &Report::mesh_bytes}};
    return t;
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    const double tau = p.getDouble("threshold");
    isosurface::MtOptions o;
    o.shell = p.getBool("shell");
    o.split = p.getEnum("split", splitNames());
    Report st;
    Timer t;
    Mesh m = isosurface::marchingTetrahedra(ctx.volume(), tau, o, &st);
    if (meshNormals(p)) m.computeVertexNormals();
    ctx.timing("extract_ms", t.ms());
    warnRange(ctx, tau, m);
    st.mesh_bytes = m.bytes();
    counters().report(ctx, st);
    ctx.outputMesh("mesh", std::move(m), {{"threshold", tau}});
  }
};
VOXLAB_REGISTER_STAGE(MarchingTetrahedraStage);

class Mc33Stage : public Stage {
 public:
  static StageInfo info() {
    return plainParams(isoInfo(
        "iso.mc33", "beyond the thesis (§2.3.2 context)",
        "Marching Cubes 33 (Chernyaev; Lewiner et al.) with the corrected interior test of Vega, Abache & Coll "
        "(JCGT 2019): topologically correct with respect to the trilinear interpolant. Face tests by the "
        "asymptotic decider, interior tests by a cross-section sweep; tunnels between cycles that would need an "
        "in-face rung go through a ring of three interior vertices, so the mesh stays manifold. Runs on iso.fast's "
        "row passes (planes in parallel, output independent of the thread count); iso.marching_cubes and the "
        "traversals offer the same tiling as ambiguity: mc33.",
        {thresholdParam(), shellParam(), normalsParam()}, counters().columns(), "surface production time"));
  }
  struct Report : isosurface::Mc33Stats {
    uint64_t mesh_bytes = 0;
  };
  static const CounterTable<Report>& counters() {
    using S = isosurface::Mc33Stats;
    static const CounterTable<Report> t = {
        {"cells_visited", "cells examined (after row trimming)", &S::cells_visited},
        {"transverse_cells", "cells with case neither 0 nor 255", &S::transverse_cells},
        {"triangles", "triangles produced", &S::triangles},
        {"vertices", "vertices produced, interior ones included", &S::vertices},
        {"interior_vertices", "cell interior vertices (1 per fan, 3 per ring tube)", &S::interior_vertices},
        {"ring_tubes", "cells tiled with an interior ring", &S::ring_tubes},
        {"ambiguous_face_tests", "face tests evaluated", &S::ambiguous_face_tests},
        {"interior_tests", "interior tests evaluated", &S::interior_tests},
        {"mesh_bytes", "bytes of positions, normals and indices", &Report::mesh_bytes}};
    return t;
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    const double tau = p.getDouble("threshold");
    isosurface::Mc33Options o;
    o.shell = p.getBool("shell");
    o.normals = meshNormals(p) ? isosurface::Mc33Options::Normals::mesh : isosurface::Mc33Options::Normals::gradient;
    Report st;
    Timer t;
    Mesh m = isosurface::mc33(ctx.volume(), tau, o, &st);
    ctx.timing("extract_ms", t.ms());
    warnRange(ctx, tau, m);
    st.mesh_bytes = m.bytes();
    counters().report(ctx, st);
    ctx.outputMesh("mesh", std::move(m), {{"threshold", tau}});
  }
};
VOXLAB_REGISTER_STAGE(Mc33Stage);

class FastStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i = tilingInfo(
        "iso.fast", "beyond the thesis",
        "Our fastest single-threshold extractor, organised as flying edges: inside bits of every grid point, "
        "passes over whole rows that count each row's crossed edges and triangles, prefix sums for every row's "
        "first vertex and triangle, then one pass that writes each vertex and triangle once into arrays allocated "
        "once (vertex ids from the row offsets, no edge caches; row trimming bounds the cells examined). Planes "
        "in parallel (TBB); byte-identical output for any thread count; the same triangles, vertices and normals "
        "as iso.marching_cubes with the same ambiguity option (vertices ordered by edge row). A sparse input is "
        "extracted over the bricks of cells next to its leaves and value changes only, bricks in parallel (the "
        "same triangles as on the densified volume).");
    i.params.push_back(pInt("chunk_slabs", 8, 1, 1 << 20, "slabs",
                            "grid planes per parallel work unit (the output never depends on it or on the "
                            "thread count)"));
    i.params.push_back(pBool("simd", true,
                             "the vertex pass's AVX2 lanes and the count and triangle passes' AVX-512 kernels where "
                             "the CPU runs them; false: the scalar passes (the same mesh byte for byte, for A/B "
                             "timing)"));
    counters().appendTo(i.counters);
    return sparseAware(plainParams(i));
  }
  static const CounterTable<isosurface::FastStats>& counters() {
    using F = isosurface::FastStats;
    static const CounterTable<F> t = {{"chunks", "parallel work units (grid planes of chunk_slabs)", &F::chunks}};
    return t;
  }
  void run(StageContext& ctx) override {
    if (ctx.isSparse()) {
      counters().report(ctx, {});
      return runSparse(ctx, /*parallel=*/true);
    }
    sparseCounters().report(ctx, {});
    const Params& p = ctx.params();
    isosurface::FastStats fs;
    runTiling(
        ctx,
        [&](double tau, const McOptions& o, McStats& st) {
          isosurface::FastOptions fo;
          fo.mc = o;
          fo.chunk_slabs = int(p.getInt("chunk_slabs"));
          fo.simd = p.getBool("simd");
          Mesh m = isosurface::fastExtract(ctx.volume(), tau, fo, &fs);
          st = fs.mc;
          return m;
        },
        [&](const McStats&) {
          counters().report(ctx, fs);
          return uint64_t(0);  // the bits and row tables are the tiler's work_bytes
        });
  }
};
VOXLAB_REGISTER_STAGE(FastStage);

}  // namespace
}  // namespace voxlab
