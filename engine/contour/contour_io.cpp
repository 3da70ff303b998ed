#include "contour/contour_io.h"

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <unistd.h>

#include "core/error.h"

namespace voxlab::contour {
namespace {

constexpr const char* kMagic = "voxlab-contours";

struct Token {
  std::string_view text;
  int col = 0;  // 1-based
};

std::vector<Token> tokenize(std::string_view line) {
  std::vector<Token> t;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size()) break;
    size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    t.push_back({line.substr(i, j - i), int(i) + 1});
    i = j;
  }
  return t;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

bool parseNumber(std::string_view s, double& v) {
  // An optional sign, then a digit or '.': no "inf"/"nan" words, no "+-1".
  const bool plus = !s.empty() && s[0] == '+';
  if (plus) s.remove_prefix(1);
  const size_t d = !plus && !s.empty() && s[0] == '-' ? 1 : 0;
  if (d >= s.size() || !(std::isdigit(static_cast<unsigned char>(s[d])) || s[d] == '.')) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size() && std::isfinite(v);
}

class Parser {
 public:
  Parser(const std::string& path) : path_(path) {}

  [[noreturn]] void fail(int line, int col, const std::string& msg) const {
    throw InputError(fmt::format("{}:{}:{}: {}", path_, line, col, msg));
  }

  static std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

  double number(const Token& t, int line, const char* what) const {
    double v;
    if (!parseNumber(t.text, v))
      fail(line, t.col, fmt::format("expected a number ({}), found {}", what, quoted(t.text)));
    return v;
  }

  void noMore(const std::vector<Token>& t, size_t n, int line, const char* after) const {
    if (t.size() > n)
      fail(line, t[n].col, fmt::format("expected end of line after {}, found {}", after, quoted(t[n].text)));
  }

  ContourStack parse(const std::string& text) {
    ContourStack stack;
    bool magic = false;
    int slice = -1;
    bool inContour = false;
    Contour cur;
    int contourLine = 0, contourCol = 0;
    int lineNo = 0;
    size_t pos = 0;
    while (pos <= text.size()) {
      size_t nl = text.find('\n', pos);
      if (nl == std::string::npos) nl = text.size();
      std::string_view line(text.data() + pos, nl - pos);
      pos = nl + 1;
      ++lineNo;
      if (size_t h = line.find('#'); h != std::string_view::npos) line = line.substr(0, h);
      auto tok = tokenize(line);
      if (tok.empty()) {
        if (nl == text.size()) break;
        continue;
      }
      const std::string_view k = tok[0].text;
      auto restAfter = [&](const Token& t) {
        size_t off = size_t(t.col - 1) + t.text.size();
        return std::string(trim(line.substr(off)));
      };
      if (!magic) {
        if (k != kMagic)
          fail(lineNo, tok[0].col,
               fmt::format("expected '{} 1' (the first line of a contour file), found {}", kMagic, quoted(k)));
        if (tok.size() < 2)
          fail(lineNo, tok[0].col + int(k.size()), fmt::format("expected the format version 1 after '{}'", kMagic));
        if (tok[1].text != "1")
          fail(lineNo, tok[1].col, fmt::format("expected format version 1, found {}", quoted(tok[1].text)));
        noMore(tok, 2, lineNo, "the format version");
        magic = true;
      } else if (inContour) {
        if (k == "end") {
          noMore(tok, 1, lineNo, "'end'");
          finish(cur, lineNo, tok[0].col, contourLine);
          stack.slices[size_t(slice)].contours.push_back(std::move(cur));
          cur = Contour();
          inContour = false;
        } else {
          double x;
          if (!parseNumber(k, x)) {
            if (k == "slice" || k == "contour" || k == "name")
              fail(lineNo, tok[0].col,
                   fmt::format("expected 'end' before {} (the contour started at line {} is not ended)", quoted(k),
                               contourLine));
            fail(lineNo, tok[0].col, fmt::format("expected a number (the point's x) or 'end', found {}", quoted(k)));
          }
          if (tok.size() < 2) fail(lineNo, tok[0].col + int(k.size()), "expected the point's y after its x");
          double y = number(tok[1], lineNo, "the point's y");
          noMore(tok, 2, lineNo, "the point's y");
          cur.points.push_back({x, y});
        }
      } else if (k == "name") {
        stack.name = restAfter(tok[0]);
      } else if (k == "slice") {
        if (tok.size() < 2) fail(lineNo, tok[0].col + int(k.size()), "expected the slice's z after 'slice'");
        double z = number(tok[1], lineNo, "the slice's z");
        noMore(tok, 2, lineNo, "the slice's z");
        ContourSlice s;
        s.z = z;
        stack.slices.push_back(std::move(s));
        slice = int(stack.slices.size()) - 1;
      } else if (k == "contour") {
        if (slice < 0) fail(lineNo, tok[0].col, "expected 'slice <z>' before the first 'contour'");
        cur = Contour();
        std::string label = restAfter(tok[0]);
        if (tok.size() >= 2 && (tok[1].text == "open" || tok[1].text == "closed")) {
          cur.closed = tok[1].text == "closed";
          label = restAfter(tok[1]);
        }
        cur.name = label.empty() ? fmt::format("{}:{}", path_, lineNo) : label;
        inContour = true;
        contourLine = lineNo;
        contourCol = tok[0].col;
      } else {
        double x;
        if (k == "end") fail(lineNo, tok[0].col, "expected 'contour' before 'end' (no contour is open)");
        if (parseNumber(k, x))
          fail(lineNo, tok[0].col, "expected 'contour' before a point (points go inside a 'contour' ... 'end' block)");
        fail(lineNo, tok[0].col, fmt::format("expected 'slice', 'contour' or 'name', found {}", quoted(k)));
      }
      if (nl == text.size()) break;
    }
    if (!magic)
      fail(1, 1, fmt::format("expected '{} 1' (the first line of a contour file), found the end of the file", kMagic));
    if (inContour) fail(contourLine, contourCol, "expected 'end' closing this contour before the end of the file");
    stack.normalise();
    return stack;
  }

 private:
  void finish(Contour& c, int line, int col, int contourLine) const {
    auto& p = c.points;
    if (c.closed && p.size() >= 2 && p.front().x == p.back().x && p.front().y == p.back().y) p.pop_back();
    const size_t need = c.closed ? 3 : 2;
    if (p.size() < need)
      fail(line, col,
           fmt::format("expected at least {} points in {} contour, found {} (the contour started at line {}{})", need,
                       c.closed ? "a closed" : "an open", p.size(), contourLine,
                       c.closed ? "; a repeated closing point does not count" : ""));
  }

  std::string path_;
};

std::string num(double v) {
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, p);
}

std::string sanitise(const std::string& s) {
  std::string r = s;
  for (char& ch : r)
    if (ch == '#' || ch == '\n' || ch == '\r') ch = ' ';
  return std::string(trim(r));
}

// --- validation ---------------------------------------------------------------------------

struct Edge {
  Vec2d a, b;
  double xmin, xmax, ymin, ymax;
  int contour, index;  // edge `index` runs from point index to the next point
};

/// Orientation of r about the line p->q, with values within a relative 1e-10 (the sine of the
/// angle) of collinear counted as 0, so keyhole channels and touching vertices never "cross".
int side(const Vec2d& p, const Vec2d& q, const Vec2d& r) {
  const double ux = q.x - p.x, uy = q.y - p.y, vx = r.x - p.x, vy = r.y - p.y;
  const double o = ux * vy - uy * vx;
  const double tol = 1e-10 * std::sqrt((ux * ux + uy * uy) * (vx * vx + vy * vy));
  return o > tol ? 1 : (o < -tol ? -1 : 0);
}

std::string contourRef(const Contour& c, int i) {
  return c.name.empty() ? fmt::format("contour {}", i) : fmt::format("contour {} '{}'", i, c.name);
}

/// The next point of contour c after point i that differs from it.
const Vec2d& nextDistinct(const Contour& c, size_t i) {
  const auto& p = c.points;
  const size_t n = p.size();
  for (size_t k = 1; k < n; ++k) {
    const Vec2d& q = p[(i + k) % n];
    if (q.x != p[i].x || q.y != p[i].y) return q;
  }
  return p[i];
}

const Vec2d& prevDistinct(const Contour& c, size_t i) {
  const auto& p = c.points;
  const size_t n = p.size();
  for (size_t k = 1; k < n; ++k) {
    const Vec2d& q = p[(i + n - k) % n];
    if (q.x != p[i].x || q.y != p[i].y) return q;
  }
  return p[i];
}

/// A visit of a contour to a point: the first of a run of equal consecutive points.
struct Visit {
  double x, y;
  int contour, index;
};

/// True when two visits to the same point cross there: their four rays (to the previous and
/// next distinct points) are all different and alternate around the point. Coinciding rays
/// (a keyhole's channel, a shared edge) count as touching.
bool crossAtVertex(const ContourSlice& s, const Visit& a, const Visit& b) {
  const Contour& ca = s.contours[size_t(a.contour)];
  const Contour& cb = s.contours[size_t(b.contour)];
  const Vec2d p{a.x, a.y};
  const Vec2d r[4] = {prevDistinct(ca, size_t(a.index)), nextDistinct(ca, size_t(a.index)),
                      prevDistinct(cb, size_t(b.index)), nextDistinct(cb, size_t(b.index))};
  double ang[4];
  for (int i = 0; i < 4; ++i) ang[i] = std::atan2(r[i].y - p.y, r[i].x - p.x);
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (std::abs(ang[i] - ang[j]) < 1e-9 || std::abs(std::abs(ang[i] - ang[j]) - 2 * M_PI) < 1e-9) return false;
  // b's rays separate a's two rays iff exactly one of b's rays lies in the angular interval
  // going counter-clockwise from a's first ray to its second.
  auto inside = [&](double t) {
    const double lo = ang[0], span = std::fmod(ang[1] - lo + 4 * M_PI, 2 * M_PI);
    return std::fmod(t - lo + 4 * M_PI, 2 * M_PI) < span;
  };
  return inside(ang[2]) != inside(ang[3]);
}

}  // namespace

ContourStack parseContours(const std::string& text, const std::string& path) { return Parser(path).parse(text); }

ContourStack readContourFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open contour file: " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseContours(ss.str(), path);
}

std::string formatContours(const ContourStack& stack) {
  std::string o;
  o += fmt::format("# voxlab contour stack: {} slices, {} contours, {} points\n", stack.slices.size(),
                   stack.numContours(), stack.numPoints());
  o += std::string(kMagic) + " 1\n";
  if (std::string n = sanitise(stack.name); !n.empty()) o += "name " + n + "\n";
  for (const auto& s : stack.slices) {
    o += "slice " + num(s.z) + "\n";
    for (const auto& c : s.contours) {
      std::string label = sanitise(c.name);
      std::string first = label.substr(0, label.find_first_of(" \t"));
      o += "contour";
      if (!c.closed) o += " open";
      else if (first == "open" || first == "closed") o += " closed";
      if (!label.empty()) o += " " + label;
      o += "\n";
      for (const auto& p : c.points) o += num(p.x) + " " + num(p.y) + "\n";
      o += "end\n";
    }
  }
  return o;
}

void writeContourFile(const ContourStack& stack, const std::string& path) {
  namespace fs = std::filesystem;
  const std::string text = formatContours(stack);
  const fs::path target(path);
  const fs::path tmp = target.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write contour file: " + std::strerror(errno));
    out.write(text.data(), std::streamsize(text.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError(path + ": writing the contour file failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ec2;
    fs::remove(tmp, ec2);
    throw InputError(path + ": cannot rename temporary file into place: " + ec.message());
  }
}

void validateContours(const ContourStack& stack) {
  std::vector<Edge> edges;
  std::vector<size_t> active;
  std::vector<Visit> visits;
  for (size_t si = 0; si < stack.slices.size(); ++si) {
    const ContourSlice& s = stack.slices[si];
    const std::string where = fmt::format("slice {} (z = {})", si, s.z);
    auto fail = [&](const std::string& msg) {
      throw InputError(where + ": " + msg + " (the reconstruction needs closed, non-self-intersecting contours, §6.9)");
    };
    edges.clear();
    int zeroArea = -1;
    for (size_t ci = 0; ci < s.contours.size(); ++ci) {
      const Contour& c = s.contours[ci];
      const auto& p = c.points;
      const std::string ref = contourRef(c, int(ci));
      if (!c.closed) fail(ref + " is open");
      size_t distinct = 0;
      double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY, area = 0;
      for (size_t i = 0; i < p.size(); ++i) {
        const Vec2d& a = p[i];
        const Vec2d& b = p[(i + 1) % p.size()];
        if (!std::isfinite(a.x) || !std::isfinite(a.y)) fail(fmt::format("{} has a non-finite point {}", ref, i));
        xmin = std::min(xmin, a.x), xmax = std::max(xmax, a.x), ymin = std::min(ymin, a.y), ymax = std::max(ymax, a.y);
        area += (a.x - p[0].x) * (b.y - p[0].y) - (b.x - p[0].x) * (a.y - p[0].y);
        if (a.x == b.x && a.y == b.y) continue;
        ++distinct;
        edges.push_back(
            {a, b, std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y), int(ci), int(i)});
      }
      if (distinct < 3) fail(fmt::format("{} has {} distinct points (at least 3 are needed)", ref, distinct));
      const double extent = (xmax - xmin) + (ymax - ymin);
      // Checked after the crossings: a symmetric figure eight also has zero signed area.
      if (!(std::abs(area) > 1e-12 * extent * extent) && zeroArea < 0) zeroArea = int(ci);
    }
    std::stable_sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.xmin < b.xmin; });
    active.clear();
    for (size_t ei = 0; ei < edges.size(); ++ei) {
      const Edge& e = edges[ei];
      size_t keep = 0;
      for (size_t k = 0; k < active.size(); ++k) {
        const Edge& f = edges[active[k]];
        if (f.xmax < e.xmin) continue;  // ends before e starts: never overlaps a later edge either
        active[keep++] = active[k];
        if (f.ymax < e.ymin || e.ymax < f.ymin) continue;
        // f first, e second (f has the smaller xmin: a deterministic order for messages).
        const int d1 = side(f.a, f.b, e.a), d2 = side(f.a, f.b, e.b);
        const int d3 = side(e.a, e.b, f.a), d4 = side(e.a, e.b, f.b);
        bool cross = d1 * d2 < 0 && d3 * d4 < 0;
        Vec2d at{};
        if (cross) {
          // Proper crossing: the point on f.
          const double ux = f.b.x - f.a.x, uy = f.b.y - f.a.y, vx = e.b.x - e.a.x, vy = e.b.y - e.a.y;
          const double t = ((e.a.x - f.a.x) * vy - (e.a.y - f.a.y) * vx) / (ux * vy - uy * vx);
          at = {f.a.x + t * ux, f.a.y + t * uy};
        } else {
          // A vertex strictly inside the other edge (the end point of one edge, so each vertex is
          // looked at once): a crossing when the contour's next point is on the other side.
          auto through = [&](const Edge& line, const Edge& via, int sPrev, int sEnd, int s0, int s1) {
            if (!(sEnd == 0 && sPrev != 0 && s0 * s1 < 0)) return false;
            const Contour& c = s.contours[size_t(via.contour)];
            const size_t endIdx = (size_t(via.index) + 1) % c.points.size();
            const int sNext = side(line.a, line.b, nextDistinct(c, endIdx));
            if (sNext != -sPrev) return false;
            at = via.b;
            return true;
          };
          cross = through(f, e, d1, d2, d3, d4) || through(e, f, d3, d4, d1, d2);
        }
        if (cross) {
          const Contour& cf = s.contours[size_t(f.contour)];
          const Contour& ce = s.contours[size_t(e.contour)];
          if (f.contour == e.contour)
            fail(fmt::format("{} crosses itself: its edges {} and {} cross at ({}, {})", contourRef(cf, f.contour),
                             std::min(f.index, e.index), std::max(f.index, e.index), at.x, at.y));
          const bool fFirst = f.contour < e.contour;
          fail(fmt::format("{} and {} cross at ({}, {}) (contours of one slice may nest or touch but not cross)",
                           contourRef(fFirst ? cf : ce, fFirst ? f.contour : e.contour),
                           contourRef(fFirst ? ce : cf, fFirst ? e.contour : f.contour), at.x, at.y));
        }
      }
      active.resize(keep);
      active.push_back(ei);
    }
    // Crossings through a point that two visits share exactly (not seen by the edge tests,
    // whose orientations are 0 there): group the visits by coordinates.
    visits.clear();
    for (size_t ci = 0; ci < s.contours.size(); ++ci) {
      const auto& p = s.contours[ci].points;
      for (size_t i = 0; i < p.size(); ++i) {
        const Vec2d& q = p[(i + p.size() - 1) % p.size()];
        if (q.x == p[i].x && q.y == p[i].y) continue;
        visits.push_back({p[i].x + 0.0, p[i].y + 0.0, int(ci), int(i)});  // + 0.0: -0 == +0
      }
    }
    std::sort(visits.begin(), visits.end(), [](const Visit& a, const Visit& b) {
      return a.x != b.x               ? a.x < b.x
             : a.y != b.y             ? a.y < b.y
             : a.contour != b.contour ? a.contour < b.contour
                                      : a.index < b.index;
    });
    for (size_t i = 0; i < visits.size();) {
      size_t j = i + 1;
      while (j < visits.size() && visits[j].x == visits[i].x && visits[j].y == visits[i].y) ++j;
      for (size_t a = i; a < j; ++a)
        for (size_t b = a + 1; b < j; ++b) {
          const Visit& va = visits[a];
          const Visit& vb = visits[b];
          if (!crossAtVertex(s, va, vb)) continue;
          const Contour& ca = s.contours[size_t(va.contour)];
          if (va.contour == vb.contour)
            fail(fmt::format("{} crosses itself: its points {} and {} coincide at ({}, {}) and cross there",
                             contourRef(ca, va.contour), va.index, vb.index, va.x, va.y));
          fail(fmt::format(
              "{} and {} cross at ({}, {}) (at a shared point; contours of one slice may nest or touch but not "
              "cross)",
              contourRef(ca, va.contour), contourRef(s.contours[size_t(vb.contour)], vb.contour), va.x, va.y));
        }
      i = j;
    }
    if (zeroArea >= 0)
      fail(contourRef(s.contours[size_t(zeroArea)], zeroArea) + " has zero area (its points are collinear)");
  }
}

}  // namespace voxlab::contour
