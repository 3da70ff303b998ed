#include "isosurface/mc_tables.h"

#include <deque>
#include <initializer_list>
#include <stdexcept>
#include <string>

namespace voxlab::isosurface {

namespace {

using Tri = std::array<int, 3>;

McCase makeCase(std::initializer_list<Tri> tris) {
  McCase c;
  int n = 0;
  for (const Tri& t : tris) {
    for (int e : t) c.edges[n++] = int8_t(e);
  }
  c.ntri = uint8_t(n / 3);
  return c;
}

McBaseCase base(uint8_t index, std::initializer_list<Tri> tris) { return {index, makeCase(tris)}; }

// Table 2.1 (rotations) and 2.2 (transpositions), verbatim: the old bits printed under the
// header b7 b6 b5 b4 b3 b2 b1 b0.
constexpr std::array<std::array<int, 8>, 6> kRows = {{
    {5, 4, 1, 0, 7, 6, 3, 2},  // rotation about x
    {6, 2, 4, 0, 7, 3, 5, 1},  // rotation about y
    {6, 4, 7, 5, 2, 0, 3, 1},  // rotation about z
    {3, 2, 1, 0, 7, 6, 5, 4},  // transposition about xy
    {6, 7, 4, 5, 2, 3, 0, 1},  // transposition about yz
    {5, 4, 7, 6, 1, 0, 3, 2},  // transposition about zx
}};

int edgeOf(int a, int b) {
  for (int e = 0; e < 12; ++e) {
    const auto& ev = kMcEdgeVertices[size_t(e)];
    if ((ev[0] == a && ev[1] == b) || (ev[0] == b && ev[1] == a)) return e;
  }
  throw std::logic_error("mc_tables: vertices " + std::to_string(a) + ", " + std::to_string(b) +
                         " are not joined by a cube edge");
}

McDerivedTable buildDefault() { return deriveMcTable(mcBaseCases()); }

const McDerivedTable& defaultTable() {
  static const McDerivedTable table = buildDefault();
  return table;
}

}  // namespace

const char* mcTransformName(McTransform t) {
  switch (t) {
    case McTransform::rotX: return "rotX";
    case McTransform::rotY: return "rotY";
    case McTransform::rotZ: return "rotZ";
    case McTransform::transXY: return "transXY";
    case McTransform::transYZ: return "transYZ";
    case McTransform::transZX: return "transZX";
  }
  return "?";
}

const std::array<int, 8>& mcTransformRow(McTransform t) { return kRows[size_t(t)]; }

std::array<int, 8> mcTransformVertexMap(McTransform t) {
  const auto& row = mcTransformRow(t);
  std::array<int, 8> map{};
  // Column c shows new bit 7 - c = old bit row[c]: old vertex row[c] moves to new vertex 7 - c.
  for (int c = 0; c < 8; ++c) map[size_t(row[size_t(c)])] = 7 - c;
  return map;
}

std::array<int, 12> mcTransformEdgeMap(McTransform t) {
  const auto vm = mcTransformVertexMap(t);
  std::array<int, 12> map{};
  for (int e = 0; e < 12; ++e) {
    const auto& ev = kMcEdgeVertices[size_t(e)];
    map[size_t(e)] = edgeOf(vm[size_t(ev[0])], vm[size_t(ev[1])]);
  }
  return map;
}

uint8_t mcApplyTransform(uint8_t c, McTransform t) {
  const auto& row = mcTransformRow(t);
  unsigned out = 0;
  for (int col = 0; col < 8; ++col)
    if ((c >> row[size_t(col)]) & 1) out |= 1u << (7 - col);
  return uint8_t(out);
}

McCase mcApplyTransform(const McCase& tiling, McTransform t) {
  const auto em = mcTransformEdgeMap(t);
  const bool flip = mcTransformIsReflection(t);
  McCase out;
  out.ntri = tiling.ntri;
  for (int i = 0; i < tiling.ntri; ++i) {
    int a = em[size_t(tiling.edges[3 * i])], b = em[size_t(tiling.edges[3 * i + 1])],
        c = em[size_t(tiling.edges[3 * i + 2])];
    if (flip) std::swap(b, c);  // a reflection turns counter-clockwise into clockwise
    out.edges[3 * i] = int8_t(a);
    out.edges[3 * i + 1] = int8_t(b);
    out.edges[3 * i + 2] = int8_t(c);
  }
  return out;
}

const std::vector<McBaseCase>& mcThesisBaseCases() {
  // Table 2.3, triangles by edge number, in the printed order.
  static const std::vector<McBaseCase> cases = {
      base(1, {{0, 1, 8}}),
      base(3, {{1, 8, 3}, {3, 8, 11}}),
      base(6, {{1, 2, 9}, {0, 11, 3}}),
      base(7, {{8, 11, 9}, {9, 11, 2}, {2, 11, 3}}),  // printed "2, 11 3"
      base(15, {{8, 11, 9}, {9, 11, 10}}),
      base(22, {{1, 2, 9}, {0, 11, 3}, {8, 5, 4}}),
      base(23, {{3, 2, 11}, {11, 2, 9}, {9, 4, 11}, {9, 5, 4}}),
      base(24, {{8, 5, 4}, {3, 10, 2}}),
      base(25, {{5, 4, 0}, {0, 1, 5}, {2, 3, 10}}),
      base(27, {{10, 2, 11}, {11, 2, 1}, {11, 1, 4}, {4, 1, 5}}),
      base(30, {{8, 5, 4}, {9, 1, 0}, {9, 0, 11}, {9, 11, 10}}),
      base(31, {{11, 10, 9}, {9, 4, 11}, {9, 5, 4}}),
      base(60, {{5, 7, 11}, {5, 11, 8}, {10, 9, 3}, {3, 9, 1}}),
      base(61, {{0, 3, 11}, {5, 7, 10}, {5, 10, 9}}),
      base(63, {{5, 7, 10}, {10, 9, 5}}),
      base(105, {{0, 1, 8}, {3, 10, 2}, {6, 5, 9}, {4, 7, 11}}),
      base(107, {{6, 5, 9}, {8, 4, 1}, {4, 2, 1}, {4, 7, 2}, {7, 10, 2}}),
      base(111, {{8, 4, 5}, {6, 7, 10}}),
      base(126, {{8, 1, 0}, {6, 7, 10}}),
      base(127, {{6, 7, 10}}),
  };
  return cases;
}

const std::vector<McBaseCase>& mcBaseCases() {
  static const std::vector<McBaseCase> cases = [] {
    std::vector<McBaseCase> v = mcThesisBaseCases();
    for (McBaseCase& b : v) {
      // 61 (outside 1, 6, 7): the thesis cuts off vertex 1 alone, joining inside vertices 3 and
      // 5 across face x = 1. Separating them joins 1 and 7 instead: one heptagon
      // through edges 0, 3, 10, 9, 5, 7, 11, triangulated for the largest smallest angle (33.6 deg).
      if (b.index == 61) b.tiling = makeCase({{3, 10, 9}, {0, 3, 9}, {0, 9, 5}, {5, 7, 11}, {0, 5, 11}});
      // 111 (outside 4, 7): the thesis cuts off 4 and 7 separately, joining inside vertices 5
      // and 6 across face z = 1. Separating them: one hexagon 5-8-4-7-10-6, fanned from edge 8.
      if (b.index == 111) b.tiling = makeCase({{6, 5, 8}, {10, 6, 8}, {7, 10, 8}, {4, 7, 8}});
    }
    return v;
  }();
  return cases;
}

uint16_t mcTransverseEdges(uint8_t c) {
  uint16_t m = 0;
  for (int e = 0; e < 12; ++e) {
    const auto& ev = kMcEdgeVertices[size_t(e)];
    if (((c >> ev[0]) & 1) != ((c >> ev[1]) & 1)) m = uint16_t(m | (1u << e));
  }
  return m;
}

McDerivedTable deriveMcTable(const std::vector<McBaseCase>& bases) {
  McDerivedTable out;
  std::array<bool, 256> done{};
  done[0] = done[255] = true;
  out.origins[0].base_case = 0;
  out.origins[255].base_case = 255;
  for (const McBaseCase& b : bases) {
    const uint16_t transverse = mcTransverseEdges(b.index);
    if (b.tiling.ntri > kMcMaxTriangles)
      throw std::invalid_argument("deriveMcTable: base case " + std::to_string(b.index) + " has too many triangles");
    for (int i = 0; i < 3 * b.tiling.ntri; ++i) {
      const int e = b.tiling.edges[i];
      if (e < 0 || e > 11 || !((transverse >> e) & 1))
        throw std::invalid_argument("deriveMcTable: base case " + std::to_string(b.index) + " uses edge " +
                                    std::to_string(e) + ", which is not transverse");
    }
    if (done[b.index])
      throw std::invalid_argument("deriveMcTable: base case " + std::to_string(b.index) +
                                  " is derivable from base case " + std::to_string(out.origins[b.index].base_case));
    done[b.index] = true;
    out.cases[b.index] = b.tiling;
    out.origins[b.index] = {b.index, {}};
    std::deque<uint8_t> queue{b.index};
    while (!queue.empty()) {
      const uint8_t c = queue.front();
      queue.pop_front();
      for (McTransform t : kMcTransforms) {
        const uint8_t n = mcApplyTransform(c, t);
        if (done[n]) continue;
        done[n] = true;
        out.cases[n] = mcApplyTransform(out.cases[c], t);
        out.origins[n] = out.origins[c];
        out.origins[n].transforms.push_back(t);
        queue.push_back(n);
      }
    }
  }
  for (int c = 0; c < 256; ++c)
    if (!done[size_t(c)])
      throw std::invalid_argument("deriveMcTable: case " + std::to_string(c) + " is not derivable from the bases");
  return out;
}

const std::array<McCase, 256>& mcCaseTable() { return defaultTable().cases; }

const std::array<McCaseOrigin, 256>& mcCaseOrigins() { return defaultTable().origins; }

std::string describeMcOrigin(uint8_t c) {
  const McCaseOrigin& o = mcCaseOrigins()[c];
  std::string s = std::to_string(o.base_case);
  for (McTransform t : o.transforms) s = std::string(mcTransformName(t)) + "(" + s + ")";
  return s;
}

}  // namespace voxlab::isosurface
