#include "generator.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>

#include "cipher/io/instance_io.hpp"
#include "cipher/model/problem.hpp"

namespace bench {

namespace {

constexpr int kMaxGeneratedRobots = 10000;  ///< robots per generated instance at most
constexpr double kMargin = 0.1;             ///< extra clearance to obstacles, borders and other robots (m)
constexpr double kBoxGap = 2.0;             ///< minimum gap between two clutter boxes (m)
constexpr int kTriesPerBox = 2000;          ///< placements tried per clutter box
constexpr int kTriesPerPosition = 4000;     ///< placements tried per start or goal
constexpr double kPi = 3.14159265358979323846;

/// Uniform numbers from std::mt19937_64 through explicit arithmetic (the standard distributions'
/// algorithms differ between standard libraries, this does not).
class Random {
 public:
  explicit Random(std::seed_seq& seq) : engine_(seq) {}
  /// Uniform in [0, 1).
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  /// Uniform in [0, n), n > 0.
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(unit() * static_cast<double>(n)) % n; }

 private:
  std::mt19937_64 engine_;
};

/// The value of `all` whose toString is `text`; false (out untouched) for any other text.
template <typename Enum>
bool parseByName(const std::string& text, const std::vector<Enum>& all, Enum& out) {
  const auto it =
      std::find_if(all.begin(), all.end(), [&text](Enum value) { return text == toString(value); });
  if (it == all.end()) return false;
  out = *it;
  return true;
}

double rounded(double value, double step) {
  return std::round(value / step) * step;
}
double round6(double value) {
  return std::round(value * 1e6) / 1e6;
}

cipher::Box makeBox(double cx, double cy, double w, double h) {
  cipher::Box box;
  box.center = Eigen::Vector2d(round6(cx), round6(cy));
  box.size = Eigen::Vector2d(round6(w), round6(h));
  return box;
}

double distanceToBox(const cipher::Box& box, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = ((p - box.center).cwiseAbs() - 0.5 * box.size).cwiseMax(0.0);
  return d.norm();
}

/// Distance from `p` to the nearest obstacle or workspace border.
double clearance(const cipher::Workspace& ws, const Eigen::Vector2d& p) {
  double c = std::min({p.x() - ws.min.x(), ws.max.x() - p.x(), p.y() - ws.min.y(), ws.max.y() - p.y()});
  for (const cipher::Box& box : ws.obstacles) c = std::min(c, distanceToBox(box, p));
  return c;
}

double clutterFraction(InstanceKind kind) {
  switch (kind) {
    case InstanceKind::LowClutter:
      return 0.08;
    case InstanceKind::MediumClutter:
      return 0.16;
    case InstanceKind::HighClutter:
      return 0.24;
    default:
      return 0.0;
  }
}

/// The obstacles of one draw; nullopt when the boxes could not be placed apart.
std::optional<std::vector<cipher::Box>> drawObstacles(InstanceKind kind, double size, Random& random) {
  std::vector<cipher::Box> boxes;
  if (kind == InstanceKind::Open) return boxes;
  if (kind == InstanceKind::Rooms) {
    // As the shared rooms families: walls 0.04 * size thick and 0.28 * size long from the middle
    // of every border, four rooms meeting in an open centre.
    const double t = 0.04 * size;
    const double l = 0.28 * size;
    const double mid = 0.5 * size;
    boxes.push_back(makeBox(mid, 0.5 * l, t, l));
    boxes.push_back(makeBox(mid, size - 0.5 * l, t, l));
    boxes.push_back(makeBox(0.5 * l, mid, l, t));
    boxes.push_back(makeBox(size - 0.5 * l, mid, l, t));
    return boxes;
  }
  // Clutter: five squares as in the shared low/medium/high_clutter families, placed at random.
  const double side = round6(clutterFraction(kind) * size);
  for (int b = 0; b < 5; ++b) {
    bool placed = false;
    for (int attempt = 0; attempt < kTriesPerBox && !placed; ++attempt) {
      const double cx = std::clamp(rounded(random.uniform(0.5 * side, size - 0.5 * side), 0.1), 0.5 * side,
                                   size - 0.5 * side);
      const double cy = std::clamp(rounded(random.uniform(0.5 * side, size - 0.5 * side), 0.1), 0.5 * side,
                                   size - 0.5 * side);
      const cipher::Box candidate = makeBox(cx, cy, side, side);
      placed = std::all_of(boxes.begin(), boxes.end(), [&](const cipher::Box& other) {
        const Eigen::Vector2d gap =
            (candidate.center - other.center).cwiseAbs() - 0.5 * (candidate.size + other.size);
        return gap.maxCoeff() >= kBoxGap;
      });
      if (placed) boxes.push_back(candidate);
    }
    if (!placed) return std::nullopt;
  }
  return boxes;
}

/// The free cells of the largest 4-connected component of an occupancy grid of the workspace. A
/// cell is free when its centre is clear of every obstacle and border by radius + margin + cell
/// size, so that the straight moves between neighbouring free cells, and a point anywhere in a free
/// cell, stay clear by more than radius + margin.
struct FreeSpace {
  double cell = 0.1;
  int columns = 0;
  std::vector<std::size_t> cells;  ///< index = row * columns + column

  Eigen::Vector2d centre(std::size_t index, const cipher::Workspace& ws) const {
    const auto column = static_cast<double>(index % static_cast<std::size_t>(columns));
    const auto row = static_cast<double>(index / static_cast<std::size_t>(columns));
    return ws.min + Eigen::Vector2d((column + 0.5) * cell, (row + 0.5) * cell);
  }
};

FreeSpace largestFreeComponent(const cipher::Workspace& ws, double radius) {
  FreeSpace space;
  const double extent = std::max(ws.max.x() - ws.min.x(), ws.max.y() - ws.min.y());
  space.cell = std::max(0.1, extent / 1500.0);
  space.columns = static_cast<int>(std::floor((ws.max.x() - ws.min.x()) / space.cell));
  const int rows = static_cast<int>(std::floor((ws.max.y() - ws.min.y()) / space.cell));
  const std::size_t count =
      static_cast<std::size_t>(space.columns) * static_cast<std::size_t>(std::max(rows, 0));
  const double needed = radius + kMargin + space.cell;
  std::vector<int> label(count, -1);  // -2 blocked, -1 free and unlabelled, >= 0 component
  for (std::size_t i = 0; i < count; ++i) {
    if (clearance(ws, space.centre(i, ws)) < needed) label[i] = -2;
  }
  int best = -1;
  std::size_t bestSize = 0;
  int next = 0;
  std::vector<std::size_t> queue;
  const auto cols = static_cast<std::size_t>(space.columns);
  for (std::size_t seed = 0; seed < count; ++seed) {
    if (label[seed] != -1) continue;
    queue.assign(1, seed);
    label[seed] = next;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::size_t c = queue[head];
      const std::size_t column = c % cols;
      auto visit = [&](std::size_t n) {
        if (label[n] == -1) {
          label[n] = next;
          queue.push_back(n);
        }
      };
      if (column > 0) visit(c - 1);
      if (column + 1 < cols) visit(c + 1);
      if (c >= cols) visit(c - cols);
      if (c + cols < count) visit(c + cols);
    }
    if (queue.size() > bestSize) {
      bestSize = queue.size();
      best = next;
    }
    ++next;
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (label[i] == best) space.cells.push_back(i);
  }
  return space;
}

/// `n` positions in the free component, pairwise at least `separation` apart; nullopt when the
/// tries run out.
std::optional<std::vector<Eigen::Vector2d>> drawPositions(int n, const FreeSpace& space,
                                                          const cipher::Workspace& ws, double radius,
                                                          double separation, Random& random) {
  std::vector<Eigen::Vector2d> positions;
  if (space.cells.empty()) return std::nullopt;
  for (int robot = 0; robot < n; ++robot) {
    bool placed = false;
    for (int attempt = 0; attempt < kTriesPerPosition && !placed; ++attempt) {
      const Eigen::Vector2d centre = space.centre(space.cells[random.below(space.cells.size())], ws);
      const double jx = random.uniform(-0.5, 0.5) * space.cell;
      const double jy = random.uniform(-0.5, 0.5) * space.cell;
      const Eigen::Vector2d p = centre + Eigen::Vector2d(jx, jy);
      if (clearance(ws, p) < radius + kMargin) continue;
      placed = std::all_of(positions.begin(), positions.end(),
                           [&](const Eigen::Vector2d& q) { return (p - q).norm() >= separation; });
      if (placed) positions.push_back(p);
    }
    if (!placed) return std::nullopt;
  }
  return positions;
}

/// The instance file of `problem`, read back with cipher::parseInstance and checked with
/// cipher::checkProblem exactly as every consumer will read it, every robot keeping its type and
/// state size. Throws what the read-back or the check throws.
std::string checkedText(const cipher::Problem& problem, const cipher::ProblemLimits& limits) {
  const std::string text = cipher::formatInstance(problem);
  const cipher::Problem parsed = cipher::parseInstance(text, "<generated>", limits);
  cipher::checkProblem(parsed, limits);
  if (parsed.robots.size() != problem.robots.size())
    throw std::runtime_error("robot count changed on read-back");
  for (std::size_t i = 0; i < parsed.robots.size(); ++i) {
    const cipher::Robot& r = parsed.robots[i];
    if (r.type->name != problem.robots[i].type->name || r.start.size() != r.type->stateDim ||
        r.goal.size() != r.type->stateDim) {
      throw std::runtime_error(fmt::format("robot {} changed type or state size on read-back", i));
    }
  }
  return text;
}

}  // namespace

const char* toString(InstanceKind kind) {
  switch (kind) {
    case InstanceKind::Open:
      return "open";
    case InstanceKind::Rooms:
      return "rooms";
    case InstanceKind::LowClutter:
      return "low_clutter";
    case InstanceKind::MediumClutter:
      return "medium_clutter";
    case InstanceKind::HighClutter:
      return "high_clutter";
  }
  return "unknown";
}

const std::vector<InstanceKind>& allInstanceKinds() {
  static const std::vector<InstanceKind> kinds = {InstanceKind::Open, InstanceKind::Rooms,
                                                  InstanceKind::LowClutter, InstanceKind::MediumClutter,
                                                  InstanceKind::HighClutter};
  return kinds;
}

bool parseInstanceKind(const std::string& text, InstanceKind& out) {
  return parseByName(text, allInstanceKinds(), out);
}

const char* toString(Fleet fleet) {
  switch (fleet) {
    case Fleet::Sphere:
      return "sphere";
    case Fleet::BoxUnicycle:
      return "box_unicycle";
    case Fleet::Car:
      return "car";
    case Fleet::SecondOrder:
      return "second_order";
    case Fleet::DoubleIntegrator:
      return "double_integrator";
    case Fleet::SingleIntegrator:
      return "single_integrator";
    case Fleet::Hetero:
      return "hetero";
    case Fleet::LargeDisk:
      return "large_disk";
    case Fleet::SmallDisk:
      return "small_disk";
    case Fleet::Fast:
      return "fast";
    case Fleet::Tugger:
      return "tugger";
    case Fleet::Trailer:
      return "trailer";
  }
  return "unknown";
}

const std::vector<Fleet>& allFleets() {
  static const std::vector<Fleet> fleets = {
      Fleet::Sphere,      Fleet::BoxUnicycle,      Fleet::Car,
      Fleet::SecondOrder, Fleet::DoubleIntegrator, Fleet::SingleIntegrator,
      Fleet::Hetero,      Fleet::LargeDisk,        Fleet::SmallDisk,
      Fleet::Fast,        Fleet::Tugger,           Fleet::Trailer,
  };
  return fleets;
}

bool parseFleet(const std::string& text, Fleet& out) {
  return parseByName(text, allFleets(), out);
}

FleetSpec fleetSpec(Fleet fleet) {
  constexpr const char* kSphere = "unicycle_first_order_0_sphere";
  const auto row = [](std::string name, std::string like,
                      std::vector<std::pair<std::string, std::vector<double>>> values) {
    cipher::RobotTypeRow r;
    r.name = std::move(name);
    r.like = std::move(like);
    r.values = std::move(values);
    return r;
  };
  FleetSpec spec;
  switch (fleet) {
    case Fleet::Sphere:
      spec.types = {kSphere};
      break;
    case Fleet::BoxUnicycle:
      spec.types = {"unicycle_first_order_0"};
      break;
    case Fleet::Car:
      spec.types = {"car_first_order_0"};
      break;
    case Fleet::SecondOrder:
      spec.types = {"unicycle_second_order_0"};
      break;
    case Fleet::DoubleIntegrator:
      spec.types = {"double_integrator_0"};
      break;
    case Fleet::SingleIntegrator:
      spec.types = {"single_integrator_0"};
      break;
    case Fleet::Hetero:
      spec.types = {"unicycle_first_order_0",
                    "car_first_order_0",
                    "double_integrator_0",
                    "single_integrator_0",
                    kSphere,
                    "unicycle_second_order_0"};
      spec.shuffled = true;
      break;
    case Fleet::LargeDisk:
      spec.rows = {row("large_disk", kSphere, {{"radius", {1.0}}})};
      spec.types = {"large_disk"};
      break;
    case Fleet::SmallDisk:
      spec.rows = {row("small_disk", kSphere, {{"radius", {0.1}}})};
      spec.types = {"small_disk"};
      break;
    case Fleet::Fast:
      spec.rows = {row("fast_disk", kSphere, {{"radius", {0.4}}, {"v_max", {1.5}}, {"w_max", {1.5}}})};
      spec.types = {"fast_disk"};
      break;
    case Fleet::Tugger:
      spec.rows = {row("tugger", "unicycle_first_order_0", {{"size", {1.2, 0.7}}})};
      spec.types = {"tugger"};
      break;
    case Fleet::Trailer:
      spec.types = {"car_first_order_with_1_trailers_0"};
      break;
  }
  return spec;
}

std::vector<cipher::RobotTypePtr> fleetTypes(const FleetSpec& spec) {
  const std::vector<cipher::RobotTypePtr> custom = cipher::makeRobotTypes(spec.rows);
  std::vector<cipher::RobotTypePtr> types;
  for (const std::string& name : spec.types) {
    cipher::RobotTypePtr type = cipher::resolveRobotType(name, custom);
    if (type == nullptr) throw std::runtime_error(fmt::format("robot type {} is not known", name));
    types.push_back(std::move(type));
  }
  return types;
}

double fleetRadius(const FleetSpec& spec) {
  double radius = 0.0;
  for (const cipher::RobotTypePtr& type : fleetTypes(spec)) {
    radius = std::max(radius, type->footprint.boundingRadius());
  }
  return radius;
}

std::string generateInstance(const GeneratorOptions& options) {
  const cipher::ProblemLimits limits;
  if (options.size < 5 || options.size > 10000) {
    throw std::invalid_argument(fmt::format("--size must be in [5, 10000], got {}", options.size));
  }
  if (options.robots < 1 || options.robots > kMaxGeneratedRobots) {
    throw std::invalid_argument(
        fmt::format("--robots must be in [1, {}], got {}", kMaxGeneratedRobots, options.robots));
  }
  const FleetSpec spec = fleetSpec(options.fleet);
  std::vector<cipher::RobotTypePtr> types = fleetTypes(spec);
  const double radius = fleetRadius(spec);
  const double size = options.size;

  // One engine per (seed, kind, robots, size, fleet): a different family never reuses the same
  // stream. The default fleet keeps the five numbers it had before fleets existed, so its files
  // stay byte-identical.
  std::vector<std::uint32_t> words = {
      static_cast<std::uint32_t>(options.seed & 0xffffffffU), static_cast<std::uint32_t>(options.seed >> 32),
      static_cast<std::uint32_t>(options.kind), static_cast<std::uint32_t>(options.robots),
      static_cast<std::uint32_t>(options.size)};
  if (options.fleet != Fleet::Sphere) words.push_back(0x100U + static_cast<std::uint32_t>(options.fleet));
  std::seed_seq sequence(words.begin(), words.end());
  Random random(sequence);
  if (spec.shuffled) {
    // Fisher-Yates with the generator's own uniform numbers: the same seed gives the same order.
    for (std::size_t i = types.size(); i > 1; --i) std::swap(types[i - 1], types[random.below(i)]);
  }

  std::string lastError = "no attempt made";
  for (int attempt = 1; attempt <= std::max(1, options.maxAttempts); ++attempt) {
    cipher::Problem problem;
    problem.robotTypes = spec.rows;
    problem.workspace.min = Eigen::Vector2d(0.0, 0.0);
    problem.workspace.max = Eigen::Vector2d(size, size);
    auto boxes = drawObstacles(options.kind, size, random);
    if (!boxes) {
      lastError = "could not place the boxes apart";
      continue;
    }
    problem.workspace.obstacles = std::move(*boxes);
    const FreeSpace space = largestFreeComponent(problem.workspace, radius);
    const double separation = 2.0 * radius + kMargin;
    const auto starts = drawPositions(options.robots, space, problem.workspace, radius, separation, random);
    const auto goals =
        starts ? drawPositions(options.robots, space, problem.workspace, radius, separation, random)
               : std::nullopt;
    if (!starts || !goals) {
      lastError = fmt::format("no room for {} robots in the free space", options.robots);
      spdlog::debug("generate: attempt {} failed: {}", attempt, lastError);
      continue;
    }
    for (std::size_t i = 0; i < starts->size(); ++i) {
      cipher::Robot robot;
      robot.type = types[i % types.size()];
      // The type's state: the position, a random yaw where it has one, a trailer's yaw equal
      // to it (straight behind the car, not jack-knifed), every other component (velocities)
      // zero. Start first, then goal, as before fleets existed.
      const auto state = [&](const Eigen::Vector2d& p) {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(robot.type->stateDim);
        x.head<2>() = p;
        if (robot.type->yawIndex >= 0) {
          x[robot.type->yawIndex] = random.uniform(-kPi, kPi);
          if (robot.type->footprint.trailer)
            x[robot.type->footprint.trailer->yawIndex] = x[robot.type->yawIndex];
        }
        return x;
      };
      robot.start = state((*starts)[i]);
      robot.goal = state((*goals)[i]);
      problem.robots.push_back(std::move(robot));
    }
    try {
      return checkedText(problem, limits);
    } catch (const std::exception& e) {
      lastError = e.what();
      spdlog::debug("generate: attempt {} rejected: {}", attempt, lastError);
    }
  }
  throw GenerationError(fmt::format("no valid {} instance with {} {} robots on {}x{} after {} draws: {}",
                                    toString(options.kind), options.robots, toString(options.fleet),
                                    options.size, options.size, options.maxAttempts, lastError));
}

// ---------------------------------------------------------------------------------------------
// Crowded families

namespace {

constexpr double kCrowdedBoxSide = 3.0;  ///< the clutter boxes' target side (m)
constexpr double kCrowdedJitter = 0.5;   ///< least room a box has to move in its grid cell (m)
constexpr std::uint32_t kCrowdedTag = 0x43524f57U;
constexpr std::uint32_t kPuzzleTag = 0x50555a5aU;
constexpr double kDiskRadius = 0.4;  ///< unicycle_first_order_0_sphere
constexpr const char* kSphereType = "unicycle_first_order_0_sphere";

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
    const FreeSpace space = largestFreeComponent(problem.workspace, radius);
    const double separation = 2.0 * radius + kMargin;
    const auto starts = drawPositions(options.robots, space, problem.workspace, radius, separation, random);
    const auto goals =
        starts ? drawPositions(options.robots, space, problem.workspace, radius, separation, random)
               : std::nullopt;
    if (!starts || !goals) {
      lastError = fmt::format("no room for {} robots in the free space", options.robots);
      spdlog::debug("generate-crowded: attempt {} failed: {}", attempt, lastError);
      continue;
    }
    for (std::size_t i = 0; i < starts->size(); ++i) {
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
      robot.start = state((*starts)[i]);
      robot.goal = state((*goals)[i]);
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

// ---------------------------------------------------------------------------------------------
// Coordination puzzles

namespace {

constexpr double kPuzzleClear = kDiskRadius + kMargin;             ///< start/goal to boxes and borders
constexpr double kPuzzleSeparation = 2.0 * kDiskRadius + kMargin;  ///< start to start, goal to goal
constexpr double kPuzzleSpacing = 1.0;  ///< what drawn positions keep from each other (m)

double r2(double value) {
  return round6(rounded(value, 0.01));
}

/// A puzzle before its seeded mirror and robot order: workspace [0, width] x [0, height].
struct PuzzleDraft {
  struct Task {
    Eigen::Vector2d start;
    Eigen::Vector2d goal;
    bool parked = false;  ///< start == goal, yaw included
  };
  double width = 0.0;
  double height = 0.0;
  std::vector<cipher::Box> boxes;
  std::vector<Task> tasks;

  void box(double x0, double y0, double x1, double y1) {
    boxes.push_back(makeBox(0.5 * (x0 + x1), 0.5 * (y0 + y1), x1 - x0, y1 - y0));
  }
  void robot(double sx, double sy, double gx, double gy, bool parked = false) {
    tasks.push_back(
        {Eigen::Vector2d(round6(sx), round6(sy)), Eigen::Vector2d(round6(gx), round6(gy)), parked});
  }
  cipher::Workspace workspace() const {
    cipher::Workspace ws;
    ws.max = Eigen::Vector2d(width, height);
    ws.obstacles = boxes;
    return ws;
  }
};

/// A rectangle positions are drawn in.
struct Region {
  double x0, y0, x1, y1;
};

/// A uniform position (0.01 m grid) in `region`, clear of the draft's boxes and borders by
/// kPuzzleClear, kPuzzleSpacing from every position in `taken` and `avoidRadius` from `avoid`.
Eigen::Vector2d drawIn(Random& random, const PuzzleDraft& draft, const Region& region,
                       const std::vector<Eigen::Vector2d>& taken,
                       const Eigen::Vector2d& avoid = Eigen::Vector2d(-1e9, -1e9), double avoidRadius = 0.0) {
  const cipher::Workspace ws = draft.workspace();
  for (int attempt = 0; attempt < 10000; ++attempt) {
    const Eigen::Vector2d p(r2(random.uniform(region.x0, region.x1)),
                            r2(random.uniform(region.y0, region.y1)));
    if (clearance(ws, p) < kPuzzleClear) continue;
    if ((p - avoid).norm() < avoidRadius) continue;
    if (std::all_of(taken.begin(), taken.end(),
                    [&](const Eigen::Vector2d& q) { return (p - q).norm() >= kPuzzleSpacing; }))
      return p;
  }
  throw GenerationError("puzzle: no free position in a region");
}

double jitter(Random& random, double length) {
  return r2(length * random.uniform(0.9, 1.1));
}

/// Two robots swap the ends of a corridor one robot wide; an alcove in the middle of one side
/// holds one of them clear of the corridor while the other passes.
void corridorAlcove(Random& random, PuzzleDraft& d) {
  const double length = jitter(random, 8.0);
  const double width = r2(random.uniform(1.1, 1.25));
  const double wall = 0.5;
  const double depth = jitter(random, 1.6);
  const double mouth = r2(random.uniform(1.2, 1.4));
  const double top = wall + width;
  d.width = length;
  d.height = round6(top + depth + wall);
  const double xa = r2(0.5 * length + random.uniform(-0.1, 0.1) * length - 0.5 * mouth);
  const double yc = wall + 0.5 * width;
  d.box(0.0, 0.0, length, wall);
  d.box(0.0, top, xa, d.height);
  d.box(xa + mouth, top, length, d.height);
  d.box(xa, top + depth, xa + mouth, d.height);
  d.robot(0.6, yc, length - 0.6, yc);
  d.robot(length - 0.6, yc, 0.6, yc);
}

/// A parked robot (start == goal) in a corridor one robot wide blocks the only path of a robot
/// going from one end to the other; a side pocket near it lets it step aside and come back.
void parkedRobot(Random& random, PuzzleDraft& d) {
  const double length = jitter(random, 9.0);
  const double width = r2(random.uniform(1.1, 1.25));
  const double wall = 0.5;
  const double depth = jitter(random, 1.6);
  const double mouth = r2(random.uniform(1.2, 1.4));
  const double top = wall + width;
  d.width = length;
  d.height = round6(top + depth + wall);
  const double xk = r2(length * random.uniform(0.45, 0.55));  // pocket centre
  const double side = random.below(2) == 0 ? -1.0 : 1.0;
  const double xp = r2(xk + side * random.uniform(1.2, 1.8));  // the parked robot
  const double yc = wall + 0.5 * width;
  d.box(0.0, 0.0, length, wall);
  d.box(0.0, top, xk - 0.5 * mouth, d.height);
  d.box(xk + 0.5 * mouth, top, length, d.height);
  d.box(xk - 0.5 * mouth, top + depth, xk + 0.5 * mouth, d.height);
  d.robot(0.6, yc, length - 0.6, yc);
  d.robot(xp, yc, xp, yc, true);
}

/// A wall across the map with one window just wider than a robot; two robots on each side go to
/// the other side.
void window(Random& random, PuzzleDraft& d) {
  d.width = jitter(random, 8.0);
  d.height = jitter(random, 6.0);
  const double thickness = r2(random.uniform(0.3, 0.6));
  const double gap = r2(random.uniform(1.05, 1.2));
  const double xw = r2(0.5 * d.width - 0.5 * thickness);
  const double yw = r2(0.5 * d.height + random.uniform(-0.1, 0.1) * d.height - 0.5 * gap);
  d.box(xw, 0.0, xw + thickness, yw);
  d.box(xw, yw + gap, xw + thickness, d.height);
  const Region left{0.6, 0.6, xw - 0.6, d.height - 0.6};
  const Region right{xw + thickness + 0.6, 0.6, d.width - 0.6, d.height - 0.6};
  std::vector<Eigen::Vector2d> starts;
  std::vector<Eigen::Vector2d> goals;
  for (int i = 0; i < 4; ++i) starts.push_back(drawIn(random, d, i < 2 ? left : right, starts));
  for (int i = 0; i < 4; ++i) goals.push_back(drawIn(random, d, i < 2 ? right : left, goals));
  for (int i = 0; i < 4; ++i) d.robot(starts[i].x(), starts[i].y(), goals[i].x(), goals[i].y());
}

/// Two rooms joined by a door one robot wide; 2-4 robots in each room go to the other room.
void doorSwap(Random& random, PuzzleDraft& d) {
  const double room = jitter(random, 4.0);
  d.height = jitter(random, 4.0);
  const double thickness = r2(random.uniform(0.25, 0.4));
  const double door = r2(random.uniform(1.1, 1.3));
  d.width = round6(2.0 * room + thickness);
  const double yd = r2(0.5 * d.height + random.uniform(-0.15, 0.15) * d.height - 0.5 * door);
  d.box(room, 0.0, room + thickness, yd);
  d.box(room, yd + door, room + thickness, d.height);
  const int perRoom = 2 + static_cast<int>(random.below(3));
  const Region a{0.6, 0.6, room - 0.6, d.height - 0.6};
  const Region b{room + thickness + 0.6, 0.6, d.width - 0.6, d.height - 0.6};
  // Nobody starts or ends in the doorway's mouth.
  const Eigen::Vector2d doorway(room + 0.5 * thickness, yd + 0.5 * door);
  std::vector<Eigen::Vector2d> starts;
  std::vector<Eigen::Vector2d> goals;
  for (int i = 0; i < 2 * perRoom; ++i)
    starts.push_back(drawIn(random, d, i < perRoom ? a : b, starts, doorway, 1.3));
  for (int i = 0; i < 2 * perRoom; ++i)
    goals.push_back(drawIn(random, d, i < perRoom ? b : a, goals, doorway, 1.3));
  for (std::size_t i = 0; i < starts.size(); ++i)
    d.robot(starts[i].x(), starts[i].y(), goals[i].x(), goals[i].y());
}

/// 4-6 robots evenly around a central square obstacle, each going to the diametrically opposite
/// position.
void roundabout(Random& random, PuzzleDraft& d) {
  const double side = jitter(random, 7.0);
  const double island = jitter(random, 2.0);
  const int n = 4 + static_cast<int>(random.below(3));
  const double rho = r2(0.5 * side - random.uniform(0.7, 1.0));
  const double phase = random.uniform(0.0, 2.0 * kPi / n);
  d.width = side;
  d.height = side;
  const double c = 0.5 * side;
  d.box(c - 0.5 * island, c - 0.5 * island, c + 0.5 * island, c + 0.5 * island);
  for (int i = 0; i < n; ++i) {
    const double angle = phase + 2.0 * kPi * i / n;
    const double x = r2(c + rho * std::cos(angle));
    const double y = r2(c + rho * std::sin(angle));
    d.robot(x, y, 2.0 * c - x, 2.0 * c - y);
  }
}

/// A 10 x 10 m map with a regular grid of small square posts (gaps 1.2-1.5 m); 6-8 robots cross
/// it from the outermost lane on one side to the outermost lane on the opposite side, as evenly
/// over the four directions as the count allows.
void forest(Random& random, PuzzleDraft& d) {
  d.width = 10.0;
  d.height = 10.0;
  const double post = r2(random.uniform(0.3, 0.5));
  const double gap = r2(random.uniform(1.2, 1.5));
  const double pitch = post + gap;
  const int m = static_cast<int>(std::floor(10.0 / pitch));
  const double first = 0.5 * (10.0 - (m - 1) * pitch);
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < m; ++i) {
      const double x = first + i * pitch;
      const double y = first + j * pitch;
      d.box(x - 0.5 * post, y - 0.5 * post, x + 0.5 * post, y + 0.5 * post);
    }
  }
  // Lanes run between neighbouring posts; robots start and end on lane crossings.
  const int lanes = m - 1;
  const auto lane = [&](int k) { return round6(first + (k + 0.5) * pitch); };
  const int n = 6 + static_cast<int>(random.below(3));
  const auto offset = static_cast<int>(random.below(4));
  std::vector<Eigen::Vector2d> starts;
  std::vector<Eigen::Vector2d> goals;
  // A direction's start (or goal) crossing: on its first (last) lane, at lane `along` across,
  // never a corner crossing (which two directions would share).
  const auto slot = [&](int direction, bool atStart, int along) {
    const int near = atStart ? 0 : lanes - 1;
    const int far = atStart ? lanes - 1 : 0;
    switch (direction) {
      case 0:  // west to east
        return Eigen::Vector2d(lane(near), lane(along));
      case 1:  // east to west
        return Eigen::Vector2d(lane(far), lane(along));
      case 2:  // south to north
        return Eigen::Vector2d(lane(along), lane(near));
      default:  // north to south
        return Eigen::Vector2d(lane(along), lane(far));
    }
  };
  const auto isFree = [&](const std::vector<Eigen::Vector2d>& taken, const Eigen::Vector2d& p) {
    return std::all_of(taken.begin(), taken.end(),
                       [&](const Eigen::Vector2d& q) { return (p - q).norm() >= kPuzzleSpacing; });
  };
  for (int i = 0; i < n; ++i) {
    const int direction = (i + offset) % 4;
    Eigen::Vector2d start;
    Eigen::Vector2d goal;
    do start = slot(direction, true, 1 + static_cast<int>(random.below(static_cast<std::size_t>(lanes - 2))));
    while (!isFree(starts, start));
    do goal = slot(direction, false, 1 + static_cast<int>(random.below(static_cast<std::size_t>(lanes - 2))));
    while (!isFree(goals, goal));
    starts.push_back(start);
    goals.push_back(goal);
    d.robot(start.x(), start.y(), goal.x(), goal.y());
  }
}

/// Throws GenerationError unless every start and goal keeps the puzzle clearances.
void checkPuzzleClearances(const cipher::Problem& problem) {
  const std::size_t n = problem.robots.size();
  for (std::size_t i = 0; i < n; ++i) {
    const cipher::Robot& r = problem.robots[i];
    for (const Eigen::Vector2d& p : {r.startPosition(), r.goalPosition()}) {
      if (clearance(problem.workspace, p) < kPuzzleClear - 1e-9) {
        throw GenerationError(
            fmt::format("puzzle: robot {} at ({}, {}) is too close to a box or border", i, p.x(), p.y()));
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      const cipher::Robot& o = problem.robots[j];
      if ((r.startPosition() - o.startPosition()).norm() < kPuzzleSeparation - 1e-9 ||
          (r.goalPosition() - o.goalPosition()).norm() < kPuzzleSeparation - 1e-9) {
        throw GenerationError(fmt::format("puzzle: robots {} and {} are too close", j, i));
      }
    }
  }
}

}  // namespace

const char* toString(PuzzleKind kind) {
  switch (kind) {
    case PuzzleKind::CorridorAlcove:
      return "corridor_alcove";
    case PuzzleKind::ParkedRobot:
      return "parked_robot";
    case PuzzleKind::Window:
      return "window";
    case PuzzleKind::DoorSwap:
      return "door_swap";
    case PuzzleKind::Roundabout:
      return "roundabout";
    case PuzzleKind::Forest:
      return "forest";
  }
  return "unknown";
}

const std::vector<PuzzleKind>& allPuzzleKinds() {
  static const std::vector<PuzzleKind> kinds = {PuzzleKind::CorridorAlcove, PuzzleKind::ParkedRobot,
                                                PuzzleKind::Window,         PuzzleKind::DoorSwap,
                                                PuzzleKind::Roundabout,     PuzzleKind::Forest};
  return kinds;
}

bool parsePuzzleKind(const std::string& text, PuzzleKind& out) {
  return parseByName(text, allPuzzleKinds(), out);
}

std::string generatePuzzle(const PuzzleOptions& options) {
  const std::vector<std::uint32_t> words = {static_cast<std::uint32_t>(options.seed & 0xffffffffU),
                                            static_cast<std::uint32_t>(options.seed >> 32), kPuzzleTag,
                                            static_cast<std::uint32_t>(options.kind)};
  std::seed_seq sequence(words.begin(), words.end());
  Random random(sequence);
  PuzzleDraft d;
  switch (options.kind) {
    case PuzzleKind::CorridorAlcove:
      corridorAlcove(random, d);
      break;
    case PuzzleKind::ParkedRobot:
      parkedRobot(random, d);
      break;
    case PuzzleKind::Window:
      window(random, d);
      break;
    case PuzzleKind::DoorSwap:
      doorSwap(random, d);
      break;
    case PuzzleKind::Roundabout:
      roundabout(random, d);
      break;
    case PuzzleKind::Forest:
      forest(random, d);
      break;
  }
  // The seeded variations every kind shares: a mirror in x and/or y, the robots' order, yaws.
  const bool mirrorX = random.below(2) == 1;
  const bool mirrorY = random.below(2) == 1;
  const auto mirror = [&](Eigen::Vector2d p) {
    if (mirrorX) p.x() = round6(d.width - p.x());
    if (mirrorY) p.y() = round6(d.height - p.y());
    return p;
  };
  std::vector<std::size_t> order(d.tasks.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[random.below(i)]);

  cipher::Problem problem;
  problem.workspace.max = Eigen::Vector2d(d.width, d.height);
  for (const cipher::Box& box : d.boxes) {
    const Eigen::Vector2d c = mirror(box.center);
    problem.workspace.obstacles.push_back(makeBox(c.x(), c.y(), box.size.x(), box.size.y()));
  }
  const cipher::RobotTypePtr type = cipher::findRobotType(kSphereType);
  for (const std::size_t index : order) {
    const PuzzleDraft::Task& task = d.tasks[index];
    cipher::Robot robot;
    robot.type = type;
    const Eigen::Vector2d s = mirror(task.start);
    const Eigen::Vector2d g = mirror(task.goal);
    const double startYaw = r2(random.uniform(-kPi, kPi));
    const double goalYaw = task.parked ? startYaw : r2(random.uniform(-kPi, kPi));
    robot.start = Eigen::Vector3d(s.x(), s.y(), startYaw);
    robot.goal = Eigen::Vector3d(g.x(), g.y(), goalYaw);
    problem.robots.push_back(std::move(robot));
  }
  checkPuzzleClearances(problem);
  try {
    return checkedText(problem, cipher::ProblemLimits{});
  } catch (const std::exception& e) {
    throw GenerationError(
        fmt::format("puzzle {} seed {}: {}", toString(options.kind), options.seed, e.what()));
  }
}

}  // namespace bench
