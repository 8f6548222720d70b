#include "cipher/mapf/lattice.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <queue>
#include <unordered_set>
#include <utility>

#include "cipher/geometry/geometry.hpp"
#include "lattice_grid.hpp"

namespace cipher::lattice {

namespace detail {
namespace {

/// Problems of at most this many robots try every lattice placement and the finer lattice.
constexpr std::size_t kFewRobots = 8;

class LatticePlanner {
 public:
  LatticePlanner(const Problem& problem, const Settings& settings, const StopCondition& stop,
                 const Vec& shift, double scale = 1.0, bool joint = false)
      : problem_(problem), settings_(settings), stop_(stop), shift_(shift), scale_(scale), joint_(joint) {}

  Result run() {
    Result out;
    if (!setUp(out)) return out;
    std::vector<std::vector<Vec>> paths(problem_.robots.size());
    if (joint_) {
      // A few robots that no order lets through one after another (a swap through a door): a
      // joint search, in which any robot may wait or step aside for any other.
      if (!jointPlan(out, paths)) {
        out.reason = fmt::format("no joint plan of the {} robots within {} constraint-tree nodes",
                                 problem_.robots.size(), kJointNodes);
        return out;
      }
      return finish(out, paths);
    }
    if (!planInOrder(out, paths)) return out;
    return finish(out, paths);
  }

 private:
  // The lattice for the largest robot, each robot's attachment to it and its hops to the goal,
  // and the centres a robot resting on each goal would block. False (with the reason in `out`)
  // when the lattice would be too large or a robot cannot use it.
  bool setUp(Result& out) {
    const std::size_t n = problem_.robots.size();
    double largest = 0.0;
    double slowest = std::numeric_limits<double>::infinity();
    for (const Robot& r : problem_.robots) {
      largest = std::max(largest, r.radius());
      slowest = std::min(slowest, r.type->maxSpeed);
    }
    out.side = (2.0 * largest + settings_.clearance) * scale_;
    const Vec size = problem_.workspace.max - problem_.workspace.min;
    const double cells = (std::floor(size.x() / out.side) + 1.0) * (std::floor(size.y() / out.side) + 1.0);
    if (n == 0 || cells > static_cast<double>(settings_.maxCells)) {
      out.reason = fmt::format("a lattice of {:.0f} cells of {:.3f} m is beyond the limit of {}", cells,
                               out.side, settings_.maxCells);
      return false;
    }
    grid_ = buildGrid(problem_.workspace, out.side, largest, shift_);
    out.cells = static_cast<std::size_t>(std::count(grid_.usable.begin(), grid_.usable.end(), 1));
    substeps_ = std::max(1, static_cast<int>(std::ceil(out.side / (slowest * settings_.dt) - 1e-9)));

    attachments_.resize(n);
    hops_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Robot& r = problem_.robots[i];
      Attachment& a = attachments_[i];
      a.fromStart = centresNear(grid_, r.startPosition(), r.radius(), problem_.workspace);
      a.toGoal = centresNear(grid_, r.goalPosition(), r.radius(), problem_.workspace);
      a.direct = (r.goalPosition() - r.startPosition()).norm() <= grid_.side &&
                 geometry::sweptDiskClearOfObstacles(r.startPosition(), r.goalPosition(), r.radius(),
                                                     problem_.workspace);
      if (!a.direct && (a.fromStart.empty() || a.toGoal.empty())) {
        out.reason = fmt::format("robot {}: its {} is not within {:.3f} m of a lattice cell it can reach", i,
                                 a.fromStart.empty() ? "start" : "goal", grid_.side);
        out.offLattice = true;
        return false;
      }
      hops_[i] = hopsToGoal(grid_, a);
      if (!a.direct && startHops(static_cast<int>(i)) < 0) {
        out.reason = fmt::format("robot {}: its goal cannot be reached on the lattice", i);
        out.offLattice = true;
        return false;
      }
    }

    // The centres a robot resting on each goal would block (for the largest robot there).
    goalCells_.assign(n, {});
    for (std::size_t i = 0; i < n; ++i) {
      const Vec g = problem_.robots[i].goalPosition();
      const double reach = largest + problem_.robots[i].radius() + settings_.clearance;
      const int span = static_cast<int>(std::ceil(reach / grid_.side));
      for (int y = std::max(0, grid_.bucketY(g.y()) - span);
           y <= std::min(grid_.ny - 1, grid_.bucketY(g.y()) + span); ++y) {
        for (int x = std::max(0, grid_.bucketX(g.x()) - span);
             x <= std::min(grid_.nx - 1, grid_.bucketX(g.x()) + span); ++x) {
          if ((grid_.centre(grid_.id(x, y)) - g).norm() < reach) goalCells_[i].push_back(grid_.id(x, y));
        }
      }
    }

    return true;
  }

  // One prioritized pass on the lattice: the reservations of the robots planned so far, and the
  // operations that plan, take back and plan again a robot. Priority restarts keep one (and
  // its failure counts) and reset it.
  struct Pass {
    LatticePlanner& owner;
    Result& out;
    std::vector<std::vector<Vec>>& paths;
    Reservations reserved;
    std::vector<int> failures;
    std::vector<int> startDisk;
    std::vector<int> restDisk;
    std::vector<int> rank;

    Pass(LatticePlanner& planner, Result& result, std::vector<std::vector<Vec>>& planned, std::size_t n)
        : owner(planner),
          out(result),
          paths(planned),
          reserved(planner.grid_, planner.settings_.clearance, n),
          failures(n, 0),
          startDisk(n, -1),
          restDisk(n, -1),
          rank(n, 0) {}

    // Everybody back on their start, nobody planned, in `order`.
    void reset(const std::vector<int>& order) {
      reserved.reset();
      owner.goalCover_.assign(owner.grid_.usable.size(), 0);
      for (const std::vector<int>& covered : owner.goalCells_) {
        for (int v : covered) ++owner.goalCover_[static_cast<std::size_t>(v)];
      }
      const auto& robots = owner.problem_.robots;
      for (std::size_t i = 0; i < robots.size(); ++i) {
        startDisk[i] =
            reserved.addDisk({robots[i].startPosition(), robots[i].radius(), 0, static_cast<int>(i), true});
        rank[static_cast<std::size_t>(order[i])] = static_cast<int>(i);
      }
    }
    // A robot about to be planned: its start no longer counts as an obstacle (its moves do), nor
    // its goal as somebody else's.
    void begin(int robot) {
      reserved.disk(startDisk[static_cast<std::size_t>(robot)]).from = -1;
      for (int v : owner.goalCells_[static_cast<std::size_t>(robot)]) {
        --owner.goalCover_[static_cast<std::size_t>(v)];
      }
    }
    void commit(int robot, std::vector<Vec> path) {
      const double radius = owner.problem_.robots[static_cast<std::size_t>(robot)].radius();
      for (std::size_t k = 0; k + 1 < path.size(); ++k) {
        reserved.addMove({path[k], path[k + 1], radius, static_cast<int>(k), robot, 0});
      }
      restDisk[static_cast<std::size_t>(robot)] =
          reserved.addDisk({path.back(), radius, static_cast<int>(path.size()) - 1, robot, false});
      paths[static_cast<std::size_t>(robot)] = std::move(path);
    }
    // The inverse of begin + commit: the robot is back on its start, unplanned.
    void unplan(int robot) {
      reserved.retire(robot);
      reserved.disk(restDisk[static_cast<std::size_t>(robot)]).from = -1;
      reserved.disk(startDisk[static_cast<std::size_t>(robot)]).from = 0;
      for (int v : owner.goalCells_[static_cast<std::size_t>(robot)]) {
        ++owner.goalCover_[static_cast<std::size_t>(v)];
      }
    }
    std::optional<std::vector<Vec>> plan(int robot) {
      return owner.search(robot, reserved, out.expansions, failures[static_cast<std::size_t>(robot)] >= 2);
    }
    // Takes `others` (planned robots) out, plans `robot` (begun, unplanned), then plans them again
    // in their order. If any of that fails, everything is put back as it was and false returned.
    bool displace(int robot, std::vector<int> others) {
      if (others.empty() || others.size() > kMaxCulprits) return false;
      std::sort(others.begin(), others.end(), [this](int a, int b) {
        return rank[static_cast<std::size_t>(a)] < rank[static_cast<std::size_t>(b)];
      });
      std::vector<std::vector<Vec>> old;
      for (int c : others) {
        old.push_back(paths[static_cast<std::size_t>(c)]);
        unplan(c);
      }
      std::size_t replanned = 0;
      bool ok = false;
      if (std::optional<std::vector<Vec>> path = plan(robot)) {
        commit(robot, std::move(*path));
        ok = true;
        for (; replanned < others.size() && ok; ++replanned) {
          const int c = others[replanned];
          begin(c);
          std::optional<std::vector<Vec>> again = plan(c);
          if (again) {
            commit(c, std::move(*again));
          } else {
            unplan(c);
            ok = false;
          }
        }
        if (!ok) {
          unplan(robot);
          begin(robot);
          for (std::size_t k = 0; k + 1 < replanned; ++k) unplan(others[k]);
        }
      }
      if (!ok) {
        for (std::size_t k = 0; k < others.size(); ++k) {
          begin(others[k]);
          commit(others[k], std::move(old[k]));
        }
        return false;
      }
      ++out.repairs;
      return true;
    }
  };

  // Every robot in turn around those planned before it, with priority restarts. False (with the
  // reason in `out`) when stopped or out of restarts.
  bool planInOrder(Result& out, std::vector<std::vector<Vec>>& paths) {
    const std::size_t n = problem_.robots.size();
    std::vector<int> order = initialOrder();
    const int maxRestarts = settings_.maxRestarts < 0 ? static_cast<int>(n) : settings_.maxRestarts;
    Pass pass(*this, out, paths, n);
    for (int attempt = 0;; ++attempt) {
      pass.reset(order);
      int failed = -1;
      for (int robot : order) {
        if (stop_.shouldStop()) {
          out.reason = "stopped";
          return false;
        }
        pass.begin(robot);
        // Robots planned before that pass its goal after it could be there are planned again
        // after it (around it resting there) where that works: a late pass would make it wait
        // for it, or find no time at all to arrive.
        const Robot& r = problem_.robots[static_cast<std::size_t>(robot)];
        std::vector<int> passers;
        pass.reserved.robotsPassing(r.goalPosition(), r.radius(), startHops(robot), passers);
        if (pass.displace(robot, std::move(passers))) continue;
        // Otherwise it is planned around them; if that fails, the planned robots on its
        // shortest way (at the steps it would pass there) and across its goal after it would
        // arrive are planned again after it.
        std::optional<std::vector<Vec>> path = pass.plan(robot);
        if (path) {
          pass.commit(robot, std::move(*path));
        } else if (!pass.displace(robot, culpritsOf(robot, pass.reserved))) {
          failed = robot;
          break;
        }
      }
      if (failed < 0) break;
      // The robots on whose starts its way would run (found by a search that ignores the
      // starts) go first, then the failed robot, then the others in their order. A robot that
      // fails again (robots on each other's way) goes first and no longer treats the unplanned
      // starts as obstacles; the robots on its way come right after it and have to make room.
      std::vector<int> blockers = blockersOf(failed, pass.reserved, out.expansions);
      const bool again = ++pass.failures[static_cast<std::size_t>(failed)] >= 2;
      const bool progress = order.front() != failed || !blockers.empty();
      if (!progress || attempt >= maxRestarts) {
        out.reason = fmt::format(
            "robot {}: no path on the lattice around the robots before it ({} restart(s))", failed, attempt);
        out.restarts = attempt;
        return false;
      }
      spdlog::debug("lattice: robot {} found no path (attempt {}); {} robot(s) on its way go first: {}",
                    failed, attempt + 1, blockers.size(), fmt::join(blockers, ", "));
      std::vector<int> next;
      if (again) next.push_back(failed);
      next.insert(next.end(), blockers.begin(), blockers.end());
      if (!again) next.push_back(failed);
      for (int robot : order) {
        if (std::find(next.begin(), next.end(), robot) == next.end()) next.push_back(robot);
      }
      order = std::move(next);
      out.restarts = attempt + 1;
    }

    return true;
  }

 public:
  Result& finish(Result& out, const std::vector<std::vector<Vec>>& paths) const {
    out.trajectories.resize(paths.size());
    for (std::size_t i = 0; i < paths.size(); ++i) out.trajectories[i] = sample(problem_.robots[i], paths[i]);
    out.solved = true;
    out.reason.clear();
    return out;
  }

  /// Conflict-based search over every robot on the lattice (constraints on single moves, and on
  /// arriving while another would still pass the goal), the constraint tree ordered by sum of
  /// arrival steps, then by the number of conflicts. At most kJointNodes nodes are expanded.
  bool jointPlan(Result& out, std::vector<std::vector<Vec>>& paths) {
    const std::size_t n = problem_.robots.size();
    const Reservations none(grid_, settings_.clearance, n);
    goalCover_.assign(grid_.usable.size(), 0);  // everybody is planned at once: no goal to keep clear
    struct Node {
      std::vector<MoveConstraints> constraints;
      std::vector<std::vector<int>> paths;
      int cost = 0;
      int conflicts = 0;
      JointConflict first;  ///< the earliest conflict, when there is one
    };
    std::vector<Node> tree;
    const auto cost = [](const std::vector<std::vector<int>>& p) {
      int sum = 0;
      for (const auto& path : p) sum += static_cast<int>(path.size()) - 1;
      return sum;
    };
    std::vector<double> radii;
    for (const Robot& r : problem_.robots) radii.push_back(r.radius());
    std::vector<std::vector<Vec>> positions(n);
    // The robot's own path stays out of what it avoids.
    const auto replan = [&](int robot, MoveConstraints& c, const std::vector<std::vector<int>>& current) {
      for (std::size_t i = 0; i < n; ++i) {
        positions[i] = static_cast<int>(i) == robot ? std::vector<Vec>()
                                                    : positionsAlong(static_cast<int>(i), current[i]);
      }
      c.others = &positions;
      c.otherRadii = &radii;
      auto path = searchVertices(robot, none, out.expansions, true, &c);
      c.others = nullptr;
      c.otherRadii = nullptr;
      return path;
    };
    Node root;
    root.constraints.resize(n);
    root.paths.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      auto path = replan(static_cast<int>(i), root.constraints[i], root.paths);
      if (!path) return false;
      root.paths[i] = std::move(*path);
    }
    root.cost = cost(root.paths);
    root.conflicts = countConflicts(root.paths, &root.first);
    tree.push_back(std::move(root));
    using Entry = std::tuple<int, int, int>;  // cost, conflicts, node
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    open.emplace(tree[0].cost, tree[0].conflicts, 0);
    for (int expanded = 0; !open.empty() && expanded < kJointNodes; ++expanded) {
      if (stop_.shouldStop()) return false;
      const int id = std::get<2>(open.top());
      open.pop();
      if (tree[static_cast<std::size_t>(id)].conflicts == 0) {
        for (std::size_t i = 0; i < n; ++i) {
          paths[i] = positionsAlong(static_cast<int>(i), tree[static_cast<std::size_t>(id)].paths[i]);
        }
        out.joint = true;
        out.jointNodes = expanded + 1;
        return true;
      }
      const JointConflict first = tree[static_cast<std::size_t>(id)].first;
      for (const int robot : {first.a, first.b}) {
        Node child = tree[static_cast<std::size_t>(id)];
        const auto& mine = child.paths[static_cast<std::size_t>(robot)];
        MoveConstraints& c = child.constraints[static_cast<std::size_t>(robot)];
        const int last = static_cast<int>(mine.size()) - 1;
        if (first.step >= last) {
          c.arriveNoEarlierThan(first.step + 1);  // it was resting on its goal
        } else {
          c.forbid(mine[static_cast<std::size_t>(first.step)], mine[static_cast<std::size_t>(first.step) + 1],
                   first.step);
        }
        auto path = replan(robot, c, child.paths);
        if (!path) continue;
        child.paths[static_cast<std::size_t>(robot)] = std::move(*path);
        child.cost = cost(child.paths);
        child.conflicts = countConflicts(child.paths, &child.first);
        tree.push_back(std::move(child));
        open.emplace(tree.back().cost, tree.back().conflicts, static_cast<int>(tree.size()) - 1);
      }
    }
    spdlog::debug("lattice: joint search of {} robots gave up after {} constraint-tree nodes", n,
                  tree.size());
    return false;
  }

  struct JointConflict {
    int a = -1;
    int b = -1;
    int step = -1;
  };

  /// Conflicting (pair, step)s among the robots' lattice paths (a robot rests on its goal after
  /// its last step); the earliest one in `first`.
  int countConflicts(const std::vector<std::vector<int>>& vertexPaths, JointConflict* first) const {
    const std::size_t n = vertexPaths.size();
    std::size_t steps = 0;
    for (const auto& p : vertexPaths) steps = std::max(steps, p.size());
    const auto at = [&](std::size_t i, std::size_t k) {
      const auto& p = vertexPaths[i];
      return position(static_cast<int>(i), p[std::min(k, p.size() - 1)]);
    };
    int count = 0;
    for (std::size_t k = 0; k < steps; ++k) {
      for (std::size_t i = 0; i < n; ++i) {
        const Vec a0 = at(i, k);
        const Vec a1 = at(i, k + 1);
        const double ri = problem_.robots[i].radius();
        for (std::size_t j = i + 1; j < n; ++j) {
          // Both resting for ever from here: only a step where one of them still moves counts.
          if (k + 1 >= vertexPaths[i].size() && k + 1 >= vertexPaths[j].size() && k + 1 < steps) continue;
          const double reach = ri + problem_.robots[j].radius() + settings_.clearance;
          if (geometry::closestApproach(a0, a1, at(j, k), at(j, k + 1)).distance >= reach) continue;
          if (count++ == 0 && first != nullptr)
            *first = {static_cast<int>(i), static_cast<int>(j), static_cast<int>(k)};
        }
      }
    }
    return count;
  }

 private:
  int startHops(int robot) const {
    const Attachment& a = attachments_[static_cast<std::size_t>(robot)];
    if (a.direct) return 1;
    int best = -1;
    for (int v : a.fromStart) {
      const int h = hopsAt(hops_[static_cast<std::size_t>(robot)], v);
      if (h >= 0 && (best < 0 || h + 1 < best)) best = h + 1;
    }
    return best;
  }

  /// The planned robots on `robot`'s shortest way on the lattice (at the steps it would pass
  /// there without waiting) and those passing its goal after it would arrive.
  std::vector<int> culpritsOf(int robot, const Reservations& reserved) const {
    std::vector<int> culprits;
    const Robot& r = problem_.robots[static_cast<std::size_t>(robot)];
    const Attachment& att = attachments_[static_cast<std::size_t>(robot)];
    const Hops& hops = hops_[static_cast<std::size_t>(robot)];
    std::vector<Vec> way{r.startPosition()};
    if (!att.direct) {
      int v = -1;
      for (int a : att.fromStart) {
        if (hopsAt(hops, a) >= 0 && (v < 0 || hopsAt(hops, a) < hopsAt(hops, v))) v = a;
      }
      while (v >= 0 && hopsAt(hops, v) > 1) {
        way.push_back(grid_.centre(v));
        int next = -1;
        grid_.forNeighbours(v, [&](int w) {
          if (next < 0 && hopsAt(hops, w) == hopsAt(hops, v) - 1) next = w;
        });
        v = next;
      }
      if (v >= 0) way.push_back(grid_.centre(v));
    }
    way.push_back(r.goalPosition());
    for (std::size_t k = 0; k + 1 < way.size(); ++k) {
      reserved.robotsMet(way[k], way[k + 1], r.radius(), static_cast<int>(k), culprits);
    }
    reserved.robotsPassing(r.goalPosition(), r.radius(), static_cast<int>(way.size()) - 1, culprits);
    culprits.erase(std::remove(culprits.begin(), culprits.end(), robot), culprits.end());
    return culprits;
  }

  /// The unplanned robots whose starts the failed robot's way runs into, by a search that ignores
  /// them (empty when even that finds nothing).
  std::vector<int> blockersOf(int robot, const Reservations& reserved, std::size_t& expansions) const {
    std::vector<int> blockers;
    const std::optional<std::vector<Vec>> path = search(robot, reserved, expansions, true);
    if (!path) return blockers;
    const double radius = problem_.robots[static_cast<std::size_t>(robot)].radius();
    for (std::size_t k = 0; k + 1 < path->size(); ++k)
      reserved.startsHit((*path)[k], (*path)[k + 1], radius, blockers);
    blockers.erase(std::remove(blockers.begin(), blockers.end(), robot), blockers.end());
    return blockers;
  }

  /// Longest way first, except that a robot whose goal is on another's start goes after it (as
  /// far as such pairs are not circular).
  std::vector<int> initialOrder() const {
    const std::size_t n = problem_.robots.size();
    std::vector<std::vector<int>> after(n);
    std::vector<int> before(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const Robot& ri = problem_.robots[i];
      for (std::size_t j = 0; j < n; ++j) {
        const Robot& rj = problem_.robots[j];
        if (i == j) continue;
        if ((ri.goalPosition() - rj.startPosition()).norm() <
            ri.radius() + rj.radius() + settings_.clearance) {
          after[j].push_back(static_cast<int>(i));  // j before i
          ++before[i];
        }
      }
    }
    auto longer = [this](int a, int b) {
      const int ha = startHops(a);
      const int hb = startHops(b);
      return ha != hb ? ha < hb : a > b;  // priority_queue: top = most hops, then lowest index
    };
    std::priority_queue<int, std::vector<int>, decltype(longer)> ready(longer);
    for (std::size_t i = 0; i < n; ++i) {
      if (before[i] == 0) ready.push(static_cast<int>(i));
    }
    std::vector<int> order;
    std::vector<char> placed(n, 0);
    while (order.size() < n) {
      if (ready.empty()) {
        // A cycle: take the longest unplaced robot.
        int pick = -1;
        for (std::size_t i = 0; i < n; ++i) {
          if (!placed[i] && (pick < 0 || longer(pick, static_cast<int>(i)))) pick = static_cast<int>(i);
        }
        before[static_cast<std::size_t>(pick)] = 0;
        ready.push(pick);
      }
      const int v = ready.top();
      ready.pop();
      if (placed[static_cast<std::size_t>(v)]) continue;
      placed[static_cast<std::size_t>(v)] = 1;
      order.push_back(v);
      for (int w : after[static_cast<std::size_t>(v)]) {
        if (!placed[static_cast<std::size_t>(w)] && --before[static_cast<std::size_t>(w)] == 0) ready.push(w);
      }
    }
    return order;
  }

  /// Earliest-arrival space-time A* of one robot; positions per step from its start to its goal.
  /// `ignoreStarts`: the unplanned robots' starts are no obstacles.
  std::optional<std::vector<Vec>> search(int robot, const Reservations& reserved, std::size_t& expansions,
                                         bool ignoreStarts = false) const {
    std::optional<std::vector<int>> vertices =
        searchVertices(robot, reserved, expansions, ignoreStarts, nullptr);
    if (!vertices) return std::nullopt;
    return positionsAlong(robot, *vertices);
  }

  /// The positions of `robot` along a path of lattice vertices.
  std::vector<Vec> positionsAlong(int robot, const std::vector<int>& vertices) const {
    std::vector<Vec> path;
    path.reserve(vertices.size());
    for (int v : vertices) path.push_back(position(robot, v));
    return path;
  }

  /// The position of lattice vertex `v` for `robot` (its start and goal are two extra vertices).
  Vec position(int robot, int v) const {
    const int cells = static_cast<int>(grid_.usable.size());
    if (v == cells) return problem_.robots[static_cast<std::size_t>(robot)].startPosition();
    if (v == cells + 1) return problem_.robots[static_cast<std::size_t>(robot)].goalPosition();
    return grid_.centre(v);
  }

  /// Per robot, whether its start disk is no obstacle to `robot`: every start with
  /// `ignoreStarts`, else those its goal covers (those robots go first when they can, and
  /// otherwise have to leave before it arrives).
  std::vector<char> startsIgnored(int robot, bool ignoreStarts) const {
    const Robot& r = problem_.robots[static_cast<std::size_t>(robot)];
    std::vector<char> ignoreStart(problem_.robots.size(), ignoreStarts ? 1 : 0);
    for (std::size_t j = 0; j < problem_.robots.size() && !ignoreStarts; ++j) {
      const Robot& o = problem_.robots[j];
      if ((r.goalPosition() - o.startPosition()).norm() < r.radius() + o.radius() + settings_.clearance)
        ignoreStart[j] = 1;
    }
    return ignoreStart;
  }

  /// The joint search's tie-break: how many of the other robots' current paths the move of
  /// `robot` from a to b during step t meets (0 without constraints).
  int meetings(int robot, const Vec& a, const Vec& b, int t, const MoveConstraints* constraints) const {
    if (constraints == nullptr || constraints->others == nullptr) return 0;
    const double radius = problem_.robots[static_cast<std::size_t>(robot)].radius();
    int count = 0;
    const auto& others = *constraints->others;
    for (std::size_t j = 0; j < others.size(); ++j) {
      const auto& p = others[j];
      if (p.empty() || static_cast<int>(j) == robot) continue;
      const auto k = static_cast<std::size_t>(t);
      const Vec& o0 = p[std::min(k, p.size() - 1)];
      const Vec& o1 = p[std::min(k + 1, p.size() - 1)];
      if (geometry::closestApproach(a, b, o0, o1).distance <
          radius + (*constraints->otherRadii)[j] + settings_.clearance)
        ++count;
    }
    return count;
  }

  /// The search behind search(): vertex ids per step. With `constraints` (the joint search), the
  /// moves they forbid are not taken and the goal is not entered before their `arriveFrom`.
  std::optional<std::vector<int>> searchVertices(int robot, const Reservations& reserved,
                                                 std::size_t& expansions, bool ignoreStarts,
                                                 const MoveConstraints* constraints) const {
    const Robot& r = problem_.robots[static_cast<std::size_t>(robot)];
    const Attachment& att = attachments_[static_cast<std::size_t>(robot)];
    const Hops& hops = hops_[static_cast<std::size_t>(robot)];
    const double radius = r.radius();
    const int cells = static_cast<int>(grid_.usable.size());
    const int kStart = cells;
    const int kGoal = cells + 1;
    const std::vector<char> ignoreStart = startsIgnored(robot, ignoreStarts);
    std::optional<int> restFrom = reserved.restableFrom(r.goalPosition(), radius, ignoreStart);
    if (!restFrom) return std::nullopt;
    if (constraints != nullptr) restFrom = std::max(*restFrom, constraints->arriveFrom);
    const int h0 = startHops(robot);
    const std::size_t budget =
        std::max(settings_.maxExpansions, settings_.expansionsPerHop * static_cast<std::size_t>(h0));
    const int horizon = std::max(*restFrom, reserved.latest()) + 2 * h0 + 64 +
                        (constraints != nullptr ? constraints->latest : 0);

    auto position = [&](int v) { return this->position(robot, v); };
    auto h = [&](int v) {
      if (v == kGoal) return 0;
      if (v == kStart) return h0;
      return hopsAt(hops, v);
    };
    struct Node {
      int vertex;
      int step;
      int parent;
      int penalty;  ///< kGoalPenalty for every entry into a centre next to a goal still to come
      int met;      ///< joint search: moves so far that meet another robot's current path
    };
    std::vector<Node> nodes;
    std::unordered_set<std::uint64_t> seen;
    auto key = [](int v, int t) {
      return (static_cast<std::uint64_t>(t) << 32) | static_cast<std::uint32_t>(v);
    };
    // Open list: smallest f, then the nearest to the goal, then the earliest pushed. The goal
    // cannot be entered before *restFrom, so f = max(t + h, *restFrom): a robot that has to
    // arrive late heads for its goal and waits there instead of trying every detour that arrives
    // no later. Passing next to the goal of a robot planned later costs kGoalPenalty steps: that
    // robot would have to arrive after it, which a late pass can make impossible.
    using Entry = std::tuple<int, int, int, int>;  // f, met, h, node
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    nodes.push_back({kStart, 0, -1, 0, 0});
    seen.insert(key(kStart, 0));
    open.emplace(std::max(h0, *restFrom), 0, h0, 0);
    std::size_t expanded = 0;
    int found = -1;
    while (!open.empty()) {
      const int index = std::get<3>(open.top());
      open.pop();
      const Node node = nodes[static_cast<std::size_t>(index)];
      if (node.vertex == kGoal) {
        found = index;
        break;
      }
      if (++expanded > budget || ((expanded & 1023) == 0 && stop_.shouldStop())) break;
      if (node.step >= horizon) continue;
      const Vec from = position(node.vertex);
      const int t = node.step;
      auto tryMove = [&](int to) {
        const int hv = h(to);
        if (hv < 0 || !seen.insert(key(to, t + 1)).second) return;
        const Vec p = position(to);
        if (to == kGoal && t + 1 < *restFrom) {
          seen.erase(key(to, t + 1));
          return;
        }
        if (!reserved.free(from, p, radius, t, ignoreStart) ||
            (constraints != nullptr && constraints->forbids(node.vertex, to, t))) {
          seen.erase(key(to, t + 1));
          return;
        }
        const int penalty =
            node.penalty + (to < cells && to != node.vertex && goalCover_[static_cast<std::size_t>(to)] > 0
                                ? kGoalPenalty
                                : 0);
        const int met = node.met + meetings(robot, from, p, t, constraints);
        nodes.push_back({to, t + 1, index, penalty, met});
        open.emplace(std::max(t + 1 + hv, *restFrom) + penalty, met, hv, static_cast<int>(nodes.size()) - 1);
      };
      tryMove(node.vertex);  // wait
      if (node.vertex == kStart) {
        for (int v : att.fromStart) tryMove(v);
        if (att.direct) tryMove(kGoal);
      } else {
        grid_.forNeighbours(node.vertex, [&](int w) { tryMove(w); });
        if (std::find(att.toGoal.begin(), att.toGoal.end(), node.vertex) != att.toGoal.end()) tryMove(kGoal);
      }
    }
    expansions += expanded;
    if (found < 0)
      spdlog::debug(
          "lattice: robot {} search ended after {} expansions (h0 {}, rest from {}, horizon {}, open {})",
          robot, expanded, h0, *restFrom, horizon, open.size());
    if (found < 0) return std::nullopt;
    std::vector<int> path;
    for (int k = found; k >= 0; k = nodes[static_cast<std::size_t>(k)].parent) {
      path.push_back(nodes[static_cast<std::size_t>(k)].vertex);
    }
    std::reverse(path.begin(), path.end());
    return path;
  }

  Trajectory sample(const Robot& robot, const std::vector<Vec>& path) const {
    Trajectory t;
    Eigen::VectorXd state = robot.start;
    t.states.reserve((path.size() - 1) * static_cast<std::size_t>(substeps_) + 1);
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      for (int j = 0; j < substeps_; ++j) {
        const double s = static_cast<double>(j) / substeps_;
        state.head<2>() = (1.0 - s) * path[k] + s * path[k + 1];
        t.states.push_back(state);
      }
    }
    state.head<2>() = path.back();
    t.states.push_back(state);
    t.states.front() = robot.start;
    return t;
  }

  /// Steps an entry into a centre next to the goal of a robot still to be planned costs.
  static constexpr int kGoalPenalty = 4;
  /// Planned robots a repair (or a late pass of a goal) takes out at most.
  static constexpr std::size_t kMaxCulprits = 8;
  /// The joint search (for at most kFewRobots robots): constraint-tree nodes at most.
  static constexpr int kJointNodes = 2000;

  const Problem& problem_;
  Settings settings_;
  const StopCondition& stop_;
  Vec shift_;     ///< of the lattice from its centred position, in cells
  double scale_;  ///< cell side in units of the largest robot's diameter plus the clearance
  bool joint_;    ///< plan all robots jointly instead of one after another
  Grid grid_;
  int substeps_ = 1;
  std::vector<Attachment> attachments_;
  std::vector<Hops> hops_;
  std::vector<std::vector<int>> goalCells_;  ///< per robot: centres its resting disk blocks
  std::vector<int> goalCover_;               ///< per centre: goals of robots not yet planned there
};

}  // namespace
}  // namespace detail

using detail::Vec;

std::string unsupportedReason(const Problem& problem) {
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    const RobotType& type = *problem.robots[i].type;
    if (type.footprint.shape != FootprintShape::Disk || type.footprint.trailer || !type.geometricSupported ||
        !type.velocityIndices.empty() || !(type.maxSpeed > 0.0)) {
      return fmt::format("robot {}: type '{}' is not a disk moving at will", i, type.name);
    }
  }
  return {};
}

Result plan(const Problem& problem, const Settings& settings, const StopCondition& stop) {
  if (std::string why = unsupportedReason(problem); !why.empty()) {
    Result out;
    out.reason = std::move(why);
    return out;
  }
  // A lattice that misses a start, a goal or a narrow way between them is moved by half a cell
  // (three more placements): narrow gaps let a robot through at some offsets only. At most
  // kFewRobots robots in a tight room (an alcove or a door the lattice does not hold) then try
  // a lattice of half the cell side at each placement, and last the joint search on all eight.
  const bool few = problem.robots.size() <= detail::kFewRobots;
  Result out;
  std::optional<Result> first;  // the first failure of robots planned one by one
  std::size_t expansions = 0;
  for (const bool joint : {false, true}) {
    if (joint && (!settings.joint || !few)) continue;
    for (const double scale : {1.0, 0.5}) {
      const bool wanted = joint || (scale == 1.0 ? settings.prioritized : settings.finePrioritized && few);
      if (!wanted) continue;
      for (const Vec& shift : {Vec(0.0, 0.0), Vec(0.5, 0.0), Vec(0.0, 0.5), Vec(0.5, 0.5)}) {
        out = detail::LatticePlanner(problem, settings, stop, shift, scale, joint).run();
        expansions += out.expansions;
        out.expansions = expansions;
        if (!joint && !first) first = out;
        if (out.solved || stop.shouldStop()) return out;
        // On the robot-wide lattice, robots planned one after another try another placement
        // only when this one misses a start, a goal or the way between them.
        if (!out.offLattice && !joint && scale == 1.0) break;
      }
      if (!few) break;
    }
  }
  // The first failure says the most (the coarse lattice at its first placement).
  if (!first) first = out;
  if (first->reason.empty()) first->reason = "nothing to try for more than 8 robots";
  first->expansions = expansions;
  return *first;
}

}  // namespace cipher::lattice
