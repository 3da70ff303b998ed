// OBJ text read by our own parser.
//
// OpenMesh's OBJ reader aborts the whole process (a library assertion) on a face line none of
// whose words it can read as a vertex, and passes over numbers it cannot read without a word. OBJ
// is therefore parsed here, line by line: every vertex must be three finite numbers, every face
// must name vertices the file has already defined (1-based, or negative: relative to the last
// one), and the first problem is refused with its line.
#pragma once

#include <string>

#include "core/mesh_ply.h"

namespace voxlab {

/// @brief The vertices ("v x y z", further numbers ignored) and faces ("f a b c ...", each word
/// `v`, `v/t`, `v//n` or `v/t/n`) of OBJ text, as stored; polygons are fanned from their first
/// vertex, every other statement (vt, vn, g, o, s, usemtl, mtllib, l, comments) is skipped, and a
/// line ending in a backslash continues on the next. @throws InputError
/// "<path>:<line>: <what>" for a malformed or non-finite coordinate, a vertex with fewer than
/// three, a face with no vertices, or a face naming a vertex not yet defined.
TextMesh readTextObj(const std::string& text, const std::string& path);

}  // namespace voxlab
