// Charts of a run as figures (gnuplot): labels with units from the column docs, a colour and a
// marker per series, facets, error bars, the Pareto front per comparable group, zeros on log
// axes shown and noted; PNG and SVG.
#pragma once

#include <string>
#include <vector>

#include "config.h"
#include "csv.h"

namespace voxlab::driver {

struct ChartPoint {
  double x, y;
  std::string series, label;
  std::string group = {};                     ///< Pareto group (same dataset and size): fronts never join groups
  std::string facet = {};                     ///< panel
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0;  ///< error bar ends (equal to x / y: none)
  bool x_zero = false, y_zero = false;        ///< value <= 0 drawn at the edge of a log axis
};

/// Indices of the points on the Pareto front (minimise x and y), ordered by x.
std::vector<size_t> paretoFront(const std::vector<ChartPoint>& pts);

/// The chart's points from the summary (one per row and y column), with groups, facets and
/// error bars filled in.
std::vector<ChartPoint> chartPoints(const Config& c, const ChartConfig& chart, const CsvTable& summary);

/// Colour-blind-safe palette (Paul Tol's muted scheme and three Okabe–Ito colours): 12 colours,
/// each series also gets its own marker.
const std::vector<std::string>& seriesColours();

/// Writes <name>.dat, <name>.gp and (when gnuplot is installed) <name>.png and <name>.svg.
void writeChart(const Config& c, const ChartConfig& chart, const CsvTable& summary, const std::string& dir);

}  // namespace voxlab::driver
