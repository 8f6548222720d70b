#include "plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <set>

#include "cipher/render/svg.hpp"

namespace bench {

namespace {

using cipher::escapeXml;

constexpr double kWidth = 720.0;
constexpr double kHeight = 440.0;
constexpr double kLeft = 80.0;
constexpr double kTop = 44.0;
constexpr double kRight = kWidth - 190.0;  // the legend lives to the right of the plot area
constexpr double kBottom = kHeight - 62.0;

constexpr std::array<const char*, 10> kColours = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                                  "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr int kMarkerShapes = 7;

std::string tickLabel(double value) {
  if (std::abs(value) < 1e-12) return "0";
  return fmt::format("{:g}", value);
}

/// About `target` round tick values (1, 2 or 5 times a power of ten) covering [lo, hi].
std::vector<double> niceTicks(double lo, double hi, int target) {
  const double span = hi - lo;
  if (!(span > 0.0)) return {lo};
  const double raw = span / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step) {
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  }
  return ticks;
}

struct Axis {
  double lo = 0.0;
  double hi = 1.0;
  bool log = false;
  double pixelLo = 0.0;  // pixel of `lo`
  double pixelHi = 1.0;  // pixel of `hi`

  double toPixel(double v) const {
    const double a = log ? std::log10(lo) : lo;
    const double b = log ? std::log10(hi) : hi;
    const double x = log ? std::log10(v) : v;
    return pixelLo + (x - a) / (b - a) * (pixelHi - pixelLo);
  }
};

std::string marker(int shape, double x, double y, const char* colour) {
  const double s = 4.5;
  switch (shape % kMarkerShapes) {
    case 0:
      return fmt::format(R"(<circle cx="{:.2f}" cy="{:.2f}" r="{:.2f}" fill="{}"/>)", x, y, s, colour);
    case 1:
      return fmt::format(R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" fill="{}"/>)",
                         x - s * 0.85, y - s * 0.85, s * 1.7, s * 1.7, colour);
    case 2:
      return fmt::format(R"(<polygon points="{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}" fill="{}"/>)", x,
                         y - s * 1.15, x + s, y + s * 0.75, x - s, y + s * 0.75, colour);
    case 3:
      return fmt::format(
          R"(<polygon points="{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}" fill="{}"/>)", x,
          y - s * 1.2, x + s, y, x, y + s * 1.2, x - s, y, colour);
    case 4:
      return fmt::format(R"(<polygon points="{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}" fill="{}"/>)", x,
                         y + s * 1.15, x + s, y - s * 0.75, x - s, y - s * 0.75, colour);
    case 5:
      return fmt::format(
          R"(<path d="M{:.2f},{:.2f}L{:.2f},{:.2f}M{:.2f},{:.2f}L{:.2f},{:.2f}" stroke="{}" stroke-width="2.2"/>)",
          x - s, y - s, x + s, y + s, x - s, y + s, x + s, y - s, colour);
    default:
      return fmt::format(
          R"(<path d="M{:.2f},{:.2f}L{:.2f},{:.2f}M{:.2f},{:.2f}L{:.2f},{:.2f}" stroke="{}" stroke-width="2.2"/>)",
          x - s * 1.2, y, x + s * 1.2, y, x, y - s * 1.2, x, y + s * 1.2, colour);
  }
}

/// The axes of a plot and their ticks (minor ones on a log y axis only).
struct Frame {
  Axis x;
  Axis y;
  std::vector<double> xTicks;
  std::vector<double> yTicks;
  std::vector<double> yMinorTicks;

  double clampY(double v) const { return std::min(std::max(v, y.lo), y.hi); }
};

/// Whether a point is drawn: finite, and positive on a log y axis.
bool drawn(const PlotSpec& spec, double x, double y) {
  return std::isfinite(x) && std::isfinite(y) && !(spec.logY && !(y > 0.0));
}

/// The x axis over the data's x values, padded 5 % (1 for a single value): every value a tick
/// when there are at most 12, else round ticks.
void setXAxis(const std::set<double>& xs, Frame& frame) {
  Axis& xAxis = frame.x;
  std::vector<double>& xTicks = frame.xTicks;
  xAxis.pixelLo = kLeft;
  xAxis.pixelHi = kRight;
  if (xs.empty()) {
    xAxis.lo = 0.0;
    xAxis.hi = 1.0;
    xTicks = {0.0, 1.0};
  } else {
    const double lo = *xs.begin();
    const double hi = *xs.rbegin();
    const double pad = hi > lo ? 0.05 * (hi - lo) : 1.0;
    xAxis.lo = lo - pad;
    xAxis.hi = hi + pad;
    if (xs.size() <= 12) {
      xTicks.assign(xs.begin(), xs.end());
    } else {
      for (const double t : niceTicks(lo, hi, 8)) {
        if (t >= xAxis.lo && t <= xAxis.hi) xTicks.push_back(t);
      }
    }
  }
}

/// The y axis over the data's y values (and the reference line): whole decades on a log axis
/// (at most nine, minor ticks between), else round ticks within the spec's fixed range or around
/// the data.
void setYAxis(const PlotSpec& spec, const std::vector<double>& ys, Frame& frame) {
  Axis& yAxis = frame.y;
  std::vector<double>& yTicks = frame.yTicks;
  std::vector<double>& yMinorTicks = frame.yMinorTicks;
  yAxis.log = spec.logY;
  yAxis.pixelLo = kBottom;
  yAxis.pixelHi = kTop;
  if (spec.logY) {
    double lo = ys.empty() ? 0.1 : *std::min_element(ys.begin(), ys.end());
    double hi = ys.empty() ? 10.0 : *std::max_element(ys.begin(), ys.end());
    int kLo = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    int kHi = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    if (kHi <= kLo) kHi = kLo + 1;
    kLo = std::max(kLo, kHi - 9);  // at most nine decades; smaller values sit on the axis
    yAxis.lo = std::pow(10.0, kLo);
    yAxis.hi = std::pow(10.0, kHi);
    for (int k = kLo; k <= kHi; ++k) {
      yTicks.push_back(std::pow(10.0, k));
      if (k < kHi) {
        for (int m = 2; m <= 9; ++m) yMinorTicks.push_back(m * std::pow(10.0, k));
      }
    }
  } else {
    double lo = spec.yMin ? *spec.yMin : (ys.empty() ? 0.0 : *std::min_element(ys.begin(), ys.end()));
    double hi = spec.yMax ? *spec.yMax : (ys.empty() ? 1.0 : *std::max_element(ys.begin(), ys.end()));
    if (!(hi > lo)) hi = lo + 1.0;
    yTicks = niceTicks(lo, hi, 5);
    if (!spec.yMin) lo = std::min(lo, yTicks.front());
    if (!spec.yMax) hi = std::max(hi, yTicks.back());
    const double pad = spec.yMin && spec.yMax ? 0.03 * (hi - lo) : 0.0;  // room for markers at the ends
    yAxis.lo = lo - pad;
    yAxis.hi = hi + pad;
  }
}

/// The axes for the series' drawn points and the reference line.
Frame frameFor(const PlotSpec& spec, const std::vector<Series>& series) {
  // Data ranges.
  std::set<double> xs;
  std::vector<double> ys;
  for (const Series& s : series) {
    for (const auto& [x, y] : s.points) {
      if (!drawn(spec, x, y)) continue;
      xs.insert(x);
      ys.push_back(y);
    }
  }
  if (spec.hline && (!spec.logY || spec.hline->first > 0.0)) ys.push_back(spec.hline->first);
  Frame frame;
  setXAxis(xs, frame);
  setYAxis(spec, ys, frame);
  return frame;
}

/// The <svg> element's start, the white background and the title.
void writeHeader(std::string& out, const PlotSpec& spec) {
  auto it = std::back_inserter(out);
  fmt::format_to(it,
                 R"(<svg xmlns="http://www.w3.org/2000/svg" width="{0}" height="{1}" viewBox="0 0 {0} {1}" )"
                 R"(font-family="Helvetica, Arial, sans-serif" font-size="12">)"
                 "\n",
                 kWidth, kHeight);
  fmt::format_to(it,
                 R"(<rect x="0" y="0" width="{}" height="{}" fill="white"/>)"
                 "\n",
                 kWidth, kHeight);
  fmt::format_to(it,
                 R"(<text x="{:.1f}" y="24" text-anchor="middle" font-size="15" font-weight="bold">{}</text>)"
                 "\n",
                 (kLeft + kRight) / 2.0, escapeXml(spec.title));
}

/// The light grid lines: minor and major y ticks, x ticks.
void writeGrid(std::string& out, const Frame& frame) {
  auto it = std::back_inserter(out);
  const Axis& xAxis = frame.x;
  const Axis& yAxis = frame.y;
  for (const double t : frame.yMinorTicks) {
    const double y = yAxis.toPixel(t);
    fmt::format_to(it,
                   R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke="#f0f0f0"/>)"
                   "\n",
                   kLeft, y, kRight, y);
  }
  for (const double t : frame.yTicks) {
    const double y = yAxis.toPixel(t);
    fmt::format_to(it,
                   R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke="#dcdcdc"/>)"
                   "\n",
                   kLeft, y, kRight, y);
  }
  for (const double t : frame.xTicks) {
    const double x = xAxis.toPixel(t);
    fmt::format_to(it,
                   R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke="#dcdcdc"/>)"
                   "\n",
                   x, kTop, x, kBottom);
  }
}

/// The dashed reference line with its label (when the spec has one that the y axis can show).
void writeReferenceLine(std::string& out, const PlotSpec& spec, const Frame& frame) {
  auto it = std::back_inserter(out);
  if (spec.hline && (!spec.logY || spec.hline->first > 0.0)) {
    const double y = frame.y.toPixel(frame.clampY(spec.hline->first));
    fmt::format_to(
        it,
        R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke="#555555" stroke-width="1.2" )"
        R"(stroke-dasharray="6,4"/>)"
        "\n",
        kLeft, y, kRight, y);
    fmt::format_to(it,
                   R"(<text x="{:.2f}" y="{:.2f}" text-anchor="end" fill="#555555" font-size="11">{}</text>)"
                   "\n",
                   kRight - 4.0, y < kTop + 16.0 ? y + 13.0 : y - 4.0, escapeXml(spec.hline->second));
  }
}

/// Each series' drawn points sorted by x: a line, then its markers on top.
void writeSeries(std::string& out, const PlotSpec& spec, const std::vector<Series>& series,
                 const Frame& frame) {
  auto it = std::back_inserter(out);
  const Axis& xAxis = frame.x;
  const Axis& yAxis = frame.y;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const char* colour = kColours[i % kColours.size()];
    std::vector<std::pair<double, double>> points;
    for (const auto& p : series[i].points) {
      if (!drawn(spec, p.first, p.second)) continue;
      points.push_back(p);
    }
    std::sort(points.begin(), points.end());
    if (points.empty()) continue;
    std::string polyline;
    for (const auto& [x, y] : points) {
      polyline += fmt::format("{:.2f},{:.2f} ", xAxis.toPixel(x), yAxis.toPixel(frame.clampY(y)));
    }
    polyline.pop_back();
    fmt::format_to(
        it,
        R"(<polyline points="{}" fill="none" stroke="{}" stroke-width="1.8" stroke-linejoin="round"/>)"
        "\n",
        polyline, colour);
    for (const auto& [x, y] : points) {
      fmt::format_to(it, "{}\n",
                     marker(static_cast<int>(i), xAxis.toPixel(x), yAxis.toPixel(frame.clampY(y)), colour));
    }
  }
}

/// The frame around the plot area, the ticks on the axes and their labels.
void writeTicks(std::string& out, const PlotSpec& spec, const Frame& frame) {
  auto it = std::back_inserter(out);
  const Axis& xAxis = frame.x;
  const Axis& yAxis = frame.y;
  fmt::format_to(it,
                 R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" fill="none" stroke="black"/>)"
                 "\n",
                 kLeft, kTop, kRight - kLeft, kBottom - kTop);
  for (const double t : frame.xTicks) {
    const double x = xAxis.toPixel(t);
    fmt::format_to(it,
                   R"(<line x1="{0:.2f}" y1="{1:.2f}" x2="{0:.2f}" y2="{2:.2f}" stroke="black"/>)"
                   "\n",
                   x, kBottom, kBottom + 5.0);
    fmt::format_to(it,
                   R"(<text x="{:.2f}" y="{:.2f}" text-anchor="middle">{}</text>)"
                   "\n",
                   x, kBottom + 19.0, tickLabel(t));
  }
  for (const double t : frame.yMinorTicks) {
    const double y = yAxis.toPixel(t);
    fmt::format_to(it,
                   R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke="black"/>)"
                   "\n",
                   kLeft - 3.0, y, kLeft, y);
  }
  for (const double t : frame.yTicks) {
    const double y = yAxis.toPixel(t);
    fmt::format_to(it,
                   R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke="black"/>)"
                   "\n",
                   kLeft - 6.0, y, kLeft, y);
    fmt::format_to(it,
                   R"(<text x="{:.2f}" y="{:.2f}" text-anchor="end">{}{}</text>)"
                   "\n",
                   kLeft - 9.0, y + 4.0, tickLabel(t), escapeXml(spec.yUnitSuffix));
  }
}

/// The x axis label under the plot and the y axis label along its left side.
void writeAxisLabels(std::string& out, const PlotSpec& spec) {
  auto it = std::back_inserter(out);
  fmt::format_to(it,
                 R"(<text x="{:.2f}" y="{:.2f}" text-anchor="middle" font-size="13">{}</text>)"
                 "\n",
                 (kLeft + kRight) / 2.0, kBottom + 44.0, escapeXml(spec.xLabel));
  const double yMid = (kTop + kBottom) / 2.0;
  fmt::format_to(it,
                 R"(<text x="{0:.2f}" y="{1:.2f}" text-anchor="middle" font-size="13" )"
                 R"svg(transform="rotate(-90 {0:.2f} {1:.2f})">{2}</text>)svg"
                 "\n",
                 20.0, yMid, escapeXml(spec.yLabel));
}

/// The legend to the right of the plot area: each series' line, marker and name.
void writeLegend(std::string& out, const std::vector<Series>& series) {
  auto it = std::back_inserter(out);
  const double legendX = kRight + 18.0;
  const double legendHeight = 14.0 + 20.0 * static_cast<double>(series.size());
  fmt::format_to(
      it,
      R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" fill="white" stroke="#999999"/>)"
      "\n",
      legendX - 8.0, kTop, kWidth - legendX - 4.0, legendHeight);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const char* colour = kColours[i % kColours.size()];
    const double y = kTop + 17.0 + 20.0 * static_cast<double>(i);
    fmt::format_to(it,
                   R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke="{}" stroke-width="1.8"/>)"
                   "\n",
                   legendX, y, legendX + 28.0, y, colour);
    fmt::format_to(it, "{}\n", marker(static_cast<int>(i), legendX + 14.0, y, colour));
    fmt::format_to(it,
                   R"(<text x="{:.2f}" y="{:.2f}">{}</text>)"
                   "\n",
                   legendX + 36.0, y + 4.0, escapeXml(series[i].name));
  }
}

}  // namespace

std::string renderLinePlot(const PlotSpec& spec, const std::vector<Series>& series) {
  const Frame frame = frameFor(spec, series);
  std::string out;
  writeHeader(out, spec);
  writeGrid(out, frame);
  writeReferenceLine(out, spec, frame);
  writeSeries(out, spec, series, frame);  // lines, then markers on top
  writeTicks(out, spec, frame);
  writeAxisLabels(out, spec);
  writeLegend(out, series);
  out += "</svg>\n";
  return out;
}

}  // namespace bench
