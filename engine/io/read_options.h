// Options shared by all volume readers (non-finite voxel policy) and the helper that applies
// them: scan a float volume for NaN/Inf and either reject it with a message naming the file and
// the first offending voxel, or replace every such voxel by a chosen value.
#pragma once

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <variant>

#include "core/error.h"
#include "core/volume.h"

namespace voxlab::io {

/// @brief Reader options common to every format.
struct ReadOptions {
  /// What to do with NaN / ±Inf voxels in float data: `error` (default) rejects the file,
  /// `replace` substitutes `replacement`.
  enum class NonFinite { error, replace } non_finite = NonFinite::error;
  /// Value written over NaN / ±Inf voxels when `non_finite == replace`.
  double replacement = 0.0;
};

/// @brief Applies the non-finite policy of @p opt to a float volume.
/// @param vol   volume to check (modified in place when replacing)
/// @param opt   policy: error or replace
/// @param file  name of the input used in the error message
/// @return number of voxels replaced (0 when the data is finite)
/// @throws InputError e.g. "hydrogen.nrrd: voxel (3, 4, 5) is NaN (set non_finite: replace to
///         substitute a value)" for the first NaN/Inf voxel in memory order when the policy is
///         `error`.
inline int64_t handleNonFinite(Volume<float>& vol, const ReadOptions& opt, const std::string& file) {
  float* d = vol.data();
  const size_t n = vol.size();
  int64_t replaced = 0;
  const float repl = float(opt.replacement);
  if (opt.non_finite == ReadOptions::NonFinite::replace && !std::isfinite(repl)) {
    std::ostringstream os;
    os << file << ": non_finite: replace needs a finite replacement value, got " << opt.replacement;
    throw InputError(os.str());
  }
  for (size_t idx = 0; idx < n; ++idx) {
    if (std::isfinite(d[idx])) continue;
    if (opt.non_finite == ReadOptions::NonFinite::error) {
      const int64_t nx = vol.nx(), ny = vol.ny();
      const int64_t i = int64_t(idx) % nx, j = (int64_t(idx) / nx) % ny, k = int64_t(idx) / (nx * ny);
      const char* what = std::isnan(d[idx]) ? "NaN" : (d[idx] > 0 ? "+Inf" : "-Inf");
      std::ostringstream os;
      os << file << ": voxel (" << i << ", " << j << ", " << k << ") is " << what
         << " (set non_finite: replace to substitute a value)";
      throw InputError(os.str());
    }
    d[idx] = repl;
    ++replaced;
  }
  return replaced;
}

/// @brief Same as the float overload for any volume; integer volumes cannot hold NaN/Inf and
/// are left untouched.
/// @param vol   volume to check
/// @param opt   policy: error or replace
/// @param file  name of the input used in the error message
/// @return number of voxels replaced
inline int64_t handleNonFinite(AnyVolume& vol, const ReadOptions& opt, const std::string& file) {
  if (auto* f = std::get_if<Volume<float>>(&vol)) return handleNonFinite(*f, opt, file);
  return 0;
}

}  // namespace voxlab::io
