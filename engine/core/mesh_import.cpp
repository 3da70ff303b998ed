#include "core/mesh_import.h"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/ImporterT.hh>

#include <cmath>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <vector>
#include <sstream>
#include <system_error>

#include "core/error.h"

namespace voxlab {

namespace {

/// OpenMesh's importer with the checks the readers leave out. Errors found while the reader
/// runs are thrown from the callbacks (OpenMesh's readers hold no state that would leak).
class CheckingImporter : public OpenMesh::IO::ImporterT<TriMesh> {
 public:
  using Base = OpenMesh::IO::ImporterT<TriMesh>;
  CheckingImporter(TriMesh& m, std::string path, int64_t file_bytes)
      : Base(m), mesh_(m), path_(std::move(path)), file_bytes_(file_bytes) {}

  // A header that claims more than the file can hold is refused before its counts are reserved.
  void reserve(unsigned int nv, unsigned int ne, unsigned int nf) override {
    try {
      checkMeshCounts(path_, nv, nf, file_bytes_);
    } catch (const InputError& e) {
      fail(e.what());
    }
    declared_vertices_ = nv;
    // The edge count is only a hint (OFF headers often give 0 or garbage): bound it by the faces.
    Base::reserve(nv, std::min<unsigned int>(ne, 3 * nf + 3), nf);
  }

  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3f& p) override { return checked(p[0], p[1], p[2], Base::add_vertex(p)); }
  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3d& p) override { return checked(p[0], p[1], p[2], Base::add_vertex(p)); }

  // Binary PLY sets each position after adding the vertex.
  void set_point(OpenMesh::VertexHandle h, const OpenMesh::Vec3f& p) override {
    checked(p[0], p[1], p[2], h);
    Base::set_point(h, p);
  }

  OpenMesh::FaceHandle add_face(const VHandles& idx) override {
    const size_t face = faces_++;
    for (const auto& v : idx)
      if (v.idx() < 0 || size_t(v.idx()) >= mesh_.n_vertices()) {
        std::ostringstream os;
        os << path_ << ": face " << face << " refers to vertex " << v.idx() << ", but the file has "
           << mesh_.n_vertices() << " vertices";
        if (mesh_.n_vertices() > 0) os << " (0.." << mesh_.n_vertices() - 1 << ")";
        fail(os.str());
      }
    return Base::add_face(idx);
  }

  /// The first error, kept in case a reader swallows the exception and just returns false.
  const std::string& error() const { return error_; }

  /// Vertices the header declared (0 when the format has no header counts).
  unsigned int declaredVertices() const { return declared_vertices_; }

 private:
  [[noreturn]] void fail(const std::string& msg) {
    if (error_.empty()) error_ = msg;
    throw InputError(msg);
  }

  OpenMesh::VertexHandle checked(double x, double y, double z, OpenMesh::VertexHandle h) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      std::ostringstream os;
      os << path_ << ": vertex " << h.idx() << " is (" << x << ", " << y << ", " << z
         << "), expected finite coordinates";
      fail(os.str());
    }
    return h;
  }

  TriMesh& mesh_;
  std::string path_;
  int64_t file_bytes_;
  unsigned int declared_vertices_ = 0;
  size_t faces_ = 0;
  std::string error_;
};

std::string lowerExt(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (auto& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

/// Checks a PLY header line by line and returns its format line. OpenMesh's PLY reader loops for
/// ever on a header that never ends and dereferences a null element for a property that
/// belongs to none, so both are refused here first, with any unknown keyword or type.
std::string checkPlyHeader(std::istream& in, const std::string& path) {
  static const std::set<std::string> types = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double",
                                              "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  std::string fmt, line;
  bool element = false;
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
      if (fmt.empty()) bad("no format line before end_header");
      return fmt;
    }
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      // OpenMesh's header loop spins on a format line it cannot parse: only the three of the
      // PLY format, version 1.0, once, before the elements.
      const bool known = w.size() == 3 && (w[1] == "ascii" || w[1] == "binary_little_endian" ||
                                            w[1] == "binary_big_endian") && w[2] == "1.0";
      if (!known) bad("malformed format line (expected 'format ascii|binary_little_endian|binary_big_endian 1.0')");
      if (!fmt.empty() || element) bad("a second format line, or one after an element");
      fmt = line;
    } else if (w[0] == "element") {
      if (w.size() != 3 || w[2].empty() || w[2].find_first_not_of("0123456789") != std::string::npos)
        bad("malformed element line");
      // OpenMesh keeps counts in 32 bits: a larger one wraps, and its header loop never ends.
      if (w[2].size() > 10 || std::stoull(w[2]) > 0xffffffffull) bad("element count " + w[2].substr(0, 24) + " over 2^32");
      element = true;
    } else if (w[0] == "property") {
      if (!element) bad("a property before any element");
      const bool list = w.size() == 5 && w[1] == "list";
      if (!(list && types.count(w[2]) && types.count(w[3])) && !(w.size() == 3 && types.count(w[1])))
        bad("malformed property line");
    } else {
      bad("unknown keyword '" + w[0].substr(0, 40) + "'");
    }
  }
  throw InputError(path + ": PLY header has no 'end_header' line");
}

/// Checks that every face of an ASCII OFF file lists no more vertex indices than the file holds.
/// OpenMesh reads the vertex section line by line but the faces as one stream of numbers, and
/// takes each face's vertex count on trust (unsigned: "-2" is four billion): it would read on
/// through the file, or push back indices past its end until memory runs out. The faces are
/// therefore walked here as OpenMesh walks them, each count checked against what follows.
void checkOffFaces(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::vector<std::string> w;
  int64_t line_no = 0;
  auto next = [&] {  // the next line with content, split into words
    while (std::getline(in, line)) {
      ++line_no;
      const size_t hash = line.find('#');
      std::istringstream words(hash == std::string::npos ? line : line.substr(0, hash));
      w.clear();
      for (std::string t; words >> t;) w.push_back(t);
      if (!w.empty()) return true;
    }
    return false;
  };
  // OpenMesh reads the header and the vertices as a stream of numbers too: the layout is held to
  // the one where lines and numbers agree (counts "nv nf ne", then three numbers per vertex
  // line), so that the face section below starts where OpenMesh's does.
  auto bad = [&](const std::string& why) {
    throw InputError(path + ":" + std::to_string(line_no) + ": " + why + " (a text OFF file: 'OFF', 'nv nf ne', "
                     "one 'x y z' line per vertex, then the faces)");
  };
  if (!next()) return;
  if (w[0] != "OFF") bad("'" + w[0].substr(0, 24) + "' is not the plain OFF keyword (COFF, NOFF and other variants are not read)");
  std::vector<std::string> counts(w.begin() + 1, w.end());  // "OFF nv nf ne" on one line
  if (counts.empty()) {
    if (!next()) return;
    counts = w;
  }
  auto isCount = [](const std::string& t) { return !t.empty() && t.find_first_not_of("0123456789") == std::string::npos; };
  if (counts.size() != 3 || !isCount(counts[0]) || !isCount(counts[1]) || !isCount(counts[2]))
    bad("expected the three counts 'nv nf ne'");
  const int64_t nv = std::atoll(counts[0].c_str()), nf = std::atoll(counts[1].c_str());
  for (int64_t v = 0; v < nv; ++v) {
    if (!next()) return;  // the vertex count against the file: checkMeshCounts
    if (w.size() != 3) bad("vertex " + std::to_string(v) + " has " + std::to_string(w.size()) + " numbers, not 3");
    for (const std::string& t : w) {  // whole numbers only: a stream read stops inside "0q"
      char* end = nullptr;
      std::strtod(t.c_str(), &end);
      if (end != t.c_str() + t.size()) bad("vertex " + std::to_string(v) + ": '" + t.substr(0, 24) + "' is not a number");
    }
  }
  // Two passes over the face section: count its numbers, then walk the faces against the count.
  const std::streampos faces_at = in.tellg();
  const int64_t faces_line = line_no;
  int64_t total = 0;
  for (std::string t; in >> t;) ++total;
  in.clear();
  in.seekg(faces_at);
  line_no = faces_line;
  int64_t used = 0;
  std::string t;
  auto word = [&] {  // the next number, keeping count of lines
    for (;;) {
      const int c = in.peek();
      if (c == EOF) return false;
      if (!std::isspace(c)) break;
      line_no += in.get() == '\n';
    }
    in >> t;
    ++used;
    return true;
  };
  auto index = [&](int64_t f) {  // a face's numbers are whole and non-negative, or the stream splits them
    if (t.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(path + ":" + std::to_string(line_no + 1) + ": face " + std::to_string(f) + ": '" +
                       t.substr(0, 24) + "' is not a vertex count or index");
  };
  for (int64_t f = 0; f < nf && word(); ++f) {
    const int64_t n = std::atoll(t.c_str()), left = total - used;
    if (t[0] == '-' || n > left)
      throw InputError(path + ":" + std::to_string(line_no + 1) + ": face " + std::to_string(f) + " lists " +
                       t.substr(0, 24) + " vertices, but only " + std::to_string(left) + " numbers follow in the file");
    index(f);
    for (int64_t k = 0; k < n && word(); ++k) index(f);
  }
}

/// OpenMesh's text readers cannot parse "nan" or "inf": the stream fails and the rest of the
/// file is read as garbage (or, for ASCII PLY, read forever). Text meshes are therefore scanned
/// for such coordinates first, and the first one is reported with its line; a PLY header must
/// end (its reader would not stop otherwise).
void scanTextCoordinates(const std::string& path) {
  const std::string ext = lowerExt(path);
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line)) return;
  if (ext == ".ply") {
    // OpenMesh takes the magic as the first word after any whitespace ("\tply" is a PLY to it,
    // and its header loop never ends without end_header), so the header is checked from there.
    in.clear();
    in.seekg(0);
    std::string magic;
    if (!(in >> magic)) throw InputError(path + ": empty PLY file");
    std::string lower = magic;
    for (auto& ch : lower) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    // OpenMesh matches the magic without regard to case ("PLY"): anything but that word is no PLY.
    if (lower != "ply") throw InputError(path + ": not a PLY file (its first word is '" + magic.substr(0, 24) + "', not 'ply')");
    std::getline(in, line);  // the rest of the magic line
    const std::string fmt = checkPlyHeader(in, path);
    if (fmt.find("ascii") == std::string::npos) return;
  } else if (ext == ".off") {
    if (line.find("BINARY") != std::string::npos) return;
  } else if (ext != ".obj" && !(ext == ".stl" && line.rfind("solid", 0) == 0)) {
    return;
  }
  in.clear();
  in.seekg(0);
  int64_t line_no = 0;
  bool in_ply_header = ext == ".ply";
  while (std::getline(in, line)) {
    ++line_no;
    if (in_ply_header) {
      in_ply_header = line.rfind("end_header", 0) != 0;
      continue;
    }
    std::istringstream words(line);
    std::string w;
    words >> w;
    if (w.empty() || w[0] == '#') continue;
    if (ext == ".obj" && w != "v") continue;
    if (ext == ".stl" && w != "vertex") continue;
    if (ext == ".off" && line_no == 1) continue;
    do {
      std::string t = w;
      for (auto& c : t) c = char(std::tolower(static_cast<unsigned char>(c)));
      if (t.find("nan") != std::string::npos || t.find("inf") != std::string::npos) {
        std::ostringstream os;
        os << path << ":" << line_no << ": '" << w.substr(0, 40) << "' is not a finite number (a vertex "
           << "coordinate must be finite)";
        throw InputError(os.str());
      }
    } while (words >> w);
  }
}

}  // namespace

int64_t checkMeshFileBeforeRead(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": mesh file not found");
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot determine file size (" + ec.message() + ")");
  scanTextCoordinates(path);
  if (lowerExt(path) == ".off") {
    std::ifstream head(path, std::ios::binary);
    std::string first;
    std::getline(head, first);
    if (first.find("BINARY") == std::string::npos) checkOffFaces(path);
  }
  return int64_t(bytes);
}

void checkMeshCounts(const std::string& path, uint64_t vertices, uint64_t faces, int64_t file_bytes) {
  // The smallest encodings: a binary vertex of three 1-byte properties, a binary face of a
  // 1-byte count and three 1-byte indices.
  const double need = double(vertices) * 3 + double(faces) * 4;
  if (need > double(file_bytes)) {
    std::ostringstream os;
    os << path << ": the header declares " << vertices << " vertices and " << faces << " faces, more than the "
       << file_bytes << "-byte file can hold (at least " << uint64_t(need) << " bytes)";
    throw InputError(os.str());
  }
}

void checkFiniteVertex(const std::string& path, uint64_t vertex, double x, double y, double z) {
  if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) return;
  std::ostringstream os;
  os << path << ": vertex " << vertex << " is (" << x << ", " << y << ", " << z << "), expected finite coordinates";
  throw InputError(os.str());
}

void importMesh(TriMesh& m, const std::string& path) {
  const int64_t bytes = checkMeshFileBeforeRead(path);
  m.clear();
  CheckingImporter importer(m, path, bytes);
  // Vertices are read without requesting normals so files with broken normals still load.
  OpenMesh::IO::Options opt;
  const bool ok = OpenMesh::IO::IOManager().read(path, importer, opt);
  if (!importer.error().empty()) throw InputError(importer.error());
  if (!ok)
    throw InputError(path + ": could not read mesh (expected a PLY, OBJ, OFF or STL file)");
  // Some readers (binary PLY) write positions into the mesh directly, past the importer.
  for (const auto v : m.vertices()) {
    const auto& p = m.point(v);
    checkFiniteVertex(path, uint64_t(v.idx()), p[0], p[1], p[2]);
  }
  if (importer.declaredVertices() > m.n_vertices()) {
    std::ostringstream os;
    os << path << ": the header declares " << importer.declaredVertices() << " vertices, but the file holds "
       << m.n_vertices() << " (truncated?)";
    throw InputError(os.str());
  }
}

}  // namespace voxlab
