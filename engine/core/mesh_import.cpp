#include "core/mesh_import.h"

#include <cmath>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>
#include <sstream>
#include <system_error>

#include "core/error.h"
#include "core/mesh_ply.h"

namespace voxlab {

namespace {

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
    throw InputError(path + ":" + std::to_string(line_no) + ": " + why +
                     " (a text OFF file: 'OFF', 'nv nf ne', "
                     "one 'x y z' line per vertex, then the faces)");
  };
  if (!next()) return;
  if (w[0] != "OFF")
    bad("'" + w[0].substr(0, 24) + "' is not the plain OFF keyword (COFF, NOFF and other variants are not read)");
  std::vector<std::string> counts(w.begin() + 1, w.end());  // "OFF nv nf ne" on one line
  if (counts.empty()) {
    if (!next()) return;
    counts = w;
  }
  auto isCount = [](const std::string& t) {
    return !t.empty() && t.find_first_not_of("0123456789") == std::string::npos;
  };
  if (counts.size() != 3 || !isCount(counts[0]) || !isCount(counts[1]) || !isCount(counts[2]))
    bad("expected the three counts 'nv nf ne'");
  const int64_t nv = std::atoll(counts[0].c_str()), nf = std::atoll(counts[1].c_str());
  for (int64_t v = 0; v < nv; ++v) {
    if (!next()) return;  // the vertex count against the file: checkMeshCounts
    if (w.size() != 3) bad("vertex " + std::to_string(v) + " has " + std::to_string(w.size()) + " numbers, not 3");
    for (const std::string& t : w) {  // whole numbers only: a stream read stops inside "0q"
      char* end = nullptr;
      std::strtod(t.c_str(), &end);
      if (end != t.c_str() + t.size())
        bad("vertex " + std::to_string(v) + ": '" + t.substr(0, 24) + "' is not a number");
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
  const std::string ext = meshFileExtension(path);
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line)) return;
  if (ext == ".ply") {
    // Text PLY is read by our own parser, which checks its numbers as it reads them; binary PLY
    // goes to OpenMesh, whose header loop never ends on a header that does not, so it is checked.
    in.clear();
    in.seekg(0);
    readPlyMagic(in, path);
    readPlyHeader(in, path);
    return;
  } else if (ext == ".off") {
    if (line.find("BINARY") != std::string::npos) return;
  } else if (!(ext == ".stl" && line.rfind("solid", 0) == 0)) {  // OBJ: our parser checks its numbers
    return;
  }
  in.clear();
  in.seekg(0);
  int64_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream words(line);
    std::string w;
    words >> w;
    if (w.empty() || w[0] == '#') continue;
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

std::string meshFileExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (auto& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

int64_t checkMeshFileBeforeRead(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": mesh file not found");
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot determine file size (" + ec.message() + ")");
  scanTextCoordinates(path);
  if (meshFileExtension(path) == ".off") {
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

}  // namespace voxlab
