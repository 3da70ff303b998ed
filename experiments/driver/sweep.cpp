#include "sweep.h"

#include <cstdio>

#include "config.h"

namespace voxlab::driver {

std::string SweepPoint::id() const {
  char buf[32];
  std::snprintf(buf, sizeof buf, "p%0*zu", id_width, index);
  return buf;
}

const ParamValue* SweepPoint::value(const std::string& key) const {
  for (const auto& [k, v] : values)
    if (k == key) return &v;
  return nullptr;
}

Params paramsAt(const StepConfig& s, const SweepPoint& p, bool current) {
  Params out = s.params;
  for (const auto& [key, value] : p.values) {
    auto dot = key.find('.');
    const std::string target = key.substr(0, dot);
    if (target == s.label || (current && target == "dataset")) out.set(key.substr(dot + 1), value);
  }
  return out;
}

namespace {
/// The odometer step over the axes' positions, last axis fastest; false after the last point.
template <class Axes>
bool advance(std::vector<size_t>& idx, const Axes& axes) {
  for (size_t a = axes.size(); a > 0; --a) {
    if (++idx[a - 1] < axes[a - 1].size()) return true;
    idx[a - 1] = 0;
  }
  return false;
}
}  // namespace

std::vector<SweepPoint> expandSweep(const Config& c) {
  // Each axis is a list of assignments; zip is one axis whose entries assign several keys.
  using Assign = std::vector<std::pair<std::string, ParamValue>>;
  std::vector<std::vector<Assign>> axes;
  bool dataset_swept = false;
  for (const Axis* a : c.axes()) dataset_swept |= a->key == "dataset";
  if (!dataset_swept) {
    std::vector<Assign> ds;
    for (const auto& d : c.datasets) ds.push_back({{"dataset", ParamValue(d.name)}});
    axes.push_back(ds);
  }
  for (const auto& a : c.grid) {
    std::vector<Assign> ax;
    for (const auto& v : a.values) ax.push_back({{a.key, v}});
    axes.push_back(ax);
  }
  for (const auto& group : c.zips) {
    size_t n = 1;
    for (const auto& a : group) n = std::max(n, a.values.size());
    std::vector<Assign> ax(n);
    for (size_t i = 0; i < n; ++i)
      for (const auto& a : group) ax[i].push_back({a.key, a.values.size() == 1 ? a.values[0] : a.values[i]});
    axes.push_back(ax);
  }
  std::vector<SweepPoint> out;
  std::vector<size_t> idx(axes.size(), 0);
  for (bool more = true; more;) {
    SweepPoint p;
    p.index = out.size();
    for (size_t a = 0; a < axes.size(); ++a)
      for (const auto& [k, v] : axes[a][idx[a]]) {
        if (k == "dataset") p.dataset = std::get<std::string>(v);
        else p.values.push_back({k, v});
      }
    out.push_back(std::move(p));
    more = advance(idx, axes);
  }
  int width = 4;
  for (size_t n = out.size() - 1; n >= 10000; n /= 10) ++width;
  for (auto& p : out) p.id_width = width;
  return out;
}

}  // namespace voxlab::driver
