#include "dependency_builder.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

#include "cipher/geometry/geometry.hpp"

namespace cipher::execution_detail {

namespace {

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

bool stillStep(const Trajectory& t, std::size_t k) {
  const Eigen::Vector2d a = t.states[k].head<2>();
  const Eigen::Vector2d b = t.states[k + 1].head<2>();
  return (b - a).norm() <= kStill;
}

/// Whether the still step `k` joins the run of waits that starts at step `start` and ends at k - 1.
bool joinsRun(const Trajectory& t, std::size_t start, std::size_t k) {
  const Eigen::Vector2d from = t.states[start].head<2>();
  const Eigen::Vector2d to = t.states[start + 1].head<2>();
  const Eigen::Vector2d a = t.states[k].head<2>();
  return (to - from).norm() <= kStill && (to - a).norm() <= kStill;
}

}  // namespace

void appendElements(const Trajectory& trajectory, int robot, std::vector<Element>& out) {
  const auto& s = trajectory.states;
  const std::size_t begin = out.size();
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const Eigen::Vector2d a = s[k].head<2>();
    const Eigen::Vector2d b = s[k + 1].head<2>();
    const bool still = (b - a).norm() <= kStill;
    if (still && out.size() > begin && out.back().last + 1 == k &&
        (out.back().to - out.back().from).norm() <= kStill && (out.back().to - a).norm() <= kStill) {
      out.back().last = k;
      continue;
    }
    out.push_back({robot, k, k, a, b, 0.5 * (b - a).norm()});
  }
}

std::size_t elementStart(const Trajectory& trajectory, std::size_t k) {
  if (!stillStep(trajectory, k)) return k;
  // A still step after a moving one (or the first step) starts an element; from there on, the
  // runs as appendElements forms them.
  std::size_t start = k;
  while (start > 0 && stillStep(trajectory, start - 1)) --start;
  for (std::size_t j = start + 1; j <= k; ++j) {
    if (!joinsRun(trajectory, start, j)) start = j;
  }
  return start;
}

Dependency orderDependency(const SameIndexOutcome& o) {
  return o.order == Order::LowerFirst ? Dependency{o.higher, o.step, o.lower, o.step + 1}
                                      : Dependency{o.lower, o.step, o.higher, o.step + 1};
}

std::vector<Dependency> compress(std::vector<Dependency> raw) {
  std::sort(raw.begin(), raw.end(), [](const Dependency& x, const Dependency& y) {
    return std::tie(x.robot, x.after, x.step, x.reached) < std::tie(y.robot, y.after, y.step, y.reached);
  });
  std::vector<Dependency> out;
  for (std::size_t k = 0; k < raw.size();) {
    std::size_t best = 0;
    const int robot = raw[k].robot;
    const int other = raw[k].after;
    for (; k < raw.size() && raw[k].robot == robot && raw[k].after == other; ++k) {
      if (raw[k].reached > best) {
        best = raw[k].reached;
        if (!out.empty() && out.back().robot == robot && out.back().after == other &&
            out.back().step == raw[k].step) {
          out.back().reached = best;
        } else {
          out.push_back(raw[k]);
        }
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const Dependency& x, const Dependency& y) {
    return std::tie(x.robot, x.step, x.after) < std::tie(y.robot, y.step, y.after);
  });
  return out;
}

void sortCouplings(std::vector<Coupling>& couplings) {
  std::sort(couplings.begin(), couplings.end(), [](const Coupling& x, const Coupling& y) {
    return std::tie(x.step, x.a, x.b) < std::tie(y.step, y.a, y.b);
  });
  couplings.erase(std::unique(couplings.begin(), couplings.end()), couplings.end());
}

DependencyBuilder::DependencyBuilder(const Plan& plan, std::vector<double> radius)
    : plan_(plan), radius_(std::move(radius)) {
  std::size_t steps = 0;
  for (const Trajectory& t : plan.result) steps += t.states.empty() ? 0 : t.states.size() - 1;
  elements_.reserve(steps);  // at most one element a step: one allocation, never moved
  for (std::size_t i = 0; i < plan.result.size(); ++i) {
    robotElements_.push_back(elements_.size());
    appendElements(plan.result[i], static_cast<int>(i), elements_);
  }
  robotElements_.push_back(elements_.size());
  waits_.resize(elements_.size());
}

ExecutionDependencies DependencyBuilder::build() {
  std::vector<std::size_t> all(elements_.size());
  for (std::size_t e = 0; e < all.size(); ++e) all[e] = e;
  findTouchingPairs(all, all, std::vector<char>(plan_.result.size(), 1));
  std::vector<Dependency> raw = takeWaits();
  ExecutionDependencies out;
  for (const SameIndexOutcome& o : orderSameIndexSteps()) {
    if (o.order == Order::Together) {
      out.couplings.push_back({o.lower, o.higher, o.step});
    } else {
      raw.push_back(orderDependency(o));
    }
  }
  out.dependencies = compress(std::move(raw));
  sortCouplings(out.couplings);
  return out;
}

void DependencyBuilder::touchPairsWith(const std::vector<char>& fresh) {
  std::vector<std::size_t> members;
  std::vector<std::size_t> all(elements_.size());
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    all[e] = e;
    if (fresh[static_cast<std::size_t>(elements_[e].robot)] != 0) members.push_back(e);
  }
  // The members are the fresh robots' elements: a fresh robot's are tested against the higher
  // fresh robots', a kept robot's against every fresh robot's.
  findTouchingPairs(members, all, fresh);
}

void DependencyBuilder::touchRobots(int lower, int higher) {
  const auto l = static_cast<std::size_t>(lower);
  const auto h = static_cast<std::size_t>(higher);
  std::vector<Entry> others;
  for (std::size_t f = robotElements_[h]; f < robotElements_[h + 1]; ++f) others.push_back(entryOf(f));
  for (std::size_t e = robotElements_[l]; e < robotElements_[l + 1]; ++e) {
    const Entry ea = entryOf(e);
    for (const Entry& eb : others) {
      if (!touch(ea, eb)) continue;
      after(e, eb.element);
      after(eb.element, e);
    }
  }
}

void DependencyBuilder::addSameIndexPair(std::size_t step, int lower, int higher) {
  sameIndex_[step].emplace_back(lower, higher);
}

std::vector<Dependency> DependencyBuilder::takeWaits() {
  std::size_t count = 0;
  for (const auto& w : waits_) count += w.size();
  std::vector<Dependency> raw;
  raw.reserve(count);
  for (auto& w : waits_) {
    raw.insert(raw.end(), w.begin(), w.end());
    w = {};
  }
  return raw;
}

Eigen::Vector2d DependencyBuilder::at(int robot, std::size_t k) const {
  const auto& s = plan_.result[static_cast<std::size_t>(robot)].states;
  return s[std::min(k, s.size() - 1)].head<2>();
}

DependencyBuilder::Entry DependencyBuilder::entryOf(std::size_t element) const {
  const Element& el = elements_[element];
  const Eigen::Vector2d mid = 0.5 * (el.from + el.to);
  return {el.robot, element, 0, 0, mid.x(), mid.y(), el.half};
}

// A cell's entries are in element order, so by robot: the robots above the element's own are
// found by binary search. A pair is tested in the first cell (row, then column) that the scanned
// element's neighbourhood and the other element's box share, once.
void DependencyBuilder::findTouchingPairs(const std::vector<std::size_t>& members,
                                          const std::vector<std::size_t>& scanned,
                                          const std::vector<char>& higherOnly) {
  if (members.empty() || scanned.empty()) return;
  double maxRadius = 0.0;
  double maxStep = 0.0;
  Eigen::Vector2d lo = elements_[members.front()].from;
  Eigen::Vector2d hi = lo;
  for (const std::size_t e : members) {
    const Element& el = elements_[e];
    maxStep = std::max(maxStep, (el.to - el.from).norm());
    lo = lo.cwiseMin(el.from.cwiseMin(el.to));
    hi = hi.cwiseMax(el.from.cwiseMax(el.to));
  }
  for (double r : radius_) maxRadius = std::max(maxRadius, r);
  // Wider than any reach (two radii and kSlack), so every element within reach of another's box
  // is in a cell next to it: the pairs found are all touching pairs, whichever elements the grid
  // holds (deriveReplanDependencies' grid holds only some). Without the 2 kSlack, a plan in which
  // no robot moves had cells of exactly two radii and missed pairs just within reach.
  const double cell =
      std::max({2.0 * maxRadius + std::max(maxStep, 2.0 * kSlack), (hi - lo).maxCoeff() / 2048.0, 1e-6});
  const auto nx = static_cast<std::int64_t>(std::floor((hi.x() - lo.x()) / cell)) + 1;
  const auto ny = static_cast<std::int64_t>(std::floor((hi.y() - lo.y()) / cell)) + 1;
  const auto cellOf = [&](const Eigen::Vector2d& p) {
    return std::make_pair(static_cast<std::int64_t>(std::floor((p.x() - lo.x()) / cell)),
                          static_cast<std::int64_t>(std::floor((p.y() - lo.y()) / cell)));
  };
  const auto placed = [&](std::size_t e) {
    Entry entry = entryOf(e);
    const Element& el = elements_[e];
    std::tie(entry.x0, entry.y0) = cellOf(el.from.cwiseMin(el.to));
    return entry;
  };
  std::unordered_map<std::int64_t, std::vector<Entry>> grid;
  for (const std::size_t e : members) {
    const Entry entry = placed(e);
    const Element& el = elements_[e];
    const auto [x1, y1] = cellOf(el.from.cwiseMax(el.to));
    for (std::int64_t y = entry.y0; y <= y1; ++y)
      for (std::int64_t x = entry.x0; x <= x1; ++x) grid[y * nx + x].push_back(entry);
  }
  const auto byRobot = [](int robot, const Entry& entry) { return robot < entry.robot; };
  for (const std::size_t e : scanned) {
    const Element& a = elements_[e];
    const Entry ea = placed(e);
    const auto [x1, y1] = cellOf(a.from.cwiseMax(a.to));
    if (x1 + 1 < 0 || y1 + 1 < 0 || ea.x0 - 1 >= nx || ea.y0 - 1 >= ny) continue;  // no member near
    const bool higher = higherOnly[static_cast<std::size_t>(a.robot)] != 0;
    for (std::int64_t y = ea.y0 - 1; y <= y1 + 1; ++y) {
      for (std::int64_t x = ea.x0 - 1; x <= x1 + 1; ++x) {
        if (x < 0 || y < 0 || x >= nx) continue;
        const auto found = grid.find(y * nx + x);
        if (found == grid.end()) continue;
        const std::vector<Entry>& list = found->second;
        const auto from =
            higher ? std::upper_bound(list.begin(), list.end(), a.robot, byRobot) : list.begin();
        for (auto it = from; it != list.end(); ++it) {
          if (it->robot == a.robot) continue;
          if (std::max(it->x0, ea.x0 - 1) != x || std::max(it->y0, ea.y0 - 1) != y) continue;
          // The pair's test and its waits always with the lower robot first, as a scan of every
          // element does.
          if (a.robot < it->robot) {
            if (touch(ea, *it)) touching(e, it->element);
          } else if (touch(*it, ea)) {
            touching(it->element, e);
          }
        }
      }
    }
  }
}

// Whether the swept disks of two elements touch: segmentDistance < reach. The midpoints decide
// most pairs (the segments' distance is at most theirs, and at least theirs minus both half
// lengths), with a margin far above the rounding of either computation; the rest are computed.
bool DependencyBuilder::touch(const Entry& a, const Entry& b) const {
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
void DependencyBuilder::after(std::size_t from, std::size_t to) {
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

void DependencyBuilder::touching(std::size_t lower, std::size_t higher) {
  after(lower, higher);
  after(higher, lower);
  const Element& a = elements_[lower];
  const Element& b = elements_[higher];
  for (std::size_t m = std::max(a.first, b.first); m <= std::min(a.last, b.last); ++m) {
    sameIndex_[m].push_back({a.robot, b.robot});
  }
}

// i may take step m before j when i's step keeps clear of j's state m and j's step of i's
// state m + 1.
bool DependencyBuilder::mayGoFirst(int i, int j, std::size_t m) const {
  const double r = reach(i, j);
  return geometry::pointSegmentDistance(at(j, m), at(i, m), at(i, m + 1)) >= r &&
         geometry::pointSegmentDistance(at(i, m + 1), at(j, m), at(j, m + 1)) >= r;
}

/// Robots coupled at one step index (union-find), and reachability between their groups.
struct DependencyBuilder::Groups {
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

std::vector<SameIndexOutcome> DependencyBuilder::orderSameIndexSteps() {
  std::vector<SameIndexOutcome> out;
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
        out.push_back({m, i, j, Order::Together});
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
      const int lower = std::min(first, second);
      const int higher = std::max(first, second);
      const Order how = groups.find(first) == groups.find(second) ? Order::Together
                        : first == lower                          ? Order::LowerFirst
                                                                  : Order::HigherFirst;
      out.push_back({m, lower, higher, how});
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace cipher::execution_detail
