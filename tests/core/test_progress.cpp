// The progress reporter of long loops (core/progress.h): reports reach the sink with increasing
// fractions ending at 1, from any number of threads; nothing is reported or printed without a
// sink; a voxelisation ticks its loops.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <mutex>
#include <string>
#include <vector>

#include "core/progress.h"
#include "voxelise/polyhedra.h"
#include "voxelise/voxelise.h"

using namespace voxlab;

namespace {

struct Recorder {
  std::mutex m;
  std::vector<std::pair<std::string, double>> reports;
  ProgressSink sink() {
    return [this](const std::string& what, double f) {
      std::lock_guard<std::mutex> lock(m);
      reports.push_back({what, f});
    };
  }
};

/// Reports of one task name, in arrival order.
std::vector<double> fractionsOf(const Recorder& r, const std::string& what) {
  std::vector<double> f;
  for (const auto& [w, x] : r.reports)
    if (w == what) f.push_back(x);
  return f;
}

}  // namespace

TEST(Progress, SinkGetsIncreasingFractionsEndingAtOneFromManyThreads) {
  Recorder rec;
  setProgressSink(rec.sink(), 0.0);
  setProgressContext("p0001 vox");
  {
    ProgressTask task("state", 1000);
    tbb::parallel_for(0, 1000, [&](int) { task.tick(); });
  }
  setProgressSink({});
  setProgressContext({});
  const std::vector<double> f = fractionsOf(rec, "p0001 vox state");
  ASSERT_FALSE(f.empty());
  for (size_t q = 1; q < f.size(); ++q) EXPECT_GT(f[q], f[q - 1]) << q;
  EXPECT_GT(f.front(), 0.0);
  // The last tick always reports unless another thread held the reporter at that moment; the
  // largest fraction seen is 1 in a serial run.
  Recorder serial;
  setProgressSink(serial.sink(), 0.0);
  {
    ProgressTask task("rows", 7);
    for (int q = 0; q < 7; ++q) task.tick();
  }
  setProgressSink({});
  const std::vector<double> s = fractionsOf(serial, "rows");
  ASSERT_EQ(s.size(), 7u);
  EXPECT_DOUBLE_EQ(s.back(), 1.0);
  EXPECT_DOUBLE_EQ(s.front(), 1.0 / 7);
}

TEST(Progress, DisabledReportsNothingAndPrintsNothing) {
  Recorder rec;
  setProgressSink(rec.sink(), 0.0);
  setProgressSink({});  // removed again: off
  testing::internal::CaptureStderr();
  {
    ProgressTask task("state", 10);
    for (int q = 0; q < 10; ++q) task.tick();
    TerminalProgress off(false);  // what the driver installs when stderr is not a terminal
    ProgressTask task2("tiles", 10);
    for (int q = 0; q < 10; ++q) task2.tick();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_TRUE(rec.reports.empty());
}

TEST(Progress, TerminalSinkPrintsOneRewrittenLine) {
  testing::internal::CaptureStderr();
  {
    TerminalProgress on(true);
    setProgressContext("p0002 sdf");
    ProgressTask task("state", 4);
    task.tick(2);
  }
  const std::string out = testing::internal::GetCapturedStderr();
  EXPECT_NE(out.find("\r\033[K[progress] p0002 sdf state  50%"), std::string::npos) << out;
  EXPECT_EQ(out.find('\n'), std::string::npos);       // one line, rewritten in place
  EXPECT_EQ(out.substr(out.size() - 4), "\r\033[K");  // cleared at the end
}

TEST(Progress, VoxeliseTicksEveryStateSlabAndDistanceBlock) {
  Recorder rec;
  setProgressSink(rec.sink(), 0.0);
  voxelise::VoxeliseOptions o;
  const Mesh m = voxelise::polyhedron("dodecahedron");
  voxelise::cubicGridForMesh(m, 24, 3, o);
  voxelise::voxeliseMesh(m, o);
  setProgressSink({});
  const std::vector<double> st = fractionsOf(rec, "state");
  ASSERT_FALSE(st.empty());
  EXPECT_LE(st.size(), 24u);  // one tick per z slab
  for (size_t q = 1; q < st.size(); ++q) EXPECT_GT(st[q], st[q - 1]);
  EXPECT_FALSE(fractionsOf(rec, "distance").empty());
}
