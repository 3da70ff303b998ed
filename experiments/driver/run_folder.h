// The run folder: one writer at a time, and never a folder that holds something else.
#pragma once

#include <string>

namespace voxlab::driver {

/// @brief An exclusive lock on a run folder for the lifetime of the object (flock on
/// <dir>/.voxlab.lock, which records the holder's pid and host). Throws InputError when another
/// run holds it, or when `dir` is a non-empty folder that is not a voxlab run (it would mix
/// results into foreign files); IoError when the folder cannot be created.
class RunFolderLock {
 public:
  explicit RunFolderLock(const std::string& dir);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_ = -1;
};

/// This machine's host name ("unknown" if it has none).
std::string hostName();

}  // namespace voxlab::driver
