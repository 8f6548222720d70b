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
#include "generator_detail.hpp"

namespace bench {

namespace {

constexpr double kBoxGap = 2.0;          ///< minimum gap between two clutter boxes (m)
constexpr int kTriesPerBox = 2000;       ///< placements tried per clutter box
constexpr int kTriesPerPosition = 4000;  ///< placements tried per start or goal

double distanceToBox(const cipher::Box& box, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = ((p - box.center).cwiseAbs() - 0.5 * box.size).cwiseMax(0.0);
  return d.norm();
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// What every generator draws with (generator_detail.hpp)

namespace detail {

cipher::Box makeBox(double cx, double cy, double w, double h) {
  cipher::Box box;
  box.center = Eigen::Vector2d(round6(cx), round6(cy));
  box.size = Eigen::Vector2d(round6(w), round6(h));
  return box;
}

double clearance(const cipher::Workspace& ws, const Eigen::Vector2d& p) {
  double c = std::min({p.x() - ws.min.x(), ws.max.x() - p.x(), p.y() - ws.min.y(), ws.max.y() - p.y()});
  for (const cipher::Box& box : ws.obstacles) c = std::min(c, distanceToBox(box, p));
  return c;
}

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

std::optional<Endpoints> drawEndpoints(int n, const cipher::Workspace& ws, double radius, Random& random) {
  const FreeSpace space = largestFreeComponent(ws, radius);
  const double separation = 2.0 * radius + kMargin;
  auto starts = drawPositions(n, space, ws, radius, separation, random);
  if (!starts) return std::nullopt;
  auto goals = drawPositions(n, space, ws, radius, separation, random);
  if (!goals) return std::nullopt;
  return Endpoints{std::move(*starts), std::move(*goals)};
}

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

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// Fleets and the instance kinds (generateInstance)

namespace {

using detail::checkedText;
using detail::drawEndpoints;
using detail::Endpoints;
using detail::kMaxGeneratedRobots;
using detail::kPi;
using detail::makeBox;
using detail::parseByName;
using detail::Random;
using detail::round6;
using detail::rounded;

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
  if (kind == InstanceKind::Warehouse) return warehouseLayout(static_cast<int>(size)).racks;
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
    case InstanceKind::Warehouse:
      return "warehouse";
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
  if (text == toString(InstanceKind::Warehouse)) {
    out = InstanceKind::Warehouse;
    return true;
  }
  return parseByName(text, allInstanceKinds(), out);
}

WarehouseLayout warehouseLayout(int size) {
  if (size < 20) throw std::invalid_argument(fmt::format("a warehouse needs --size >= 20, got {}", size));
  constexpr double kRackLength = 8.0;
  constexpr double kRackDepth = 2.4;
  constexpr double kTooth = 1.025;  ///< four teeth and three pockets of kPocket make a rack face
  constexpr double kPocket = 1.3;   ///< pocket width (and station width)
  constexpr double kPocketDepth = 1.1;
  constexpr double kSpine = kRackDepth - 2.0 * kPocketDepth;
  constexpr double kSpot = 0.55;  ///< a spot's distance from the pocket's back wall
  constexpr double kAisle = 3.2;
  constexpr double kCrossAisle = 3.0;
  constexpr double kSideMargin = 3.0;
  constexpr double kStationBand = 4.5;
  constexpr double kStationPitch = 2.0;
  const double s = size;
  const auto columns =
      static_cast<int>(std::floor((s - 2.0 * kSideMargin + kCrossAisle) / (kRackLength + kCrossAisle)));
  const auto rows =
      static_cast<int>(std::floor((s - kSideMargin - kStationBand + kAisle) / (kRackDepth + kAisle)));
  const double width = columns * kRackLength + (columns - 1) * kCrossAisle;
  const double height = rows * kRackDepth + (rows - 1) * kAisle;
  const double x0 = kSideMargin + 0.5 * (s - 2.0 * kSideMargin - width);
  const double y0 = kStationBand + 0.5 * (s - kSideMargin - kStationBand - height);
  WarehouseLayout layout;
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      const double left = x0 + column * (kRackLength + kCrossAisle);
      const double bottom = y0 + row * (kRackDepth + kAisle);
      layout.racks.push_back(
          makeBox(left + 0.5 * kRackLength, bottom + 0.5 * kRackDepth, kRackLength, kSpine));
      for (int tooth = 0; tooth < 4; ++tooth) {
        const double x = left + tooth * (kTooth + kPocket);
        layout.racks.push_back(makeBox(x + 0.5 * kTooth, bottom + 0.5 * kRackDepth, kTooth, kRackDepth));
        if (tooth == 3) continue;
        const double pocket = x + kTooth + 0.5 * kPocket;
        layout.taskSpots.emplace_back(round6(pocket), round6(bottom + kPocketDepth - kSpot));
        layout.taskSpots.emplace_back(round6(pocket), round6(bottom + kRackDepth - kPocketDepth + kSpot));
      }
    }
  }
  // Stations: pockets in a wall along the bottom border, every 2 m.
  double wall = 0.0;
  for (double x = kStationPitch; x <= s - kStationPitch + 1e-9; x += kStationPitch) {
    const double from = x - 0.5 * kPocket;
    layout.racks.push_back(makeBox(0.5 * (wall + from), 0.5 * kPocketDepth, from - wall, kPocketDepth));
    layout.taskSpots.emplace_back(round6(x), round6(kPocketDepth - kSpot));
    wall = x + 0.5 * kPocket;
  }
  layout.racks.push_back(makeBox(0.5 * (wall + s), 0.5 * kPocketDepth, s - wall, kPocketDepth));
  return layout;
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
    const std::optional<Endpoints> endpoints =
        drawEndpoints(options.robots, problem.workspace, radius, random);
    if (!endpoints) {
      lastError = fmt::format("no room for {} robots in the free space", options.robots);
      spdlog::debug("generate: attempt {} failed: {}", attempt, lastError);
      continue;
    }
    for (std::size_t i = 0; i < endpoints->starts.size(); ++i) {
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
      robot.start = state(endpoints->starts[i]);
      robot.goal = state(endpoints->goals[i]);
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

}  // namespace bench
