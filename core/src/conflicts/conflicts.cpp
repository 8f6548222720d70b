#include "cipher/conflicts/conflicts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "cipher/geometry/geometry.hpp"

namespace cipher {

namespace {

/// Absolute slack added to every broad-phase box, so that rounding never hides a true contact.
constexpr double kBoxSlack = 1e-9;

/// One present robot's positions, resting at the last one afterwards.
struct Track {
  int robot = -1;
  double radius = 0.0;
  double grow = 0.0;  ///< broad-phase growth: max(0, radius + margin / 2) + slack
  std::vector<Eigen::Vector2d> positions;

  std::size_t intervals() const { return positions.size() - 1; }
  const Eigen::Vector2d& at(std::size_t k) const { return positions[std::min(k, positions.size() - 1)]; }
};

/// Axis-aligned box.
struct Aabb {
  Eigen::Vector2d lo;
  Eigen::Vector2d hi;

  bool overlaps(const Aabb& other) const {
    return lo.x() <= other.hi.x() && other.lo.x() <= hi.x() && lo.y() <= other.hi.y() &&
           other.lo.y() <= hi.y();
  }
};

/// Box of the disk of `track` swept over interval k, grown for the broad phase.
Aabb sweptBox(const Track& track, std::size_t k) {
  const Eigen::Vector2d& a = track.at(k);
  const Eigen::Vector2d& b = track.at(k + 1);
  return {a.cwiseMin(b).array() - track.grow, a.cwiseMax(b).array() + track.grow};
}

Aabb restingBox(const Track& track) {
  const Eigen::Vector2d& p = track.positions.back();
  return {p.array() - track.grow, p.array() + track.grow};
}

void requireValid(const std::vector<const Trajectory*>& trajectories, const std::vector<double>& radii,
                  const ConflictQuery& query) {
  if (radii.size() != trajectories.size()) {
    throw std::invalid_argument("conflict detection: " + std::to_string(trajectories.size()) +
                                " trajectories but " + std::to_string(radii.size()) + " radii");
  }
  if (!std::isfinite(query.dt) || !(query.dt > 0.0)) {
    throw std::invalid_argument("conflict detection: dt = " + std::to_string(query.dt) +
                                " is not a finite positive number of seconds");
  }
  if (!std::isfinite(query.margin)) {
    throw std::invalid_argument("conflict detection: margin is not finite");
  }
}

/// Tracks of the present robots (null or empty trajectories are absent), in robot order.
std::vector<Track> makeTracks(const std::vector<const Trajectory*>& trajectories,
                              const std::vector<double>& radii, const ConflictQuery& query) {
  requireValid(trajectories, radii, query);
  std::vector<Track> tracks;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const Trajectory* trajectory = trajectories[i];
    if (trajectory == nullptr || trajectory->states.empty()) continue;
    const double radius = radii[i];
    if (!std::isfinite(radius) || radius < 0.0) {
      throw std::invalid_argument("conflict detection: robot " + std::to_string(i) + " has radius " +
                                  std::to_string(radius));
    }
    Track track;
    track.robot = static_cast<int>(i);
    track.radius = radius;
    track.grow = std::max(0.0, radius + 0.5 * query.margin) + kBoxSlack;
    track.positions.reserve(trajectory->states.size());
    for (std::size_t k = 0; k < trajectory->states.size(); ++k) {
      const Eigen::VectorXd& state = trajectory->states[k];
      if (state.size() < 2 || !std::isfinite(state[0]) || !std::isfinite(state[1])) {
        throw std::invalid_argument("conflict detection: robot " + std::to_string(i) + " state " +
                                    std::to_string(k) + " has no finite (x, y) position");
      }
      track.positions.emplace_back(state[0], state[1]);
    }
    tracks.push_back(std::move(track));
  }
  return tracks;
}

std::uint64_t pairKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint64_t>(static_cast<std::uint32_t>(b));
}

/// Exact narrow phase plus the bookkeeping of contact episodes, shared by every search.
class PairTester {
 public:
  explicit PairTester(const ConflictQuery& query) : query_(query) {}

  /// Tests tracks a and b over interval k (either may be resting). Intervals of one pair must be
  /// tested in increasing k; a pair that is in contact at the end of interval k - 1 is in contact
  /// at the start of interval k, so it is tested there whenever one of the two still moves.
  void test(const Track* a, const Track* b, std::size_t k) {
    if (a->robot > b->robot) std::swap(a, b);
    const std::uint64_t key = pairKey(a->robot, b->robot);
    if (query_.firstPerPair && reported_.count(key) != 0) return;
    const double threshold = a->radius + b->radius + query_.margin;
    if (!(threshold > 0.0)) return;
    const Eigen::Vector2d& a0 = a->at(k);
    const Eigen::Vector2d& a1 = a->at(k + 1);
    const Eigen::Vector2d& b0 = b->at(k);
    const Eigen::Vector2d& b1 = b->at(k + 1);
    const geometry::ClosestApproach approach = geometry::closestApproach(a0, a1, b0, b1);
    if (!(approach.distance < threshold)) return;

    bool continuing = false;
    if (!query_.firstPerPair) {
      const auto found = endContact_.find(key);
      continuing = found != endContact_.end() && k > 0 && found->second == k - 1;
      if ((a1 - b1).norm() < threshold) {
        endContact_[key] = k;
      } else if (found != endContact_.end()) {
        endContact_.erase(found);
      }
    }
    if (continuing) return;

    const double s = geometry::firstContactMovingPoints(a0, a1, b0, b1, threshold).value_or(approach.s);
    Conflict conflict;
    conflict.robotA = a->robot;
    conflict.robotB = b->robot;
    conflict.step = static_cast<int>(k);
    conflict.time = (static_cast<double>(k) + s) * query_.dt;
    conflict.positionA = a0 + s * (a1 - a0);
    conflict.positionB = b0 + s * (b1 - b0);
    conflict.position = 0.5 * (conflict.positionA + conflict.positionB);
    conflicts_.push_back(conflict);
    if (query_.firstPerPair) reported_.insert(key);
  }

  std::size_t count() const { return conflicts_.size(); }

  /// The conflicts found, sorted by (time, robotA, robotB) and truncated to maxConflicts.
  std::vector<Conflict> take() {
    std::sort(conflicts_.begin(), conflicts_.end(), [](const Conflict& x, const Conflict& y) {
      if (x.time != y.time) return x.time < y.time;
      if (x.robotA != y.robotA) return x.robotA < y.robotA;
      return x.robotB < y.robotB;
    });
    if (conflicts_.size() > query_.maxConflicts) conflicts_.resize(query_.maxConflicts);
    return std::move(conflicts_);
  }

 private:
  const ConflictQuery& query_;
  std::vector<Conflict> conflicts_;
  std::unordered_set<std::uint64_t> reported_;                 ///< firstPerPair: pairs already reported
  std::unordered_map<std::uint64_t, std::size_t> endContact_;  ///< pair -> last interval ending in contact
};

/// Uniform grid of side `cell` over the plane, hashed into 2^bits buckets. Cell coordinates are
/// clamped so that absurd coordinates cannot overflow (clamped cells only cost extra candidates,
/// never a missed pair).
class Grid {
 public:
  Grid(double cell, int bits) : inverse_(1.0 / cell), shift_(64 - bits) {}

  std::int32_t cellOf(double v) const {
    constexpr double kLimit = 1073741824.0;  // 2^30
    return static_cast<std::int32_t>(std::floor(std::clamp(v * inverse_, -kLimit, kLimit)));
  }

  std::size_t bucket(std::int32_t cx, std::int32_t cy) const {
    std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) |
                        static_cast<std::uint64_t>(static_cast<std::uint32_t>(cy));
    key ^= key >> 31;
    key *= 0x9E3779B97F4A7C15ULL;
    key ^= key >> 29;
    key *= 0xBF58476D1CE4E5B9ULL;
    return static_cast<std::size_t>(key >> shift_);
  }

  /// Two overlapping boxes share several cells when they straddle cell borders; the pair is
  /// examined only in the cell that holds the lower corner of their intersection (which lies in
  /// both boxes, hence in a cell both are stored in).
  bool isReferenceCell(const Aabb& x, const Aabb& y, std::int32_t cx, std::int32_t cy) const {
    return cellOf(std::max(x.lo.x(), y.lo.x())) == cx && cellOf(std::max(x.lo.y(), y.lo.y())) == cy;
  }

 private:
  double inverse_;
  int shift_;
};

/// Side of the broad-phase cells: every swept box fits in one cell per axis, so it covers at most
/// 2 x 2 cells.
double cellSide(const std::vector<Track>& tracks) {
  double maxGrow = 0.0;
  double maxStep = 0.0;
  for (const Track& track : tracks) {
    maxGrow = std::max(maxGrow, track.grow);
    for (std::size_t k = 0; k < track.intervals(); ++k) {
      maxStep = std::max(maxStep, (track.positions[k + 1] - track.positions[k]).norm());
    }
  }
  return std::max(2.0 * maxGrow + maxStep, 1e-6);
}

int bucketBits(std::size_t robots) {
  int bits = 4;
  while ((std::size_t{1} << bits) < 8 * robots) ++bits;
  return bits;
}

/// The broad phase of findConflicts. Per interval, the moving robots' swept boxes go into a
/// spatial hash rebuilt for that interval (buckets are reset lazily by an interval stamp). A robot
/// that rests for the rest of the horizon is a static disk: it is stored once, when it stops, in a
/// second, persistent hash over the same buckets, which the moving robots query.
class ConflictSearch {
 public:
  ConflictSearch(std::vector<Track> tracks, const ConflictQuery& query)
      : tracks_(std::move(tracks)),
        query_(query),
        tester_(query),
        grid_(cellSide(tracks_), bucketBits(tracks_.size())),
        head_(std::size_t{1} << bucketBits(tracks_.size()), -1),
        stamp_(head_.size(), 0),
        restingHead_(head_.size(), -1) {}

  std::vector<Conflict> run() {
    if (tracks_.size() < 2 || query_.maxConflicts == 0) return {};
    // Robots by the interval at which they start resting.
    std::vector<const Track*> order;
    order.reserve(tracks_.size());
    for (const Track& track : tracks_) order.push_back(&track);
    std::stable_sort(order.begin(), order.end(),
                     [](const Track* x, const Track* y) { return x->intervals() < y->intervals(); });
    const std::size_t horizon = order.back()->intervals();

    // Robots with a single state rest from t = 0: test them against each other once. Later, a
    // pair of resting robots was tested while one of them still moved.
    std::size_t resting = 0;
    while (resting < order.size() && order[resting]->intervals() == 0) {
      addResting(*order[resting], true);
      ++resting;
    }
    for (std::size_t k = 0; k < horizon; ++k) {
      while (resting < order.size() && order[resting]->intervals() <= k) {
        addResting(*order[resting], false);
        ++resting;
      }
      sweepInterval(order, resting, k);
      if (tester_.count() >= query_.maxConflicts) break;  // later intervals only hold later contacts
    }
    return tester_.take();
  }

 private:
  struct Entry {
    const Track* track;
    Aabb box;
    std::int32_t cx;
    std::int32_t cy;
    int next;  ///< the previous entry of the same bucket, -1 at the end
  };

  template <typename Visit>
  void forEachCell(const Aabb& box, Visit&& visit) const {
    const std::int32_t x0 = grid_.cellOf(box.lo.x());
    const std::int32_t x1 = grid_.cellOf(box.hi.x());
    const std::int32_t y0 = grid_.cellOf(box.lo.y());
    const std::int32_t y1 = grid_.cellOf(box.hi.y());
    for (std::int32_t cx = x0; cx <= x1; ++cx) {
      for (std::int32_t cy = y0; cy <= y1; ++cy) visit(cx, cy, grid_.bucket(cx, cy));
    }
  }

  /// Tests `track` (with `box`, in cell (cx, cy)) against the entries of one bucket chain.
  void testChain(const std::vector<Entry>& entries, int first, const Track& track, const Aabb& box,
                 std::int32_t cx, std::int32_t cy, std::size_t k) {
    for (int j = first; j >= 0; j = entries[static_cast<std::size_t>(j)].next) {
      const Entry& other = entries[static_cast<std::size_t>(j)];
      if (other.cx != cx || other.cy != cy) continue;  // another cell in the same bucket
      if (box.overlaps(other.box) && grid_.isReferenceCell(box, other.box, cx, cy)) {
        tester_.test(&track, other.track, k);
      }
    }
  }

  /// Stores a robot that rests from now on; if `testResting`, first tests it against the robots
  /// already resting.
  void addResting(const Track& track, bool testResting) {
    const Aabb box = restingBox(track);
    forEachCell(box, [&](std::int32_t cx, std::int32_t cy, std::size_t bucket) {
      if (testResting) testChain(resting_, restingHead_[bucket], track, box, cx, cy, 0);
      resting_.push_back(Entry{&track, box, cx, cy, restingHead_[bucket]});
      restingHead_[bucket] = static_cast<int>(resting_.size() - 1);
    });
  }

  /// Interval k: the robots order[moving..] move (they have more than k intervals), the others rest.
  void sweepInterval(const std::vector<const Track*>& order, std::size_t moving, std::size_t k) {
    const std::size_t stamp = k + 1;
    entries_.clear();
    for (std::size_t i = moving; i < order.size(); ++i) {
      const Track& track = *order[i];
      const Aabb box = sweptBox(track, k);
      forEachCell(box, [&](std::int32_t cx, std::int32_t cy, std::size_t bucket) {
        if (restingHead_[bucket] >= 0) testChain(resting_, restingHead_[bucket], track, box, cx, cy, k);
        if (stamp_[bucket] != stamp) {
          stamp_[bucket] = stamp;
          head_[bucket] = -1;
        }
        // Against the moving robots inserted before it.
        testChain(entries_, head_[bucket], track, box, cx, cy, k);
        entries_.push_back(Entry{&track, box, cx, cy, head_[bucket]});
        head_[bucket] = static_cast<int>(entries_.size() - 1);
      });
    }
  }

  std::vector<Track> tracks_;
  const ConflictQuery& query_;
  PairTester tester_;
  Grid grid_;
  std::vector<Entry> entries_;  ///< this interval's moving robots, one entry per covered cell
  std::vector<int> head_;       ///< bucket -> last entry of entries_, valid if stamp_ is the interval's
  std::vector<std::size_t> stamp_;
  std::vector<Entry> resting_;    ///< resting robots, one entry per covered cell
  std::vector<int> restingHead_;  ///< bucket -> last entry of resting_
};

}  // namespace

std::vector<Conflict> findConflicts(const std::vector<const Trajectory*>& trajectories,
                                    const std::vector<double>& radii, const ConflictQuery& query) {
  return ConflictSearch(makeTracks(trajectories, radii, query), query).run();
}

std::vector<Conflict> conflictsWith(int robot, const std::vector<const Trajectory*>& trajectories,
                                    const std::vector<double>& radii, const ConflictQuery& query) {
  std::vector<Track> tracks = makeTracks(trajectories, radii, query);
  const auto focus = std::find_if(tracks.begin(), tracks.end(),
                                  [robot](const Track& track) { return track.robot == robot; });
  if (focus == tracks.end() || query.maxConflicts == 0) return {};

  // Whole-trajectory boxes reject most pairs outright.
  auto boundsOf = [](const Track& track) {
    Aabb box{track.positions.front(), track.positions.front()};
    for (const Eigen::Vector2d& p : track.positions) {
      box.lo = box.lo.cwiseMin(p);
      box.hi = box.hi.cwiseMax(p);
    }
    box.lo.array() -= track.grow;
    box.hi.array() += track.grow;
    return box;
  };
  const Aabb focusBounds = boundsOf(*focus);
  PairTester tester(query);
  for (const Track& other : tracks) {
    if (other.robot == robot || !focusBounds.overlaps(boundsOf(other))) continue;
    const std::size_t intervals = std::max(focus->intervals(), other.intervals());
    if (intervals == 0) tester.test(&*focus, &other, 0);
    for (std::size_t k = 0; k < intervals; ++k) {
      if (sweptBox(*focus, k).overlaps(sweptBox(other, k))) tester.test(&*focus, &other, k);
    }
  }
  return tester.take();
}

std::optional<Conflict> firstConflict(const std::vector<const Trajectory*>& trajectories,
                                      const std::vector<double>& radii, const ConflictQuery& query) {
  ConflictQuery first = query;
  first.maxConflicts = 1;
  std::vector<Conflict> conflicts = findConflicts(trajectories, radii, first);
  if (conflicts.empty()) return std::nullopt;
  return conflicts.front();
}

std::vector<const Trajectory*> trajectoryPointers(const std::vector<Trajectory>& trajectories) {
  std::vector<const Trajectory*> pointers;
  pointers.reserve(trajectories.size());
  for (const Trajectory& trajectory : trajectories) pointers.push_back(&trajectory);
  return pointers;
}

}  // namespace cipher
