// Errors are exceptions whose message names the input and what was expected (design habit 7).
#pragma once

#include <stdexcept>
#include <string>

namespace voxlab {

/// @brief Bad input data or parameters: a file of the wrong size, an unsupported encoding,
/// NaN voxels, an unknown option. The message is complete and user-facing, e.g.
/// "CThead.7: expected 131072 bytes for 256×256 uint16, found 65536".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace voxlab
