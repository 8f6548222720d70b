#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "cipher/conflicts/conflicts.hpp"
#include "cipher/model/plan.hpp"

namespace cipher {
namespace {

using Eigen::Vector2d;
using Eigen::VectorXd;

constexpr double kDt = 0.1;
constexpr double kRadius = 0.4;
constexpr double kStep = 0.05;  // v_max * dt

VectorXd pose(const Vector2d& p) {
  VectorXd s(3);
  s << p.x(), p.y(), 0.0;
  return s;
}

/// A trajectory through the given positions (one state each).
Trajectory through(const std::vector<Vector2d>& points) {
  Trajectory t;
  for (const Vector2d& p : points) t.states.push_back(pose(p));
  return t;
}

/// `steps` equal straight steps from `from` to `to` (steps + 1 states).
Trajectory linear(const Vector2d& from, const Vector2d& to, int steps) {
  Trajectory t;
  for (int k = 0; k <= steps; ++k)
    t.states.push_back(pose(from + (to - from) * (static_cast<double>(k) / steps)));
  return t;
}

/// Appends `more`, dropping its first state (it repeats t's last).
void append(Trajectory& t, const Trajectory& more) {
  t.states.insert(t.states.end(), more.states.begin() + 1, more.states.end());
}

ConflictQuery query(double margin = 0.0, bool firstPerPair = true) {
  ConflictQuery q;
  q.dt = kDt;
  q.margin = margin;
  q.firstPerPair = firstPerPair;
  return q;
}

std::vector<double> radii(std::size_t n) {
  return std::vector<double>(n, kRadius);
}

/// Smaller root of a s^2 + 2 b s + c = 0 (the test's own formula, not the library's).
double smallerRoot(double a, double b, double c) {
  return (-b - std::sqrt(b * b - a * c)) / a;
}

// ---------------------------------------------------------------------------------------------
// Reference: every pair, every interval, exact, written independently of the library.

struct Reference {
  int a;
  int b;
  int step;
  double time;
};

std::vector<Reference> bruteForce(const std::vector<const Trajectory*>& trajectories,
                                  const std::vector<double>& r, double margin, bool firstPerPair) {
  std::vector<Reference> out;
  const int n = static_cast<int>(trajectories.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const Trajectory* ti = trajectories[static_cast<std::size_t>(i)];
      const Trajectory* tj = trajectories[static_cast<std::size_t>(j)];
      if (ti == nullptr || tj == nullptr || ti->states.empty() || tj->states.empty()) continue;
      const double thr = r[static_cast<std::size_t>(i)] + r[static_cast<std::size_t>(j)] + margin;
      auto at = [](const Trajectory* t, std::size_t k) -> Vector2d {
        return t->states[std::min(k, t->states.size() - 1)].head<2>();
      };
      const std::size_t intervals = std::max(ti->states.size(), tj->states.size()) - 1;
      if (intervals == 0) {
        if ((at(ti, 0) - at(tj, 0)).norm() < thr) out.push_back({i, j, 0, 0.0});
        continue;
      }
      bool inContact = false;
      for (std::size_t k = 0; k < intervals; ++k) {
        const Vector2d d0 = at(ti, k) - at(tj, k);
        const Vector2d dv = (at(ti, k + 1) - at(ti, k)) - (at(tj, k + 1) - at(tj, k));
        const double a = dv.squaredNorm();
        const double b = d0.dot(dv);
        const double sMin = a > 0.0 ? std::clamp(-b / a, 0.0, 1.0) : 0.0;
        const double minDistance = (d0 + sMin * dv).norm();
        const bool endContact = (d0 + dv).norm() < thr;
        if (minDistance < thr && !inContact) {
          const double c = d0.squaredNorm() - thr * thr;
          const double s = c <= 0.0 ? 0.0 : std::clamp(smallerRoot(a, b, c), 0.0, 1.0);
          out.push_back({i, j, static_cast<int>(k), (static_cast<double>(k) + s) * kDt});
          if (firstPerPair) break;
        }
        inContact = minDistance < thr && endContact;
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const Reference& x, const Reference& y) {
    if (x.time != y.time) return x.time < y.time;
    return std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b);
  });
  return out;
}

/// Same conflicts (pairs, order of episodes per pair, steps, times within 1e-9).
void expectSame(const std::vector<Conflict>& found, const std::vector<Reference>& expected) {
  std::map<std::pair<int, int>, std::vector<const Conflict*>> byPair;
  for (const Conflict& c : found) byPair[{c.robotA, c.robotB}].push_back(&c);
  std::map<std::pair<int, int>, std::vector<const Reference*>> expectedByPair;
  for (const Reference& e : expected) expectedByPair[{e.a, e.b}].push_back(&e);
  ASSERT_EQ(found.size(), expected.size());
  ASSERT_EQ(byPair.size(), expectedByPair.size());
  for (const auto& [pair, list] : expectedByPair) {
    const auto it = byPair.find(pair);
    ASSERT_NE(it, byPair.end()) << "missed pair " << pair.first << "-" << pair.second;
    ASSERT_EQ(it->second.size(), list.size()) << "pair " << pair.first << "-" << pair.second;
    for (std::size_t e = 0; e < list.size(); ++e) {
      EXPECT_NEAR(it->second[e]->time, list[e]->time, 1e-9) << "pair " << pair.first << "-" << pair.second;
      EXPECT_EQ(it->second[e]->step, list[e]->step) << "pair " << pair.first << "-" << pair.second;
    }
  }
  for (std::size_t i = 1; i < found.size(); ++i) {
    const Conflict& p = found[i - 1];
    const Conflict& c = found[i];
    EXPECT_TRUE(p.time < c.time || (p.time == c.time &&
                                    std::make_pair(p.robotA, p.robotB) < std::make_pair(c.robotA, c.robotB)));
  }
}

/// Random walks with pauses inside [0, size]^2, steps <= 0.05 m, lengths between 1 and steps + 1
/// states (a few single-state robots).
std::vector<Trajectory> randomWalks(unsigned seed, int robots, double size, int steps) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> turn(0.0, 0.3);
  std::vector<Trajectory> out;
  for (int i = 0; i < robots; ++i) {
    // Drawn in a fixed order (arguments are evaluated in an unspecified one: g++ and clang++
    // differ), y first as g++ did when the expected counts below were chosen.
    const double y = size * unit(rng);
    const double x = size * unit(rng);
    Vector2d p(x, y);
    double heading = 6.283185307179586 * unit(rng);
    const int length = unit(rng) < 0.1 ? 0 : static_cast<int>(unit(rng) * steps) + 1;
    Trajectory t;
    t.states.push_back(pose(p));
    for (int k = 0; k < std::min(length, steps); ++k) {
      if (unit(rng) >= 0.1) {  // else pause for a step
        heading += turn(rng);
        Vector2d next = p + kStep * unit(rng) * Vector2d(std::cos(heading), std::sin(heading));
        for (int axis = 0; axis < 2; ++axis) {
          if (next[axis] < 0.0 || next[axis] > size) {
            next[axis] = std::clamp(next[axis], 0.0, size);
            heading = axis == 0 ? 3.141592653589793 - heading : -heading;
          }
        }
        p = next;
      }
      t.states.push_back(pose(p));
    }
    out.push_back(std::move(t));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------

TEST(ConflictDetection, CrossingTouchingOnlyBetweenSamples) {
  // A moves +x along y = 0, B moves +y along x = 0; the closest approach, 0.7995 m, is at step 20.5.
  const double d = 0.7995;
  const double x0 = (-2.05 + d * std::sqrt(2.0)) / 2.0;
  const double y0 = (-2.05 - d * std::sqrt(2.0)) / 2.0;
  std::vector<Vector2d> pa, pb;
  for (int k = 0; k <= 40; ++k) {
    pa.emplace_back(x0 + kStep * k, 0.0);
    pb.emplace_back(0.0, y0 + kStep * k);
  }
  for (int k = 0; k <= 40; ++k) ASSERT_GT((pa[k] - pb[k]).norm(), 2 * kRadius) << "sample " << k;
  const Trajectory a = through(pa);
  const Trajectory b = through(pb);

  // |(x0 + 0.05 tau, -(y0 + 0.05 tau))|^2 = 0.64, tau in steps.
  const double tau = smallerRoot(2 * kStep * kStep, kStep * (x0 + y0), x0 * x0 + y0 * y0 - 0.64);
  ASSERT_GT(tau, 20.0);
  ASSERT_LT(tau, 21.0);

  const auto conflicts = findConflicts({&a, &b}, radii(2), query());
  ASSERT_EQ(conflicts.size(), 1u);
  const Conflict& c = conflicts[0];
  EXPECT_EQ(c.robotA, 0);
  EXPECT_EQ(c.robotB, 1);
  EXPECT_EQ(c.step, 20);
  EXPECT_NEAR(c.time, tau * kDt, 1e-9);
  EXPECT_NEAR((c.positionA - Vector2d(x0 + kStep * tau, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((c.positionB - Vector2d(0.0, y0 + kStep * tau)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((c.positionA - c.positionB).norm(), 2 * kRadius, 1e-9);
  EXPECT_NEAR((c.position - 0.5 * (c.positionA + c.positionB)).norm(), 0.0, 1e-12);

  // The same through conflictsWith and firstConflict, and with the robots listed the other way.
  const auto withA = conflictsWith(0, {&a, &b}, radii(2), query());
  ASSERT_EQ(withA.size(), 1u);
  EXPECT_NEAR(withA[0].time, tau * kDt, 1e-9);
  const auto first = firstConflict({&b, &a}, radii(2), query());
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->robotA, 0);
  EXPECT_EQ(first->robotB, 1);
  EXPECT_NEAR(first->time, tau * kDt, 1e-9);
  EXPECT_NEAR((first->positionA - Vector2d(0.0, y0 + kStep * tau)).norm(), 0.0, 1e-9);  // b is robot 0
}

TEST(ConflictDetection, GrazingContactIsFound) {
  // B passes a resting A, axis-aligned, 10 micrometres closer than the sum of the radii.
  const Trajectory a = through({{0.0, 0.0}});
  const Trajectory b = linear({-2.01, 0.79999}, {1.99, 0.79999}, 80);
  const auto conflicts = findConflicts({&a, &b}, radii(2), query());
  ASSERT_EQ(conflicts.size(), 1u);
  const double tau = (2.01 - std::sqrt(0.64 - 0.79999 * 0.79999)) / kStep;
  EXPECT_EQ(conflicts[0].step, static_cast<int>(std::floor(tau)));
  EXPECT_NEAR(conflicts[0].time, tau * kDt, 1e-9);
  EXPECT_EQ(conflictsWith(0, {&a, &b}, radii(2), query()).size(), 1u);
  // A negative margin (a tolerance) turns it into a miss.
  EXPECT_TRUE(findConflicts({&a, &b}, radii(2), query(-1e-4)).empty());
}

TEST(ConflictDetection, HeadOn) {
  // Gap 3.03 - 0.8 closes at 0.1 m per step: contact at step 22.3.
  const Trajectory a = linear({0.0, 0.0}, {3.0, 0.0}, 60);
  const Trajectory b = linear({3.03, 0.0}, {0.03, 0.0}, 60);
  const auto conflicts = findConflicts({&a, &b}, radii(2), query());
  ASSERT_EQ(conflicts.size(), 1u);
  const Conflict& c = conflicts[0];
  EXPECT_EQ(c.step, 22);
  EXPECT_NEAR(c.time, 2.23, 1e-9);
  EXPECT_NEAR((c.positionA - Vector2d(1.115, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((c.positionB - Vector2d(1.915, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((c.position - Vector2d(1.515, 0.0)).norm(), 0.0, 1e-9);
}

TEST(ConflictDetection, DrivingIntoRobotRestingAtItsGoal) {
  // B reaches (5.5, 0) at step 10 and rests; A arrives at x = 4.7 at step 93.8.
  const Trajectory a = linear({0.01, 0.0}, {10.01, 0.0}, 200);
  const Trajectory b = linear({5.0, 0.0}, {5.5, 0.0}, 10);
  const auto conflicts = findConflicts({&a, &b}, radii(2), query());
  ASSERT_EQ(conflicts.size(), 1u);
  EXPECT_EQ(conflicts[0].robotA, 0);
  EXPECT_EQ(conflicts[0].robotB, 1);
  EXPECT_EQ(conflicts[0].step, 93);
  EXPECT_NEAR(conflicts[0].time, 9.38, 1e-9);
  EXPECT_NEAR((conflicts[0].positionB - Vector2d(5.5, 0.0)).norm(), 0.0, 1e-12);

  // The moving one rests too: A stops at x = 3 at step 60, B (single state) is hit by nobody, and
  // C drives into A's resting place long after A's trajectory ended.
  const Trajectory a2 = linear({0.0, 0.0}, {3.0, 0.0}, 60);
  const Trajectory lone = through({{0.0, 5.0}});
  Trajectory c = linear({3.0, 3.0}, {3.0, 3.0}, 100);  // waits 100 steps
  append(c, linear({3.0, 3.0}, {3.0, 0.03}, 60));      // then comes down at 0.0495 m per step
  const auto later = findConflicts({&a2, &lone, &c}, radii(3), query());
  ASSERT_EQ(later.size(), 1u);
  EXPECT_EQ(later[0].robotA, 0);
  EXPECT_EQ(later[0].robotB, 2);
  const double tau = 100.0 + 2.2 / (2.97 / 60.0);  // y = 0.8
  EXPECT_EQ(later[0].step, 144);
  EXPECT_NEAR(later[0].time, tau * kDt, 1e-9);
}

TEST(ConflictDetection, SingleStateRobotsOverlapAtTimeZero) {
  const Trajectory a = through({{0.0, 0.0}});
  const Trajectory b = through({{0.5, 0.0}});
  const Trajectory c = through({{10.0, 10.0}});
  const Trajectory d = through({{0.25, 0.6}});
  const auto conflicts = findConflicts({&a, &b, &c, &d}, radii(4), query());
  ASSERT_EQ(conflicts.size(), 3u);  // 0-1, 0-3, 1-3
  for (const Conflict& k : conflicts) {
    EXPECT_EQ(k.step, 0);
    EXPECT_EQ(k.time, 0.0);
  }
  EXPECT_EQ(std::make_pair(conflicts[0].robotA, conflicts[0].robotB), std::make_pair(0, 1));
  EXPECT_EQ(std::make_pair(conflicts[1].robotA, conflicts[1].robotB), std::make_pair(0, 3));
  EXPECT_EQ(std::make_pair(conflicts[2].robotA, conflicts[2].robotB), std::make_pair(1, 3));
  EXPECT_NEAR((conflicts[0].position - Vector2d(0.25, 0.0)).norm(), 0.0, 1e-12);

  // A single-state robot against one that starts on top of it and drives away.
  const Trajectory e = linear({0.3, 0.0}, {3.3, 0.0}, 60);
  const auto mixed = findConflicts({&a, &e}, radii(2), query());
  ASSERT_EQ(mixed.size(), 1u);
  EXPECT_EQ(mixed[0].step, 0);
  EXPECT_EQ(mixed[0].time, 0.0);
}

TEST(ConflictDetection, WellSeparatedRobotsGiveNone) {
  std::vector<Trajectory> trajectories;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      const Vector2d start(3.0 * i, 3.0 * j);
      trajectories.push_back(linear(start, start + Vector2d(2.0, 1.0), 50));  // parallel, 3 m apart
    }
  }
  const auto pointers = trajectoryPointers(trajectories);
  EXPECT_TRUE(findConflicts(pointers, radii(pointers.size()), query()).empty());
  EXPECT_FALSE(firstConflict(pointers, radii(pointers.size()), query()).has_value());
  EXPECT_TRUE(conflictsWith(55, pointers, radii(pointers.size()), query()).empty());
  // Disks 0.8 m apart at the closest (touching, not closer) do not conflict.
  const Trajectory a = through({{0.0, 0.0}});
  const Trajectory b = linear({-2.0, 0.8}, {2.0, 0.8}, 80);
  EXPECT_TRUE(findConflicts({&a, &b}, radii(2), query()).empty());
}

TEST(ConflictDetection, MarginMakesNearMissesCount) {
  // Opposite directions on lines 0.85 m apart: no contact; with margin 0.1 (0.9 m) there is one.
  const Trajectory a = linear({-2.0, 0.0}, {2.0, 0.0}, 80);
  const Trajectory b = linear({2.03, 0.85}, {-1.97, 0.85}, 80);
  EXPECT_TRUE(findConflicts({&a, &b}, radii(2), query()).empty());
  const auto conflicts = findConflicts({&a, &b}, radii(2), query(0.1));
  ASSERT_EQ(conflicts.size(), 1u);
  // Relative x: -4.03 + 0.1 tau; contact when |dx| = sqrt(0.81 - 0.7225).
  const double tau = (4.03 - std::sqrt(0.81 - 0.85 * 0.85)) / 0.1;
  EXPECT_EQ(conflicts[0].step, static_cast<int>(std::floor(tau)));
  EXPECT_NEAR(conflicts[0].time, tau * kDt, 1e-9);
  EXPECT_NEAR((conflicts[0].positionA - conflicts[0].positionB).norm(), 0.9, 1e-9);
  EXPECT_EQ(conflictsWith(1, {&a, &b}, radii(2), query(0.1)).size(), 1u);
}

TEST(ConflictDetection, RepeatedContactsWhenNotFirstPerPair) {
  // A passes a single-state B three times, 0.75 m to its side.
  const Trajectory b = through({{0.0, 0.75}});
  Trajectory a = linear({-2.01, 0.0}, {1.99, 0.0}, 80);
  append(a, linear({1.99, 0.0}, {-2.01, 0.0}, 80));
  append(a, linear({-2.01, 0.0}, {1.99, 0.0}, 80));
  const double c = std::sqrt(0.64 - 0.75 * 0.75);
  const std::vector<double> taus = {(2.01 - c) / kStep, 80 + (1.99 - c) / kStep, 160 + (2.01 - c) / kStep};

  const auto once = findConflicts({&a, &b}, radii(2), query());
  ASSERT_EQ(once.size(), 1u);
  EXPECT_NEAR(once[0].time, taus[0] * kDt, 1e-9);

  const auto all = findConflicts({&a, &b}, radii(2), query(0.0, false));
  ASSERT_EQ(all.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(all[i].step, static_cast<int>(std::floor(taus[i])));
    EXPECT_NEAR(all[i].time, taus[i] * kDt, 1e-9);
  }
  const auto allWith = conflictsWith(1, {&a, &b}, radii(2), query(0.0, false));
  ASSERT_EQ(allWith.size(), 3u);
  EXPECT_NEAR(allWith[2].time, taus[2] * kDt, 1e-9);

  ConflictQuery two = query(0.0, false);
  two.maxConflicts = 2;
  const auto firstTwo = findConflicts({&a, &b}, radii(2), two);
  ASSERT_EQ(firstTwo.size(), 2u);
  EXPECT_NEAR(firstTwo[1].time, taus[1] * kDt, 1e-9);
}

TEST(ConflictDetection, ConflictsWithFilters) {
  // 0 and 1 collide head-on, 2 and 3 collide head-on, 4 is alone.
  const Trajectory r0 = linear({0.0, 0.0}, {3.0, 0.0}, 60);
  const Trajectory r1 = linear({3.03, 0.0}, {0.03, 0.0}, 60);
  const Trajectory r2 = linear({0.0, 10.0}, {3.0, 10.0}, 60);
  const Trajectory r3 = linear({3.13, 10.0}, {0.13, 10.0}, 60);
  const Trajectory r4 = linear({20.0, 20.0}, {20.0, 23.0}, 60);
  const std::vector<const Trajectory*> all = {&r0, &r1, &r2, &r3, &r4};
  const auto everything = findConflicts(all, radii(5), query());
  ASSERT_EQ(everything.size(), 2u);
  EXPECT_EQ(everything[0].robotA, 0);
  EXPECT_EQ(everything[1].robotA, 2);

  for (int robot = 0; robot < 5; ++robot) {
    const auto mine = conflictsWith(robot, all, radii(5), query());
    std::vector<Conflict> expected;
    for (const Conflict& c : everything) {
      if (c.robotA == robot || c.robotB == robot) expected.push_back(c);
    }
    ASSERT_EQ(mine.size(), expected.size()) << "robot " << robot;
    for (std::size_t i = 0; i < mine.size(); ++i) {
      EXPECT_EQ(mine[i].robotA, expected[i].robotA);
      EXPECT_EQ(mine[i].robotB, expected[i].robotB);
      EXPECT_EQ(mine[i].step, expected[i].step);
      EXPECT_NEAR(mine[i].time, expected[i].time, 1e-12);
    }
  }
  EXPECT_TRUE(conflictsWith(4, all, radii(5), query()).empty());
  EXPECT_TRUE(conflictsWith(7, all, radii(5), query()).empty());  // out of range
  EXPECT_TRUE(conflictsWith(-1, all, radii(5), query()).empty());
}

TEST(ConflictDetection, NullTrajectoriesAreSkipped) {
  const Trajectory r0 = linear({0.0, 0.0}, {3.0, 0.0}, 60);
  const Trajectory r2 = linear({3.03, 0.0}, {0.03, 0.0}, 60);
  const Trajectory empty;
  const std::vector<const Trajectory*> all = {&r0, nullptr, &r2, &empty};
  const auto conflicts = findConflicts(all, radii(4), query());
  ASSERT_EQ(conflicts.size(), 1u);
  EXPECT_EQ(conflicts[0].robotA, 0);
  EXPECT_EQ(conflicts[0].robotB, 2);
  EXPECT_NEAR(conflicts[0].time, 2.23, 1e-9);
  EXPECT_TRUE(conflictsWith(1, all, radii(4), query()).empty());
  EXPECT_TRUE(conflictsWith(3, all, radii(4), query()).empty());
  EXPECT_EQ(conflictsWith(2, all, radii(4), query()).size(), 1u);
  EXPECT_TRUE(findConflicts({nullptr, nullptr}, radii(2), query()).empty());
  EXPECT_TRUE(findConflicts({}, {}, query()).empty());
}

TEST(ConflictDetection, RejectsBadArguments) {
  const Trajectory a = through({{0.0, 0.0}});
  EXPECT_THROW(findConflicts({&a}, radii(2), query()), std::invalid_argument);
  ConflictQuery noDt;
  EXPECT_THROW(findConflicts({&a}, radii(1), noDt), std::invalid_argument);
  EXPECT_THROW(findConflicts({&a}, {-1.0}, query()), std::invalid_argument);
  Trajectory bad;
  bad.states.push_back(VectorXd::Constant(1, 0.0));
  EXPECT_THROW(findConflicts({&bad}, radii(1), query()), std::invalid_argument);
  Trajectory nan = through({{0.0, std::nan("")}});
  EXPECT_THROW(conflictsWith(0, {&nan}, radii(1), query()), std::invalid_argument);
}

TEST(ConflictDetection, MaxConflictsKeepsTheEarliest) {
  const auto walks = randomWalks(7, 30, 10.0, 200);
  const auto pointers = trajectoryPointers(walks);
  const auto all = findConflicts(pointers, radii(pointers.size()), query());
  ASSERT_GE(all.size(), 5u);
  ConflictQuery limited = query();
  limited.maxConflicts = 4;
  const auto some = findConflicts(pointers, radii(pointers.size()), limited);
  ASSERT_EQ(some.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(some[i].robotA, all[i].robotA);
    EXPECT_EQ(some[i].robotB, all[i].robotB);
    EXPECT_EQ(some[i].time, all[i].time);
  }
  const auto first = firstConflict(pointers, radii(pointers.size()), query());
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->time, all[0].time);
  limited.maxConflicts = 0;
  EXPECT_TRUE(findConflicts(pointers, radii(pointers.size()), limited).empty());
}

TEST(ConflictRandomized, MatchesBruteForce) {
  struct Setup {
    unsigned seed;
    int robots;
    double size;
    int steps;
    double margin;
    bool mixedRadii;
  };
  const std::vector<Setup> setups = {
      {1, 30, 15.0, 300, 0.0, false}, {2, 30, 15.0, 300, 0.0, false}, {3, 30, 15.0, 300, 0.2, false},
      {4, 30, 15.0, 300, 0.0, true},  {5, 80, 20.0, 150, 0.05, true},
  };
  for (const Setup& setup : setups) {
    SCOPED_TRACE(::testing::Message() << "seed " << setup.seed);
    const auto walks = randomWalks(setup.seed, setup.robots, setup.size, setup.steps);
    const auto pointers = trajectoryPointers(walks);
    std::vector<double> r = radii(pointers.size());
    if (setup.mixedRadii) {
      std::mt19937 rng(setup.seed + 100);
      std::uniform_real_distribution<double> radius(0.05, 0.6);
      for (double& x : r) x = radius(rng);
    }
    for (const bool firstPerPair : {true, false}) {
      SCOPED_TRACE(firstPerPair ? "first per pair" : "every episode");
      const ConflictQuery q = query(setup.margin, firstPerPair);
      const auto expected = bruteForce(pointers, r, setup.margin, firstPerPair);
      ASSERT_GE(expected.size(), 10u);  // the check is not vacuous
      const auto found = findConflicts(pointers, r, q);
      expectSame(found, expected);
      if (setup.seed > 2) continue;
      for (int robot = 0; robot < setup.robots; ++robot) {
        std::vector<Reference> mine;
        for (const Reference& e : expected) {
          if (e.a == robot || e.b == robot) mine.push_back(e);
        }
        expectSame(conflictsWith(robot, pointers, r, q), mine);
      }
    }
  }
}

}  // namespace
}  // namespace cipher
