#include "run_folder.h"

#include <filesystem>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "core/error.h"
#include "csv.h"

namespace fs = std::filesystem;

namespace voxlab::driver {

namespace {
const char* kLockName = ".voxlab.lock";

bool hasRunMark(const fs::path& dir) {
  std::error_code ec;
  for (const char* mark : {kLockName, "runs.csv", "resolved.yaml"})
    if (fs::exists(dir / mark, ec)) return true;
  return false;
}

/// A folder voxlab may write into: new, empty, one it wrote before, or one that holds only
/// run folders (the shards of the run merged into it, e.g. shard-0-of-3/).
bool isRunFolder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec) || fs::is_empty(dir, ec) || hasRunMark(dir)) return true;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (!e.is_directory() || !hasRunMark(e.path())) return false;
  return !ec;
}
}  // namespace

std::string hostName() {
  char buf[256] = {0};
  if (::gethostname(buf, sizeof buf - 1) != 0 || !buf[0]) return "unknown";
  return buf;
}

RunFolderLock::RunFolderLock(const std::string& dir) {
  if (!isRunFolder(dir))
    throw InputError(dir +
                     ": not empty and not a voxlab run folder (no runs.csv or resolved.yaml): "
                     "choose another --out");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir + ": cannot create the run folder: " + ec.message());
  const std::string path = (fs::path(dir) / kLockName).string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw IoError(path + ": cannot create the lock file");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char holder[128] = {0};
    ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    fd_ = -1;
    std::string who = n > 0 ? std::string(holder, size_t(n)) : "another process";
    while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
    throw InputError(dir + ": another voxlab run (" + who +
                     ") is writing this folder: wait for it or choose another --out");
  }
  const std::string me = "pid " + std::to_string(::getpid()) + " on " + hostName() + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != ssize_t(me.size())) {
    // The lock is held either way; the holder's name is only a courtesy to the one refused.
  }
}

RunFolderLock::~RunFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

}  // namespace voxlab::driver
