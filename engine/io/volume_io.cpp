// Extension-based dispatch to the NRRD, NIfTI and OpenVDB readers.
#include "io/volume_io.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/error.h"
#include "io/nifti_reader.h"
#include "io/nrrd_reader.h"
#include "io/vdb_io.h"

namespace voxlab::io {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

AnyVolume readVolume(const std::string& path, const ReadOptions& opt) {
  std::string name = std::filesystem::path(path).filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (endsWith(name, ".nrrd") || endsWith(name, ".nhdr")) return readNrrd(path, opt);
  if (endsWith(name, ".nii") || endsWith(name, ".nii.gz")) return readNifti(path, opt);
  if (endsWith(name, ".vdb")) {
    AnyVolume vol = readVdb(path);
    handleNonFinite(vol, opt, path);
    return vol;
  }
  const std::string ext = std::filesystem::path(path).extension().string();
  throw InputError(path + ": unknown volume format " +
                   (ext.empty() ? std::string("(no file extension)") : "'" + ext + "'") +
                   " (supported: .nrrd, .nhdr, .nii, .nii.gz, .vdb; raw data needs readRaw with dimensions and type)");
}

}  // namespace voxlab::io
