#include "core/mesh_ply.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

#include "core/error.h"

namespace voxlab {

void readPlyMagic(std::istream& in, const std::string& path) {
  std::string magic;
  if (!(in >> magic)) throw InputError(path + ": empty PLY file");
  std::string lower = magic;
  for (auto& ch : lower) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  if (lower != "ply")
    throw InputError(path + ": not a PLY file (its first word is '" + magic.substr(0, 24) + "', not 'ply')");
  std::string rest;
  std::getline(in, rest);
}

PlyHeader readPlyHeader(std::istream& in, const std::string& path) {
  static const std::set<std::string> types = {"char",  "uchar",  "short",   "ushort", "int",   "uint",
                                              "float", "double", "int8",    "uint8",  "int16", "uint16",
                                              "int32", "uint32", "float32", "float64"};
  PlyHeader h;
  std::string line;
  for (int64_t line_no = 2; std::getline(in, line); ++line_no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string t; words >> t;) w.push_back(t);
    auto bad = [&](const std::string& why) {
      throw InputError(path + ":" + std::to_string(line_no) + ": " + why + " in the PLY header");
    };
    if (w.empty()) continue;
    if (w[0] == "end_header") {
      if (h.format.empty()) bad("no format line before end_header");
      h.end_line = line_no;
      return h;
    }
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      // OpenMesh's header loop spins on a format line it cannot parse: only the three of the
      // PLY format, version 1.0, once, before the elements.
      const bool known = w.size() == 3 &&
                         (w[1] == "ascii" || w[1] == "binary_little_endian" || w[1] == "binary_big_endian") &&
                         w[2] == "1.0";
      if (!known) bad("malformed format line (expected 'format ascii|binary_little_endian|binary_big_endian 1.0')");
      if (!h.format.empty() || !h.elements.empty()) bad("a second format line, or one after an element");
      h.format = w[1];
    } else if (w[0] == "element") {
      if (w.size() != 3 || w[2].empty() || w[2].find_first_not_of("0123456789") != std::string::npos)
        bad("malformed element line");
      // OpenMesh keeps counts in 32 bits: a larger one wraps, and its header loop never ends.
      if (w[2].size() > 10 || std::stoull(w[2]) > 0xffffffffull)
        bad("element count " + w[2].substr(0, 24) + " over 2^32");
      h.elements.push_back({w[1], std::stoull(w[2]), {}});
    } else if (w[0] == "property") {
      if (h.elements.empty()) bad("a property before any element");
      const bool list = w.size() == 5 && w[1] == "list";
      if (list && types.count(w[2]) && types.count(w[3]))
        h.elements.back().properties.push_back({w[4], true, w[2], w[3]});
      else if (w.size() == 3 && types.count(w[1])) h.elements.back().properties.push_back({w[2], false, "", w[1]});
      else bad("malformed property line");
    } else {
      bad("unknown keyword '" + w[0].substr(0, 40) + "'");
    }
  }
  throw InputError(path + ": PLY header has no 'end_header' line");
}

namespace mesh_ply_internal {

/// The body as a stream of numbers, with the line and the element of the current one for
/// messages (built only when one is needed: a large mesh has millions of numbers).
class Tokens {
 public:
  Tokens(const std::string& body, int64_t first_line, const std::string& path)
      : p_(body.data()), end_(body.data() + body.size()), line_(first_line), token_line_(first_line), path_(path) {}

  /// Names what the next numbers belong to: element `element` number `index`, property `prop`.
  void at(const std::string& element, uint64_t index, const std::string& prop) {
    element_ = &element;
    index_ = index;
    prop_ = &prop;
  }
  template <typename T>
  T number() {
    skipSpace();
    if (p_ == end_) fail("the file ends before " + where());
    token_line_ = line_;
    const char* start = p_;
    while (p_ != end_ && !isSpace(*p_)) ++p_;
    T v{};
    // A leading '+' is valid text for a number (C's readers take it) but not for from_chars.
    const char* digits = start + (*start == '+' && p_ - start > 1);
    const auto r = std::from_chars(digits, p_, v);
    if (r.ec != std::errc() || r.ptr != p_)
      fail(where() + ": '" + std::string(start, std::min<size_t>(size_t(p_ - start), 24)) + "' is not " +
           (std::is_integral_v<T> ? "a whole number" : "a number"));
    return v;
  }
  bool atEnd() {
    skipSpace();
    token_line_ = line_;
    return p_ == end_;
  }
  /// Bytes left: every number takes at least two (a digit and a separator), which bounds what
  /// may be reserved from a header's claims.
  size_t bytesLeft() const { return size_t(end_ - p_); }
  std::string where() const {
    return *element_ + " " + std::to_string(index_) + (prop_->empty() ? "" : " property '" + *prop_ + "'");
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(path_ + ":" + std::to_string(token_line_) + ": " + why);
  }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  void skipSpace() {
    for (; p_ != end_ && isSpace(*p_); ++p_) line_ += *p_ == '\n';
  }
  const char* p_;
  const char* end_;
  int64_t line_;
  int64_t token_line_;  ///< the line of the last number read: where an error points
  const std::string& path_;
  const std::string* element_ = nullptr;
  uint64_t index_ = 0;
  const std::string* prop_ = nullptr;
};

bool isFloatType(const std::string& t) { return t == "float" || t == "float32"; }

/// One property's value(s), read and checked as numbers, then dropped.
void skipProperty(Tokens& in, const PlyProperty& p) {
  const uint64_t n = p.list ? in.number<uint64_t>() : 1;
  for (uint64_t k = 0; k < n; ++k) in.number<double>();
}

float coordinate(Tokens& in, const PlyProperty& p) {
  // Float properties are rounded once, straight to float, as a float reader would.
  return isFloatType(p.type) ? in.number<float>() : float(in.number<double>());
}

void readVertices(Tokens& in, const PlyElement& e, const std::string& path, TextMesh& out) {
  int axis_of[3] = {-1, -1, -1};
  for (size_t k = 0; k < e.properties.size(); ++k)
    for (int a = 0; a < 3; ++a)
      if (!e.properties[k].list && e.properties[k].name == std::string(1, char('x' + a))) axis_of[a] = int(k);
  if (axis_of[0] < 0 || axis_of[1] < 0 || axis_of[2] < 0)
    throw InputError(path + ": the PLY vertex element has no scalar x, y and z properties");
  out.mesh.positions.reserve(3 * std::min<uint64_t>(e.count, in.bytesLeft() / 6));
  for (uint64_t v = 0; v < e.count; ++v) {
    float xyz[3] = {0, 0, 0};
    for (size_t k = 0; k < e.properties.size(); ++k) {
      in.at(e.name, v, e.properties[k].name);
      const int a = k == size_t(axis_of[0]) ? 0 : k == size_t(axis_of[1]) ? 1 : k == size_t(axis_of[2]) ? 2 : -1;
      if (a < 0) skipProperty(in, e.properties[k]);
      else xyz[a] = coordinate(in, e.properties[k]);
    }
    if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2])) {
      std::ostringstream os;
      os << "vertex " << v << " is (" << xyz[0] << ", " << xyz[1] << ", " << xyz[2] << "), expected finite coordinates";
      in.fail(os.str());
    }
    out.mesh.positions.insert(out.mesh.positions.end(), xyz, xyz + 3);
  }
}

void readFaces(Tokens& in, const PlyElement& e, uint64_t vertices, const std::string& path, TextMesh& out) {
  int list = -1;
  for (size_t k = 0; k < e.properties.size(); ++k)
    if (e.properties[k].list && (e.properties[k].name == "vertex_indices" || e.properties[k].name == "vertex_index"))
      list = int(k);
  if (list < 0) throw InputError(path + ": the PLY face element has no list property vertex_indices");
  out.mesh.triangles.reserve(3 * std::min<uint64_t>(e.count, in.bytesLeft() / 8));
  std::vector<uint32_t> idx;
  for (uint64_t f = 0; f < e.count; ++f) {
    for (size_t k = 0; k < e.properties.size(); ++k) {
      in.at(e.name, f, e.properties[k].name);
      if (int(k) != list) {
        skipProperty(in, e.properties[k]);
        continue;
      }
      // The count bounds nothing that is allocated: indices are kept only as they are read.
      const uint64_t n = in.number<uint64_t>();
      idx.clear();
      for (uint64_t j = 0; j < n; ++j) {
        const int64_t v = in.number<int64_t>();
        if (v < 0 || uint64_t(v) >= vertices)
          in.fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + ", but the file has " +
                  std::to_string(vertices) + " vertices" +
                  (vertices ? " (0.." + std::to_string(vertices - 1) + ")" : ""));
        idx.push_back(uint32_t(v));
      }
      for (size_t i = 1; i + 1 < idx.size(); ++i) out.mesh.addTriangle(idx[0], idx[i], idx[i + 1]);
    }
    ++out.faces;
  }
}

}  // namespace mesh_ply_internal

TextMesh readTextPlyBody(const std::string& body, const PlyHeader& header, const std::string& path) {
  using namespace mesh_ply_internal;
  uint64_t vertices = 0;
  int vertex_elements = 0, face_elements = 0;
  for (const PlyElement& e : header.elements) {
    vertex_elements += e.name == "vertex";
    face_elements += e.name == "face";
    if (e.name == "vertex") vertices = e.count;
  }
  if (vertex_elements > 1 || face_elements > 1)
    throw InputError(path + ": the PLY header declares more than one vertex or face element");
  Tokens in(body, header.end_line + 1, path);
  TextMesh out;
  for (const PlyElement& e : header.elements) {
    if (e.name == "vertex") readVertices(in, e, path, out);
    else if (e.name == "face") readFaces(in, e, vertices, path, out);
    else
      for (uint64_t i = 0; i < e.count; ++i)
        for (const PlyProperty& p : e.properties) {
          in.at(e.name, i, p.name);
          skipProperty(in, p);
        }
  }
  // Numbers left over mean the header's counts and the body disagree: a count is wrong somewhere.
  if (!in.atEnd()) in.fail("numbers follow the last element the header declares (do its counts match the body?)");
  return out;
}

}  // namespace voxlab
