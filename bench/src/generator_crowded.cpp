// The crowded families: disks (or one built-in type) at a given density on a square workspace,
// with optional box clutter on a jittered grid (generateCrowdedInstance).

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

#include "generator.hpp"
#include "generator_detail.hpp"

namespace bench {

namespace {

using detail::checkedText;
using detail::drawEndpoints;
using detail::Endpoints;
using detail::kDiskRadius;
using detail::kMargin;
using detail::kMaxGeneratedRobots;
using detail::kPi;
using detail::kSphereType;
using detail::makeBox;
using detail::parseByName;
using detail::Random;
using detail::round6;
using detail::rounded;

constexpr double kCrowdedBoxSide = 3.0;  ///< the clutter boxes' target side (m)
constexpr double kCrowdedJitter = 0.5;   ///< least room a box has to move in its grid cell (m)
constexpr std::uint32_t kCrowdedTag = 0x43524f57U;

/// The clutter boxes of a crowded workspace: `count` squares of side `side` on a jittered
/// `columns` x `columns` grid, one box per cell at most.
struct ClutterLayout {
  int count = 0;
  double side = 0.0;
  double gap = 0.0;  ///< least gap between two boxes; half of it to the borders
  int columns = 0;
};

/// The layout for a workspace of side `size`; throws std::invalid_argument when the boxes do
/// not fit apart.
ClutterLayout clutterLayout(double size, Clutter clutter, double radius) {
  ClutterLayout layout;
  const double coverage = clutterCoverage(clutter);
  if (coverage <= 0.0) return layout;
  const double area = coverage * size * size;
  layout.count = std::max(1, static_cast<int>(std::lround(area / (kCrowdedBoxSide * kCrowdedBoxSide))));
  layout.side = round6(std::sqrt(area / layout.count));
  layout.gap = 2.0 * (radius + kMargin) + 0.4;
  layout.columns = static_cast<int>(std::floor(size / (layout.side + layout.gap + kCrowdedJitter)));
  if (layout.columns * layout.columns < layout.count) {
    throw std::invalid_argument(fmt::format("a {}x{} workspace is too small for {} clutter with radius {}",
                                            size, size, toString(clutter), radius));
  }
  return layout;
}

/// The side of a square that lets the robots cover `density` of its free area.
double sideForDensity(int robots, double radius, double density, Clutter clutter) {
  const double robotArea = robots * kPi * radius * radius;
  const double side = std::sqrt(robotArea / (density * (1.0 - clutterCoverage(clutter))));
  return std::ceil(side * 100.0 - 1e-9) / 100.0;
}

/// Places the layout's boxes: `count` distinct grid cells in a seeded order, each box at a
/// uniform place (0.01 m grid) inside its cell that keeps half the gap to the cell's borders.
std::vector<cipher::Box> drawClutter(double size, const ClutterLayout& layout, Random& random) {
  std::vector<cipher::Box> boxes;
  if (layout.count == 0) return boxes;
  const auto cells = static_cast<std::size_t>(layout.columns) * static_cast<std::size_t>(layout.columns);
  std::vector<std::size_t> order(cells);
  for (std::size_t i = 0; i < cells; ++i) order[i] = i;
  const double cell = size / layout.columns;
  const auto coordinate = [&](std::size_t index) {
    const double lo = static_cast<double>(index) * cell + 0.5 * (layout.gap + layout.side);
    const double hi = static_cast<double>(index + 1) * cell - 0.5 * (layout.gap + layout.side);
    const double lo2 = std::ceil(lo * 100.0) / 100.0;
    const double hi2 = std::floor(hi * 100.0) / 100.0;
    const double value = random.uniform(lo, hi);
    return hi2 >= lo2 ? std::clamp(rounded(value, 0.01), lo2, hi2) : 0.5 * (lo + hi);
  };
  for (int b = 0; b < layout.count; ++b) {
    // Partial Fisher-Yates: the b-th box takes a cell no earlier box took.
    const auto k = static_cast<std::size_t>(b);
    std::swap(order[k], order[k + random.below(cells - k)]);
    const std::size_t column = order[k] % static_cast<std::size_t>(layout.columns);
    const std::size_t row = order[k] / static_cast<std::size_t>(layout.columns);
    const double cx = coordinate(column);
    const double cy = coordinate(row);
    boxes.push_back(makeBox(cx, cy, layout.side, layout.side));
  }
  return boxes;
}

void checkCrowdedOptions(const CrowdedOptions& options) {
  if (options.robots < 1 || options.robots > kMaxGeneratedRobots) {
    throw std::invalid_argument(
        fmt::format("--robots must be in [1, {}], got {}", kMaxGeneratedRobots, options.robots));
  }
  if (!(options.radius >= 0.05 && options.radius <= 2.0)) {
    throw std::invalid_argument(fmt::format("--radius must be in [0.05, 2], got {}", options.radius));
  }
  if (!(options.size == 0.0 || (options.size >= 3.0 && options.size <= 1000.0))) {
    throw std::invalid_argument(
        fmt::format("--size must be in [3, 1000] (or 0: from --density), got {}", options.size));
  }
  if (options.size == 0.0 && !(options.density > 0.0 && options.density <= kMaxCrowdedDensity)) {
    throw std::invalid_argument(
        fmt::format("--density must be in (0, {}], got {}", kMaxCrowdedDensity, options.density));
  }
}

}  // namespace

const char* toString(Clutter clutter) {
  switch (clutter) {
    case Clutter::None:
      return "none";
    case Clutter::Light:
      return "light";
    case Clutter::Heavy:
      return "heavy";
  }
  return "unknown";
}

const std::vector<Clutter>& allClutters() {
  static const std::vector<Clutter> clutters = {Clutter::None, Clutter::Light, Clutter::Heavy};
  return clutters;
}

bool parseClutter(const std::string& text, Clutter& out) {
  return parseByName(text, allClutters(), out);
}

double clutterCoverage(Clutter clutter) {
  switch (clutter) {
    case Clutter::None:
      return 0.0;
    case Clutter::Light:
      return 0.08;
    case Clutter::Heavy:
      return 0.16;
  }
  return 0.0;
}

double crowdedSide(const CrowdedOptions& options) {
  checkCrowdedOptions(options);
  const double side = options.size > 0.0
                          ? options.size
                          : sideForDensity(options.robots, options.radius, options.density, options.clutter);
  if (side < 3.0 || side > 1000.0) {
    throw std::invalid_argument(fmt::format("the workspace side {} m is outside [3, 1000]", side));
  }
  const ClutterLayout layout = clutterLayout(side, options.clutter, options.radius);
  const double freeArea = side * side - layout.count * layout.side * layout.side;
  const double density = options.robots * kPi * options.radius * options.radius / freeArea;
  if (density > kMaxCrowdedDensity + 1e-12) {
    throw std::invalid_argument(fmt::format(
        "{} robots of radius {} on {}x{} with {} clutter cover {:.4f} of the "
        "free area, more than {}",
        options.robots, options.radius, side, side, toString(options.clutter), density, kMaxCrowdedDensity));
  }
  return side;
}

double crowdedDensity(const cipher::Problem& problem) {
  const cipher::Workspace& ws = problem.workspace;
  double freeArea = (ws.max.x() - ws.min.x()) * (ws.max.y() - ws.min.y());
  for (const cipher::Box& box : ws.obstacles) freeArea -= box.size.x() * box.size.y();
  double robotArea = 0.0;
  for (const cipher::Robot& robot : problem.robots) robotArea += kPi * robot.radius() * robot.radius();
  return robotArea / freeArea;
}

std::string generateCrowdedInstance(const CrowdedOptions& options) {
  const cipher::ProblemLimits limits;
  const double side = crowdedSide(options);
  const ClutterLayout layout = clutterLayout(side, options.clutter, options.radius);
  FleetSpec spec;
  if (!options.type.empty()) {
    spec.types = {options.type};
  } else if (options.radius == kDiskRadius) {
    spec.types = {kSphereType};
  } else {
    cipher::RobotTypeRow row;
    row.name = "crowded_disk";
    row.like = kSphereType;
    row.values = {{"radius", {round6(options.radius)}}};
    spec.rows = {row};
    spec.types = {"crowded_disk"};
  }
  const cipher::RobotTypePtr type = fleetTypes(spec).front();
  const double radius = type->footprint.boundingRadius();
  if (std::abs(radius - options.radius) > 1e-9) {
    throw std::invalid_argument(fmt::format("robot type {} has bounding radius {}, not the radius {} given",
                                            type->name, radius, options.radius));
  }

  // One stream per (seed, robots, clutter, side, radius): the side, not the density that gave
  // it, so --size and the --density that derives the same side give the same file.
  const std::vector<std::uint32_t> words = {static_cast<std::uint32_t>(options.seed & 0xffffffffU),
                                            static_cast<std::uint32_t>(options.seed >> 32),
                                            kCrowdedTag,
                                            static_cast<std::uint32_t>(options.robots),
                                            static_cast<std::uint32_t>(options.clutter),
                                            static_cast<std::uint32_t>(std::lround(side * 100.0)),
                                            static_cast<std::uint32_t>(std::lround(radius * 1e4))};
  std::seed_seq sequence(words.begin(), words.end());
  Random random(sequence);

  std::string lastError = "no attempt made";
  for (int attempt = 1; attempt <= std::max(1, options.maxAttempts); ++attempt) {
    cipher::Problem problem;
    problem.robotTypes = spec.rows;
    problem.workspace.min = Eigen::Vector2d(0.0, 0.0);
    problem.workspace.max = Eigen::Vector2d(side, side);
    problem.workspace.obstacles = drawClutter(side, layout, random);
    const std::optional<Endpoints> endpoints =
        drawEndpoints(options.robots, problem.workspace, radius, random);
    if (!endpoints) {
      lastError = fmt::format("no room for {} robots in the free space", options.robots);
      spdlog::debug("generate-crowded: attempt {} failed: {}", attempt, lastError);
      continue;
    }
    for (std::size_t i = 0; i < endpoints->starts.size(); ++i) {
      cipher::Robot robot;
      robot.type = type;
      // At rest: position, a random heading where the type has one (a trailer along it).
      const auto state = [&](const Eigen::Vector2d& p) {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(type->stateDim);
        x.head<2>() = p;
        const double yaw = random.uniform(-kPi, kPi);
        if (type->yawIndex >= 0) x[type->yawIndex] = yaw;
        if (type->footprint.trailer) x[type->footprint.trailer->yawIndex] = yaw;
        return x;
      };
      robot.start = state(endpoints->starts[i]);
      robot.goal = state(endpoints->goals[i]);
      problem.robots.push_back(std::move(robot));
    }
    try {
      return checkedText(problem, limits);
    } catch (const std::exception& e) {
      lastError = e.what();
      spdlog::debug("generate-crowded: attempt {} rejected: {}", attempt, lastError);
    }
  }
  throw GenerationError(fmt::format(
      "no valid crowded instance with {} robots of radius {} on {}x{} ({} clutter) "
      "after {} draws: {}",
      options.robots, options.radius, side, side, toString(options.clutter), options.maxAttempts, lastError));
}

}  // namespace bench
