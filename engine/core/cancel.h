// Cooperative cancellation of long stages: the driver's SIGINT handler raises the request and
// every long loop (per slab, tile or block of work) checks it, so an interrupted point ends
// as failed ("interrupted") within moments instead of running to the end.
#pragma once

#include <atomic>
#include <stdexcept>

namespace voxlab {

/// Thrown by checkCancelled(); the driver records the point as failed with this message.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

/// The process-wide request flag (async-signal-safe to set: a lock-free atomic).
inline std::atomic<bool>& cancelRequest() {
  static std::atomic<bool> flag{false};
  return flag;
}

/// Throws Interrupted when cancellation was requested. Cheap (one relaxed load): call it once
/// per unit of parallel work. Inside a TBB loop the exception cancels the loop and is rethrown
/// by the calling thread.
inline void checkCancelled() {
  if (cancelRequest().load(std::memory_order_relaxed)) throw Interrupted();
}

}  // namespace voxlab
