// The driver without MPI: every run is a single process.
#include "core/error.h"
#include "mpi/mpi_run.h"

namespace voxlab::driver::mpi {

bool built() { return false; }
void initIfLaunched(int*, char***) {}
void finalize() {}
int rank() { return 0; }
int size() { return 1; }
RunResult runOverRanks(const Config&, const RunOptions&) {
  throw InputError("this voxlab was built without MPI (install libopenmpi-dev and rebuild)");
}

}  // namespace voxlab::driver::mpi
