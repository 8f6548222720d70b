// Small coordination puzzles for unicycle_first_order_0_sphere disks: corridors with an alcove
// or a parked robot, a window, a door, a roundabout and a forest of posts (generatePuzzle).

#include <fmt/format.h>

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
using detail::clearance;
using detail::kDiskRadius;
using detail::kMargin;
using detail::kPi;
using detail::kSphereType;
using detail::makeBox;
using detail::parseByName;
using detail::Random;
using detail::round6;
using detail::rounded;

constexpr std::uint32_t kPuzzleTag = 0x50555a5aU;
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
