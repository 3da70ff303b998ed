// `voxlab --version`: what this binary is — version, the git revision it was built from
// (stamped at build time), compiler and the libraries it was compiled against.
#pragma once

#include <string>

namespace voxlab::driver {

std::string versionText();
/// The revision compiled into the binary ("unknown" outside a git checkout).
std::string builtRevision();

}  // namespace voxlab::driver
