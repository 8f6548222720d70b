#include "cipher/execution/dependencies.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "cipher/geometry/geometry.hpp"

// Why the dependencies keep robots apart under any delays. Each robot i executes its steps in
// order and is always at a state q_i or taking its step q_i; what it occupies is then a part of
// the disk swept along its step q_i (radius: its bounding radius). Two steps "touch" when those
// swept disks do. Invariant: two robots never occupy touching parts. For touching steps a of i
// and b of j with a < b, j starts b only after i has finished a (a dependency); with a == b, one
// of them goes first only if it keeps clear of the other where the other waits (the waiting
// robot's state vs the moving robot's step, before and after), else both take the step in the
// same time step, as the plan does (a coupling; the plan keeps them apart at every instant).
// Suppose i and j occupy touching parts, i at q_i <= q_j. If j waits at its state q_j (the end
// of its step q_j - 1, which then touches i's step q_i): q_j - 1 > q_i contradicts the dependency
// of j's step q_j - 1 on i's step q_i; q_j - 1 == q_i means j went first at that index, and the
// order was chosen only if i's step keeps clear of j's state q_j. If j moves, its step q_j touches
// i's step q_i: q_j > q_i contradicts the dependency, q_j == q_i the order or the coupling. Orders
// at one index form no cycle (checked; a cycle becomes couplings), and every dependency points to
// an earlier or the same index, so the robots at the lowest index can always move: no deadlock.

namespace cipher {

namespace {

/// A run of one robot's steps over the same segment: one moving step, or consecutive waits.
struct Element {
  int robot = 0;
  std::size_t first = 0;  ///< step indices first..last
  std::size_t last = 0;
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
  double half = 0.0;  ///< half the segment's length
};

constexpr double kStill = 1e-12;
constexpr double kSlack = 1e-9;

double segmentDistance(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b0,
                       const Eigen::Vector2d& b1) {
  const auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    return u.x() * v.y() - u.y() * v.x();
  };
  const Eigen::Vector2d da = a1 - a0;
  const Eigen::Vector2d db = b1 - b0;
  const double d1 = cross(da, b0 - a0);
  const double d2 = cross(da, b1 - a0);
  const double d3 = cross(db, a0 - b0);
  const double d4 = cross(db, a1 - b0);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return 0.0;
  return std::min({geometry::pointSegmentDistance(a0, b0, b1), geometry::pointSegmentDistance(a1, b0, b1),
                   geometry::pointSegmentDistance(b0, a0, a1), geometry::pointSegmentDistance(b1, a0, a1)});
}

class Builder {
 public:
  Builder(const Problem& problem, const Plan& plan) : plan_(plan) {
    for (const Robot& r : problem.robots) radius_.push_back(r.radius());
    for (std::size_t i = 0; i < plan.result.size(); ++i) addElements(static_cast<int>(i));
  }

  ExecutionDependencies build() {
    waits_.resize(elements_.size());
    findTouchingPairs();
    std::size_t count = 0;
    for (const auto& w : waits_) count += w.size();
    raw_.reserve(count);
    for (auto& w : waits_) {
      raw_.insert(raw_.end(), w.begin(), w.end());
      w = {};
    }
    orderSameIndexSteps();
    return compress();
  }

 private:
  Eigen::Vector2d at(int robot, std::size_t k) const {
    const auto& s = plan_.result[static_cast<std::size_t>(robot)].states;
    return s[std::min(k, s.size() - 1)].head<2>();
  }
  double reach(int i, int j) const {
    return radius_[static_cast<std::size_t>(i)] + radius_[static_cast<std::size_t>(j)] + kSlack;
  }

  void addElements(int robot) {
    const auto& s = plan_.result[static_cast<std::size_t>(robot)].states;
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
      const Eigen::Vector2d a = s[k].head<2>();
      const Eigen::Vector2d b = s[k + 1].head<2>();
      const bool still = (b - a).norm() <= kStill;
      if (still && !elements_.empty() && elements_.back().robot == robot && elements_.back().last + 1 == k &&
          (elements_.back().to - elements_.back().from).norm() <= kStill &&
          (elements_.back().to - a).norm() <= kStill) {
        elements_.back().last = k;
        continue;
      }
      elements_.push_back({robot, k, k, a, b, 0.5 * (b - a).norm()});
    }
  }

  /// An element as the candidate test reads it, stored in the grid cells side by side: its
  /// robot, its index, its first cell, its midpoint and half its length.
  struct Entry {
    int robot = 0;
    std::size_t element = 0;
    std::int64_t x0 = 0;
    std::int64_t y0 = 0;
    double mx = 0.0;
    double my = 0.0;
    double half = 0.0;
  };

  // Candidate pairs from a uniform grid over the elements' boxes, then the exact test. A cell's
  // entries are in element order, so by robot: the robots above the element's own are found by
  // binary search. A pair is tested in the first cell (row, then column) that the element's
  // neighbourhood and the other element's box share, once.
  void findTouchingPairs() {
    if (elements_.empty()) return;
    double maxRadius = 0.0;
    double maxStep = 0.0;
    Eigen::Vector2d lo = elements_.front().from;
    Eigen::Vector2d hi = lo;
    for (const Element& e : elements_) {
      maxStep = std::max(maxStep, (e.to - e.from).norm());
      lo = lo.cwiseMin(e.from.cwiseMin(e.to));
      hi = hi.cwiseMax(e.from.cwiseMax(e.to));
    }
    for (double r : radius_) maxRadius = std::max(maxRadius, r);
    const double cell = std::max({2.0 * maxRadius + maxStep, (hi - lo).maxCoeff() / 2048.0, 1e-6});
    const auto nx = static_cast<std::int64_t>(std::floor((hi.x() - lo.x()) / cell)) + 1;
    const auto cellOf = [&](const Eigen::Vector2d& p) {
      return std::make_pair(static_cast<std::int64_t>(std::floor((p.x() - lo.x()) / cell)),
                            static_cast<std::int64_t>(std::floor((p.y() - lo.y()) / cell)));
    };
    std::vector<Entry> entries(elements_.size());
    std::unordered_map<std::int64_t, std::vector<Entry>> grid;
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      const Element& el = elements_[e];
      const auto [x0, y0] = cellOf(el.from.cwiseMin(el.to));
      const auto [x1, y1] = cellOf(el.from.cwiseMax(el.to));
      const Eigen::Vector2d mid = 0.5 * (el.from + el.to);
      entries[e] = {el.robot, e, x0, y0, mid.x(), mid.y(), el.half};
      for (std::int64_t y = y0; y <= y1; ++y)
        for (std::int64_t x = x0; x <= x1; ++x) grid[y * nx + x].push_back(entries[e]);
    }
    const auto byRobot = [](int robot, const Entry& entry) { return robot < entry.robot; };
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      const Element& a = elements_[e];
      const Entry& ea = entries[e];
      const auto [x1, y1] = cellOf(a.from.cwiseMax(a.to));
      for (std::int64_t y = ea.y0 - 1; y <= y1 + 1; ++y) {
        for (std::int64_t x = ea.x0 - 1; x <= x1 + 1; ++x) {
          if (x < 0 || y < 0 || x >= nx) continue;
          const auto found = grid.find(y * nx + x);
          if (found == grid.end()) continue;
          const std::vector<Entry>& list = found->second;
          for (auto it = std::upper_bound(list.begin(), list.end(), a.robot, byRobot); it != list.end();
               ++it) {
            if (std::max(it->x0, ea.x0 - 1) != x || std::max(it->y0, ea.y0 - 1) != y) continue;
            if (touch(ea, *it)) touching(e, it->element);
          }
        }
      }
    }
  }

  // Whether the swept disks of two elements touch: segmentDistance < reach. The midpoints decide
  // most pairs (the segments' distance is at most theirs, and at least theirs minus both half
  // lengths), with a margin far above the rounding of either computation; the rest are computed.
  bool touch(const Entry& a, const Entry& b) const {
    constexpr double kSure = 1e-6;
    const double r = reach(a.robot, b.robot);
    const double dx = a.mx - b.mx;
    const double dy = a.my - b.my;
    const double mid = std::sqrt(dx * dx + dy * dy);
    if (mid - a.half - b.half >= r + kSure) return false;
    if (mid < r - kSure) return true;
    const Element& ea = elements_[a.element];
    const Element& eb = elements_[b.element];
    return segmentDistance(ea.from, ea.to, eb.from, eb.to) < r;
  }

  // Steps of element `to`'s robot that come after a touching step of element `from`'s robot
  // wait for it. Only the largest state to wait for per step and robot is kept (compress keeps
  // no other), merged into the waiting element's list as the pairs are found.
  void after(std::size_t from, std::size_t to) {
    const Element& a = elements_[from];
    const Element& b = elements_[to];
    // From the first such step on; beyond a.last + 1 the state to wait for stays a.last + 1 (implied).
    const std::size_t first = std::max(b.first, a.first + 1);
    std::vector<Dependency>& waits = waits_[to];
    for (std::size_t k = first; k <= b.last && (k == first || k <= a.last + 1); ++k) {
      const std::size_t reached = std::min(a.last, k - 1) + 1;
      const auto same = std::find_if(waits.begin(), waits.end(),
                                     [&](const Dependency& d) { return d.after == a.robot && d.step == k; });
      if (same == waits.end()) {
        waits.push_back({b.robot, k, a.robot, reached});
      } else {
        same->reached = std::max(same->reached, reached);
      }
    }
  }

  void touching(std::size_t e, std::size_t f) {
    after(e, f);
    after(f, e);
    const Element& a = elements_[e];
    const Element& b = elements_[f];
    for (std::size_t m = std::max(a.first, b.first); m <= std::min(a.last, b.last); ++m) {
      sameIndex_[m].push_back({a.robot, b.robot});
    }
  }

  // i may take step m before j when i's step keeps clear of j's state m and j's step of i's
  // state m + 1.
  bool mayGoFirst(int i, int j, std::size_t m) const {
    const double r = reach(i, j);
    return geometry::pointSegmentDistance(at(j, m), at(i, m), at(i, m + 1)) >= r &&
           geometry::pointSegmentDistance(at(i, m + 1), at(j, m), at(j, m + 1)) >= r;
  }

  void orderSameIndexSteps() {
    for (auto& [m, pairs] : sameIndex_) {
      std::sort(pairs.begin(), pairs.end());
      pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
      // Orient: the one that may go first goes first (the lower index if both may), else couple.
      std::vector<std::pair<int, int>> order;
      Groups groups;
      for (const auto& [i, j] : pairs) {
        if (mayGoFirst(i, j, m)) {
          order.emplace_back(i, j);
        } else if (mayGoFirst(j, i, m)) {
          order.emplace_back(j, i);
        } else {
          groups.join(i, j);
          couplings_.push_back({std::min(i, j), std::max(i, j), m});
        }
      }
      // Coupled robots move together, so an order between two of them, or orders that wait in a
      // circle through groups (robots following each other round a loop), would wait for ever:
      // those robots are coupled instead, until the orders between groups have no cycle.
      for (bool merged = true; merged;) {
        merged = false;
        for (const auto& [first, second] : order) {
          if (groups.find(first) == groups.find(second)) continue;
          if (groups.reaches(order, second, first)) {
            groups.join(first, second);
            merged = true;
          }
        }
      }
      for (const auto& [first, second] : order) {
        if (groups.find(first) == groups.find(second)) {
          couplings_.push_back({std::min(first, second), std::max(first, second), m});
        } else {
          raw_.push_back({second, m, first, m + 1});
        }
      }
    }
  }

  /// Robots coupled at one step index (union-find), and reachability between their groups.
  struct Groups {
    std::map<int, int> parent;
    int find(int r) {
      auto it = parent.find(r);
      if (it == parent.end() || it->second == r) return r;
      const int root = find(it->second);
      parent[r] = root;
      return root;
    }
    void join(int a, int b) {
      const int ra = find(a);
      const int rb = find(b);
      if (ra != rb) parent[ra] = rb;
      parent.emplace(rb, rb);
    }
    /// Whether the group of `to` is reachable from the group of `from` along `order` edges.
    bool reaches(const std::vector<std::pair<int, int>>& order, int from, int to) {
      const int target = find(to);
      std::vector<int> stack{find(from)};
      std::set<int> visited;
      while (!stack.empty()) {
        const int g = stack.back();
        stack.pop_back();
        if (g == target) return true;
        if (!visited.insert(g).second) continue;
        for (const auto& [a, b] : order) {
          if (find(a) == g && find(b) != g) stack.push_back(find(b));
        }
      }
      return false;
    }
  };

  // Per robot and robot it waits for, only where the state to wait for increases.
  ExecutionDependencies compress() {
    std::sort(raw_.begin(), raw_.end(), [](const Dependency& x, const Dependency& y) {
      return std::tie(x.robot, x.after, x.step, x.reached) < std::tie(y.robot, y.after, y.step, y.reached);
    });
    ExecutionDependencies out;
    for (std::size_t k = 0; k < raw_.size();) {
      std::size_t best = 0;
      const int robot = raw_[k].robot;
      const int other = raw_[k].after;
      for (; k < raw_.size() && raw_[k].robot == robot && raw_[k].after == other; ++k) {
        if (raw_[k].reached > best) {
          best = raw_[k].reached;
          if (!out.dependencies.empty() && out.dependencies.back().robot == robot &&
              out.dependencies.back().after == other && out.dependencies.back().step == raw_[k].step) {
            out.dependencies.back().reached = best;
          } else {
            out.dependencies.push_back(raw_[k]);
          }
        }
      }
    }
    std::sort(out.dependencies.begin(), out.dependencies.end(), [](const Dependency& x, const Dependency& y) {
      return std::tie(x.robot, x.step, x.after) < std::tie(y.robot, y.step, y.after);
    });
    std::sort(couplings_.begin(), couplings_.end(), [](const Coupling& x, const Coupling& y) {
      return std::tie(x.step, x.a, x.b) < std::tie(y.step, y.a, y.b);
    });
    couplings_.erase(std::unique(couplings_.begin(), couplings_.end()), couplings_.end());
    out.couplings = std::move(couplings_);
    return out;
  }

  const Plan& plan_;
  std::vector<double> radius_;
  std::vector<Element> elements_;
  std::vector<std::vector<Dependency>> waits_;  ///< per element: what its steps wait for
  std::vector<Dependency> raw_;
  std::map<std::size_t, std::vector<std::pair<int, int>>> sameIndex_;
  std::vector<Coupling> couplings_;
};

}  // namespace

ExecutionDependencies deriveDependencies(const Problem& problem, const Plan& plan) {
  if (plan.result.size() != problem.robots.size()) {
    throw std::invalid_argument(fmt::format("deriveDependencies: {} trajectories for {} robots",
                                            plan.result.size(), problem.robots.size()));
  }
  return Builder(problem, plan).build();
}

ExecutionSchedule::ExecutionSchedule(const Plan& plan, const ExecutionDependencies& deps) {
  const std::size_t n = plan.result.size();
  last_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) last_[i] = plan.result[i].states.size() - 1;
  waitsFor_.resize(n);
  for (const Dependency& d : deps.dependencies)
    waitsFor_[static_cast<std::size_t>(d.robot)].emplace(d.step, Wait{d.after, d.reached});
  partners_.resize(n);
  for (const Coupling& c : deps.couplings) {
    partners_[static_cast<std::size_t>(c.a)].emplace(c.step, c.b);
    partners_[static_cast<std::size_t>(c.b)].emplace(c.step, c.a);
  }
}

bool ExecutionSchedule::advance(std::vector<std::size_t>& q, const std::vector<char>& stopped,
                                std::vector<char>& moving) const {
  const std::size_t n = q.size();
  moving.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (q[i] >= last_[i] || stopped[i] != 0) continue;
    moving[i] = 1;
    const auto range = waitsFor_[i].equal_range(q[i]);
    for (auto d = range.first; d != range.second; ++d) {
      if (q[static_cast<std::size_t>(d->second.after)] < d->second.reached) moving[i] = 0;
    }
  }
  // Coupled robots move together or not at all.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (moving[i] == 0) continue;
      const auto range = partners_[i].equal_range(q[i]);
      for (auto p = range.first; p != range.second; ++p) {
        const auto j = static_cast<std::size_t>(p->second);
        const bool together = moving[j] != 0 && q[j] == q[i];
        if (!together && q[j] < q[i] + 1) {
          moving[i] = 0;
          changed = true;
          break;
        }
      }
    }
  }
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (moving[i] == 0) continue;
    ++q[i];
    any = true;
  }
  return any;
}

Execution simulateExecution(const Plan& plan, const ExecutionDependencies& deps,
                            const DelaySettings& delays) {
  const std::size_t n = plan.result.size();
  const ExecutionSchedule schedule(plan, deps);
  Execution out;
  out.trajectories.resize(n);
  std::vector<std::size_t> q(n, 0);
  std::vector<int> stopLeft(n, 0);
  std::size_t planSteps = 0;
  for (std::size_t i = 0; i < n; ++i) {
    planSteps = std::max(planSteps, schedule.last(i));
    out.trajectories[i].states.push_back(plan.result[i].states.front());
  }
  std::mt19937_64 rng(delays.seed);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  std::uniform_int_distribution<int> length(1, std::max(1, delays.maxStopSteps));
  const std::size_t limit =
      10 * (planSteps + 1) + 1000 * static_cast<std::size_t>(std::max(1, delays.maxStopSteps));
  std::vector<char> stopped(n, 0);
  std::vector<char> moving(n, 0);
  for (std::size_t tick = 0; tick < limit; ++tick) {
    bool unfinished = false;
    bool anyStopped = false;
    for (std::size_t i = 0; i < n; ++i) {
      stopped[i] = 0;
      if (q[i] >= schedule.last(i)) continue;
      unfinished = true;
      if (stopLeft[i] == 0 && coin(rng) < delays.stopProbability) stopLeft[i] = length(rng);
      if (stopLeft[i] > 0) {
        --stopLeft[i];
        ++out.stopped;
        anyStopped = true;
        stopped[i] = 1;
      }
    }
    if (!unfinished) break;
    const bool anyMoved = schedule.advance(q, stopped, moving);
    for (std::size_t i = 0; i < n; ++i) {
      if (moving[i] == 0 && q[i] < schedule.last(i) && stopLeft[i] == 0) ++out.waited;
      out.trajectories[i].states.push_back(plan.result[i].states[q[i]]);
    }
    ++out.steps;
    if (!anyMoved && !anyStopped) {
      out.deadlock = true;
      break;
    }
  }
  for (Trajectory& t : out.trajectories) {
    while (t.states.size() > 1 && t.states.back() == t.states[t.states.size() - 2]) t.states.pop_back();
  }
  return out;
}

Problem geometryOnly(const Problem& problem) {
  Problem out = problem;
  std::map<const RobotType*, RobotTypePtr> made;
  for (Robot& r : out.robots) {
    auto& type = made[r.type.get()];
    if (!type) {
      auto copy = std::make_shared<RobotType>(*r.type);
      copy->propagate = {};
      copy->geometricSupported = true;
      copy->maxSpeed = 1e9;
      type = copy;
    }
    r.type = type;
  }
  return out;
}

ValidationReport validateExecution(const Problem& problem, const Plan& plan, const Execution& run) {
  Plan executed;
  executed.status = PlanStatus::Solved;
  executed.dt = plan.dt;
  executed.result = run.trajectories;
  return validatePlan(geometryOnly(problem), executed);
}

}  // namespace cipher
