// Command-line front end of the driver, callable from tests.
#pragma once

#include <iosfwd>
#include <string>

namespace voxlab::driver {

/// Exit codes: 0 every point ok (compare: no drift); 1 some point failed (compare: drift); 2 config
/// or usage error (also: the run folder is held by another run, or an incomplete shard set to
/// merge); 3 results could not be written (disk full, read-only); 130 interrupted (SIGINT:
/// completed rows kept, --resume goes on).
int cliMain(int argc, char** argv, std::ostream& out, std::ostream& err);

/// `voxlab stages`: every registered stage by family, generated from the schemas.
std::string stagesListing();
/// `voxlab describe NAME`: the stage's doc, ports, parameter table and result columns.
std::string describeStage(const std::string& name);

}  // namespace voxlab::driver
