// RT Structure Set loading: contour.rtstruct's reader (engine/contour/rtstruct.cpp) on the
// clinical-size test structure set of rtstruct_writer.h (ten ROIs, one empty, one of 52,000
// points). A plain program, one measurement per run, so a script can alternate rounds:
//
//   build/bin/bench_rtstruct FILE [ROI]
//     writes FILE first when it does not exist; reads ROI (default "Body", the 52,000-point one)
//     and prints the wall time of readRtStruct (the whole file is parsed for any ROI), contours
//     and points.
//
// experiments/bench/rtstruct.sh runs the rounds; results/bench/RESULTS_rtstruct.md.
#include <cstdio>
#include <filesystem>
#include <string>

#include "contour/rtstruct.h"
#include "core/stage.h"  // Timer
#include "rtstruct_writer.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s FILE [ROI]\n", argv[0]);
    return 2;
  }
  const std::string path = argv[1], roi = argc == 3 ? argv[2] : "Body";
  if (!std::filesystem::exists(path)) {
    std::string err;
    if (!voxlab::bench::writeTestRtStruct(path, &err)) {
      std::fprintf(stderr, "cannot write %s: %s\n", path.c_str(), err.c_str());
      return 1;
    }
  }
  voxlab::Timer t;
  const voxlab::ContourStack s = voxlab::contour::readRtStruct(path, roi, nullptr);
  const double ms = t.ms();
  std::printf("roi=%s load_ms=%.1f slices=%zu contours=%zu points=%zu\n", roi.c_str(), ms, s.slices.size(),
              s.numContours(), s.numPoints());
  return 0;
}
