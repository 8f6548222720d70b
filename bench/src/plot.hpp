#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace bench {

/// One line of a plot: a name for the legend and (x, y) points (drawn sorted by x).
struct Series {
  std::string name;
  std::vector<std::pair<double, double>> points;
};

struct PlotSpec {
  std::string title;
  std::string xLabel;
  std::string yLabel;
  bool logY = false;
  std::optional<double> yMin;  ///< fixed range (linear axes); computed from the data when empty
  std::optional<double> yMax;
  std::string yUnitSuffix;                              ///< appended to y tick labels, e.g. "%"
  std::optional<std::pair<double, std::string>> hline;  ///< dashed reference line and its label
};

/// A stand-alone SVG line plot in the style of a paper figure: one line with markers per series
/// (colour and marker shape per series), axes with ticks, tick labels and axis labels, a light
/// grid, a legend to the right, log-scale y axes with decades and minor ticks.
std::string renderLinePlot(const PlotSpec& spec, const std::vector<Series>& series);

/// Text escaped for SVG/XML content and attribute values.
std::string xmlEscape(const std::string& text);

}  // namespace bench
