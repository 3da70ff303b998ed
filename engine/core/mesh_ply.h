// PLY headers and text PLY bodies, read by our own parser.
//
// OpenMesh's ASCII PLY reader takes each list count on trust and reads the body as one stream of
// numbers: a count that a shifted or damaged line turns into a coordinate makes it read on and
// allocate until memory runs out. Text PLY is therefore parsed here, token by token against the
// header's elements, with every count checked as it is read and nothing reserved from the file's
// claims beyond what the file's size allows. Binary PLY still goes through OpenMesh, after the
// same header check.
#pragma once

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace voxlab {

struct PlyProperty {
  std::string name;
  bool list = false;
  std::string count_type;  ///< list properties: the type of the count
  std::string type;        ///< the scalar type, or the type of a list's items
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  std::string format;  ///< "ascii", "binary_little_endian" or "binary_big_endian"
  std::vector<PlyElement> elements;
  int64_t end_line = 0;  ///< line number of end_header (1-based)
};

/// Reads the magic word "ply" from the start of `in` (after any whitespace, without regard to
/// case, as OpenMesh does) and the rest of its line. @throws InputError when it is not there.
void readPlyMagic(std::istream& in, const std::string& path);

/// @brief Parses a PLY header from `in`, positioned just after the magic line, up to and
/// including end_header, holding it to the PLY grammar: one format line (version 1.0) before
/// the elements, element counts below 2^32, known property types, properties only inside an
/// element. @throws InputError "<path>:<line>: <what> in the PLY header".
PlyHeader readPlyHeader(std::istream& in, const std::string& path);

/// The vertices and polygons of a text PLY body, as stored.
struct PlyTextMesh {
  Mesh mesh;           ///< positions and fan-triangulated polygons (no normals yet)
  uint64_t faces = 0;  ///< polygons as stored
};

/// @brief Reads the body of a text PLY file whose header is `header`, from `body` (the bytes
/// after end_header's line). Vertices come from the x, y, z properties of element "vertex",
/// polygons from the list property vertex_indices (or vertex_index) of element "face"; other
/// elements and properties are read and skipped. @throws InputError naming the line and the
/// element of the first problem: a missing or malformed number, a list count larger than what
/// follows, a face naming a vertex the file does not have, numbers left over after the last
/// element, a non-finite coordinate.
PlyTextMesh readTextPlyBody(const std::string& body, const PlyHeader& header, const std::string& path);

}  // namespace voxlab
