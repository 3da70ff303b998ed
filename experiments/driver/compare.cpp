#include "compare.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "columns.h"
#include "config.h"
#include "core/error.h"

namespace voxlab::driver {

namespace {

namespace fs = std::filesystem;

bool number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(out);
}

std::string fixed3(double v) {
  if (!std::isfinite(v)) return "";
  char b[48];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

/// One run directory: its summary, config and revision.
struct Run {
  std::string dir, revision;
  CsvTable summary;
  Config config;
};

Run loadRun(const std::string& dir) {
  Run r;
  r.dir = dir;
  if (!fs::exists(dir + "/summary.csv") || !fs::exists(dir + "/config.yaml"))
    throw InputError(dir + ": not a run directory (no summary.csv and config.yaml)");
  r.summary = readCsv(dir + "/summary.csv");
  Diagnostics diags;
  auto c = loadConfigText(readFile(dir + "/config.yaml"), dir + "/config.yaml", {}, diags);
  if (!c) throw InputError(dir + "/config.yaml: " + diags.str());
  r.config = std::move(*c);
  r.revision = "unknown";
  if (fs::exists(dir + "/resolved.yaml")) {
    YAML::Node y = YAML::LoadFile(dir + "/resolved.yaml");
    if (y["run"] && y["run"]["git_revision"]) r.revision = y["run"]["git_revision"].as<std::string>();
  }
  return r;
}

/// The point's identity: dataset and every swept key, "dataset=ct12 mc.threshold=400".
std::string pointKey(const CsvTable& t, size_t row, const std::vector<std::string>& axes) {
  std::string k;
  for (const auto& a : axes) k += (k.empty() ? "" : " ") + a + "=" + t.cell(row, a);
  return k;
}

std::map<std::string, size_t> indexByKey(const CsvTable& t, const std::vector<std::string>& axes) {
  std::map<std::string, size_t> out;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    std::string k = pointKey(t, i, axes);
    // A sweep may repeat a tuple; the n-th occurrence matches the n-th occurrence.
    for (int n = 2; out.count(k); ++n) k = pointKey(t, i, axes) + " #" + std::to_string(n);
    out[k] = i;
  }
  return out;
}

/// Declared tolerances of every step and source column of `c`, then the explicit overrides.
std::map<std::string, double> tolerances(const Config& c, const std::map<std::string, double>& overrides) {
  std::map<std::string, double> out;
  auto add = [&](const std::string& label, const StageInfo* info) {
    if (!info) return;
    for (const auto* cols : {&info->counters, &info->metrics})
      for (const auto& col : *cols)
        if (col.tolerance > 0) out[label + "." + col.name] = col.tolerance;
  };
  for (const auto& d : c.datasets) add("source", d.step.info);
  for (const auto& s : c.steps) add(s.label, s.info);
  for (const auto& [k, v] : overrides) out[k] = v;
  return out;
}

/// Columns whose values must agree: everything but the point index, the repetition count and
/// the timing statistics.
bool comparedColumn(const std::string& col) { return col != "point" && col != "repeats_ok" && !isTimingColumn(col); }

struct TimingStats {
  std::vector<double> ratios, spread_a, spread_b;
};

/// Relative MAD of a timing in one summary row (mad / median), NaN when unknown.
double relativeSpread(const CsvTable& t, size_t row, const std::string& base) {
  double med, mad, reps;
  if (!number(t.cell(row, "repeats_ok"), reps) || reps < 2) return std::nan("");  // one sample: no spread
  if (!number(t.cell(row, timingStatColumn(base, "median")), med) ||
      !number(t.cell(row, timingStatColumn(base, "mad")), mad) || med <= 0)
    return std::nan("");
  return mad / med;
}

double geomean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += std::log(x);
  return v.empty() ? std::nan("") : std::exp(s / double(v.size()));
}

std::string percent(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return "–";
  std::sort(v.begin(), v.end());
  char b[32];
  std::snprintf(b, sizeof b, "±%.1f%%", 100.0 * v[v.size() / 2]);
  return b;
}

std::string mdCell(std::string s) {
  for (size_t p = 0; (p = s.find('|', p)) != std::string::npos; p += 2) s.replace(p, 1, "\\|");
  return s.empty() ? "(empty)" : s;
}

}  // namespace

bool withinTolerance(double a, double b, double tol) {
  return std::fabs(a - b) <= tol * std::max(std::fabs(a), std::fabs(b));
}

CompareResult compareRuns(const std::string& dir_a, const std::string& dir_b, const CompareOptions& opts) {
  const Run A = loadRun(dir_a), B = loadRun(dir_b);
  std::vector<std::string> axes = {"dataset"};
  for (const auto& a : axisColumns(A.config)) axes.push_back(a);
  {
    auto ax = axisColumns(A.config), bx = axisColumns(B.config);
    std::sort(ax.begin(), ax.end());
    std::sort(bx.begin(), bx.end());
    if (ax != bx)
      throw InputError("compare: " + dir_a + " and " + dir_b + " sweep different axes: their points cannot be matched");
  }
  const auto tol = tolerances(B.config, opts.tolerances);
  const auto ia = indexByKey(A.summary, axes), ib = indexByKey(B.summary, axes);

  CompareResult res;
  res.csv.header = {"kind", "point", "column", "a", "b", "tolerance", "ratio", "ratio_low", "ratio_high", "verdict"};
  struct Drift {
    std::string point, column, a, b, tolerance;
  };
  std::vector<Drift> drifts;
  auto drift = [&](const std::string& kind, const std::string& point, const std::string& col, const std::string& a,
                   const std::string& b, const std::string& t, const std::string& verdict) {
    drifts.push_back({point, col, a, b, t.empty() ? verdict : t});
    res.csv.rows.push_back({kind, point, col, a, b, t, "", "", "", verdict});
  };

  // Columns: a removed column is drift, an added one (a new counter) only a note.
  std::vector<std::string> cols, added;
  for (const auto& h : A.summary.header)
    if (comparedColumn(h) && std::find(axes.begin(), axes.end(), h) == axes.end()) {
      if (B.summary.column(h) < 0) drift("column", "", h, "present", "absent", "", "removed");
      else cols.push_back(h);
    }
  for (const auto& h : B.summary.header)
    if (comparedColumn(h) && A.summary.column(h) < 0 && std::find(axes.begin(), axes.end(), h) == axes.end()) {
      added.push_back(h);
      res.csv.rows.push_back({"column", "", h, "absent", "present", "", "", "", "", "added"});
    }

  size_t compared = 0, tolerated = 0;
  std::map<std::string, TimingStats> timings;
  std::vector<std::string> timing_order;
  for (const auto& h : A.summary.header)
    if (h.size() > 10 && h.compare(h.size() - 10, 10, "_median_ms") == 0 && B.summary.column(h) >= 0)
      timing_order.push_back(h.substr(0, h.size() - 10) + "_ms");
  for (const auto& [key, ra] : ia) {
    auto it = ib.find(key);
    if (it == ib.end()) {
      drift("point", key, "", A.summary.cell(ra, "point"), "", "", "only in A");
      continue;
    }
    const size_t rb = it->second;
    ++res.matched;
    for (const auto& col : cols) {
      const std::string &a = A.summary.cell(ra, col), &b = B.summary.cell(rb, col);
      ++compared;
      if (a == b) continue;
      double x, y;
      auto t = tol.find(col);
      if (t != tol.end() && number(a, x) && number(b, y) && withinTolerance(x, y, t->second)) {
        ++tolerated;
        continue;
      }
      drift("value", key, col, a, b, t == tol.end() ? "" : fixed3(t->second), "differs");
    }
    for (const auto& base : timing_order) {
      double ma, mb, mina, maxa, minb, maxb;
      const auto& SA = A.summary;
      const auto& SB = B.summary;
      if (!number(SA.cell(ra, timingStatColumn(base, "median")), ma) ||
          !number(SB.cell(rb, timingStatColumn(base, "median")), mb) || ma <= 0 || mb <= 0)
        continue;
      const bool range = number(SA.cell(ra, timingStatColumn(base, "min")), mina) &&
                         number(SA.cell(ra, timingStatColumn(base, "max")), maxa) &&
                         number(SB.cell(rb, timingStatColumn(base, "min")), minb) &&
                         number(SB.cell(rb, timingStatColumn(base, "max")), maxb) && mina > 0 && maxa > 0;
      auto& ts = timings[base];
      ts.ratios.push_back(mb / ma);
      ts.spread_a.push_back(relativeSpread(SA, ra, base));
      ts.spread_b.push_back(relativeSpread(SB, rb, base));
      res.csv.rows.push_back({"timing", key, base, SA.cell(ra, timingStatColumn(base, "median")),
                              SB.cell(rb, timingStatColumn(base, "median")), "", fixed3(mb / ma),
                              range ? fixed3(minb / maxa) : "", range ? fixed3(maxb / mina) : "", ""});
    }
  }
  for (const auto& [key, rb] : ib)
    if (!ia.count(key)) drift("point", key, "", "", B.summary.cell(rb, "point"), "", "only in B");
  res.drifts = drifts.size();

  std::ostringstream md;
  md << "# voxlab compare: " << B.config.experiment << "\n\n";
  md << "- A: `" << dir_a << "` (revision " << A.revision << ")\n";
  md << "- B: `" << dir_b << "` (revision " << B.revision << ")\n\n";
  md << (res.drifts ? "**DRIFT: " + std::to_string(res.drifts) + " difference" + (res.drifts == 1 ? "" : "s") + "**"
                    : std::string("**No drift**"))
     << " — " << res.matched << " points matched by (" <<
      [&] {
        std::string s;
        for (const auto& a : axes) s += (s.empty() ? "" : ", ") + a;
        return s;
      }()
     << "), " << compared << " values compared, " << tolerated << " within a declared tolerance.\n";
  if (!added.empty()) {
    md << "\nNew columns in B (not compared):";
    for (const auto& a : added) md << " `" << a << "`";
    md << "\n";
  }
  if (!drifts.empty()) {
    md << "\n## Drift\n\n| point | column | A | B | tolerance / verdict |\n|---|---|---|---|---|\n";
    for (size_t i = 0; i < drifts.size() && i < opts.max_listed; ++i) {
      const auto& d = drifts[i];
      md << "| " << mdCell(d.point) << " | " << mdCell(d.column) << " | " << mdCell(d.a) << " | " << mdCell(d.b)
         << " | " << mdCell(d.tolerance) << " |\n";
    }
    if (drifts.size() > opts.max_listed)
      md << "\n… and " << drifts.size() - opts.max_listed << " more (the CSV lists every one).\n";
  }
  if (!timings.empty()) {
    md << "\n## Timings (B / A of the medians; informational)\n\n"
          "| timing | points | B/A geometric mean | B/A range over points | spread A (MAD) | spread B (MAD) |\n"
          "|---|---:|---:|---:|---:|---:|\n";
    for (const auto& base : timing_order) {
      auto it = timings.find(base);
      if (it == timings.end()) continue;
      const auto& r = it->second.ratios;
      md << "| " << base << " | " << r.size() << " | " << fixed3(geomean(r)) << " | "
         << fixed3(*std::min_element(r.begin(), r.end())) << "–" << fixed3(*std::max_element(r.begin(), r.end()))
         << " | " << percent(it->second.spread_a) << " | " << percent(it->second.spread_b) << " |\n";
    }
  }
  res.markdown = md.str();
  return res;
}

}  // namespace voxlab::driver
