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

/// Longest message kept in a CSV cell or printed for one error.
constexpr size_t kMaxMessageBytes = 400;

/// @brief A message cut to kMaxMessageBytes: its head and tail kept, the middle replaced by
/// " [... N bytes elided ...] ", so a corrupt input cannot turn one error into megabytes.
inline std::string capMessage(const std::string& msg, size_t max = kMaxMessageBytes) {
  if (msg.size() <= max) return msg;
  const size_t tail = max / 4, head = max - tail;
  // Cut on UTF-8 character boundaries (never inside a multi-byte sequence).
  size_t h = head, t = msg.size() - tail;
  while (h > 0 && (static_cast<unsigned char>(msg[h]) & 0xC0) == 0x80) --h;
  while (t < msg.size() && (static_cast<unsigned char>(msg[t]) & 0xC0) == 0x80) ++t;
  return msg.substr(0, h) + " [... " + std::to_string(t - h) + " bytes elided ...] " + msg.substr(t);
}

}  // namespace voxlab
