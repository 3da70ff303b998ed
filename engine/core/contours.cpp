#include "core/contours.h"

#include <algorithm>

namespace voxlab {

void ContourStack::normalise() {
  std::stable_sort(slices.begin(), slices.end(),
                   [](const ContourSlice& a, const ContourSlice& b) { return a.z < b.z; });
  std::vector<ContourSlice> merged;
  for (auto& s : slices) {
    if (!merged.empty() && merged.back().z == s.z) {
      for (auto& c : s.contours) merged.back().contours.push_back(std::move(c));
    } else {
      merged.push_back(std::move(s));
    }
  }
  slices = std::move(merged);
}

}  // namespace voxlab
