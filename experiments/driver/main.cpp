// voxlab: the batch experiment driver. `voxlab run CONFIG…`, `voxlab check CONFIG…`,
// `voxlab stages`, `voxlab describe NAME`, `voxlab merge --out DIR SHARD…`; under mpirun one
// sweep runs over every rank.
#include <CLI/CLI.hpp>

#include <iostream>

#include "cli.h"
#include "mpi/mpi_run.h"

int main(int argc, char** argv) {
  using namespace voxlab::driver;
  if (mpi::launchedByMpi() && !mpi::built()) {
    std::cerr << "voxlab: error: started by an MPI launcher, but this voxlab was built without MPI: every rank "
                 "would run the whole sweep (install libopenmpi-dev and rebuild)\n";
    return 2;
  }
  mpi::initIfLaunched(&argc, &argv);
  const int status = cliMain(argc, argv, std::cout, std::cerr);
  mpi::finalize();
  return status;
}
