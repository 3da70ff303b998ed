// Reports made from runs.csv: the per-point summary (median/min/max/MAD of timings), the
// speed-vs-accuracy chart with its Pareto front, and Markdown tables beside published values.
#pragma once

#include <string>
#include <vector>

#include "config.h"
#include "chart.h"
#include "csv.h"

namespace voxlab::driver {

/// @brief One row per sweep point: timing statistics over the ok repetitions; counters and
/// metrics of the first ok repetition (they are deterministic).
CsvTable summarise(const Config& c, const CsvTable& runs);

/// Summary column that holds a runs-level column's value (timings: their median).
std::string summaryColumnFor(const std::string& run_column);

/// @brief One number format for a whole table column: integers when every value is one, else
/// fixed notation with three significant figures on the smallest non-zero magnitude, or
/// exponent form when that would need more than 6 decimals or the column spans more than 10^7.
struct NumberFormat {
  bool scientific = false;
  int decimals = 0;
  std::string format(double v) const;  ///< "–" for NaN
};
NumberFormat columnFormat(const std::vector<double>& values);
/// @brief The format of a column of given numbers (published values): the fewest decimals (at
/// most 6) that show every value as it was given, e.g. {28.6, 0.75, 113.2} -> 2 decimals.
NumberFormat givenDigitsFormat(const std::vector<double>& values);

/// @brief Where and when a run folder's rows were measured, from its resolved.yaml (cpu,
/// threads, revision) and the `started` times of runs.csv; "unknown" for what is missing, "date
/// not recorded" for rows without `started`.
struct RunProvenance {
  std::string machine, date, revision;
  /// "Measured on <machine>, <date>; revision <revision>."
  std::string sentence() const;
};
RunProvenance runProvenance(const std::string& dir);

/// @brief Markdown: published beside ours, with ratios to each row's baseline; one table per
/// row unit, one number format per column, ± MAD on timings measured over repetitions.
/// @param provenance a sentence naming the machine and date (RunProvenance::sentence)
std::string renderTable(const Config& c, const TableConfig& t, const CsvTable& summary,
                        const std::string& provenance = "");

double median(std::vector<double> v);

/// @brief The one number format of tables and reports: integers (and anything from 10^4 up)
/// as integers, others in fixed notation to 4 significant figures (0.06782, 0.00027), exponent
/// form only below 10^-9 or from 10^15.
std::string readableNumber(double v);

/// Text split into lines of at most `width` characters (UTF-8 code points) at spaces.
std::vector<std::string> wrapText(const std::string& text, size_t width);

/// @brief Contact sheet of a table: `<dir>/<table>_sheet.png` tiling the image of every row
/// (images/<point>_<dataset>_<step>.png of the summary row it matches, the step being its
/// column's label) as thumbnails of `thumb` pixels with the row labels (DejaVu Sans through
/// OIIO; unlabelled when no font is found), in row order. Rows without an image are left out.
/// @return false (and writes nothing) when no row has an image
bool writeContactSheet(const Config& c, const TableConfig& t, const CsvTable& summary, const std::string& dir,
                       int thumb = 200);

}  // namespace voxlab::driver
