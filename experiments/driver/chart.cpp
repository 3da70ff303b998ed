#include "chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "columns.h"
#include "core/params.h"
#include "report.h"

namespace voxlab::driver {

namespace {

std::string num(double v) { return formatValue(ParamValue(v)); }

bool parseNum(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(out);
}

std::string quote(const std::string& s) {
  std::string o;
  for (char ch : s) {
    if (ch == '"' || ch == '\\') o += '\\';
    o += ch;
  }
  return "\"" + o + "\"";
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

/// Default comparable group: the dataset and every axis that changes the dataset (its size,
/// resolution, …): times and errors of different inputs are not on one front.
std::vector<std::string> paretoKeys(const Config& c, const ChartConfig& ch) {
  if (!ch.pareto_by.empty()) return ch.pareto_by;
  std::vector<std::string> keys = {"dataset"};
  for (const Axis* a : c.axes())
    if (a->key != "dataset" && (a->target_is_dataset || a->current_dataset)) keys.push_back(a->key);
  return keys;
}

/// Error bar ends of a summary timing cell (min/max, or median ± MAD); none for other columns.
void errorBar(const CsvTable& s, size_t row, const std::string& run_col, const std::string& mode, double v, double& lo,
              double& hi) {
  lo = hi = v;
  if (mode == "none" || !isTimingColumn(run_col)) return;
  double a, b;
  if (mode == "mad") {
    if (parseNum(s.cell(row, timingStatColumn(run_col, "mad")), a)) lo = v - a, hi = v + a;
  } else if (parseNum(s.cell(row, timingStatColumn(run_col, "min")), a) &&
             parseNum(s.cell(row, timingStatColumn(run_col, "max")), b)) {
    lo = a, hi = b;
  }
}

/// The y-axis label: the columns' common label, else their common unit.
std::string commonLabel(const Config& c, const std::vector<std::string>& cols, const std::string& fallback) {
  auto strip = [](std::string l) {
    const size_t p = l.find(": ");
    return p == std::string::npos ? l : l.substr(p + 2);
  };
  if (cols.size() == 1) return columnLabel(c, cols[0]);
  const std::string first = strip(columnLabel(c, cols[0]));
  bool same = true, same_unit = true;
  for (const auto& col : cols) {
    same &= strip(columnLabel(c, col)) == first;
    same_unit &= columnUnit(col) == columnUnit(cols[0]);
  }
  if (same) return first;
  const std::string unit = columnUnit(cols[0]);
  return same_unit && !unit.empty() ? fallback + " (" + unit + ")" : fallback;
}

/// Legend name of y column k without a configured label: when every y column is the same
/// measurement of a different step, the step ("mc (iso.marching_cubes)"), else the column.
std::string seriesName(const Config& c, const std::vector<std::string>& ycols, size_t k) {
  auto tail = [](const std::string& col) { return col.substr(col.find('.') + 1); };
  for (const auto& y : ycols)
    if (tail(y) != tail(ycols[k]) || y.find('.') == std::string::npos) return ycols[k];
  const std::string label = ycols[k].substr(0, ycols[k].find('.'));
  const StepConfig* s = c.step(label);
  return s && s->stage != label ? label + " (" + s->stage + ")" : label;
}

}  // namespace

const std::vector<std::string>& seriesColours() {
  static const std::vector<std::string> c = {"#332288", "#CC6677", "#117733", "#DDCC77", "#88CCEE", "#882255",
                                             "#44AA99", "#999933", "#AA4499", "#0072B2", "#E69F00", "#000000"};
  return c;
}

std::vector<size_t> paretoFront(const std::vector<ChartPoint>& pts) {
  std::vector<size_t> idx(pts.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(),
            [&](size_t a, size_t b) { return pts[a].x != pts[b].x ? pts[a].x < pts[b].x : pts[a].y < pts[b].y; });
  std::vector<size_t> front;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i : idx)
    if (pts[i].y < best) {
      best = pts[i].y;
      front.push_back(i);
    }
  return front;
}

std::vector<ChartPoint> chartPoints(const Config& c, const ChartConfig& ch, const CsvTable& summary) {
  std::vector<ChartPoint> pts;
  const bool multi = ch.ys.size() > 1;
  const bool paired = !ch.xs.empty() && ch.xs.size() == ch.ys.size() && multi;
  std::vector<std::string> ycols = multi ? ch.ys : std::vector<std::string>{ch.y}, xcols, names;
  for (size_t k = 0; k < ycols.size(); ++k) {
    xcols.push_back(paired ? ch.xs[k] : ch.x);
    names.push_back(multi ? (k < ch.labels.size() && !ch.labels[k].empty() ? ch.labels[k] : seriesName(c, ycols, k))
                          : "");
  }
  const auto group_keys = paretoKeys(c, ch);
  for (size_t i = 0; i < summary.rows.size(); ++i) {
    bool keep = true;
    for (const auto& [k, want] : ch.where)
      if (summary.cell(i, summaryColumnFor(k)) != want) keep = false;
    if (!keep) continue;
    std::string group;
    for (const auto& k : group_keys) group += (group.empty() ? "" : ", ") + summary.cell(i, summaryColumnFor(k));
    for (size_t k = 0; k < ycols.size(); ++k) {
      ChartPoint p;
      if (!parseNum(summary.cell(i, summaryColumnFor(xcols[k])), p.x) ||
          !parseNum(summary.cell(i, summaryColumnFor(ycols[k])), p.y))
        continue;
      p.series = multi ? names[k] : summary.cell(i, summaryColumnFor(ch.series));
      p.label = summary.cell(i, "point");
      p.group = group;
      p.facet = ch.facet.empty() ? "" : summary.cell(i, summaryColumnFor(ch.facet));
      errorBar(summary, i, xcols[k], ch.error_bars, p.x, p.xlo, p.xhi);
      errorBar(summary, i, ycols[k], ch.error_bars, p.y, p.ylo, p.yhi);
      p.x_zero = ch.logx && p.x <= 0;
      p.y_zero = ch.logy && p.y <= 0;
      pts.push_back(p);
    }
  }
  if (ch.lines)
    std::stable_sort(pts.begin(), pts.end(), [](const ChartPoint& a, const ChartPoint& b) { return a.x < b.x; });
  return pts;
}

void writeChart(const Config& c, const ChartConfig& ch, const CsvTable& summary, const std::string& dir) {
  std::vector<ChartPoint> pts = chartPoints(c, ch, summary);
  const bool multi = ch.ys.size() > 1;
  const bool paired = !ch.xs.empty() && ch.xs.size() == ch.ys.size() && multi;
  const bool pareto = !ch.lines && (!multi || paired);
  std::vector<std::string> series, facets;
  auto addUnique = [](std::vector<std::string>& v, const std::string& s) {
    if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
  };
  for (const auto& p : pts) {
    addUnique(series, p.series);
    addUnique(facets, p.facet);
  }
  if (facets.empty()) facets.push_back("");

  // Values <= 0 cannot sit on a log axis: they are drawn at half the smallest positive value,
  // ringed, and counted in a note instead of vanishing.
  double xfloor = std::numeric_limits<double>::infinity(), yfloor = xfloor;
  size_t x_zeros = 0, y_zeros = 0;
  for (const auto& p : pts) {
    if (p.x > 0) xfloor = std::min(xfloor, p.x);
    if (p.y > 0) yfloor = std::min(yfloor, p.y);
  }
  xfloor = std::isfinite(xfloor) ? xfloor / 2 : 1;
  yfloor = std::isfinite(yfloor) ? yfloor / 2 : 1;
  for (auto& p : pts) {
    if (p.x_zero) p.x = p.xlo = p.xhi = xfloor, ++x_zeros;
    if (p.y_zero) p.y = p.ylo = p.yhi = yfloor, ++y_zeros;
    if (ch.logx) p.xlo = p.xlo > 0 ? p.xlo : p.x;
    if (ch.logy) p.ylo = p.ylo > 0 ? p.ylo : p.y;
  }
  bool xerr = false, yerr = false;
  for (const auto& p : pts) {
    xerr |= p.xlo != p.xhi;
    yerr |= p.ylo != p.yhi;
  }

  // Data blocks: per facet, each series, the ringed zeros, then one front per Pareto group.
  std::ostringstream dat;
  dat << "# " << ch.x << " " << (multi ? "y" : ch.y) << " x_low x_high y_low y_high point\n";
  int block = 0;
  struct Panel {
    std::vector<std::pair<size_t, int>> series_blocks;  // series index, block
    int zeros = -1;
    std::vector<std::pair<int, std::string>> fronts;  // block, colour
  };
  std::vector<Panel> panels(facets.size());
  auto line = [&](const ChartPoint& p) {
    dat << num(p.x) << " " << num(p.y) << " " << num(p.xlo) << " " << num(p.xhi) << " " << num(p.ylo) << " "
        << num(p.yhi) << " " << p.label << "\n";
  };
  for (size_t f = 0; f < facets.size(); ++f) {
    for (size_t s = 0; s < series.size(); ++s) {
      bool any = false;
      for (const auto& p : pts)
        if (p.facet == facets[f] && p.series == series[s]) {
          if (!any) dat << "# facet " << facets[f] << " series " << series[s] << "\n";
          any = true;
          line(p);
        }
      if (any) {
        dat << "\n\n";
        panels[f].series_blocks.push_back({s, block++});
      }
    }
    bool zeros = false;
    for (const auto& p : pts)
      if (p.facet == facets[f] && (p.x_zero || p.y_zero)) {
        if (!zeros) dat << "# facet " << facets[f] << " values <= 0 on a log axis\n";
        zeros = true;
        line(p);
      }
    if (zeros) {
      dat << "\n\n";
      panels[f].zeros = block++;
    }
    if (!pareto) continue;
    std::vector<std::string> groups;
    for (const auto& p : pts)
      if (p.facet == facets[f]) addUnique(groups, p.group);
    for (const auto& g : groups) {
      std::vector<ChartPoint> sub;
      for (const auto& p : pts)
        if (p.facet == facets[f] && p.group == g) sub.push_back(p);  // zeros at their floor: still the best
      if (sub.size() < 2) continue;                                  // a lone point is no front
      const auto front = paretoFront(sub);
      if (front.size() < 2) continue;  // one point dominating its group: nothing to draw
      dat << "# facet " << facets[f] << " pareto front of " << g << "\n";
      std::string colour = "#444444";  // a front within one series takes its colour
      bool one_series = true;
      for (size_t i : front) {
        line(sub[i]);
        one_series &= sub[i].series == sub[front[0]].series;
      }
      if (one_series) {
        const size_t s = size_t(std::find(series.begin(), series.end(), sub[front[0]].series) - series.begin());
        colour = seriesColours()[s % seriesColours().size()];
      }
      dat << "\n\n";
      panels[f].fronts.push_back({block++, colour});
    }
  }
  const std::string base = ch.name.empty() ? "chart" : ch.name;
  writeFileAtomic(dir + "/" + base + ".dat", dat.str());

  // Labels from the schema docs with units; titles wrapped to the figure width.
  const int ncols = int(std::min<size_t>(facets.size(), 3)),
            nrows = int((facets.size() + size_t(ncols) - 1) / size_t(ncols));
  const int W = facets.size() == 1 ? 1000 : 520 * ncols + 160, H = facets.size() == 1 ? 640 : 420 * nrows + 80;
  std::vector<std::string> xcols = paired ? ch.xs : std::vector<std::string>{ch.x};
  std::string xlabel = commonLabel(c, xcols, paired ? "time" : "x") + (ch.logx ? ", log scale" : "");
  std::string ylabel = commonLabel(c, multi ? ch.ys : std::vector<std::string>{ch.y}, paired ? "error" : "value") +
                       (ch.logy ? ", log scale" : "");
  std::string title = ch.title.empty() ? c.experiment + (pareto ? " — speed vs accuracy" : "") : ch.title;
  // centred over the plot area, which the key beside it narrows to about two thirds of the figure
  {  // gnuplot joins quoted pieces with '.'; "\n" inside double quotes is its newline
    std::vector<std::string> lines;
    for (const auto& l : wrapText(title, size_t(W / 15))) lines.push_back(quote(l));
    title = join(lines, ".\"\\n\".");
  }
  std::ostringstream gp;
  gp << "# " << (pareto ? "speed vs accuracy: " : "") << ch.x << " against " << (multi ? "several columns" : ch.y)
     << (multi ? "" : " per " + ch.series) << (ch.facet.empty() ? "" : ", one panel per " + ch.facet) << "\n";
  gp << "set xlabel " << quote(xlabel) << " noenhanced\nset ylabel " << quote(ylabel) << " noenhanced\n";
  if (ch.logx) gp << "set logscale x\n";
  if (ch.logy) gp << "set logscale y\n";
  gp << "set format x \"%g\"\nset format y \"%g\"\nset grid lc rgb '#dddddd'\nset border lc rgb '#555555'\n";
  gp << "set key outside right top noenhanced box lc rgb '#cccccc'" << (multi ? "" : " title " + quote(ch.series))
     << "\n";
  gp << "set errorbars small\nset pointsize 1.3\n";
  // the floor where values <= 0 are drawn is the axis' lower end
  if (x_zeros) gp << "set xrange [" << num(xfloor * 0.9) << ":*]\n";
  if (y_zeros) gp << "set yrange [" << num(yfloor * 0.9) << ":*]\n";
  std::vector<std::string> notes;
  if (x_zeros)
    notes.push_back(std::to_string(x_zeros) + " point(s) with x <= 0 drawn at the left edge (log axis), ringed");
  if (y_zeros)
    notes.push_back(std::to_string(y_zeros) + " point(s) with y <= 0 drawn at the bottom (log axis), ringed");
  bool any_front = false;
  for (const auto& pn : panels) any_front |= !pn.fronts.empty();
  if (any_front) notes.push_back("Pareto fronts per " + join(paretoKeys(c, ch), ", "));
  if (xerr || yerr)
    notes.push_back(std::string("bars: ") + (ch.error_bars == "mad" ? "median ± MAD" : "min–max") +
                    " over the repeats");
  if (!notes.empty())
    gp << "set bmargin 6\nset label 99 " << quote(join(notes, "; ")) << " at screen 0.01,0.02 font ',9' noenhanced\n";

  static const int kMarkers[] = {7, 5, 9, 11, 13, 15, 4, 6, 8, 10, 12, 14, 1, 2, 3};
  const std::string style = ch.lines ? (xerr && yerr ? "xyerrorlines"
                                        : xerr       ? "xerrorlines"
                                        : yerr       ? "yerrorlines"
                                                     : "linespoints")
                                     : (xerr && yerr ? "xyerrorbars"
                                        : xerr       ? "xerrorbars"
                                        : yerr       ? "yerrorbars"
                                                     : "points");
  const std::string cols = xerr && yerr ? "1:2:3:4:5:6" : xerr ? "1:2:3:4" : yerr ? "1:2:5:6" : "1:2";
  const std::string file = quote(base + ".dat");
  auto plotPanel = [&](const Panel& pn) {
    std::vector<std::string> parts;
    for (const auto& [s, b] : pn.series_blocks) {
      const std::string& colour = seriesColours()[s % seriesColours().size()];
      parts.push_back(file + " index " + std::to_string(b) + " using " + cols + " with " + style +
                      (ch.lines ? " lw 2" : "") + " lc rgb '" + colour + "' pt " +
                      std::to_string(kMarkers[s % std::size(kMarkers)]) + " title " + quote(series[s]));
    }
    if (pn.zeros >= 0)
      parts.push_back(file + " index " + std::to_string(pn.zeros) +
                      " using 1:2 with points pt 6 ps 2.6 lc rgb '#555555' title 'value <= 0 (log axis)'");
    for (const auto& [b, colour] : pn.fronts)
      parts.push_back(file + " index " + std::to_string(b) + " using 1:2 with steps lw 1.5 lc rgb '" + colour +
                      "' dt 2 notitle");
    if (!pn.fronts.empty())
      parts.push_back("NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'");
    return parts.empty() ? std::string("plot [1:10][0:1] NaN notitle") : "plot " + join(parts, ", \\\n  ");
  };
  std::ostringstream body;
  if (pts.empty()) {
    body << "set title " << title << " noenhanced\nset label 1 'no points with both values' at graph 0.3,0.5\n"
         << "plot [1:10][0:1] NaN notitle\n";
  } else if (facets.size() == 1) {
    body << "set title " << title << " noenhanced font ',13'\n" << plotPanel(panels[0]) << "\n";
  } else {
    body << "set multiplot layout " << nrows << "," << ncols << " title " << title << " noenhanced font ',13'\n";
    for (size_t f = 0; f < facets.size(); ++f)
      body << "set title " << quote(ch.facet + " = " + facets[f]) << " noenhanced\n" << plotPanel(panels[f]) << "\n";
    body << "unset multiplot\n";
  }
  gp << "set terminal pngcairo size " << W << "," << H << " noenhanced font 'DejaVu Sans,10'\nset output '" << base
     << ".png'\n"
     << body.str();
  gp << "set terminal svg size " << W << "," << H << " noenhanced font 'DejaVu Sans,10'\nset output '" << base
     << ".svg'\n"
     << body.str();
  writeFileAtomic(dir + "/" + base + ".gp", gp.str());
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    std::string cmd = "cd '" + dir + "' && gnuplot '" + base + ".gp' 2>'" + base + ".log'";
    if (std::system(cmd.c_str()) != 0)
      std::fprintf(stderr, "voxlab: warning: gnuplot failed (see %s/%s.log)\n", dir.c_str(), base.c_str());
    else std::filesystem::remove(dir + "/" + base + ".log");
  } else {
    std::fprintf(stderr, "voxlab: warning: gnuplot not found: wrote %s/%s.gp and .dat only\n", dir.c_str(),
                 base.c_str());
  }
}

}  // namespace voxlab::driver
