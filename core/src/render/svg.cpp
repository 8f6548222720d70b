#include "cipher/render/svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cipher/geometry/footprint.hpp"

namespace cipher {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMarginPx = 16.0;     ///< free space around the workspace
constexpr double kMinWidthPx = 320.0;  ///< so the title stays readable on tiny workspaces
constexpr double kTitlePx = 13.0;      ///< font sizes of the title and legend lines
constexpr double kLegendPx = 11.0;
constexpr std::size_t kMaxFrames = 400;  ///< animation samples per robot
constexpr double kGoldenAngleDeg = 137.50776405003785;

/// Appends formatted text to the buffer.
template <typename... Args>
void put(fmt::memory_buffer& out, fmt::format_string<Args...> format, Args&&... args) {
  fmt::format_to(std::back_inserter(out), format, std::forward<Args>(args)...);
}

/// A compact number: at most `decimals` decimals, trailing zeros dropped, never "-0", never
/// "nan"/"inf" (which would break the markup).
std::string num(double value, int decimals = 2) {
  if (!std::isfinite(value)) return "0";
  std::string text = fmt::format("{:.{}f}", value, decimals);
  if (text.find('.') != std::string::npos) {
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
  }
  if (text == "-0") text = "0";
  return text;
}

/// HSL (h in degrees, s and l in [0, 1]) to "#rrggbb".
std::string hslToHex(double h, double s, double l) {
  const double c = (1.0 - std::abs(2.0 * l - 1.0)) * s;
  const double hp = std::fmod(h, 360.0) / 60.0;
  const double x = c * (1.0 - std::abs(std::fmod(hp, 2.0) - 1.0));
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  if (hp < 1.0) {
    r = c, g = x;
  } else if (hp < 2.0) {
    r = x, g = c;
  } else if (hp < 3.0) {
    g = c, b = x;
  } else if (hp < 4.0) {
    g = x, b = c;
  } else if (hp < 5.0) {
    r = x, b = c;
  } else {
    r = c, b = x;
  }
  const double m = l - 0.5 * c;
  const auto channel = [m](double v) {
    return static_cast<int>(std::lround(std::clamp((v + m) * 255.0, 0.0, 255.0)));
  };
  return fmt::format("#{:02x}{:02x}{:02x}", channel(r), channel(g), channel(b));
}

/// A distinct colour per robot: hues step by the golden angle so neighbours differ strongly and
/// any number of robots spreads evenly; the lightness cycles too, so robots 32+ apart with
/// nearly the same hue still differ.
std::string robotColour(std::size_t index) {
  static constexpr std::array<double, 3> kLightness = {0.42, 0.30, 0.54};
  static constexpr std::array<double, 2> kSaturation = {0.80, 0.62};
  const double hue = std::fmod(static_cast<double>(index) * kGoldenAngleDeg + 10.0, 360.0);
  return hslToHex(hue, kSaturation[(index / 3) % kSaturation.size()], kLightness[index % kLightness.size()]);
}

/// World (metres, y up) to picture (pixels, y down).
class Frame {
 public:
  Frame(const Workspace& ws, double scale, double offsetX, double offsetY)
      : min_(ws.min), max_(ws.max), scale_(scale), offsetX_(offsetX), offsetY_(offsetY) {}

  double x(double wx) const { return offsetX_ + (wx - min_.x()) * scale_; }
  double y(double wy) const { return offsetY_ + (max_.y() - wy) * scale_; }
  double len(double metres) const { return metres * scale_; }
  double scale() const { return scale_; }

 private:
  Eigen::Vector2d min_;
  Eigen::Vector2d max_;
  double scale_;
  double offsetX_;
  double offsetY_;
};

double yawOf(const Robot& robot, const Eigen::VectorXd& state) {
  const int index = robot.type != nullptr ? robot.type->yawIndex : -1;
  if (index < 0 || index >= state.size()) return 0.0;
  return state[index];
}

bool hasYaw(const Robot& robot, const Eigen::VectorXd& state) {
  return robot.type != nullptr && robot.type->yawIndex >= 0 && robot.type->yawIndex < state.size();
}

/// A "nice" grid spacing (1, 2 or 5 times a power of ten metres) at least `minPx` pixels wide.
double gridStep(double scale, double minPx) {
  const double metres = minPx / scale;
  const double power = std::pow(10.0, std::floor(std::log10(metres)));
  for (double factor : {1.0, 2.0, 5.0, 10.0}) {
    if (factor * power >= metres) return factor * power;
  }
  return 10.0 * power;
}

void drawGrid(fmt::memory_buffer& out, const Workspace& ws, const Frame& f) {
  const double step = gridStep(f.scale(), 40.0);
  if (!std::isfinite(step) || step <= 0.0) return;
  fmt::memory_buffer d;
  for (double gx = std::ceil(ws.min.x() / step) * step; gx < ws.max.x() - 1e-9; gx += step) {
    if (gx <= ws.min.x() + 1e-9) continue;
    put(d, "M{} {}V{}", num(f.x(gx)), num(f.y(ws.max.y())), num(f.y(ws.min.y())));
  }
  for (double gy = std::ceil(ws.min.y() / step) * step; gy < ws.max.y() - 1e-9; gy += step) {
    if (gy <= ws.min.y() + 1e-9) continue;
    put(d, "M{} {}H{}", num(f.x(ws.min.x())), num(f.y(gy)), num(f.x(ws.max.x())));
  }
  if (d.size() == 0) return;
  put(out, "<path class=\"grid\" d=\"{}\" fill=\"none\" stroke=\"#e2e2dc\" stroke-width=\"1\"/>\n",
      fmt::to_string(d));
}

/// The footprint of `robot` at `state`, every body of it (a box along the yaw, a disk, a
/// trailer). `style` is the presentation attributes.
void drawFootprint(fmt::memory_buffer& out, const char* cls, std::size_t index, const Robot& robot,
                   const Eigen::VectorXd& state, const Frame& f, std::string_view style) {
  if (robot.type == nullptr || state.size() < 2) return;
  for (const geometry::Body& body : geometry::footprintAt(*robot.type, state)) {
    const double cx = f.x(body.centre.x());
    const double cy = f.y(body.centre.y());
    if (body.isBox) {
      // World yaw is counter-clockwise with y up; in the picture (y down) that is a clockwise turn.
      const double yaw = std::atan2(body.box.axes(1, 0), body.box.axes(0, 0));
      const double length = 2.0 * body.box.halfExtents.x();
      const double width = 2.0 * body.box.halfExtents.y();
      put(out,
          "<rect class=\"{}\" data-robot=\"{}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" "
          "transform=\"translate({} {}) rotate({})\" {}/>\n",
          cls, index, num(-0.5 * f.len(length)), num(-0.5 * f.len(width)), num(f.len(length)),
          num(f.len(width)), num(cx), num(cy), num(-yaw * 180.0 / kPi), style);
    } else {
      put(out, "<circle class=\"{}\" data-robot=\"{}\" cx=\"{}\" cy=\"{}\" r=\"{}\" {}/>\n", cls, index,
          num(cx), num(cy), num(std::max(f.len(body.radius), 1.0)), style);
    }
  }
}

/// A short line from the centre in the heading direction, so the start and goal yaw are visible.
void drawHeading(fmt::memory_buffer& out, const Robot& robot, const Eigen::VectorXd& state, const Frame& f,
                 std::string_view colour, bool dashed) {
  if (!hasYaw(robot, state)) return;
  const double yaw = yawOf(robot, state);
  const double r = std::max(f.len(robot.radius()), 3.0);
  const double x0 = f.x(state[0]);
  const double y0 = f.y(state[1]);
  put(out,
      "<line class=\"heading\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"1.2\" "
      "stroke-linecap=\"round\"{}/>\n",
      num(x0), num(y0), num(x0 + r * std::cos(yaw)), num(y0 - r * std::sin(yaw)), colour,
      dashed ? " stroke-opacity=\"0.7\"" : "");
}

/// The robot index next to a footprint, with a white halo so it reads on any background.
void drawLabel(fmt::memory_buffer& out, const char* cls, std::size_t index, const Robot& robot,
               const Eigen::VectorXd& state, const Frame& f, std::string_view colour, double fontPx) {
  const double r = f.len(robot.type != nullptr ? robot.radius() : 0.0);
  const double offset = std::max(r * 0.75, 2.0);
  put(out,
      "<text class=\"{}\" x=\"{}\" y=\"{}\" font-size=\"{}\" fill=\"{}\" stroke=\"#ffffff\" "
      "stroke-width=\"{}\" stroke-linejoin=\"round\" paint-order=\"stroke\">{}</text>\n",
      cls, num(f.x(state[0]) + offset), num(f.y(state[1]) - offset), num(fontPx, 1), colour,
      num(fontPx * 0.25, 1), index);
}

bool usableState(const Eigen::VectorXd& state) {
  return state.size() >= 2 && std::isfinite(state[0]) && std::isfinite(state[1]);
}

bool usableTrajectory(const Trajectory& t) {
  if (t.states.empty()) return false;
  return std::all_of(t.states.begin(), t.states.end(), usableState);
}

/// Distance from `q` to the segment a-b.
double segmentDistance(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return (q - a).norm();
  const double along = std::clamp((q - a).dot(ab) / len2, 0.0, 1.0);
  return (q - (a + along * ab)).norm();
}

/// The path as polyline points, simplified (Douglas-Peucker) to within `kPathTolerancePx`: the
/// picture is the same and the file much smaller, as sampled paths are mostly straight runs and
/// waits.
std::string pathPoints(const Trajectory& t, const Frame& f) {
  constexpr double kPathTolerancePx = 0.15;
  std::vector<Eigen::Vector2d> px;
  px.reserve(t.states.size());
  for (const auto& s : t.states) {
    const Eigen::Vector2d p(f.x(s[0]), f.y(s[1]));
    if (!px.empty() && (p - px.back()).norm() < 0.01) continue;
    px.push_back(p);
  }
  std::vector<bool> keep(px.size(), false);
  if (!px.empty()) keep.front() = keep.back() = true;
  // Explicit stack of [first, last] ranges, so a long wiggly path cannot overflow the call stack.
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  if (px.size() > 2) ranges.emplace_back(0, px.size() - 1);
  while (!ranges.empty()) {
    const auto [first, last] = ranges.back();
    ranges.pop_back();
    double worst = -1.0;
    std::size_t worstIndex = first;
    for (std::size_t i = first + 1; i < last; ++i) {
      const double d = segmentDistance(px[i], px[first], px[last]);
      if (d > worst) {
        worst = d;
        worstIndex = i;
      }
    }
    if (worst <= kPathTolerancePx) continue;
    keep[worstIndex] = true;
    if (worstIndex - first > 1) ranges.emplace_back(first, worstIndex);
    if (last - worstIndex > 1) ranges.emplace_back(worstIndex, last);
  }
  fmt::memory_buffer pts;
  bool firstPoint = true;
  for (std::size_t i = 0; i < px.size(); ++i) {
    if (!keep[i]) continue;
    put(pts, "{}{},{}", firstPoint ? "" : " ", num(px[i].x(), 1), num(px[i].y(), 1));
    firstPoint = false;
  }
  return fmt::to_string(pts);
}

/// `values` lists for the animation: `frames` positions equally spaced in time from 0 to the
/// makespan; a robot whose trajectory is shorter rests at its last state.
void animationValues(const Trajectory& t, double dt, double makespan, std::size_t frames, const Frame& f,
                     std::string& xs, std::string& ys) {
  fmt::memory_buffer bx;
  fmt::memory_buffer by;
  for (std::size_t j = 0; j < frames; ++j) {
    Eigen::Vector2d p;
    if (j == 0) {
      p = t.states.front().head<2>();
    } else if (j + 1 == frames) {
      p = t.states.back().head<2>();
    } else {
      p = t.positionAt(makespan * static_cast<double>(j) / static_cast<double>(frames - 1), dt);
    }
    put(bx, "{}{}", j == 0 ? "" : ";", num(f.x(p.x()), 1));
    put(by, "{}{}", j == 0 ? "" : ";", num(f.y(p.y()), 1));
  }
  xs = fmt::to_string(bx);
  ys = fmt::to_string(by);
}

std::string truncated(const std::string& text, std::size_t limit) {
  if (text.size() <= limit) return text;
  return text.substr(0, limit - 3) + "...";
}

/// Code points in UTF-8 text.
std::size_t displayLength(std::string_view text) {
  return static_cast<std::size_t>(std::count_if(
      text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

/// Joins `items` with " \u00b7 " into as few lines as fit `widthPx` at `fontPx`, estimating
/// `emPerChar` per character (a little generous for the sans-serif fonts viewers use).
std::vector<std::string> wrapItems(const std::vector<std::string>& items, double widthPx, double fontPx,
                                   double emPerChar) {
  static const std::string kSeparator = " \u00b7 ";
  const auto maxChars = static_cast<std::size_t>(std::max(widthPx / (emPerChar * fontPx), 10.0));
  std::vector<std::string> lines;
  for (const auto& item : items) {
    if (!lines.empty() &&
        displayLength(lines.back()) + displayLength(kSeparator) + displayLength(item) <= maxChars) {
      lines.back() += kSeparator + item;
    } else {
      lines.push_back(item);
    }
  }
  return lines;
}

// Every robot's goal (dashed outline) and start (solid) footprint with its heading; their index
// labels go to `labels`, drawn last.
void drawEndpoints(fmt::memory_buffer& out, fmt::memory_buffer& labels, const Problem& problem,
                   const Frame& f, const std::vector<std::string>& colours, double scale) {
  const std::size_t robotCount = problem.robots.size();
  const double fontPx = std::clamp(0.9 * scale, 8.0, 14.0);
  for (std::size_t i = 0; i < robotCount; ++i) {
    const Robot& robot = problem.robots[i];
    if (!usableState(robot.goal)) continue;
    const double dash = std::max(f.len(robot.type != nullptr ? robot.radius() : 0.0) * 0.35, 2.0);
    const std::string style = fmt::format(
        "fill=\"{0}\" fill-opacity=\"0.08\" stroke=\"{0}\" stroke-width=\"1.5\" stroke-dasharray=\"{1} {2}\"",
        colours[i], num(dash, 1), num(dash * 0.7, 1));
    drawFootprint(out, "goal", i, robot, robot.goal, f, style);
    drawHeading(out, robot, robot.goal, f, colours[i], true);
    drawLabel(labels, "goal-label", i, robot, robot.goal, f, colours[i], fontPx * 0.85);
  }
  for (std::size_t i = 0; i < robotCount; ++i) {
    const Robot& robot = problem.robots[i];
    if (!usableState(robot.start)) continue;
    const std::string style =
        fmt::format("fill=\"{0}\" fill-opacity=\"0.55\" stroke=\"{0}\" stroke-width=\"1.2\"", colours[i]);
    drawFootprint(out, "start", i, robot, robot.start, f, style);
    drawHeading(out, robot, robot.start, f, "#ffffff", false);
    drawLabel(labels, "start-label", i, robot, robot.start, f, colours[i], fontPx);
  }
}

// The robots moving along the plan's trajectories, each animation `seconds` long: every robot's
// animation has the same duration and frame count, so they stay in sync, and loops for ever.
void drawRobots(fmt::memory_buffer& out, const Problem& problem, const Plan& plan, const Frame& f,
                const std::vector<std::string>& colours, double seconds) {
  const std::size_t robotCount = problem.robots.size();
  const double makespan = plan.makespan();
  std::size_t longest = 0;
  for (const auto& t : plan.result) longest = std::max(longest, t.states.size());
  const std::size_t frames = std::clamp<std::size_t>(longest, 2, kMaxFrames);
  const std::string dur = num(seconds, 3);
  for (std::size_t i = 0; i < robotCount && i < plan.result.size(); ++i) {
    const Trajectory& t = plan.result[i];
    if (!usableTrajectory(t)) continue;
    const Robot& robot = problem.robots[i];
    std::string xs;
    std::string ys;
    animationValues(t, plan.dt, makespan, frames, f, xs, ys);
    const double r = std::max(f.len(robot.type != nullptr ? robot.radius() : 0.0), 2.0);
    const Eigen::Vector2d p0 = t.states.front().head<2>();
    put(out,
        "<circle class=\"robot\" data-robot=\"{}\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\" "
        "stroke=\"#1a1a1a\" stroke-width=\"0.8\" fill-opacity=\"0.9\">\n",
        i, num(f.x(p0.x()), 1), num(f.y(p0.y()), 1), num(r), colours[i]);
    put(out,
        "<animate attributeName=\"cx\" dur=\"{}s\" repeatCount=\"indefinite\" calcMode=\"linear\" "
        "values=\"{}\"/>\n",
        dur, xs);
    put(out,
        "<animate attributeName=\"cy\" dur=\"{}s\" repeatCount=\"indefinite\" calcMode=\"linear\" "
        "values=\"{}\"/>\n",
        dur, ys);
    put(out, "</circle>\n");
  }
}

}  // namespace

std::string renderSvg(const Problem& problem, const Plan* plan, const SvgOptions& options) {
  const Workspace& ws = problem.workspace;
  const double scale =
      std::isfinite(options.pixelsPerMeter) && options.pixelsPerMeter > 0.0 ? options.pixelsPerMeter : 12.0;
  const double speed =
      std::isfinite(options.animationSpeed) && options.animationSpeed > 0.0 ? options.animationSpeed : 1.0;
  const double wsWidth = std::max(ws.max.x() - ws.min.x(), 0.0) * scale;
  const double wsHeight = std::max(ws.max.y() - ws.min.y(), 0.0) * scale;
  const double width = std::max(wsWidth + 2.0 * kMarginPx, kMinWidthPx);

  const bool havePlan = plan != nullptr && plan->status == PlanStatus::Solved && !plan->result.empty() &&
                        std::isfinite(plan->dt) && plan->dt > 0.0;
  const double makespan = havePlan ? plan->makespan() : 0.0;
  const std::size_t robotCount = problem.robots.size();

  // Title and legend, wrapped to the picture's width. No clock time in them, so two renders of
  // the same plan are identical.
  std::vector<std::string> titleItems;
  if (plan != nullptr) {
    titleItems.push_back(
        fmt::format("planner: {}", plan->planner.empty() ? std::string("?") : truncated(plan->planner, 40)));
    std::string status = fmt::format("status: {}", toString(plan->status));
    if (plan->status != PlanStatus::Solved && !plan->reason.empty()) {
      status += fmt::format(" ({})", truncated(plan->reason, 60));
    }
    titleItems.push_back(status);
  } else {
    titleItems.emplace_back("Cipher problem");
    titleItems.emplace_back("no plan");
  }
  std::vector<std::string> legendItems;
  legendItems.push_back(fmt::format("{} robot{}", robotCount, robotCount == 1 ? "" : "s"));
  if (havePlan) legendItems.push_back(fmt::format("makespan {} s", num(makespan, 2)));
  if (havePlan && plan->planningTimeS > 0.0) {
    legendItems.push_back(fmt::format("planned in {} s", num(plan->planningTimeS, 3)));
  }
  legendItems.emplace_back("solid: start, dashed: goal");
  const double textWidth = width - 2.0 * kMarginPx;
  const auto titleLines = wrapItems(titleItems, textWidth, kTitlePx, 0.6);
  const auto legendLines = wrapItems(legendItems, textWidth, kLegendPx, 0.55);
  const double titleStep = kTitlePx + 4.0;
  const double legendStep = kLegendPx + 4.0;
  const double headerPx = 6.0 + static_cast<double>(titleLines.size()) * titleStep +
                          static_cast<double>(legendLines.size()) * legendStep;

  const double height = headerPx + wsHeight + 2.0 * kMarginPx;
  const Frame f(ws, scale, 0.5 * (width - wsWidth), headerPx + kMarginPx);

  fmt::memory_buffer out;
  put(out,
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n",
      num(width), num(height));
  put(out, "<rect class=\"background\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n", num(width),
      num(height));
  double baseline = 4.0;
  for (const auto& line : titleLines) {
    baseline += titleStep;
    put(out,
        "<text class=\"title\" x=\"{}\" y=\"{}\" font-size=\"{}\" font-weight=\"bold\" "
        "fill=\"#222222\">{}</text>\n",
        num(kMarginPx), num(baseline), num(kTitlePx), escapeXml(line));
  }
  for (const auto& line : legendLines) {
    baseline += legendStep;
    put(out, "<text class=\"legend\" x=\"{}\" y=\"{}\" font-size=\"{}\" fill=\"#555555\">{}</text>\n",
        num(kMarginPx), num(baseline), num(kLegendPx), escapeXml(line));
  }

  // Workspace, grid, obstacles.
  put(out,
      "<rect class=\"workspace\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#f6f6f1\" "
      "stroke=\"#3a3a3a\" stroke-width=\"1.5\"/>\n",
      num(f.x(ws.min.x())), num(f.y(ws.max.y())), num(wsWidth), num(wsHeight));
  drawGrid(out, ws, f);
  for (const Box& box : ws.obstacles) {
    const Eigen::Vector2d lo = box.lower();
    const Eigen::Vector2d hi = box.upper();
    put(out,
        "<rect class=\"obstacle\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#5a5a5a\" "
        "stroke=\"#333333\" stroke-width=\"0.8\"/>\n",
        num(f.x(lo.x())), num(f.y(hi.y())), num(f.len(hi.x() - lo.x())), num(f.len(hi.y() - lo.y())));
  }

  std::vector<std::string> colours;
  colours.reserve(robotCount);
  for (std::size_t i = 0; i < robotCount; ++i) colours.push_back(robotColour(i));

  // Paths below the footprints, so starts and goals stay visible where paths cross them.
  if (havePlan) {
    const double strokePx = std::clamp(0.06 * scale, 1.0, 3.0);
    for (std::size_t i = 0; i < robotCount && i < plan->result.size(); ++i) {
      const Trajectory& t = plan->result[i];
      if (!usableTrajectory(t)) continue;
      put(out,
          "<polyline class=\"path\" data-robot=\"{}\" points=\"{}\" fill=\"none\" stroke=\"{}\" "
          "stroke-width=\"{}\" stroke-opacity=\"0.75\" stroke-linejoin=\"round\" "
          "stroke-linecap=\"round\"/>\n",
          i, pathPoints(t, f), colours[i], num(strokePx));
    }
  }

  // Goals (dashed outline), then starts (solid). Their index labels go on top of everything,
  // the moving robots included, so they stay readable.
  fmt::memory_buffer labels;
  drawEndpoints(out, labels, problem, f, colours, scale);
  if (havePlan && options.animate && makespan > 0.0)
    drawRobots(out, problem, *plan, f, colours, makespan / speed);
  out.append(labels);
  put(out, "</svg>");
  return fmt::to_string(out);
}

std::string escapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // Control characters are not allowed in XML 1.0; drop them.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') out += c;
    }
  }
  return out;
}

}  // namespace cipher
