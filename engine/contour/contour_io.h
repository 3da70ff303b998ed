// The plain contour-stack text format (".contours", documented in the README) and the check of
// the thesis's only input requirement on contours (§6.9): closed and non-self-intersecting.
//
//   # comments start with '#' (anywhere on a line); blank lines are ignored
//   voxlab-contours 1            first non-comment line: magic and version
//   name <free text>             optional: the stack's name
//   slice <z>                    starts a slice; slices in any order, equal z merge
//   contour [open] [<label>]     starts a contour of the current slice (closed unless 'open')
//   <x> <y>                      one point per line, world units
//   end                          ends the contour
#pragma once

#include <string>

#include "core/contours.h"

namespace voxlab::contour {

/// @brief Reads a contour file. Contours keep their orientation and start point; a repeated
/// closing point (last == first) of a closed contour is dropped; the stack is normalised
/// (slices sorted by z, equal z merged). A contour's name is its label, or "file:line" of its
/// `contour` line when it has none. Errors throw InputError "file:line:col: expected …".
ContourStack readContourFile(const std::string& path);
/// Parses the text of a contour file; `path` is only used in messages and contour names.
ContourStack parseContours(const std::string& text, const std::string& path);

/// @brief Writes `stack` in the contour format (numbers in shortest round-trip form, so reading
/// it back gives exactly the same coordinates), atomically: a temporary file renamed into place.
/// A name's '#', CR and LF become spaces (they cannot be represented on one line).
void writeContourFile(const ContourStack& stack, const std::string& path);
std::string formatContours(const ContourStack& stack);

/// @brief The thesis's input requirement (§6.9). Throws InputError naming the slice (index and
/// z) and the contour (index and name) for: an open contour; fewer than 3 distinct points; zero
/// area; a contour crossing itself or two contours of one slice crossing each other. A crossing
/// is transversal: two edges crossing at interior points, a vertex inside another edge with its
/// neighbours on opposite sides, or two passes through one exact point whose four directions
/// alternate. Touching (a shared point or edge, a vertex on an edge) and keyholes (two collinear
/// edges overlapping in opposite directions) are accepted; so is a crossing that runs along a
/// collinear overlap before leaving on the other side (not detected). Per slice a sort-and-sweep
/// over the edges' x intervals plus a sort of the vertices: O(n log n + overlapping pairs).
void validateContours(const ContourStack& stack);

}  // namespace voxlab::contour
