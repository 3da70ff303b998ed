// One sweep over the ranks of an MPI job (`mpirun -n N voxlab run CONFIG`). Rank 0 holds the
// run folder: it hands out whole build groups, largest estimated cost first, to whichever rank
// asks next (itself included, on a second thread), and writes every row and output file that
// the ranks send back, so the folder equals a single-process run's and needs no shared file
// system. Configs and input data must be readable on every node. No mpi.h here: the rest of the
// driver builds the same with or without MPI.
#pragma once

#include <cstdlib>

#include "runner.h"

namespace voxlab::driver::mpi {

/// Whether an MPI launcher started this process (OpenMPI, PMI-2 and PMIx set these).
inline bool launchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}
/// Whether this voxlab was built with MPI (CMake option VOXLAB_WITH_MPI).
bool built();
/// Initialises MPI when the process was started by an MPI launcher (mpirun, srun); a voxlab
/// started by hand stays a single process and never touches MPI.
void initIfLaunched(int* argc, char*** argv);
void finalize();
int rank();  ///< 0 outside MPI
int size();  ///< 1 outside MPI
/// The sweep over every rank; on ranks other than 0 returns an empty result.
RunResult runOverRanks(const Config& c, const RunOptions& opts);

}  // namespace voxlab::driver::mpi
