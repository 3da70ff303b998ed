// iso.* stages: isosurface extraction (thesis chapter 2). All traversals share the tiler of
// isosurface/tiler_impl.h and the parameters threshold / shell / normals / ambiguity, so that,
// as in the thesis, only the traversal differs; every stage reports the same core counters.
#include <cmath>
#include <memory>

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
#include "stages/threshold_range.h"

namespace voxlab {
namespace {

using isosurface::McOptions;
using isosurface::McStats;

/// Threshold outside the data: a warning and an empty mesh, not a failure.
void warnRange(StageContext& ctx, double tau) {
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
ParamSpec normalsParam() {
  return query(pEnum("normals", "gradient", {"gradient", "mesh"},
                     "vertex normals from the grey-level gradient (eq. 2.4, interpolated) or area-weighted from the mesh"));
}
ParamSpec ambiguityParam() {
  return query(pEnum("ambiguity", "none", {"none", "facial", "asymptotic", "mc33"},
                     "ambiguous cells: plain case table (every ambiguous face separated), facial average sub-cases "
                     "(§2.2.4), the Nielson-Hamann asymptotic decider (§2.3.2), or MC33 (face and interior tests, "
                     "topologically correct for the trilinear interpolant; beyond the thesis)"));
}

/// Threshold, shell, normals, ambiguity: the parameters every traversal shares.
ParamSpec tableParam() {
  return query(pEnum("table", "library", {"library", "thesis_printed"},
                     "case table: the library's (Table 2.3 with cases 61 and 111 re-tiled so every face is consistent) "
                     "or the one derived from Table 2.3 as printed (inconsistent ambiguous faces: holes, Fig. 2.6)"));
}

std::vector<ParamSpec> tilingParams() {
  return {thresholdParam(), shellParam(), normalsParam(), ambiguityParam(), tableParam()};
}

McOptions mcOptions(const Params& p) {
  McOptions o;
  o.shell = p.getBool("shell");
  o.normals = p.getString("normals") == "mesh" ? McOptions::Normals::mesh : McOptions::Normals::gradient;
  const std::string a = p.getString("ambiguity");
  o.ambiguity = a == "facial" ? McOptions::Ambiguity::facial
                : a == "asymptotic" ? McOptions::Ambiguity::asymptotic
                : a == "mc33"       ? McOptions::Ambiguity::mc33
                                    : McOptions::Ambiguity::none;
  o.table = p.getString("table") == "thesis_printed" ? McOptions::Table::thesis_printed : McOptions::Table::library;
  return o;
}

std::vector<ColumnSpec> tilingCounters() {
  return {{"cells_visited", "cells examined by the tiler (case computed)"},
          {"transverse_cells", "cells with case neither 0 nor 255"},
          {"ambiguous_cells", "transverse cells with an ambiguous face (0 unless ambiguity != none; mc33: cells that needed a face or interior test)"},
          {"interior_vertices", "vertices inside cells (sub-case loop centres, MC33 interior vertices)"},
          {"triangles", "triangles produced"},
          {"vertices", "vertices produced (one per transverse edge, plus loop centres of ambiguity sub-cases)"},
          {"mesh_bytes", "bytes of positions, normals and indices"},
          {"peak_extra_bytes", "working memory beyond input and output: the tiler's edge caches and slab flags, plus "
                               "the stage's structure and bit volumes (iso.fast: per thread, plus the chunk meshes)"}};
}

void reportTiling(StageContext& ctx, const McStats& st, const Mesh& m) {
  ctx.counter("cells_visited", double(st.cells_visited));
  ctx.counter("transverse_cells", double(st.transverse_cells));
  ctx.counter("ambiguous_cells", double(st.ambiguous_cells));
  ctx.counter("interior_vertices", double(st.interior_vertices));
  ctx.counter("triangles", double(st.triangles));
  ctx.counter("vertices", double(st.vertices));
  ctx.counter("mesh_bytes", double(m.bytes()));
  ctx.counter("peak_extra_bytes", double(st.work_bytes));
}

/// Stages without a build phase have no query/build split: their parameters are plain.
StageInfo plainParams(StageInfo i) {
  for (auto& p : i.params) p.query = false;
  return i;
}

/// The run every tiling stage shares: threshold (with the range warning), timed extraction by
/// `extract(tau, options, stats)`, the shared counters, then `extra(stats)` for the stage's own
/// counters, and the mesh output.
template <class Extract, class Extra>
void runTiling(StageContext& ctx, Extract&& extract, Extra&& extra) {
  const double tau = ctx.params().getDouble("threshold");
  warnRange(ctx, tau);
  McStats st;
  Timer t;
  Mesh m = extract(tau, mcOptions(ctx.params()), st);
  ctx.timing("extract_ms", t.ms());
  reportTiling(ctx, st, m);
  extra(st);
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
  return isoInfo(name, thesis, std::move(doc), tilingParams(), tilingCounters(),
                 "surface production time (traversal, vertices, normals, triangles)");
}

class MarchingCubesStage : public Stage {
 public:
  static StageInfo info() {
    return plainParams(tilingInfo(
        "iso.marching_cubes", "§2.2",
        "Marching cubes: brute-force traversal of every cell in z, y, x order, case table derived from the 20 base "
        "cases of Table 2.3 by the rotations and transpositions of Tables 2.1-2.2; a sample is inside iff value >= "
        "threshold (eq. 2.5, 'inside or on'); one shared vertex per transverse edge; triangles counter-clockwise "
        "seen from outside; optional virtual shell of outside values so surfaces close at the border; ambiguous "
        "faces by the plain table, facial average or asymptotic decider."));
  }
  void run(StageContext& ctx) override {
    runTiling(
        ctx, [&](double tau, const McOptions& o, McStats& st) { return isosurface::marchingCubes(ctx.volume(), tau, o, &st); },
        [](const McStats&) {});
  }
};
VOXLAB_REGISTER_STAGE(MarchingCubesStage);

class OctreeStage : public Stage {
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
    i.counters.push_back({"nodes", "octree nodes (equals the thesis's place[] count)"});
    i.counters.push_back({"depth", "octree levels including the root"});
    i.counters.push_back({"structure_bytes", "space required: min/max per node in the voxel type, branch code, child index"});
    i.counters.push_back({"nodes_visited", "nodes whose min/max was tested"});
    i.counters.push_back({"leaves_selected", "leaves straddling the threshold"});
    i.counters.push_back({"candidate_cells", "cells of the selected leaves"});
    return i;
  }
  std::shared_ptr<const void> build(StageContext& ctx) override {
    auto tree = std::make_shared<const isosurface::BonoOctree>(
        isosurface::BonoOctree::build(ctx.volume(), ctx.params().getBool("shell")));
    ctx.counter("nodes", double(tree->numNodes()));
    ctx.counter("depth", double(tree->depth()));
    ctx.counter("structure_bytes", double(tree->bytes()));
    return tree;
  }
  void run(StageContext& ctx) override {
    const auto& tree = *static_cast<const isosurface::BonoOctree*>(ctx.built().get());
    isosurface::OctreeQueryStats qs;
    runTiling(
        ctx,
        [&](double tau, const McOptions& o, McStats& st) { return isosurface::extractOctree(tree, ctx.volume(), tau, o, &st, &qs); },
        [&](const McStats& st) {
          ctx.counter("nodes_visited", double(qs.nodes_visited));
          ctx.counter("leaves_selected", double(qs.leaves_selected));
          ctx.counter("candidate_cells", double(qs.candidate_cells));
          ctx.counter("peak_extra_bytes", double(st.work_bytes + tree.bytes() + qs.mask_bytes));
        });
  }
};
VOXLAB_REGISTER_STAGE(OctreeStage);

class IndexStage : public Stage {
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
    i.params.push_back(pInt("buckets", 256, 1, 4096, "", "index size n (n x n buckets); integer data with at most n "
                                                           "distinct levels is fully indexed"));
    i.counters.push_back({"index_size", "buckets per side actually used (n)"});
    i.counters.push_back({"full_index", "1 if fully indexed (gamma = 1)"});
    i.counters.push_back({"listed_cells", "cells in the index (not constant)"});
    i.counters.push_back({"structure_bytes", "space required: bucket offsets plus a 32-bit cell number per listed cell"});
    i.counters.push_back({"buckets_visited", "non-empty buckets read"});
    i.counters.push_back({"candidate_cells", "cells listed in them"});
    return i;
  }
  std::shared_ptr<const void> build(StageContext& ctx) override {
    auto idx = std::make_shared<const isosurface::CellIndex>(isosurface::CellIndex::build(
        ctx.volume(), ctx.params().getBool("shell"), int(ctx.params().getInt("buckets"))));
    ctx.counter("index_size", double(idx->buckets()));
    ctx.counter("full_index", idx->full() ? 1 : 0);
    ctx.counter("listed_cells", double(idx->numListed()));
    ctx.counter("structure_bytes", double(idx->bytes()));
    return idx;
  }
  void run(StageContext& ctx) override {
    const auto& idx = *static_cast<const isosurface::CellIndex*>(ctx.built().get());
    isosurface::IndexQueryStats qs;
    runTiling(
        ctx,
        [&](double tau, const McOptions& o, McStats& st) { return isosurface::extractIndexed(idx, ctx.volume(), tau, o, &st, &qs); },
        [&](const McStats& st) {
          ctx.counter("buckets_visited", double(qs.buckets_visited));
          ctx.counter("candidate_cells", double(qs.candidate_cells));
          ctx.counter("peak_extra_bytes", double(st.work_bytes + idx.bytes() + qs.mask_bytes));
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
    i.params.push_back(query(pEnum("seeds", "ray", {"ray", "given", "scan"},
                                   "ray: first transverse cell from the volume centre along +x; given: the cell `seed`; "
                                   "scan: every cell examined, a track from each unreached transverse cell")));
    i.params.push_back(query(pIntList("seed", {}, 0, 1e9, "cell", "seed cell [i, j, k] for seeds: given (grid cells; "
                                                                  "with the shell, cell 0 is the shell cell)")));
    i.params.push_back(query(pBool("report_missed", true, "compute missed_cells / missed_components (brute force, untimed)")));
    i.counters.push_back({"cells_examined", "cells whose case was computed while seeding and tracking"});
    i.counters.push_back({"seed_cells", "seeds that started a track"});
    i.counters.push_back({"tracked_cells", "transverse cells reached"});
    i.counters.push_back({"stack_peak", "largest stack of cells still to follow"});
    i.counters.push_back({"missed_cells", "transverse cells not reached (report_missed)"});
    i.counters.push_back({"missed_components", "face-connected components of transverse cells not reached"});
    i.timings.push_back({"report_missed_ms", "diagnostic: the brute-force missed_cells search (not in time_ms)"});
    return plainParams(i);
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    isosurface::ChainOptions co;
    const std::string mode = p.getString("seeds");
    co.seed_mode = mode == "given" ? isosurface::ChainOptions::Seeds::given
                   : mode == "scan" ? isosurface::ChainOptions::Seeds::scan
                                    : isosurface::ChainOptions::Seeds::ray;
    if (co.seed_mode == isosurface::ChainOptions::Seeds::given) {
      const auto s = p.getIntList("seed");
      if (s.size() != 3) throw InputError("iso.chain_of_cubes: seeds: given needs seed: [i, j, k]");
      co.seeds.push_back({s[0], s[1], s[2]});
    }
    isosurface::ChainStats cs;
    runTiling(
        ctx,
        [&](double tau, const McOptions& o, McStats& st) { return isosurface::extractChain(ctx.volume(), tau, o, co, &st, &cs); },
        [&](const McStats& st) {
          ctx.counter("cells_examined", double(cs.cells_examined));
          ctx.counter("seed_cells", double(cs.seed_cells));
          ctx.counter("tracked_cells", double(cs.tracked_cells));
          ctx.counter("stack_peak", double(cs.stack_peak));
          ctx.counter("peak_extra_bytes", double(st.work_bytes + 2 * cs.mask_bytes + cs.stack_peak * 3 * sizeof(int64_t)));
          if (!p.getBool("report_missed")) return;
          Timer diag;
          const double tau = p.getDouble("threshold");
          const bool shell = p.getBool("shell");
          const isosurface::CellMask reached = isosurface::trackSurface(ctx.volume(), tau, shell, co);
          const auto rep = isosurface::missedByTracking(ctx.volume(), tau, shell, reached);
          ctx.counter("missed_cells", double(rep.missed_cells));
          ctx.counter("missed_components", double(rep.missed_components));
          ctx.diagnostic("report_missed_ms", diag.ms());
          if (rep.missed_components > 0)
            ctx.warn(std::to_string(rep.missed_components) + " surface component(s) (" + std::to_string(rep.missed_cells) +
                     " transverse cells) were not reached from the seeds");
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
         pEnum("split", "five", {"five", "six"}, "cell subdivision: five (alternating) or six tetrahedra")},
        {{"cells_visited", "cells examined"},
         {"tetrahedra_visited", "tetrahedra examined"},
         {"transverse_tetrahedra", "tetrahedra with samples on both sides of tau"},
         {"triangles", "triangles produced"},
         {"vertices", "vertices produced (one per transverse segment)"},
         {"mesh_bytes", "bytes of positions, normals and indices"}},
        "surface production time"));
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    const double tau = p.getDouble("threshold");
    warnRange(ctx, tau);
    isosurface::MtOptions o;
    o.shell = p.getBool("shell");
    o.split = p.getString("split") == "six" ? isosurface::MtOptions::Split::six : isosurface::MtOptions::Split::five;
    isosurface::MtStats st;
    Timer t;
    Mesh m = isosurface::marchingTetrahedra(ctx.volume(), tau, o, &st);
    if (p.getString("normals") == "mesh") m.computeVertexNormals();
    ctx.timing("extract_ms", t.ms());
    ctx.counter("cells_visited", double(st.cells_visited));
    ctx.counter("tetrahedra_visited", double(st.tetrahedra_visited));
    ctx.counter("transverse_tetrahedra", double(st.transverse_tetrahedra));
    ctx.counter("triangles", double(st.triangles));
    ctx.counter("vertices", double(st.vertices));
    ctx.counter("mesh_bytes", double(m.bytes()));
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
        "in-face rung go through a ring of three interior vertices, so the mesh stays manifold. Brute-force "
        "traversal on the shared tiler; iso.fast and the traversals offer the same tiling as ambiguity: mc33.",
        {thresholdParam(), shellParam(), normalsParam()},
        {{"cells_visited", "cells examined"},
         {"transverse_cells", "cells with case neither 0 nor 255"},
         {"triangles", "triangles produced"},
         {"vertices", "vertices produced, interior ones included"},
         {"interior_vertices", "cell interior vertices (1 per fan, 3 per ring tube)"},
         {"ring_tubes", "cells tiled with an interior ring"},
         {"ambiguous_face_tests", "face tests evaluated"},
         {"interior_tests", "interior tests evaluated"},
         {"mesh_bytes", "bytes of positions, normals and indices"}},
        "surface production time"));
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    const double tau = p.getDouble("threshold");
    warnRange(ctx, tau);
    isosurface::Mc33Options o;
    o.shell = p.getBool("shell");
    o.normals = p.getString("normals") == "mesh" ? isosurface::Mc33Options::Normals::mesh
                                                  : isosurface::Mc33Options::Normals::gradient;
    isosurface::Mc33Stats st;
    Timer t;
    Mesh m = isosurface::mc33(ctx.volume(), tau, o, &st);
    ctx.timing("extract_ms", t.ms());
    ctx.counter("cells_visited", double(st.cells_visited));
    ctx.counter("transverse_cells", double(st.transverse_cells));
    ctx.counter("triangles", double(st.triangles));
    ctx.counter("vertices", double(st.vertices));
    ctx.counter("interior_vertices", double(st.interior_vertices));
    ctx.counter("ring_tubes", double(st.ring_tubes));
    ctx.counter("ambiguous_face_tests", double(st.ambiguous_face_tests));
    ctx.counter("interior_tests", double(st.interior_tests));
    ctx.counter("mesh_bytes", double(m.bytes()));
    ctx.outputMesh("mesh", std::move(m), {{"threshold", tau}});
  }
};
VOXLAB_REGISTER_STAGE(Mc33Stage);

class FastStage : public Stage {
 public:
  static StageInfo info() {
    StageInfo i = tilingInfo(
        "iso.fast", "beyond the thesis",
        "Our fastest single-threshold extractor: the shared tiler over fixed chunks of z-slabs in parallel (TBB) "
        "with flying-edges-style row trimming, chunk meshes joined in order with boundary vertices merged. "
        "Byte-identical output for any thread count; the same triangles as iso.marching_cubes with the same "
        "ambiguity option (vertex order is chunk-major).");
    i.params.push_back(pInt("chunk_slabs", 8, 1, 1 << 20, "slabs", "z-slabs per parallel work unit (fixed, so the "
                                                                      "output does not depend on the thread count)"));
    i.counters.push_back({"chunks", "parallel work units"});
    i.counters.push_back({"merged_vertices", "duplicate vertices removed at chunk boundaries"});
    return plainParams(i);
  }
  void run(StageContext& ctx) override {
    const Params& p = ctx.params();
    isosurface::FastStats fs;
    runTiling(
        ctx,
        [&](double tau, const McOptions& o, McStats& st) {
          isosurface::FastOptions fo;
          fo.mc = o;
          fo.chunk_slabs = int(p.getInt("chunk_slabs"));
          Mesh m = isosurface::fastExtract(ctx.volume(), tau, fo, &fs);
          st = fs.mc;
          return m;
        },
        [&](const McStats& st) {
          ctx.counter("peak_extra_bytes", double(st.work_bytes + fs.chunk_bytes));
          ctx.counter("chunks", double(fs.chunks));
          ctx.counter("merged_vertices", double(fs.merged_vertices));
        });
  }
};
VOXLAB_REGISTER_STAGE(FastStage);

}  // namespace
}  // namespace voxlab
