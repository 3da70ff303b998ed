// Progress of long loops: the loops that check cancellation (core/cancel.h) tick a ProgressTask
// once per unit of parallel work; a sink installed by the driver (only when stderr is a terminal)
// receives the task's name and its completed fraction, at most once per interval. With no sink a
// tick is one relaxed atomic load, so engine code ticks unconditionally.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <utility>

namespace voxlab {

/// Receives (context + task name, fraction in [0, 1]); fractions of one task arrive increasing.
using ProgressSink = std::function<void(const std::string& what, double fraction)>;

namespace progress_internal {

struct State {
  std::atomic<bool> enabled{false};
  std::mutex mutex;  // guards everything below
  ProgressSink sink;
  std::chrono::steady_clock::duration interval{};
  std::string context;  // e.g. "point 3 · step vox"
};

inline State& state() {
  static State s;
  return s;
}

}  // namespace progress_internal

/// Installs the sink (empty: progress off). `min_interval_s` spaces the reports of a task (0:
/// every tick reports, for tests).
inline void setProgressSink(ProgressSink sink, double min_interval_s = 0.25) {
  auto& s = progress_internal::state();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.sink = std::move(sink);
  s.interval =
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(min_interval_s));
  s.enabled.store(bool(s.sink), std::memory_order_release);
}

/// Names what runs now (the driver: the point and the step), prefixed to every report.
inline void setProgressContext(std::string context) {
  auto& s = progress_internal::state();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.context = std::move(context);
}

/// One long loop of `total` units. tick() is safe from any thread.
class ProgressTask {
 public:
  ProgressTask(const char* name, uint64_t total) : name_(name), total_(total) {}
  ProgressTask(const ProgressTask&) = delete;
  ProgressTask& operator=(const ProgressTask&) = delete;

  void tick(uint64_t units = 1) {
    auto& s = progress_internal::state();
    if (!s.enabled.load(std::memory_order_relaxed) || total_ == 0) return;
    const uint64_t done = done_.fetch_add(units, std::memory_order_relaxed) + units;
    const auto now = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(s.mutex, std::try_to_lock);  // a busy reporter skips, never waits
    if (!lock.owns_lock() || !s.sink) return;
    if (reported_ && now - last_ < s.interval) return;
    // Under the lock: the fraction reported is the largest seen so far, so reports increase.
    const double f = std::min(1.0, double(done) / double(total_));
    if (reported_ && f <= fraction_) return;
    fraction_ = f;
    last_ = now;
    reported_ = true;
    s.sink((s.context.empty() ? std::string() : s.context + " ") + name_, f);
  }

 private:
  const char* name_;
  uint64_t total_;
  std::atomic<uint64_t> done_{0};
  // Guarded by the state's mutex.
  std::chrono::steady_clock::time_point last_{};
  double fraction_ = 0;
  bool reported_ = false;
};

/// The terminal sink: one line rewritten in place ("\r", erased to its end), e.g.
/// "[progress] p0003 vox state 42%".
inline void printProgressLine(const std::string& what, double fraction) {
  std::fprintf(stderr, "\r\033[K[progress] %s %3.0f%%", what.c_str(), 100.0 * fraction);
  std::fflush(stderr);
}

/// Installs printProgressLine while alive when `on` (the driver passes "stderr is a terminal");
/// clears the line and removes the sink at the end.
class TerminalProgress {
 public:
  explicit TerminalProgress(bool on) : on_(on) {
    if (on_) setProgressSink(printProgressLine);
  }
  ~TerminalProgress() {
    if (!on_) return;
    setProgressSink({});
    setProgressContext({});
    std::fprintf(stderr, "\r\033[K");
  }
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

 private:
  bool on_;
};

}  // namespace voxlab
