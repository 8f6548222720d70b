#include "cipher/motion/time_parameterization.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>

#include "cipher/geometry/geometry.hpp"

namespace cipher {

std::vector<Eigen::Vector2d> discretizePolyline(const std::vector<Eigen::Vector2d>& polyline,
                                                double maxStep) {
  std::vector<Eigen::Vector2d> samples;
  if (polyline.empty()) return samples;
  samples.push_back(polyline.front());
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const Eigen::Vector2d& a = polyline[i - 1];
    const Eigen::Vector2d& b = polyline[i];
    const double length = (b - a).norm();
    if (length <= 0.0) continue;
    const auto pieces = static_cast<int>(std::ceil(length / maxStep));
    for (int p = 1; p < pieces; ++p) samples.push_back(a + (b - a) * (static_cast<double>(p) / pieces));
    samples.push_back(b);
  }
  return samples;
}

PositionTrack::PositionTrack(const Trajectory& trajectory, std::size_t fromStep) {
  const auto& states = trajectory.states;
  if (states.empty()) return;
  const std::size_t first = std::min(fromStep, states.size() - 1);
  positions.reserve(states.size() - first);
  for (std::size_t k = first; k < states.size(); ++k) positions.push_back(states[k].head<2>());
  lo = hi = positions.front();
  for (std::size_t k = 1; k < positions.size(); ++k) {
    lo = lo.cwiseMin(positions[k]);
    hi = hi.cwiseMax(positions[k]);
    maxStep = std::max(maxStep, (positions[k] - positions[k - 1]).norm());
  }
  restsFrom = positions.size() - 1;
  while (restsFrom > 0 && positions[restsFrom - 1] == positions.back()) --restsFrom;
  for (std::size_t begin = 0; begin < positions.size(); begin += kChunk) {
    Eigen::Vector2d chunkMin = positions[begin];
    Eigen::Vector2d chunkMax = positions[begin];
    for (std::size_t k = begin + 1; k < std::min(positions.size(), begin + kChunk); ++k) {
      chunkMin = chunkMin.cwiseMin(positions[k]);
      chunkMax = chunkMax.cwiseMax(positions[k]);
    }
    chunkLo.push_back(chunkMin);
    chunkHi.push_back(chunkMax);
  }
}

namespace {

// One other robot: its track (owned by the caller or by the search) and radius.
struct OtherTrack {
  const PositionTrack* track = nullptr;
  double radius = 0.0;
  const std::vector<Eigen::Vector2d>& positions() const { return track->positions; }
  Eigen::Vector2d at(std::size_t k) const {
    const auto& p = track->positions;
    return p[std::min(k, p.size() - 1)];
  }
};

// Steps [begin, end] during which robot `other` may be within reach of one path sample.
struct NearInterval {
  std::size_t other;
  std::size_t begin;
  std::size_t end;
};

constexpr std::size_t kForever = std::numeric_limits<std::size_t>::max();

class SpaceTimeSearch {
 public:
  SpaceTimeSearch(const std::vector<Eigen::Vector2d>& samples, double radius,
                  const std::vector<MovingDisk>& others, const VelocityTuningOptions& options)
      : p_(samples), radius_(radius), options_(options) {
    tracks_.reserve(others.size());
    for (const MovingDisk& o : others) {
      const PositionTrack* track = o.track;
      if (track == nullptr) {
        if (o.trajectory == nullptr || o.trajectory->states.empty()) continue;
        owned_.push_back(std::make_unique<PositionTrack>(*o.trajectory));
        track = owned_.back().get();
      }
      if (track->positions.empty()) continue;
      horizon_ = std::max(horizon_, track->positions.size());
      tracks_.push_back({track, o.radius});
    }
    buildNearLists();
    buildRestDeadlines();
  }

  // Moving from sample a to sample b during step k -> k+1 touches nobody.
  bool safe(std::size_t a, std::size_t b, std::size_t k) const {
    for (const NearInterval& near : near_[a]) {
      if (k < near.begin || k > near.end) continue;
      if (!safeAgainst(tracks_[near.other], a, b, k)) return false;
    }
    return true;
  }

  // First step from which resting at the last sample is safe for ever.
  std::size_t goalFreeFrom() const {
    const std::size_t last = p_.size() - 1;
    for (std::size_t k = horizon_ + 1; k-- > 0;) {
      if (!safe(last, last, k)) return k + 1;
    }
    return 0;
  }

  std::optional<std::vector<std::size_t>> run(const StopCondition& stop) {
    if (tracks_.empty() && options_.heuristicWeight == 1.0) {
      if (auto schedule = earliestAlone()) return schedule;
    }
    // A schedule to follow (notBefore, phase 3's region schedule) makes the robot wait at some
    // samples whatever the others do: f = step + samples to go would then expand every way of
    // spreading those waits over the path (20-80 times the path's samples, measured on the 70x70
    // maps). The earliest arrival the schedule alone allows from each sample is a tighter bound,
    // still consistent (a relaxation: the others ignored).
    if (options_.heuristicWeight == 1.0 && !options_.notBefore.empty()) {
      HeapQueue open(p_.size(), 1.0, scheduleBound());
      return search(open, stop);
    }
    // With weight 1, f = step + samples to go is an integer that never decreases along an edge
    // (advance: same f, wait: +1, back up: +2), so a bucket queue gives the same order as a heap.
    if (options_.heuristicWeight == 1.0) {
      BucketQueue open(p_.size());
      return search(open, stop);
    }
    const double w = options_.heuristicWeight;
    if (w == std::floor(w) && w <= 64.0) {
      IntegerWeightQueue open(p_.size(), static_cast<std::size_t>(w));
      return search(open, stop);
    }
    HeapQueue open(p_.size(), w);
    return search(open, stop);
  }

 private:
  // Nobody else to avoid (phase 3 times every robot alone along its region schedule): the robot
  // enters each sample as early as the schedule allows, waiting on the sample before otherwise,
  // or, where it may not wait there (a robot with velocity states waits only at rest), on the
  // last sample before it where it may, for as long as needed. That is the schedule the weight-1
  // search finds as well: every state on it has f equal to the earliest arrival, and among equal
  // f the search expands the state farthest along first, so it waits as late as it can (checked
  // against the search in the tests and on every shared instance). Nothing where the search
  // decides differently: a robot that may back up (it could dither instead of waiting), no
  // sample to wait on, or a cap on expansions it might run into first.
  std::optional<std::vector<std::size_t>> earliestAlone() const {
    const std::size_t m = p_.size();
    const std::vector<std::size_t>& notBefore = options_.notBefore;
    const std::vector<char>& canWait = options_.canWait;
    const bool waitAnywhere = std::find(canWait.begin(), canWait.end(), 0) == canWait.end();
    if (!waitAnywhere && (options_.allowBackUp || options_.maxExpansions != 0)) return std::nullopt;
    std::vector<std::size_t> schedule;
    schedule.reserve(notBefore.empty() ? m : notBefore.back() + m);
    schedule.push_back(0);
    std::size_t lastWaitable = canWait.empty() || canWait[0] != 0 ? 0 : kForever;  // step of its last visit
    for (std::size_t i = 1; i < m; ++i) {
      const std::size_t enter = notBefore.empty() ? 0 : notBefore[i];
      if (schedule.size() < enter) {
        const std::size_t wait = enter - schedule.size();
        if (waitAnywhere || canWait[i - 1] != 0) {
          schedule.insert(schedule.end(), wait, i - 1);
        } else {
          if (lastWaitable == kForever) return std::nullopt;
          schedule.insert(schedule.begin() + static_cast<std::ptrdiff_t>(lastWaitable) + 1, wait,
                          schedule[lastWaitable]);
          lastWaitable += wait;
        }
      }
      schedule.push_back(i);
      if (canWait.empty() || canWait[i] != 0) lastWaitable = schedule.size() - 1;
    }
    // The search pops one state per step of the schedule, the goal included.
    if (options_.maxExpansions != 0 && schedule.size() > options_.maxExpansions) return std::nullopt;
    return schedule;
  }

  // The queues hold (sample, step) states and pop them in (f, -sample) order: lowest (weighted)
  // arrival-time estimate first, then the one farthest along. No state is queued twice, and f
  // and sample determine the step, so that order is total.
  struct State {
    std::size_t sample;
    std::size_t step;
  };

  class HeapQueue {
   public:
    /// `floor`: per sample, a lower bound on the arrival step (empty: none).
    HeapQueue(std::size_t m, double weight, std::vector<double> floor = {})
        : m_(m), weight_(weight), floor_(std::move(floor)) {
      heap_.reserve(4 * m);
    }
    bool empty() const { return heap_.empty(); }
    void push(std::size_t sample, std::size_t step) {
      double f = static_cast<double>(step) + weight_ * static_cast<double>(m_ - 1 - sample);
      if (!floor_.empty()) f = std::max(f, floor_[sample]);
      heap_.push_back({f, sample, step});
      std::push_heap(heap_.begin(), heap_.end(), later);
    }
    State pop() {
      std::pop_heap(heap_.begin(), heap_.end(), later);
      const State s{heap_.back().sample, heap_.back().step};
      heap_.pop_back();
      return s;
    }

   private:
    struct Entry {
      double f;
      std::size_t sample;
      std::size_t step;
    };
    static bool later(const Entry& x, const Entry& y) {
      if (x.f != y.f) return x.f > y.f;
      if (x.sample != y.sample) return x.sample < y.sample;
      return x.step > y.step;
    }
    std::size_t m_;
    double weight_;
    std::vector<double> floor_;
    std::vector<Entry> heap_;
  };

  // Per sample i: the earliest step at which the last sample can be reached from i when only the
  // schedule counts: every later sample j is entered at notBefore[j] at the earliest and one
  // sample per step at best.
  std::vector<double> scheduleBound() const {
    const std::size_t m = p_.size();
    std::vector<double> bound(m, 0.0);
    double later = 0.0;  // max over j > i of notBefore[j] + (m - 1 - j)
    for (std::size_t i = m; i-- > 0;) {
      bound[i] = later;
      later = std::max(later, static_cast<double>(options_.notBefore[i]) + static_cast<double>(m - 1 - i));
    }
    return bound;
  }

  // Integer weight w: f = step + w * samples to go is an integer, but an advance lowers it by
  // w - 1, so the smallest f may go down: one bucket per f value, a cursor at the smallest
  // non-empty one, and in each bucket a max-heap of samples (distinct: f and sample fix the step).
  class IntegerWeightQueue {
   public:
    IntegerWeightQueue(std::size_t m, std::size_t weight) : m_(m), weight_(weight) {}
    bool empty() const { return size_ == 0; }
    void push(std::size_t sample, std::size_t step) {
      const std::size_t f = step + weight_ * (m_ - 1 - sample);
      if (f >= buckets_.size()) buckets_.resize(f + 1 + buckets_.size() / 2);
      std::vector<std::uint32_t>& bucket = buckets_[f];
      bucket.push_back(static_cast<std::uint32_t>(sample));
      std::push_heap(bucket.begin(), bucket.end());
      if (size_ == 0 || f < current_) current_ = f;
      ++size_;
    }
    State pop() {
      while (buckets_[current_].empty()) ++current_;
      std::vector<std::uint32_t>& bucket = buckets_[current_];
      std::pop_heap(bucket.begin(), bucket.end());
      const std::size_t sample = bucket.back();
      bucket.pop_back();
      --size_;
      return {sample, current_ - weight_ * (m_ - 1 - sample)};
    }

   private:
    std::size_t m_;
    std::size_t weight_;
    std::size_t current_ = 0;
    std::size_t size_ = 0;
    std::vector<std::vector<std::uint32_t>> buckets_;
  };

  // Weight 1: f = step + samples to go. Pushes only ever go to the current f, f + 1 or f + 2, so
  // three buckets suffice. A bucket holds distinct samples, as a bit set; the largest is popped
  // first.
  class BucketQueue {
   public:
    explicit BucketQueue(std::size_t m) : m_(m) {
      for (std::vector<std::uint64_t>& b : bits_) b.assign((m + 63) / 64, 0);
    }
    bool empty() const { return size_ == 0; }
    void push(std::size_t sample, std::size_t step) {
      const std::size_t f = step + (m_ - 1 - sample);
      if (!started_) {
        current_ = f;
        started_ = true;
      }
      const std::size_t b = f % 3;
      bits_[b][sample / 64] |= std::uint64_t{1} << (sample % 64);
      top_[b] = std::max(top_[b], sample / 64);
      ++count_[b];
      ++size_;
    }
    State pop() {
      while (count_[current_ % 3] == 0) ++current_;
      const std::size_t b = current_ % 3;
      std::vector<std::uint64_t>& bits = bits_[b];
      std::size_t word = top_[b];
      while (bits[word] == 0) --word;
      const std::size_t sample = 64 * word + highestBit(bits[word]);
      bits[word] &= ~(std::uint64_t{1} << (sample % 64));
      top_[b] = --count_[b] == 0 ? 0 : word;
      --size_;
      return {sample, current_ + sample - (m_ - 1)};
    }

   private:
    static std::size_t highestBit(std::uint64_t word) {
      std::size_t bit = 0;
      for (std::size_t shift = 32; shift > 0; shift /= 2) {
        if ((word >> shift) != 0) {
          word >>= shift;
          bit += shift;
        }
      }
      return bit;
    }
    std::size_t m_;
    std::size_t current_ = 0;
    std::size_t size_ = 0;
    bool started_ = false;
    std::array<std::vector<std::uint64_t>, 3> bits_;
    std::array<std::size_t, 3> top_{};
    std::array<std::size_t, 3> count_{};
  };

  // How each queued state was reached (2 bits per state, one row of samples per step; rows are
  // added as the search reaches new steps, so the unused part of the horizon costs nothing).
  class Arrivals {
   public:
    enum Move : std::uint64_t { kUnseen = 0, kAdvanced = 1, kWaited = 2, kBackedUp = 3 };
    Arrivals(std::size_t m, std::size_t maxStep) : words_((2 * m + 63) / 64) {
      bits_.reserve(words_ * (maxStep + 1));
    }
    Move at(std::size_t step, std::size_t sample) const {
      const std::size_t word = step * words_ + sample / 32;
      if (word >= bits_.size()) return kUnseen;
      return static_cast<Move>((bits_[word] >> (2 * (sample % 32))) & 3U);
    }
    void set(std::size_t step, std::size_t sample, Move move) {
      const std::size_t word = step * words_ + sample / 32;
      if (word >= bits_.size()) bits_.resize((step + 1) * words_, 0);
      bits_[word] |= static_cast<std::uint64_t>(move) << (2 * (sample % 32));
    }

   private:
    std::size_t words_;
    std::vector<std::uint64_t> bits_;
  };

  template <class Queue>
  std::optional<std::vector<std::size_t>> search(Queue& open, const StopCondition& stop) const {
    const std::size_t m = p_.size();
    const std::size_t freeFrom = goalFreeFrom();
    const std::vector<std::size_t>& notBefore = options_.notBefore;
    const std::size_t earliest = std::max(freeFrom, notBefore.empty() ? 0 : notBefore.back());
    const std::size_t kMax = earliest + static_cast<std::size_t>(options_.horizonFactor) * m + 100;
    // The first copy of a state to be queued is always expanded before any later one (same
    // priority, and ties went by queue order), so a state is marked when first queued and never
    // queued again: the search expands exactly the states, with the same parents, that a search
    // with a closed set and duplicate queue entries would.
    const std::vector<std::size_t> limit = deadlines(kMax);
    if (limit[0] == 0) return std::nullopt;
    Arrivals arrivals(m, kMax);
    arrivals.set(0, 0, Arrivals::kWaited);
    open.push(0, 0);
    std::size_t polls = 0;
    while (!open.empty()) {
      if ((++polls & 1023U) == 0 && stop.shouldStop()) return std::nullopt;
      if (options_.maxExpansions != 0 && polls > options_.maxExpansions) return std::nullopt;
      const State s = open.pop();
      if (s.sample == m - 1 && s.step >= freeFrom) {
        std::vector<std::size_t> schedule(s.step + 1);
        std::size_t sample = s.sample;
        for (std::size_t k = s.step + 1; k-- > 0;) {
          schedule[k] = sample;
          if (k == 0) break;
          const Arrivals::Move move = arrivals.at(k, sample);
          if (move == Arrivals::kAdvanced) {
            --sample;
          } else if (move == Arrivals::kBackedUp) {
            ++sample;
          }
        }
        return schedule;
      }
      if (s.step >= kMax) continue;
      const std::size_t next = s.step + 1;
      for (int delta : {1, 0, -1}) {
        if (delta < 0 && (s.sample == 0 || !options_.allowBackUp)) continue;
        if (delta == 0 && !options_.canWait.empty() && options_.canWait[s.sample] == 0) continue;
        const std::size_t to = delta > 0 ? s.sample + 1 : (delta == 0 ? s.sample : s.sample - 1);
        if (to >= m || next >= limit[to] || arrivals.at(next, to) != Arrivals::kUnseen) continue;
        if (delta > 0 && !notBefore.empty() && next < notBefore[to]) continue;
        if (!safe(s.sample, to, s.step)) continue;
        arrivals.set(
            next, to,
            delta > 0 ? Arrivals::kAdvanced : (delta == 0 ? Arrivals::kWaited : Arrivals::kBackedUp));
        open.push(to, next);
      }
    }
    return std::nullopt;
  }

  // A sample that another robot covers while it rests at its end (closer than the sum of radii)
  // cannot be occupied from the step that robot comes to rest: every move out of it, waiting
  // included, fails the exact test. The path's later samples must be passed before then, one per
  // step at best.
  void buildRestDeadlines() {
    const std::size_t m = p_.size();
    restDeadline_.assign(m, kForever);
    for (const OtherTrack& o : tracks_) {
      const Eigen::Vector2d& rest = o.positions().back();
      const std::size_t restsFrom = o.track->restsFrom;
      const double contact = radius_ + o.radius;
      for (std::size_t i = 0; i < m; ++i) {
        if ((p_[i] - rest).squaredNorm() < contact * contact) {
          restDeadline_[i] = std::min(restDeadline_[i], restsFrom);
        }
      }
    }
  }

  // First step from which a state at each sample can no longer reach the goal: it has to pass
  // every later sample blocked by a resting robot before that robot rests, and it has to arrive
  // by step kMax, one sample per step at best. Such states have no successor that could, and no
  // goal among their descendants, so not queueing them changes no result: it only makes a search
  // that is going to fail fail after the states that could still succeed, not after all of them.
  std::vector<std::size_t> deadlines(std::size_t kMax) const {
    const std::size_t m = p_.size();
    std::vector<std::size_t> limit(m);
    std::size_t next = kMax + 1;  // the goal sample may be reached at step kMax at the latest
    for (std::size_t i = m; i-- > 0;) {
      limit[i] = std::min(next, restDeadline_[i]);
      next = limit[i] == 0 ? 0 : limit[i] - 1;
    }
    return limit;
  }

  // The exact test of one step against one other robot.
  bool safeAgainst(const OtherTrack& o, std::size_t a, std::size_t b, std::size_t k) const {
    const double ownStep = (p_[b] - p_[a]).norm();
    const Eigen::Vector2d o0 = o.at(k);
    const Eigen::Vector2d o1 = o.at(k + 1);
    const double contact = radius_ + o.radius;
    // Broad phase: two points that start this far apart cannot close the gap within one step.
    const double reach = contact + options_.clearance + ownStep + (o1 - o0).norm();
    if ((p_[a] - o0).squaredNorm() > reach * reach) return true;
    const geometry::ClosestApproach c = geometry::closestApproach(p_[a], p_[b], o0, o1);
    if (c.distance >= contact + options_.clearance) return true;
    // Inside the clearance band but not touching: allowed only while separating (two robots
    // that start closer than the clearance must still be able to leave).
    const double startDistance = (p_[a] - o0).norm();
    return c.distance >= contact + 1e-9 && c.distance >= startDistance - 1e-12;
  }

  // The path's samples in a uniform grid: cells at least `minCell` wide (so a query within that
  // distance touches at most 3 x 3 cells) and at most 1024 per side, the samples of each cell,
  // and the cells with a sample in them or next to them.
  struct SampleGrid {
    Eigen::Vector2d lo = Eigen::Vector2d::Zero();  ///< bounding box of the samples
    Eigen::Vector2d hi = Eigen::Vector2d::Zero();
    double cell = 0.0;
    std::int64_t nx = 0;
    std::int64_t ny = 0;
    std::vector<std::size_t> cellStart;  ///< samples of cell c: cellSamples[cellStart[c] .. cellStart[c + 1])
    std::vector<std::size_t> cellSamples;  ///< sample indices, cell by cell
    std::vector<char> nearCell;            ///< per cell: a sample in it or in a neighbour
    /// The cell index along one axis, clamped to [-1, n].
    std::int64_t cellOf(double v, double origin, std::int64_t n) const {
      return std::clamp(static_cast<std::int64_t>(std::floor((v - origin) / cell)), std::int64_t{-1}, n);
    }
  };

  SampleGrid sampleGrid(double minCell) const {
    // Uniform grid over the samples, cells at least as large as any reach (so a query touches at
    // most 3 x 3 cells), and not too many of them.
    const std::size_t m = p_.size();
    SampleGrid g;
    Eigen::Vector2d& lo = g.lo;
    Eigen::Vector2d& hi = g.hi;
    lo = p_.front();
    hi = p_.front();
    for (const Eigen::Vector2d& q : p_) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    constexpr double kMaxCellsPerSide = 1024.0;
    g.cell =
        std::max({minCell, (hi.x() - lo.x()) / kMaxCellsPerSide, (hi.y() - lo.y()) / kMaxCellsPerSide, 1e-9});
    const auto nx = g.nx = static_cast<std::int64_t>(std::floor((hi.x() - lo.x()) / g.cell)) + 1;
    const auto ny = g.ny = static_cast<std::int64_t>(std::floor((hi.y() - lo.y()) / g.cell)) + 1;
    const auto cellOf = [&g](double v, double origin, std::int64_t n) { return g.cellOf(v, origin, n); };
    std::vector<std::size_t>& cellStart = g.cellStart;
    cellStart.assign(static_cast<std::size_t>(nx * ny) + 1, 0);
    std::vector<std::size_t> sampleCell(m);
    for (std::size_t i = 0; i < m; ++i) {
      sampleCell[i] = static_cast<std::size_t>(cellOf(p_[i].y(), lo.y(), ny - 1) * nx +
                                               cellOf(p_[i].x(), lo.x(), nx - 1));
      ++cellStart[sampleCell[i] + 1];
    }
    for (std::size_t c = 1; c < cellStart.size(); ++c) cellStart[c] += cellStart[c - 1];
    std::vector<std::size_t>& cellSamples = g.cellSamples;
    cellSamples.assign(m, 0);
    {
      std::vector<std::size_t> fill(cellStart.begin(), cellStart.end() - 1);
      for (std::size_t i = 0; i < m; ++i) cellSamples[fill[sampleCell[i]]++] = i;
    }
    // Cells with a sample in them or next to them: a position whose (clamped) cell is not one
    // queries only empty cells (cells are at least a reach wide), so it is skipped at once. Long
    // paths span most of the map, and most positions of the others are far from all samples.
    std::vector<char>& nearCell = g.nearCell;
    nearCell.assign(static_cast<std::size_t>(nx * ny), 0);
    for (std::int64_t y = 0; y < ny; ++y) {
      for (std::int64_t x = 0; x < nx; ++x) {
        const auto c = static_cast<std::size_t>(y * nx + x);
        if (cellStart[c] == cellStart[c + 1]) continue;
        for (std::int64_t v = std::max<std::int64_t>(y - 1, 0); v <= std::min(y + 1, ny - 1); ++v) {
          for (std::int64_t u = std::max<std::int64_t>(x - 1, 0); u <= std::min(x + 1, nx - 1); ++u) {
            nearCell[static_cast<std::size_t>(v * nx + u)] = 1;
          }
        }
      }
    }
    return g;
  }

  // For every path sample, the steps during which each other robot is close enough to it that
  // the exact test could fail: beyond the reach of the broad phase above (own step and the other
  // robot's step bounded by their largest), a robot never matters, so safe() skips it.
  void buildNearLists() {
    const std::size_t m = p_.size();
    near_.assign(m, {});
    if (tracks_.empty() || m == 0) return;
    double ownMax = 0.0;
    for (std::size_t i = 1; i < m; ++i) ownMax = std::max(ownMax, (p_[i] - p_[i - 1]).norm());
    std::vector<double> reach(tracks_.size());
    double cell = 0.0;
    for (std::size_t j = 0; j < tracks_.size(); ++j) {
      const OtherTrack& o = tracks_[j];
      // A little slack so rounding can never make the filter stricter than the exact test.
      reach[j] = (radius_ + o.radius + options_.clearance + ownMax + o.track->maxStep) * (1.0 + 1e-6) + 1e-6;
      cell = std::max(cell, reach[j]);
    }
    const SampleGrid grid = sampleGrid(cell);
    const Eigen::Vector2d& lo = grid.lo;
    const Eigen::Vector2d& hi = grid.hi;
    const std::int64_t nx = grid.nx;
    const std::int64_t ny = grid.ny;
    const auto cellOf = [&grid](double v, double origin, std::int64_t n) {
      return grid.cellOf(v, origin, n);
    };
    const std::vector<std::size_t>& cellStart = grid.cellStart;
    const std::vector<std::size_t>& cellSamples = grid.cellSamples;
    const std::vector<char>& nearCell = grid.nearCell;
    std::vector<std::size_t> lastStep(m, kForever);
    for (std::size_t j = 0; j < tracks_.size(); ++j) {
      const OtherTrack& o = tracks_[j];
      const double r2 = reach[j] * reach[j];
      // Positions farther than the reach from the samples' bounding box are near none of them.
      const Eigen::Vector2d nearLo = lo.array() - reach[j];
      const Eigen::Vector2d nearHi = hi.array() + reach[j];
      if ((o.track->hi.array() < nearLo.array()).any() || (o.track->lo.array() > nearHi.array()).any()) {
        continue;
      }
      std::fill(lastStep.begin(), lastStep.end(), kForever);
      const std::vector<Eigen::Vector2d>& positions = o.positions();
      const std::size_t steps = positions.size();
      std::vector<std::size_t> previous;  // the samples near the position of the step before
      for (std::size_t k = 0; k < steps; ++k) {
        if (k % PositionTrack::kChunk == 0) {
          // A whole chunk of positions far from every sample: skip it (nothing near, nothing to
          // carry over into the next chunk).
          const std::size_t chunk = k / PositionTrack::kChunk;
          if ((o.track->chunkHi[chunk].array() < nearLo.array()).any() ||
              (o.track->chunkLo[chunk].array() > nearHi.array()).any()) {
            previous.clear();
            k += PositionTrack::kChunk - 1;
            continue;
          }
        }
        const Eigen::Vector2d& q = positions[k];
        // The last position stands for every step after it too.
        const std::size_t end = k + 1 == steps ? kForever : k;
        if (k > 0 && q == positions[k - 1]) {
          // Waiting: the same samples are near, and their intervals go on.
          for (std::size_t i : previous) {
            near_[i].back().end = end;
            lastStep[i] = k;
          }
          continue;
        }
        previous.clear();
        if ((q.array() < nearLo.array()).any() || (q.array() > nearHi.array()).any()) continue;
        const std::int64_t qx = std::clamp(cellOf(q.x(), lo.x(), nx - 1), std::int64_t{0}, nx - 1);
        const std::int64_t qy = std::clamp(cellOf(q.y(), lo.y(), ny - 1), std::int64_t{0}, ny - 1);
        if (nearCell[static_cast<std::size_t>(qy * nx + qx)] == 0) continue;
        const std::int64_t x0 = cellOf(q.x() - reach[j], lo.x(), nx);
        const std::int64_t x1 = cellOf(q.x() + reach[j], lo.x(), nx);
        const std::int64_t y0 = cellOf(q.y() - reach[j], lo.y(), ny);
        const std::int64_t y1 = cellOf(q.y() + reach[j], lo.y(), ny);
        for (std::int64_t y = std::max<std::int64_t>(y0, 0); y <= std::min(y1, ny - 1); ++y) {
          for (std::int64_t x = std::max<std::int64_t>(x0, 0); x <= std::min(x1, nx - 1); ++x) {
            const auto c = static_cast<std::size_t>(y * nx + x);
            for (std::size_t s = cellStart[c]; s < cellStart[c + 1]; ++s) {
              const std::size_t i = cellSamples[s];
              if ((p_[i] - q).squaredNorm() > r2) continue;
              previous.push_back(i);
              if (lastStep[i] != kForever && lastStep[i] + 1 == k) {
                near_[i].back().end = end;
              } else {
                near_[i].push_back({j, k, end});
              }
              lastStep[i] = k;
            }
          }
        }
      }
    }
  }

  const std::vector<Eigen::Vector2d>& p_;
  double radius_;
  VelocityTuningOptions options_;
  std::vector<std::unique_ptr<PositionTrack>> owned_;  ///< tracks of others given without one
  std::vector<OtherTrack> tracks_;
  std::size_t horizon_ = 0;
  std::vector<std::vector<NearInterval>> near_;
  std::vector<std::size_t> restDeadline_;  ///< first step a resting robot blocks each sample
};

}  // namespace

std::optional<std::vector<std::size_t>> tuneSchedule(const std::vector<Eigen::Vector2d>& samples,
                                                     double radius, const std::vector<MovingDisk>& others,
                                                     const VelocityTuningOptions& options,
                                                     const StopCondition& stop) {
  if (samples.empty()) return std::nullopt;
  if (!options.notBefore.empty() && options.notBefore.size() != samples.size()) {
    throw std::invalid_argument("tuneVelocity: notBefore needs one step per sample");
  }
  if (!options.canWait.empty() && options.canWait.size() != samples.size()) {
    throw std::invalid_argument("tuneVelocity: canWait needs one flag per sample");
  }
  SpaceTimeSearch search(samples, radius, others, options);
  return search.run(stop);
}

std::optional<Trajectory> tuneVelocity(const std::vector<Eigen::Vector2d>& samples, double radius,
                                       const Eigen::VectorXd& startState, int yawIndex,
                                       const std::vector<MovingDisk>& others,
                                       const VelocityTuningOptions& options, const StopCondition& stop) {
  auto schedule = tuneSchedule(samples, radius, others, options, stop);
  if (!schedule) return std::nullopt;
  Trajectory t;
  t.states.reserve(schedule->size());
  t.states.push_back(startState);
  for (std::size_t k = 1; k < schedule->size(); ++k) {
    const Eigen::Vector2d& p = samples[(*schedule)[k]];
    Eigen::VectorXd s = t.states.back();
    const Eigen::Vector2d d = p - s.head<2>();
    s.head<2>() = p;
    if (yawIndex >= 0 && d.squaredNorm() > 1e-18) s[yawIndex] = std::atan2(d.y(), d.x());
    t.states.push_back(std::move(s));
  }
  return t;
}

}  // namespace cipher
