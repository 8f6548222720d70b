#include "cipher/baselines/time_parameterization.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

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

namespace {

Eigen::Vector2d positionAtStep(const Trajectory& t, std::size_t k) {
  return t.states[std::min(k, t.states.size() - 1)].head<2>();
}

class SpaceTimeSearch {
 public:
  SpaceTimeSearch(const std::vector<Eigen::Vector2d>& samples, double radius,
                  const std::vector<MovingDisk>& others, const VelocityTuningOptions& options)
      : p_(samples), radius_(radius), others_(others), options_(options) {}

  // Moving from sample a to sample b during step k -> k+1 touches nobody.
  bool safe(std::size_t a, std::size_t b, std::size_t k) const {
    const double ownStep = (p_[b] - p_[a]).norm();
    for (const MovingDisk& o : others_) {
      const Eigen::Vector2d o0 = positionAtStep(*o.trajectory, k);
      const Eigen::Vector2d o1 = positionAtStep(*o.trajectory, k + 1);
      const double contact = radius_ + o.radius;
      // Broad phase: two points that start this far apart cannot close the gap within one step.
      const double reach = contact + options_.clearance + ownStep + (o1 - o0).norm();
      if ((p_[a] - o0).squaredNorm() > reach * reach) continue;
      const geometry::ClosestApproach c = geometry::closestApproach(p_[a], p_[b], o0, o1);
      if (c.distance >= contact + options_.clearance) continue;
      // Inside the clearance band but not touching: allowed only while separating (two robots
      // that start closer than the clearance must still be able to leave).
      const double startDistance = (p_[a] - o0).norm();
      if (c.distance >= contact + 1e-9 && c.distance >= startDistance - 1e-12) continue;
      return false;
    }
    return true;
  }

  // First step from which resting at the last sample is safe for ever.
  std::size_t goalFreeFrom() const {
    std::size_t horizon = 0;
    for (const MovingDisk& o : others_) horizon = std::max(horizon, o.trajectory->states.size());
    const std::size_t last = p_.size() - 1;
    for (std::size_t k = horizon + 1; k-- > 0;) {
      if (!safe(last, last, k)) return k + 1;
    }
    return 0;
  }

  std::optional<std::vector<std::size_t>> run(const StopCondition& stop) {
    const std::size_t m = p_.size();
    const std::size_t freeFrom = goalFreeFrom();
    const std::size_t kMax = freeFrom + static_cast<std::size_t>(options_.horizonFactor) * m + 100;
    std::vector<bool> closed(m * (kMax + 1), false);
    struct Node {
      std::size_t sample;
      std::size_t step;
      std::int64_t parent;
    };
    std::vector<Node> nodes;
    nodes.reserve(4 * m);
    // (f, -sample) ordering: lowest (weighted) arrival-time estimate first, then the node farthest
    // along.
    using Entry = std::pair<std::pair<double, std::int64_t>, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    auto push = [&](std::size_t sample, std::size_t step, std::int64_t parent) {
      nodes.push_back({sample, step, parent});
      const double f =
          static_cast<double>(step) + options_.heuristicWeight * static_cast<double>(m - 1 - sample);
      open.push({{f, -static_cast<std::int64_t>(sample)}, nodes.size() - 1});
    };
    push(0, 0, -1);
    std::size_t polls = 0;
    while (!open.empty()) {
      if ((++polls & 1023U) == 0 && stop.shouldStop()) return std::nullopt;
      const std::size_t index = open.top().second;
      open.pop();
      const Node node = nodes[index];
      const std::size_t key = node.step * m + node.sample;
      if (closed[key]) continue;
      closed[key] = true;
      if (node.sample == m - 1 && node.step >= freeFrom) {
        std::vector<std::size_t> schedule;
        for (std::int64_t i = static_cast<std::int64_t>(index); i >= 0;
             i = nodes[static_cast<std::size_t>(i)].parent) {
          schedule.push_back(nodes[static_cast<std::size_t>(i)].sample);
        }
        std::reverse(schedule.begin(), schedule.end());
        return schedule;
      }
      if (node.step >= kMax) continue;
      const std::size_t next = node.step + 1;
      for (int delta : {1, 0, -1}) {
        if (delta < 0 && node.sample == 0) continue;
        const std::size_t to = delta > 0 ? node.sample + 1 : (delta == 0 ? node.sample : node.sample - 1);
        if (to >= m || closed[next * m + to]) continue;
        if (!safe(node.sample, to, node.step)) continue;
        push(to, next, static_cast<std::int64_t>(index));
      }
    }
    return std::nullopt;
  }

 private:
  const std::vector<Eigen::Vector2d>& p_;
  double radius_;
  const std::vector<MovingDisk>& others_;
  VelocityTuningOptions options_;
};

}  // namespace

std::optional<Trajectory> tuneVelocity(const std::vector<Eigen::Vector2d>& samples, double radius,
                                       const Eigen::VectorXd& startState, int yawIndex,
                                       const std::vector<MovingDisk>& others,
                                       const VelocityTuningOptions& options, const StopCondition& stop) {
  if (samples.empty()) return std::nullopt;
  SpaceTimeSearch search(samples, radius, others, options);
  auto schedule = search.run(stop);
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
