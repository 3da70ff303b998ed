#include "version.h"

#include <CLI/Version.hpp>
#include <OpenImageIO/oiioversion.h>
#include <OpenMesh/Core/System/config.h>
#include <embree3/rtcore_config.h>
#include <fmt/core.h>
#include <oneapi/tbb/version.h>
#include <openvdb/version.h>
#if __has_include(<dcmtk/config/osconfig.h>)
#include <dcmtk/config/osconfig.h>
#endif

#include <sstream>

#include "runner.h"
#include "voxlab_revision.h"

namespace voxlab::driver {

std::string builtRevision() { return VOXLAB_REVISION; }

std::string versionText() {
  std::ostringstream o;
  o << "voxlab " << VOXLAB_VERSION << "\n";
  o << "revision  " << VOXLAB_REVISION << " (at build time)\n";
  o << "compiler  " << compilerId() << ", C++" << (__cplusplus / 100 % 100) << "\n";
  o << "libraries Embree " << RTC_VERSION_STRING << ", OpenVDB " << OPENVDB_LIBRARY_VERSION_STRING << ", OpenMesh "
    << (OM_VERSION >> 16) << "." << ((OM_VERSION >> 8) & 0xff) << ", OpenImageIO " << OIIO_VERSION_STRING << ", oneTBB "
    << TBB_VERSION_MAJOR << "." << TBB_VERSION_MINOR << ", yaml-cpp " << VOXLAB_YAML_CPP_VERSION << ", fmt "
    << FMT_VERSION / 10000 << "." << FMT_VERSION / 100 % 100 << "." << FMT_VERSION % 100 << ", CLI11 " << CLI11_VERSION;
#ifdef PACKAGE_VERSION
  o << ", DCMTK " << PACKAGE_VERSION;
#endif
  o << "\n";
  return o.str();
}

}  // namespace voxlab::driver
