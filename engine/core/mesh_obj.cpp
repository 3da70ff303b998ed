#include "core/mesh_obj.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace voxlab {
namespace mesh_obj_internal {

/// The words of one logical line (continuation lines joined), with the line it started on.
class ObjLines {
 public:
  explicit ObjLines(const std::string& text) : p_(text.data()), end_(text.data() + text.size()) {}

  /// Reads the next logical line into `words`; false at the end of the text.
  bool next(std::vector<std::string_view>& words, int64_t& line_no) {
    if (p_ == end_) return false;
    words.clear();
    line_no = line_ + 1;
    bool more = true;
    while (more && p_ != end_) {
      const char* eol = p_;
      while (eol != end_ && *eol != '\n') ++eol;
      std::string_view line(p_, size_t(eol - p_));
      p_ = eol == end_ ? eol : eol + 1;
      ++line_;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      more = !line.empty() && line.back() == '\\';
      if (more) line.remove_suffix(1);
      split(line, words);
    }
    return true;
  }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
  static void split(std::string_view line, std::vector<std::string_view>& words) {
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && isSpace(line[i])) ++i;
      const size_t start = i;
      while (i < line.size() && !isSpace(line[i])) ++i;
      if (i > start) words.push_back(line.substr(start, i - start));
    }
  }
  const char* p_;
  const char* end_;
  int64_t line_ = 0;
};

/// "<path>:<line>: ", built only for a message.
struct Where {
  const std::string& path;
  int64_t line;
  std::string operator()() const { return path + ":" + std::to_string(line) + ": "; }
};

std::string quoted(std::string_view w) { return "'" + std::string(w.substr(0, 24)) + "'"; }

/// One coordinate, rounded once straight to float (as a float stream reader would).
float coordinate(std::string_view w, const Where& where, uint64_t vertex) {
  const char* b = w.data() + (w.size() > 1 && w[0] == '+');  // C's readers take a leading '+'
  float v = 0;
  const auto r = std::from_chars(b, w.data() + w.size(), v);
  if (r.ec == std::errc::result_out_of_range)
    throw InputError(where() + "vertex " + std::to_string(vertex + 1) + ": " + quoted(w) +
                     " is beyond float's range (a vertex coordinate must be finite)");
  if (r.ec != std::errc() || r.ptr != w.data() + w.size())
    throw InputError(where() + "vertex " + std::to_string(vertex + 1) + ": " + quoted(w) + " is not a number");
  return v;
}

void readVertex(const std::vector<std::string_view>& w, const Where& where, TextMesh& out) {
  const uint64_t v = out.mesh.numVertices();
  if (w.size() < 4)
    throw InputError(where() + "vertex " + std::to_string(v + 1) + " has " + std::to_string(w.size() - 1) +
                     " coordinates, expected 3");
  const float x = coordinate(w[1], where, v), y = coordinate(w[2], where, v), z = coordinate(w[3], where, v);
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
    std::ostringstream os;
    os << where() << "vertex " << v + 1 << " is (" << x << ", " << y << ", " << z << "), expected finite coordinates";
    throw InputError(os.str());
  }
  out.mesh.positions.insert(out.mesh.positions.end(), {x, y, z});
}

/// The 0-based vertex of one face word ("7", "7/2", "7//3", "-1/2/3").
uint32_t faceVertex(std::string_view w, const Where& where, uint64_t face, uint64_t vertices) {
  const std::string_view num = w.substr(0, w.find('/'));
  const char* b = num.data() + (num.size() > 1 && num[0] == '+');
  int64_t n = 0;
  const auto r = std::from_chars(b, num.data() + num.size(), n);
  if (r.ec != std::errc() || r.ptr != num.data() + num.size())
    throw InputError(where() + "face " + std::to_string(face + 1) + ": " + quoted(w) + " is not a vertex number");
  const int64_t index = n < 0 ? int64_t(vertices) + n : n - 1;
  if (n == 0 || index < 0 || uint64_t(index) >= vertices)
    throw InputError(
        where() + "face " + std::to_string(face + 1) + " refers to vertex " + std::to_string(n) + ", but " +
        std::to_string(vertices) + " vertices are defined before it" +
        (vertices ? " (1.." + std::to_string(vertices) + ", or -1..-" + std::to_string(vertices) + ")" : ""));
  return uint32_t(index);
}

void readFace(const std::vector<std::string_view>& w, const Where& where, TextMesh& out, std::vector<uint32_t>& idx) {
  const uint64_t f = out.faces++;
  if (w.size() < 2) throw InputError(where() + "face " + std::to_string(f + 1) + " lists no vertices");
  idx.clear();
  for (size_t k = 1; k < w.size(); ++k) idx.push_back(faceVertex(w[k], where, f, out.mesh.numVertices()));
  for (size_t i = 1; i + 1 < idx.size(); ++i) out.mesh.addTriangle(idx[0], idx[i], idx[i + 1]);
}

}  // namespace mesh_obj_internal

TextMesh readTextObj(const std::string& text, const std::string& path) {
  using namespace mesh_obj_internal;
  ObjLines lines(text);
  std::vector<std::string_view> w;
  std::vector<uint32_t> idx;
  TextMesh out;
  int64_t line_no = 0;
  while (lines.next(w, line_no)) {
    if (w.empty() || w[0][0] == '#') continue;
    const Where where{path, line_no};
    if (w[0] == "v") readVertex(w, where, out);
    else if (w[0] == "f") readFace(w, where, out, idx);
  }
  return out;
}

}  // namespace voxlab
