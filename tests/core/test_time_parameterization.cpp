// Path discretization and the space-time search that schedules a robot along its path.

#include <gtest/gtest.h>

#include <chrono>
#include <queue>
#include <random>

#include "cipher/geometry/geometry.hpp"
#include "cipher/motion/time_parameterization.hpp"

namespace cipher {
namespace {

constexpr double kRadius = 0.4;
constexpr double kStep = 0.05;  // v_max * dt

Trajectory stationary(const Eigen::Vector2d& p) {
  Trajectory t;
  t.states.push_back(Eigen::Vector3d(p.x(), p.y(), 0.0));
  return t;
}

Trajectory straightLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Trajectory t;
  for (const Eigen::Vector2d& p : discretizePolyline({a, b}, kStep))
    t.states.push_back(Eigen::Vector3d(p.x(), p.y(), 0.0));
  return t;
}

// Smallest distance between two trajectories over all time, resting after arrival.
double minimumSeparation(const Trajectory& a, const Trajectory& b) {
  const std::size_t steps = std::max(a.states.size(), b.states.size());
  double best = std::numeric_limits<double>::infinity();
  auto at = [](const Trajectory& t, std::size_t k) -> Eigen::Vector2d {
    return t.states[std::min(k, t.states.size() - 1)].head<2>();
  };
  for (std::size_t k = 0; k + 1 < steps; ++k) {
    best = std::min(best, geometry::closestApproach(at(a, k), at(a, k + 1), at(b, k), at(b, k + 1)).distance);
  }
  return best;
}

// The search as first written (closed set on expansion, duplicate queue entries, a scan of every
// other robot per step): the fast search must return exactly the same schedules.
std::optional<std::vector<std::size_t>> referenceSchedule(const std::vector<Eigen::Vector2d>& p,
                                                          double radius,
                                                          const std::vector<MovingDisk>& others,
                                                          const VelocityTuningOptions& options) {
  auto at = [](const Trajectory& t, std::size_t k) -> Eigen::Vector2d {
    return t.states[std::min(k, t.states.size() - 1)].head<2>();
  };
  auto safe = [&](std::size_t a, std::size_t b, std::size_t k) {
    for (const MovingDisk& o : others) {
      const Eigen::Vector2d o0 = at(*o.trajectory, k);
      const Eigen::Vector2d o1 = at(*o.trajectory, k + 1);
      const double contact = radius + o.radius;
      const geometry::ClosestApproach c = geometry::closestApproach(p[a], p[b], o0, o1);
      if (c.distance >= contact + options.clearance) continue;
      if (c.distance >= contact + 1e-9 && c.distance >= (p[a] - o0).norm() - 1e-12) continue;
      return false;
    }
    return true;
  };
  const std::size_t m = p.size();
  std::size_t horizon = 0;
  for (const MovingDisk& o : others) horizon = std::max(horizon, o.trajectory->states.size());
  std::size_t freeFrom = 0;
  for (std::size_t k = horizon + 1; k-- > 0;) {
    if (!safe(m - 1, m - 1, k)) {
      freeFrom = k + 1;
      break;
    }
  }
  const std::size_t kMax = freeFrom + static_cast<std::size_t>(options.horizonFactor) * m + 100;
  std::vector<bool> closed(m * (kMax + 1), false);
  struct Node {
    std::size_t sample, step;
    std::int64_t parent;
  };
  std::vector<Node> nodes;
  using Entry = std::pair<std::pair<double, std::int64_t>, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  auto push = [&](std::size_t sample, std::size_t step, std::int64_t parent) {
    nodes.push_back({sample, step, parent});
    const double f =
        static_cast<double>(step) + options.heuristicWeight * static_cast<double>(m - 1 - sample);
    open.push({{f, -static_cast<std::int64_t>(sample)}, nodes.size() - 1});
  };
  push(0, 0, -1);
  while (!open.empty()) {
    const std::size_t index = open.top().second;
    open.pop();
    const Node node = nodes[index];
    if (closed[node.step * m + node.sample]) continue;
    closed[node.step * m + node.sample] = true;
    if (node.sample == m - 1 && node.step >= freeFrom) {
      std::vector<std::size_t> schedule;
      for (auto i = static_cast<std::int64_t>(index); i >= 0; i = nodes[static_cast<std::size_t>(i)].parent) {
        schedule.push_back(nodes[static_cast<std::size_t>(i)].sample);
      }
      std::reverse(schedule.begin(), schedule.end());
      return schedule;
    }
    if (node.step >= kMax) continue;
    for (int delta : {1, 0, -1}) {
      if (delta < 0 && node.sample == 0) continue;
      const std::size_t to = delta > 0 ? node.sample + 1 : (delta == 0 ? node.sample : node.sample - 1);
      if (to >= m || closed[(node.step + 1) * m + to]) continue;
      if (safe(node.sample, to, node.step)) push(to, node.step + 1, static_cast<std::int64_t>(index));
    }
  }
  return std::nullopt;
}

// A robot that goes along a random polyline, sometimes pausing, sometimes backing up a little.
Trajectory wanderer(std::mt19937& rng, double size) {
  std::uniform_real_distribution<double> coordinate(0.0, size);
  std::uniform_int_distribution<int> pause(0, 40);
  std::vector<Eigen::Vector2d> polyline;
  for (int v = 0; v < 4; ++v) polyline.emplace_back(coordinate(rng), coordinate(rng));
  const auto points = discretizePolyline(polyline, kStep * 0.9);
  Trajectory t;
  for (std::size_t i = 0; i < points.size(); ++i) {
    t.states.push_back(Eigen::Vector3d(points[i].x(), points[i].y(), 0.0));
    if (i % 37 == 5) {
      for (int w = pause(rng); w > 0; --w) t.states.push_back(t.states.back());
    }
    if (i % 53 == 11 && i >= 2) {
      t.states.push_back(Eigen::Vector3d(points[i - 1].x(), points[i - 1].y(), 0.0));
      t.states.push_back(Eigen::Vector3d(points[i].x(), points[i].y(), 0.0));
    }
  }
  return t;
}

TEST(DiscretizePolyline, KeepsEveryVertexAndNeverStepsTooFar) {
  const std::vector<Eigen::Vector2d> polyline = {
      {0.0, 0.0}, {1.0, 0.0}, {1.0, 0.33}, {1.0, 0.33}, {0.0, 2.0}};
  const auto samples = discretizePolyline(polyline, kStep);
  for (const Eigen::Vector2d& v : polyline) {
    const bool found = std::any_of(samples.begin(), samples.end(),
                                   [&](const Eigen::Vector2d& s) { return (s - v).norm() == 0.0; });
    EXPECT_TRUE(found) << v.transpose();
  }
  for (std::size_t k = 1; k < samples.size(); ++k) {
    EXPECT_LE((samples[k] - samples[k - 1]).norm(), kStep + 1e-12);
    EXPECT_GT((samples[k] - samples[k - 1]).norm(), 0.0);
  }
  EXPECT_EQ(samples.front(), polyline.front());
  EXPECT_EQ(samples.back(), polyline.back());
}

TEST(TuneVelocity, GoesStraightWhenNobodyIsInTheWay) {
  const auto samples = discretizePolyline({{0.0, 0.0}, {2.0, 0.0}}, kStep);
  const auto t =
      tuneVelocity(samples, kRadius, Eigen::Vector3d(0.0, 0.0, 0.3), 2, {}, {}, StopCondition::after(5.0));
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->states.size(), samples.size());  // one sample per step: full speed, no waiting
  EXPECT_EQ(t->states.front(), Eigen::VectorXd(Eigen::Vector3d(0.0, 0.0, 0.3)));
  EXPECT_DOUBLE_EQ(t->states.back()[0], 2.0);
}

TEST(TuneVelocity, WaitsForACrossingRobotInsteadOfTouchingIt) {
  const Trajectory crossing = straightLine({5.0, -3.0}, {5.0, 3.0});
  const auto samples = discretizePolyline({{2.0, 0.0}, {8.0, 0.0}}, kStep);
  const std::vector<MovingDisk> others = {{&crossing, kRadius}};
  const auto t = tuneVelocity(samples, kRadius, Eigen::Vector3d(2.0, 0.0, 0.0), 2, others, {},
                              StopCondition::after(5.0));
  ASSERT_TRUE(t.has_value());
  EXPECT_GT(t->states.size(), samples.size());  // it had to wait
  EXPECT_GE(minimumSeparation(*t, crossing), 2 * kRadius);
}

TEST(TuneVelocity, DoesNotStopWhereARobotWillPassLater) {
  // The path ends on the line another robot sweeps much later: the robot may only come to rest
  // once that robot has gone by.
  Trajectory late = stationary({5.0, -3.0});
  for (int k = 0; k < 300; ++k) late.states.push_back(late.states.back());
  for (const Eigen::Vector2d& p : discretizePolyline({{5.0, -3.0}, {5.0, 3.0}}, kStep)) {
    late.states.push_back(Eigen::Vector3d(p.x(), p.y(), 0.0));
  }
  const auto samples = discretizePolyline({{2.0, 0.0}, {5.0, 0.0}}, kStep);
  const std::vector<MovingDisk> others = {{&late, kRadius}};
  const auto t = tuneVelocity(samples, kRadius, Eigen::Vector3d(2.0, 0.0, 0.0), 2, others, {},
                              StopCondition::after(5.0));
  ASSERT_TRUE(t.has_value());
  EXPECT_GE(t->states.size(), late.states.size() - 100);
  EXPECT_GE(minimumSeparation(*t, late), 2 * kRadius);
}

TEST(TuneVelocity, FailsWhenARobotRestsOnThePathForEver) {
  const Trajectory blocker = stationary({5.0, 0.0});
  const auto samples = discretizePolyline({{2.0, 0.0}, {8.0, 0.0}}, kStep);
  const std::vector<MovingDisk> others = {{&blocker, kRadius}};
  VelocityTuningOptions options;
  options.horizonFactor = 1;
  EXPECT_FALSE(tuneVelocity(samples, kRadius, Eigen::Vector3d(2.0, 0.0, 0.0), 2, others, options,
                            StopCondition::after(5.0))
                   .has_value());
}

TEST(TuneVelocity, PassesARobotThatComesToRestOnThePathOnlyIfItGetsThereFirst) {
  // The blocker drives down onto (5, 0) and stays there. The robot needs about 60 steps to pass
  // x = 5: it gets through when the blocker arrives at step 400 and not when it arrives at step 20.
  // Both answers are the plain reference search's.
  const auto samples = discretizePolyline({{2.0, 0.0}, {8.0, 0.0}}, kStep);
  for (const std::size_t arrival : {std::size_t{20}, std::size_t{400}}) {
    Trajectory blocker;
    for (std::size_t k = 0; k <= arrival; ++k) {
      const double y = 3.0 * (1.0 - static_cast<double>(k) / static_cast<double>(arrival));
      blocker.states.push_back(Eigen::Vector3d(5.0, y, 0.0));
    }
    const std::vector<MovingDisk> others = {{&blocker, kRadius}};
    VelocityTuningOptions options;
    options.horizonFactor = 2;
    const auto expected = referenceSchedule(samples, kRadius, others, options);
    const auto t = tuneVelocity(samples, kRadius, Eigen::Vector3d(2.0, 0.0, 0.0), 2, others, options,
                                StopCondition::after(30.0));
    ASSERT_EQ(t.has_value(), arrival == 400) << "arrival " << arrival;
    ASSERT_EQ(expected.has_value(), t.has_value());
    if (!t) continue;
    ASSERT_EQ(t->states.size(), expected->size());
    EXPECT_GE(minimumSeparation(*t, blocker), 2 * kRadius);
  }
}

// Samples along a random path of two segments in the 8 x 8 m square of `coordinate`.
std::vector<Eigen::Vector2d> randomPath(std::mt19937& rng,
                                        std::uniform_real_distribution<double>& coordinate) {
  return discretizePolyline({{coordinate(rng), coordinate(rng)},
                             {coordinate(rng), coordinate(rng)},
                             {coordinate(rng), coordinate(rng)}},
                            kStep);
}

// A schedule (notBefore) for m samples that opens later by a random `jump` at every sample i
// with i % period == phase.
std::vector<std::size_t> lateOpenings(std::size_t m, std::size_t period, std::size_t phase,
                                      std::uniform_int_distribution<int>& jump, std::mt19937& rng) {
  std::vector<std::size_t> notBefore(m, 0);
  std::size_t opens = 0;
  for (std::size_t i = 0; i < m; ++i) {
    if (i % period == phase) opens += static_cast<std::size_t>(jump(rng));
    notBefore[i] = opens;
  }
  return notBefore;
}

TEST(TuneVelocity, DoesNotAdvanceOntoASampleBeforeItsEarliestStep) {
  // The second half of the path opens at step 200 (a region the schedule enters late): the robot
  // waits at the last sample of the first half and arrives exactly 200 + (the rest) steps in.
  const auto samples = discretizePolyline({{2.0, 0.0}, {8.0, 0.0}}, kStep);
  const std::size_t half = samples.size() / 2;
  VelocityTuningOptions options;
  options.notBefore.assign(samples.size(), 0);
  for (std::size_t i = half; i < samples.size(); ++i) options.notBefore[i] = 200;
  const auto t = tuneVelocity(samples, kRadius, Eigen::Vector3d(2.0, 0.0, 0.0), 2, {}, options,
                              StopCondition::after(5.0));
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->states.size(), 200 + (samples.size() - half));
  for (std::size_t k = 0; k < 200; ++k) EXPECT_LE(t->states[k].x(), samples[half - 1].x()) << "step " << k;
  EXPECT_EQ(Eigen::Vector2d(t->states[200].head<2>()), samples[half]);

  options.notBefore.pop_back();
  EXPECT_THROW(tuneVelocity(samples, kRadius, Eigen::Vector3d(2.0, 0.0, 0.0), 2, {}, options,
                            StopCondition::after(5.0)),
               std::invalid_argument);
}

TEST(TuneVelocity, MatchesTheReferenceSearchExactly) {
  // Crowded random scenes, several weights and clearances: the same schedule as the plain search
  // (so also the same arrival times), and never closer than the radii to anybody.
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> coordinate(0.0, 8.0);
  int solved = 0;
  int waited = 0;
  for (int scene = 0; scene < 24; ++scene) {
    std::vector<Trajectory> trajectories;
    trajectories.reserve(6);
    for (int o = 0; o < 6; ++o) trajectories.push_back(wanderer(rng, 8.0));
    std::vector<MovingDisk> others;
    for (const Trajectory& t : trajectories) others.push_back({&t, kRadius * (0.5 + 0.1 * (scene % 5))});
    const std::vector<Eigen::Vector2d> polyline = {{coordinate(rng), coordinate(rng)},
                                                   {coordinate(rng), coordinate(rng)},
                                                   {coordinate(rng), coordinate(rng)}};
    const auto samples = discretizePolyline(polyline, kStep);
    VelocityTuningOptions options;
    options.clearance = scene % 3 == 0 ? 0.0 : 0.05;
    options.heuristicWeight = scene % 4 == 3 ? 2.0 : 1.0;
    options.horizonFactor = 2;
    const auto expected = referenceSchedule(samples, kRadius * 0.5, others, options);
    const auto t =
        tuneVelocity(samples, kRadius * 0.5, Eigen::Vector3d(polyline[0].x(), polyline[0].y(), 0.0), 2,
                     others, options, StopCondition::after(30.0));
    ASSERT_EQ(expected.has_value(), t.has_value()) << "scene " << scene;
    if (!t) continue;
    ++solved;
    ASSERT_EQ(t->states.size(), expected->size()) << "scene " << scene;
    for (std::size_t k = 0; k < expected->size(); ++k) {
      ASSERT_EQ(Eigen::Vector2d(t->states[k].head<2>()), samples[(*expected)[k]])
          << "scene " << scene << " step " << k;
    }
    if (t->states.size() > samples.size()) ++waited;
    for (const MovingDisk& o : others) {
      EXPECT_GE(minimumSeparation(*t, *o.trajectory), kRadius * 0.5 + o.radius - 1e-9) << "scene " << scene;
    }
  }
  EXPECT_GE(solved, 12);
  EXPECT_GE(waited, 4);  // the scenes do make robots wait, so the comparison means something
}

TEST(TuneVelocity, WithAScheduleToFollowTheArrivalIsStillTheEarliestPossible) {
  // Phase 3 follows the region schedule (notBefore), which the search bounds from below by the
  // schedule alone. Against wandering robots, the arrival must still be the earliest any
  // schedule allows: checked by a breadth-first sweep over (sample, step).
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> coordinate(0.0, 8.0);
  int checked = 0;
  for (int scene = 0; scene < 16; ++scene) {
    std::vector<Trajectory> trajectories;
    for (int o = 0; o < 4; ++o) trajectories.push_back(wanderer(rng, 8.0));
    std::vector<MovingDisk> others;
    for (const Trajectory& t : trajectories) others.push_back({&t, kRadius * 0.5});
    const std::vector<Eigen::Vector2d> polyline = {{coordinate(rng), coordinate(rng)},
                                                   {coordinate(rng), coordinate(rng)}};
    const auto samples = discretizePolyline(polyline, kStep);
    const std::size_t m = samples.size();
    VelocityTuningOptions options;
    options.horizonFactor = 2;
    options.notBefore.assign(m, 0);
    // Three stretches that open late, non-decreasing along the path.
    std::size_t opens = 0;
    for (std::size_t i = 0; i < m; ++i) {
      if (i == m / 4 || i == m / 2 || i == 3 * m / 4) opens += 20 + static_cast<std::size_t>(scene);
      options.notBefore[i] = opens;
    }
    const auto t = tuneSchedule(samples, kRadius * 0.5, others, options, StopCondition::after(30.0));
    // The sweep: which samples can be occupied at each step.
    const auto at = [](const Trajectory& tr, std::size_t k) -> Eigen::Vector2d {
      return tr.states[std::min(k, tr.states.size() - 1)].head<2>();
    };
    const auto safe = [&](std::size_t a, std::size_t b, std::size_t k) {
      for (const MovingDisk& o : others) {
        // The search's rule: clear by the clearance, or at least touching-free and separating.
        const double contact = kRadius * 0.5 + o.radius;
        const Eigen::Vector2d o0 = at(*o.trajectory, k);
        const auto c = geometry::closestApproach(samples[a], samples[b], o0, at(*o.trajectory, k + 1));
        if (c.distance >= contact + options.clearance) continue;
        if (c.distance >= contact + 1e-9 && c.distance >= (samples[a] - o0).norm() - 1e-12) continue;
        return false;
      }
      return true;
    };
    std::size_t horizon = 0;
    for (const Trajectory& tr : trajectories) horizon = std::max(horizon, tr.states.size());
    std::size_t freeFrom = 0;
    for (std::size_t k = horizon + 1; k-- > 0;) {
      if (!safe(m - 1, m - 1, k)) {
        freeFrom = k + 1;
        break;
      }
    }
    std::vector<char> reach(m, 0);
    reach[0] = 1;
    std::optional<std::size_t> earliest;
    for (std::size_t k = 0; k < freeFrom + 2 * m + 100 + opens && !earliest; ++k) {
      if (reach[m - 1] && k >= freeFrom) {
        earliest = k;
        break;
      }
      std::vector<char> next(m, 0);
      for (std::size_t i = 0; i < m; ++i) {
        if (!reach[i]) continue;
        if (safe(i, i, k)) next[i] = 1;
        if (i + 1 < m && k + 1 >= options.notBefore[i + 1] && safe(i, i + 1, k)) next[i + 1] = 1;
        if (i > 0 && safe(i, i - 1, k)) next[i - 1] = 1;
      }
      reach = std::move(next);
    }
    ASSERT_EQ(t.has_value(), earliest.has_value()) << "scene " << scene;
    if (!t) continue;
    ++checked;
    EXPECT_EQ(t->size() - 1, *earliest) << "scene " << scene;
    for (std::size_t k = 1; k < t->size(); ++k) {
      if ((*t)[k] > (*t)[k - 1]) {
        EXPECT_GE(k, options.notBefore[(*t)[k]]) << "scene " << scene << " step " << k;
      }
    }
  }
  EXPECT_GE(checked, 8);
}

TEST(TuneVelocity, AloneTheScheduleIsTheSearchsWithoutSearching) {
  // Nobody to avoid (phase 3): the schedule is built directly, entering every sample as early as
  // notBefore allows. It must be exactly the one the search returns; a robot far out of reach
  // makes the search run without changing the answer.
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> coordinate(0.0, 8.0);
  std::uniform_int_distribution<int> jump(0, 60);
  const Trajectory far = stationary({500.0, 500.0});
  const std::vector<MovingDisk> farAway = {{&far, kRadius}};
  int waited = 0;
  for (int scene = 0; scene < 40; ++scene) {
    const auto samples = randomPath(rng, coordinate);
    const std::size_t m = samples.size();
    VelocityTuningOptions options;
    if (scene % 4 != 0) {
      options.notBefore = lateOpenings(m, 23, 7, jump, rng);
    }
    if (scene % 5 == 2) {
      // Waiting allowed only on some samples: where the direct schedule would wait elsewhere,
      // the search decides (it may back up).
      options.canWait.assign(m, 1);
      for (std::size_t i = 0; i < m; i += 3) options.canWait[i] = 0;
    }
    if (scene % 7 == 3) options.maxExpansions = m + 10;
    const auto alone = tuneSchedule(samples, kRadius, {}, options, StopCondition::after(30.0));
    const auto searched = tuneSchedule(samples, kRadius, farAway, options, StopCondition::after(30.0));
    ASSERT_EQ(alone.has_value(), searched.has_value()) << "scene " << scene;
    if (!alone) continue;
    EXPECT_EQ(*alone, *searched) << "scene " << scene;
    if (alone->size() > m) ++waited;
    for (std::size_t k = 1; k < alone->size(); ++k) {
      if ((*alone)[k] > (*alone)[k - 1] && !options.notBefore.empty()) {
        EXPECT_GE(k, options.notBefore[(*alone)[k]]) << "scene " << scene << " step " << k;
      }
    }
  }
  EXPECT_GE(waited, 10);  // the schedules do make the robot wait
}

TEST(TuneVelocity, AloneWaitingOnlyAtRestTheScheduleIsStillTheSearchs) {
  // A robot with velocity states waits only where it is at rest (canWait) and cannot back up:
  // alone, it waits on the last sample before a late opening where it may. The same schedule as
  // the search's (a robot far out of reach makes the search run), and never a wait elsewhere.
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> coordinate(0.0, 8.0);
  std::uniform_int_distribution<int> jump(0, 40);
  std::uniform_int_distribution<int> restEvery(2, 30);
  const Trajectory far = stationary({500.0, 500.0});
  const std::vector<MovingDisk> farAway = {{&far, kRadius}};
  int waitedBack = 0;
  for (int scene = 0; scene < 60; ++scene) {
    const auto samples = randomPath(rng, coordinate);
    const std::size_t m = samples.size();
    VelocityTuningOptions options;
    options.allowBackUp = false;
    options.notBefore = lateOpenings(m, 17, 5, jump, rng);
    options.canWait.assign(m, 0);
    const int every = restEvery(rng);
    for (std::size_t i = 0; i < m; i += static_cast<std::size_t>(every)) options.canWait[i] = 1;
    if (scene % 5 == 4) options.canWait[0] = 0;  // even the start: nowhere to wait before the first
    const auto alone = tuneSchedule(samples, kRadius, {}, options, StopCondition::after(30.0));
    const auto searched = tuneSchedule(samples, kRadius, farAway, options, StopCondition::after(30.0));
    ASSERT_EQ(alone.has_value(), searched.has_value()) << "scene " << scene;
    if (!alone) continue;
    EXPECT_EQ(*alone, *searched) << "scene " << scene;
    for (std::size_t k = 1; k < alone->size(); ++k) {
      if ((*alone)[k] == (*alone)[k - 1]) {
        EXPECT_EQ(options.canWait[(*alone)[k]], 1) << "scene " << scene << " step " << k;
        if (options.canWait[(*alone)[k] + 1 < m ? (*alone)[k] + 1 : (*alone)[k]] == 0) ++waitedBack;
      }
    }
  }
  EXPECT_GE(waitedBack, 10);  // waits did fall back to an earlier sample
}

TEST(TuneVelocity, HeavierHeuristicStillAvoidsEverybody) {
  const Trajectory crossing = straightLine({5.0, -3.0}, {5.0, 3.0});
  const Trajectory back = straightLine({6.0, 3.0}, {6.0, -3.0});
  const auto samples = discretizePolyline({{2.0, 0.0}, {8.0, 0.0}}, kStep);
  const std::vector<MovingDisk> others = {{&crossing, kRadius}, {&back, kRadius}};
  VelocityTuningOptions options;
  options.heuristicWeight = 2.0;
  const auto t = tuneVelocity(samples, kRadius, Eigen::Vector3d(2.0, 0.0, 0.0), 2, others, options,
                              StopCondition::after(5.0));
  ASSERT_TRUE(t.has_value());
  EXPECT_GE(minimumSeparation(*t, crossing), 2 * kRadius);
  EXPECT_GE(minimumSeparation(*t, back), 2 * kRadius);
  EXPECT_EQ(Eigen::Vector2d(t->states.back().head<2>()), samples.back());
}

TEST(TuneVelocity, HonoursTheStopCondition) {
  // The blocker sits on a 60 m path for 50000 steps and then leaves: before finding the way
  // through, the search would expand tens of millions of waiting states (seconds). Cancelled, it
  // stops at once.
  Trajectory blocker = stationary({50.0, 0.0});
  blocker.states.resize(50000, blocker.states.front());
  blocker.states.push_back(Eigen::Vector3d(50.0, 0.04, 0.0));
  const auto samples = discretizePolyline({{2.0, 0.0}, {62.0, 0.0}}, kStep);
  const std::vector<MovingDisk> others = {{&blocker, kRadius}};
  CancelToken cancel;
  cancel.cancel();
  VelocityTuningOptions options;
  options.horizonFactor = 100;  // room to wait out the blocker, so only the cancel ends the search
  const auto started = std::chrono::steady_clock::now();
  EXPECT_FALSE(tuneVelocity(samples, kRadius, Eigen::Vector3d(2.0, 0.0, 0.0), 2, others, options,
                            StopCondition::after(60.0, cancel))
                   .has_value());
  // Setting up the search (the 50000-step track) is most of this; the search itself stops at its
  // first poll. Generous for sanitizer builds on a loaded machine.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 1.0);
}

}  // namespace
}  // namespace cipher
