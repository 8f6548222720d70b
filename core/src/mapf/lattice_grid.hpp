#pragma once

// Internal to core/src/mapf: the lattice of cells one robot wide that lattice.cpp plans on, the
// reservations of the robots planned on it so far, and how robots attach to it.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "cipher/geometry/geometry.hpp"
#include "cipher/mapf/lattice.hpp"

namespace cipher::lattice::detail {

using Vec = Eigen::Vector2d;

/// The lattice: usable centres and the edges between them, for the largest robot.
struct Grid {
  Vec origin = Vec::Zero();  ///< centre of cell (0, 0)
  double side = 0.0;
  int nx = 0;
  int ny = 0;
  std::vector<char> usable;
  std::vector<char> right;  ///< edge to (x + 1, y) usable
  std::vector<char> up;     ///< edge to (x, y + 1) usable

  int id(int x, int y) const { return y * nx + x; }
  Vec centre(int v) const { return origin + side * Vec(v % nx, v / nx); }
  /// Bucket of a point (cells of `side` around the centres).
  int bucketX(double x) const { return static_cast<int>(std::floor((x - origin.x()) / side + 0.5)); }
  int bucketY(double y) const { return static_cast<int>(std::floor((y - origin.y()) / side + 0.5)); }

  template <class F>
  void forNeighbours(int v, F&& f) const {
    const int x = v % nx;
    const int y = v / nx;
    if (x + 1 < nx && right[v]) f(v + 1);
    if (x > 0 && right[v - 1]) f(v - 1);
    if (y + 1 < ny && up[v]) f(v + nx);
    if (y > 0 && up[v - nx]) f(v - nx);
  }
};

inline Grid buildGrid(const Workspace& ws, double side, double radius, const Vec& shift) {
  Grid g;
  g.side = side;
  const Vec size = ws.max - ws.min;
  // Centred in the workspace, moved by `shift` cells, as many centres as fit inside it.
  const int fitX = static_cast<int>(std::floor(size.x() / side));
  const int fitY = static_cast<int>(std::floor(size.y() / side));
  Vec first = ws.min + 0.5 * (size - side * Vec(fitX, fitY)) + side * shift;
  first.x() -= side * std::floor((first.x() - ws.min.x()) / side);
  first.y() -= side * std::floor((first.y() - ws.min.y()) / side);
  g.origin = first;
  g.nx = std::max(1, static_cast<int>(std::floor((ws.max.x() - first.x()) / side)) + 1);
  g.ny = std::max(1, static_cast<int>(std::floor((ws.max.y() - first.y()) / side)) + 1);
  const std::size_t n = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
  g.usable.assign(n, 1);
  g.right.assign(n, 1);
  g.up.assign(n, 1);
  for (int y = 0; y < g.ny; ++y) {
    for (int x = 0; x < g.nx; ++x) {
      const int v = g.id(x, y);
      if (!ws.contains(g.centre(v))) g.usable[v] = 0;
      if (x + 1 == g.nx) g.right[v] = 0;
      if (y + 1 == g.ny) g.up[v] = 0;
    }
  }
  // Each box blocks the centres and edges near it only.
  for (const Box& box : ws.obstacles) {
    const Vec lo = box.lower().array() - radius - side;
    const Vec hi = box.upper().array() + radius + side;
    const int x0 = std::max(0, g.bucketX(lo.x()));
    const int x1 = std::min(g.nx - 1, g.bucketX(hi.x()));
    const int y0 = std::max(0, g.bucketY(lo.y()));
    const int y1 = std::min(g.ny - 1, g.bucketY(hi.y()));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const int v = g.id(x, y);
        const Vec c = g.centre(v);
        if (geometry::pointBoxDistance(c, box) < radius) g.usable[v] = 0;
        if (x + 1 < g.nx && geometry::segmentBoxDistance(c, g.centre(v + 1), box) < radius) g.right[v] = 0;
        if (y + 1 < g.ny && geometry::segmentBoxDistance(c, g.centre(v + g.nx), box) < radius) g.up[v] = 0;
      }
    }
  }
  for (int v = 0; v < static_cast<int>(n); ++v) {
    if (!g.usable[v]) {
      g.right[v] = 0;
      g.up[v] = 0;
      if (v % g.nx > 0) g.right[v - 1] = 0;
      if (v >= g.nx) g.up[v - g.nx] = 0;
    }
  }
  return g;
}

/// One robot's move in one step (a wait when from == to).
struct Move {
  Vec from;
  Vec to;
  double radius = 0.0;
  int step = 0;
  int robot = -1;
  int generation = 0;  ///< the robot's plan it belongs to (Reservations::retire drops a plan)
};

/// A disk that stays put: a planned robot resting on its goal from step `from` on, or an
/// unplanned robot on its start.
struct Disk {
  Vec position;
  double radius = 0.0;
  int from = 0;
  int robot = -1;
  bool start = false;
};

/// The moves and disks of the robots planned so far, bucketed by lattice cell (and step).
class Reservations {
 public:
  Reservations(const Grid& grid, double clearance, std::size_t robots)
      : grid_(&grid),
        clearance_(clearance),
        generation_(robots, 0),
        bucketsX_(grid.nx + 2 * kBorder),
        bucketsY_(grid.ny + 2 * kBorder) {
    const auto buckets = static_cast<std::size_t>(bucketsX_) * static_cast<std::size_t>(bucketsY_);
    atStep_.resize(buckets);
    anyStep_.resize(buckets);
    diskBuckets_.resize(buckets);
  }

  void reset() {
    latest_ = 0;
    moves_.clear();
    for (auto& list : atStep_) list.clear();
    for (auto& list : anyStep_) list.clear();
    disks_.clear();
    for (auto& list : diskBuckets_) list.clear();
  }

  /// Adds a move of `m.robot`'s current plan.
  void addMove(Move m) {
    m.generation = generation_[static_cast<std::size_t>(m.robot)];
    const int index = static_cast<int>(moves_.size());
    moves_.push_back(m);
    latest_ = std::max(latest_, m.step);
    forBuckets(m.from, m.to, m.radius + 0.5 * clearance_, [&](std::size_t bucket) {
      auto& list = atStep_[bucket];  // sorted by step; same steps in the order added
      const std::pair<int, int> entry{m.step, index};
      list.insert(std::upper_bound(list.begin(), list.end(), entry,
                                   [](const auto& x, const auto& y) { return x.first < y.first; }),
                  entry);
      anyStep_[bucket].push_back(index);
    });
  }

  int addDisk(const Disk& d) {
    const int index = static_cast<int>(disks_.size());
    disks_.push_back(d);
    forBuckets(d.position, d.position, d.radius + 0.5 * clearance_,
               [&](std::size_t bucket) { diskBuckets_[bucket].push_back(index); });
    return index;
  }
  Disk& disk(int index) { return disks_[static_cast<std::size_t>(index)]; }
  /// The robot's moves added so far no longer count.
  void retire(int robot) { ++generation_[static_cast<std::size_t>(robot)]; }

  /// Whether a robot of `radius` moving from `a` to `b` in `step` keeps clear of every reserved
  /// move of that step and every disk there then (start disks of the robots flagged in
  /// `ignoreStart` do not count).
  bool free(const Vec& a, const Vec& b, double radius, int step, const std::vector<char>& ignoreStart) const {
    bool ok = true;
    forEachMet(a, b, radius, step, &ignoreStart, [&ok](int) {
      ok = false;
      return false;  // one is enough
    });
    return ok;
  }

  /// The first step from which a robot of `radius` may rest at `p` for ever, as far as the
  /// reserved moves go; nothing if a resting disk is in the way for ever.
  std::optional<int> restableFrom(const Vec& p, double radius, const std::vector<char>& ignoreStart) const {
    int from = 0;
    forEachPassing(p, radius, [&from](const Move& m) { from = std::max(from, m.step + 1); });
    bool blocked = false;
    forEachDisk(p, p, radius, [&](const Disk& d) {
      if (!(d.start && ignoreStart[static_cast<std::size_t>(d.robot)])) blocked = true;
    });
    if (blocked) return std::nullopt;
    return from;
  }

  /// The robots whose start disks (still counted) a robot of `radius` moving from `a` to `b`
  /// comes too close to, appended to `out`.
  void startsHit(const Vec& a, const Vec& b, double radius, std::vector<int>& out) const {
    forEachDisk(a, b, radius, [&](const Disk& d) {
      if (d.start) note(d.robot, out);
    });
  }

  /// The planned robots a robot of `radius` moving from `a` to `b` in `step` would meet (their
  /// moves then, or their resting disks), appended to `out` once each.
  void robotsMet(const Vec& a, const Vec& b, double radius, int step, std::vector<int>& out) const {
    forEachMet(a, b, radius, step, nullptr, [&out](int robot) {
      note(robot, out);
      return true;
    });
  }

  /// The planned robots whose moves from `step` on pass a robot of `radius` resting at `p`.
  void robotsPassing(const Vec& p, double radius, int step, std::vector<int>& out) const {
    forEachPassing(p, radius, [&](const Move& m) {
      if (m.step >= step) note(m.robot, out);
    });
  }

  /// The last step of any reserved move.
  int latest() const { return latest_; }

 private:
  bool alive(const Move& m) const { return m.generation == generation_[static_cast<std::size_t>(m.robot)]; }

  static void note(int robot, std::vector<int>& out) {
    if (std::find(out.begin(), out.end(), robot) == out.end()) out.push_back(robot);
  }

  /// Calls f(robot) for each move of `step` of a current plan and each disk counted then (a rest
  /// from its step on; a start unless flagged in `ignoreStart`, never when it is null) that a
  /// robot of `radius` moving from `a` to `b` comes too close to, until f returns false.
  template <class F>
  void forEachMet(const Vec& a, const Vec& b, double radius, int step, const std::vector<char>* ignoreStart,
                  F&& f) const {
    bool going = true;
    forBuckets(a, b, radius + 0.5 * clearance_, [&](std::size_t bucket) {
      if (!going) return;
      const auto& list = atStep_[bucket];
      auto it = std::lower_bound(list.begin(), list.end(), step,
                                 [](const std::pair<int, int>& x, int t) { return x.first < t; });
      for (; it != list.end() && it->first == step; ++it) {
        const Move& m = moves_[static_cast<std::size_t>(it->second)];
        if (alive(m) &&
            geometry::closestApproach(a, b, m.from, m.to).distance < radius + m.radius + clearance_ &&
            !(going = f(m.robot)))
          return;
      }
    });
    forEachDisk(a, b, radius, [&](const Disk& d) {
      if (!going || d.from > step) return;
      if (d.start && (!ignoreStart || (*ignoreStart)[static_cast<std::size_t>(d.robot)])) return;
      going = f(d.robot);
    });
  }

  /// Calls f(move) for each move of a current plan, at any step, that passes a robot of `radius`
  /// resting at `p` too closely.
  template <class F>
  void forEachPassing(const Vec& p, double radius, F&& f) const {
    forBuckets(p, p, radius + 0.5 * clearance_, [&](std::size_t bucket) {
      for (int index : anyStep_[bucket]) {
        const Move& m = moves_[static_cast<std::size_t>(index)];
        if (alive(m) && geometry::pointSegmentDistance(p, m.from, m.to) < radius + m.radius + clearance_)
          f(m);
      }
    });
  }

  /// Calls f(disk) for each counted disk (from >= 0) a robot of `radius` moving from `a` to `b`
  /// comes too close to.
  template <class F>
  void forEachDisk(const Vec& a, const Vec& b, double radius, F&& f) const {
    forBuckets(a, b, radius + 0.5 * clearance_, [&](std::size_t bucket) {
      for (int index : diskBuckets_[bucket]) {
        const Disk& d = disks_[static_cast<std::size_t>(index)];
        if (d.from >= 0 && geometry::pointSegmentDistance(d.position, a, b) < radius + d.radius + clearance_)
          f(d);
      }
    });
  }

  /// Calls f(bucket) for each bucket the box around [a, b] grown by `pad` overlaps. Buckets are
  /// the lattice cells plus a border of kBorder (pads stay below a cell); anything farther out
  /// falls into the outermost ones, which only adds candidates.
  template <class F>
  void forBuckets(const Vec& a, const Vec& b, double pad, F&& f) const {
    const auto clampX = [this](int x) { return std::clamp(x + kBorder, 0, bucketsX_ - 1); };
    const auto clampY = [this](int y) { return std::clamp(y + kBorder, 0, bucketsY_ - 1); };
    const int x0 = clampX(grid_->bucketX(std::min(a.x(), b.x()) - pad));
    const int x1 = clampX(grid_->bucketX(std::max(a.x(), b.x()) + pad));
    const int y0 = clampY(grid_->bucketY(std::min(a.y(), b.y()) - pad));
    const int y1 = clampY(grid_->bucketY(std::max(a.y(), b.y()) + pad));
    for (int by = y0; by <= y1; ++by) {
      for (int bx = x0; bx <= x1; ++bx) {
        f(static_cast<std::size_t>(by) * static_cast<std::size_t>(bucketsX_) + static_cast<std::size_t>(bx));
      }
    }
  }

  static constexpr int kBorder = 2;

  const Grid* grid_;
  double clearance_;
  std::vector<int> generation_;  ///< per robot: the generation of its current plan
  int latest_ = 0;
  int bucketsX_;
  int bucketsY_;
  std::vector<Move> moves_;
  std::vector<std::vector<std::pair<int, int>>> atStep_;  ///< per bucket: (step, move), by step
  std::vector<std::vector<int>> anyStep_;                 ///< per bucket: moves, in the order added
  std::vector<Disk> disks_;
  std::vector<std::vector<int>> diskBuckets_;
};

/// One robot's connections to the lattice.
struct Attachment {
  std::vector<int> fromStart;  ///< centres its start is joined to
  std::vector<int> toGoal;     ///< centres joined to its goal
  bool direct = false;         ///< start joined to goal
};

/// The usable centres within `side` of `p` that a disk of `radius` reaches in a straight line.
inline std::vector<int> centresNear(const Grid& g, const Vec& p, double radius, const Workspace& ws) {
  std::vector<std::pair<double, int>> found;
  const int bx = g.bucketX(p.x());
  const int by = g.bucketY(p.y());
  for (int y = std::max(0, by - 1); y <= std::min(g.ny - 1, by + 1); ++y) {
    for (int x = std::max(0, bx - 1); x <= std::min(g.nx - 1, bx + 1); ++x) {
      const int v = g.id(x, y);
      const double d = (g.centre(v) - p).norm();
      if (g.usable[v] && d <= g.side && geometry::sweptDiskClearOfObstacles(p, g.centre(v), radius, ws))
        found.emplace_back(d, v);
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<int> out;
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

/// Hop counts from every centre to one goal, two bytes each (1000 robots on a 230 m map: 140 MB
/// instead of 280): kUnreached where the goal cannot be reached, at most kFar (a lower bound, so
/// still an admissible heuristic, beyond that).
using Hops = std::vector<std::uint16_t>;
inline constexpr std::uint16_t kUnreached = 0xFFFF;
inline constexpr std::uint16_t kFar = 0xFFFE;

/// The hops at `v`, -1 where the goal cannot be reached.
inline int hopsAt(const Hops& hops, int v) {
  const std::uint16_t h = hops[static_cast<std::size_t>(v)];
  return h == kUnreached ? -1 : h;
}

/// Hops from every centre to the goal (the goal edge counts one).
inline Hops hopsToGoal(const Grid& g, const Attachment& att) {
  Hops hops(g.usable.size(), kUnreached);
  std::vector<int> queue;
  for (int v : att.toGoal) {
    hops[static_cast<std::size_t>(v)] = 1;
    queue.push_back(v);
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int v = queue[head];
    g.forNeighbours(v, [&](int w) {
      if (hops[static_cast<std::size_t>(w)] == kUnreached) {
        hops[static_cast<std::size_t>(w)] =
            static_cast<std::uint16_t>(std::min<int>(hops[static_cast<std::size_t>(v)] + 1, kFar));
        queue.push_back(w);
      }
    });
  }
  return hops;
}

/// What the joint search forbids one robot: moves (from, to) at given steps, and arriving on its
/// goal before `arriveFrom` (it would rest there while another passes).
struct MoveConstraints {
  std::vector<std::tuple<int, int, int>> moves;  ///< (step, from, to), sorted
  int arriveFrom = 0;
  int latest = 0;  ///< the largest step constrained
  /// The other robots' positions per step (resting after their last): among moves of equal
  /// cost, the search prefers those that meet fewer of them.
  const std::vector<std::vector<Vec>>* others = nullptr;
  const std::vector<double>* otherRadii = nullptr;

  bool forbids(int from, int to, int step) const {
    return !moves.empty() && std::binary_search(moves.begin(), moves.end(), std::make_tuple(step, from, to));
  }
  void forbid(int from, int to, int step) {
    const auto entry = std::make_tuple(step, from, to);
    moves.insert(std::lower_bound(moves.begin(), moves.end(), entry), entry);
    latest = std::max(latest, step);
  }
  void arriveNoEarlierThan(int step) {
    arriveFrom = std::max(arriveFrom, step);
    latest = std::max(latest, step);
  }
};

}  // namespace cipher::lattice::detail
