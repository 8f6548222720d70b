// The crowded and puzzle generators (bench/README.md, "Crowded families" and "Coordination
// puzzles"): the same options give the same bytes and another seed other bytes, crowded files have
// the requested density and clutter, every file passes the project's own admission, and every
// puzzle kind is solved by a baseline planner.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "cipher/io/instance_io.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/model/robot_types.hpp"
#include "cipher/planning/admission.hpp"
#include "cipher/planning/registry.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/validate/validate.hpp"
#include "generator.hpp"
#include "generator_test_support.hpp"

namespace {

using bench::Clutter;
using bench::CrowdedOptions;
using bench::PuzzleKind;
using bench::PuzzleOptions;

constexpr double kMargin = 0.1;  // the generators' clearance margin (bench/README.md)

using bench::test::clearance;

CrowdedOptions crowded(int robots, Clutter clutter, std::uint64_t seed = 1, double density = 0.08) {
  CrowdedOptions o;
  o.robots = robots;
  o.clutter = clutter;
  o.seed = seed;
  o.density = density;
  return o;
}

PuzzleOptions puzzle(PuzzleKind kind, std::uint64_t seed) {
  PuzzleOptions o;
  o.kind = kind;
  o.seed = seed;
  return o;
}

/// Parses `text` as every consumer does and runs the project's admission for a geometric planner;
/// also checks the generators' clearances (radius + margin to boxes and borders, twice the radius
/// plus the margin between two starts or two goals).
cipher::Problem admitted(const std::string& text) {
  const cipher::Problem p = cipher::parseInstance(text, "<generated>");
  EXPECT_NO_THROW(cipher::checkProblem(p));
  cipher::PlanRequest request;
  request.planner = "decoupled-rrt";
  EXPECT_NO_THROW(cipher::admitRequest(p, request, cipher::PlannerRegistry::builtin()));
  for (std::size_t i = 0; i < p.robots.size(); ++i) {
    const cipher::Robot& r = p.robots[i];
    const double radius = r.radius();
    EXPECT_GE(clearance(p.workspace, r.startPosition()), radius + kMargin - 1e-9) << "robot " << i;
    EXPECT_GE(clearance(p.workspace, r.goalPosition()), radius + kMargin - 1e-9) << "robot " << i;
    for (std::size_t j = 0; j < i; ++j) {
      const double reach = radius + p.robots[j].radius() + kMargin - 1e-9;
      EXPECT_GE((r.startPosition() - p.robots[j].startPosition()).norm(), reach) << i << " " << j;
      EXPECT_GE((r.goalPosition() - p.robots[j].goalPosition()).norm(), reach) << i << " " << j;
    }
  }
  return p;
}

TEST(GeneratorCrowded, NamesRoundTripAndUnknownNamesAreRefused) {
  for (const Clutter clutter : bench::allClutters()) {
    Clutter parsed{};
    ASSERT_TRUE(bench::parseClutter(bench::toString(clutter), parsed));
    EXPECT_EQ(parsed, clutter);
  }
  std::set<std::string> names;
  for (const PuzzleKind kind : bench::allPuzzleKinds()) {
    PuzzleKind parsed{};
    ASSERT_TRUE(bench::parsePuzzleKind(bench::toString(kind), parsed));
    EXPECT_EQ(parsed, kind);
    names.insert(bench::toString(kind));
  }
  EXPECT_EQ(names.size(), 6u);
  Clutter c{};
  EXPECT_FALSE(bench::parseClutter("medium", c));
  PuzzleKind k{};
  EXPECT_FALSE(bench::parsePuzzleKind("maze", k));
}

TEST(GeneratorCrowded, SameOptionsGiveTheSameBytesAndAnotherSeedOtherBytes) {
  for (const Clutter clutter : bench::allClutters()) {
    SCOPED_TRACE(bench::toString(clutter));
    const std::string a = bench::generateCrowdedInstance(crowded(40, clutter, 3));
    EXPECT_EQ(a, bench::generateCrowdedInstance(crowded(40, clutter, 3)));
    EXPECT_NE(a, bench::generateCrowdedInstance(crowded(40, clutter, 4)));
  }
  // The side, not the density that gave it, picks the stream: --size with that side is the same.
  CrowdedOptions fixed = crowded(40, Clutter::Light, 3);
  fixed.size = bench::crowdedSide(crowded(40, Clutter::Light, 3));
  EXPECT_EQ(bench::generateCrowdedInstance(fixed),
            bench::generateCrowdedInstance(crowded(40, Clutter::Light, 3)));
}

TEST(GeneratorCrowded, DensityAndClutterAreTheRequestedOnes) {
  for (const Clutter clutter : bench::allClutters()) {
    for (const int robots : {40, 100}) {
      for (const double density : {0.05, 0.08, 0.10}) {
        SCOPED_TRACE(testing::Message() << bench::toString(clutter) << " " << robots << " " << density);
        const cipher::Problem p =
            cipher::parseInstance(bench::generateCrowdedInstance(crowded(robots, clutter, 2, density)));
        ASSERT_EQ(p.robots.size(), static_cast<std::size_t>(robots));
        EXPECT_NEAR(bench::crowdedDensity(p), density, 0.01 * density);
        EXPECT_LE(bench::crowdedDensity(p), bench::kMaxCrowdedDensity + 1e-9);
        const double area = (p.workspace.max - p.workspace.min).prod();
        double boxes = 0.0;
        for (const cipher::Box& box : p.workspace.obstacles) {
          boxes += box.size.prod();
          // Inside the workspace, so the free area is the workspace minus the boxes.
          EXPECT_GE(box.lower().minCoeff(), 0.0);
          EXPECT_LE(box.upper().x(), p.workspace.max.x());
          EXPECT_LE(box.upper().y(), p.workspace.max.y());
        }
        EXPECT_NEAR(boxes / area, bench::clutterCoverage(clutter), 1e-4);
        // Boxes apart by more than a robot's diameter plus margins: the free space stays connected.
        for (std::size_t i = 0; i < p.workspace.obstacles.size(); ++i) {
          for (std::size_t j = 0; j < i; ++j) {
            const cipher::Box& a = p.workspace.obstacles[i];
            const cipher::Box& b = p.workspace.obstacles[j];
            const double gap = ((a.center - b.center).cwiseAbs() - 0.5 * (a.size + b.size)).maxCoeff();
            EXPECT_GE(gap, 2.0 * (0.4 + kMargin) + 0.4 - 1e-6);
          }
        }
      }
    }
  }
}

TEST(GeneratorCrowded, EveryInstanceIsAdmissible) {
  for (const Clutter clutter : bench::allClutters()) {
    for (const int robots : {40, 60, 80, 100}) {
      for (const std::uint64_t seed : {1U, 2U}) {
        SCOPED_TRACE(testing::Message() << bench::toString(clutter) << " " << robots << " " << seed);
        const cipher::Problem p = admitted(bench::generateCrowdedInstance(crowded(robots, clutter, seed)));
        for (const cipher::Robot& r : p.robots) EXPECT_EQ(r.type->name, "unicycle_first_order_0_sphere");
      }
    }
  }
}

TEST(GeneratorCrowded, FixedSideAndOtherRadiiWork) {
  CrowdedOptions o = crowded(100, Clutter::Heavy, 1);
  o.size = 32.0;
  const cipher::Problem fixed = admitted(bench::generateCrowdedInstance(o));
  EXPECT_EQ(fixed.workspace.max, Eigen::Vector2d(32.0, 32.0));
  EXPECT_NEAR(bench::crowdedDensity(fixed), 100 * 3.14159265358979 * 0.16 / (1024.0 * 0.84), 1e-4);
  // Another radius is a crowded_disk robot_types row like the sphere.
  CrowdedOptions small = crowded(50, Clutter::Light, 1);
  small.radius = 0.25;
  const std::string text = bench::generateCrowdedInstance(small);
  EXPECT_EQ(text.rfind("robot_types:", 0), 0u);
  const cipher::Problem p = admitted(text);
  EXPECT_EQ(p.robots.front().type->name, "crowded_disk");
  EXPECT_DOUBLE_EQ(p.robots.front().radius(), 0.25);
  EXPECT_NEAR(bench::crowdedDensity(p), 0.08, 0.0008);
}

TEST(GeneratorCrowded, ABuiltInTypeGivesItsStatesAtRestAndItsBoundingRadius) {
  const cipher::RobotTypePtr type = cipher::findRobotType("unicycle_second_order_0");
  ASSERT_NE(type, nullptr);
  CrowdedOptions o = crowded(30, Clutter::Light, 2, 0.04);
  o.type = type->name;
  o.radius = type->footprint.boundingRadius();
  const cipher::Problem p = cipher::parseInstance(bench::generateCrowdedInstance(o), "<generated>");
  EXPECT_NO_THROW(cipher::checkProblem(p));
  cipher::PlanRequest request;
  request.planner = "kino-decoupled-rrt";
  EXPECT_NO_THROW(cipher::admitRequest(p, request, cipher::PlannerRegistry::builtin()));
  ASSERT_EQ(p.robots.size(), 30u);
  for (const cipher::Robot& r : p.robots) {
    EXPECT_EQ(r.type->name, type->name);
    ASSERT_EQ(r.start.size(), type->stateDim);
    ASSERT_EQ(r.goal.size(), type->stateDim);
    for (Eigen::Index k = 2; k < type->stateDim; ++k) {
      if (k == type->yawIndex) continue;
      EXPECT_EQ(r.start[k], 0.0);  // at rest
      EXPECT_EQ(r.goal[k], 0.0);
    }
  }
  EXPECT_NEAR(bench::crowdedDensity(p), 0.04, 0.0008);
  // Same options, same bytes; a radius that is not the type's is refused.
  EXPECT_EQ(bench::generateCrowdedInstance(o), bench::generateCrowdedInstance(o));
  o.radius = 0.4;
  EXPECT_THROW(bench::generateCrowdedInstance(o), std::invalid_argument);
}

TEST(GeneratorCrowded, BadOptionsAreRefused) {
  EXPECT_THROW(bench::crowdedSide(crowded(40, Clutter::None, 1, 0.11)), std::invalid_argument);
  EXPECT_THROW(bench::crowdedSide(crowded(40, Clutter::None, 1, 0.0)), std::invalid_argument);
  EXPECT_THROW(bench::crowdedSide(crowded(0, Clutter::None, 1)), std::invalid_argument);
  EXPECT_THROW(bench::crowdedSide(crowded(10001, Clutter::None, 1)), std::invalid_argument);
  CrowdedOptions tooDense = crowded(100, Clutter::None, 1);
  tooDense.size = 20.0;  // 100 disks of 0.4 m cover 12.6 % of 20 x 20
  EXPECT_THROW(bench::generateCrowdedInstance(tooDense), std::invalid_argument);
  CrowdedOptions badRadius = crowded(10, Clutter::None, 1);
  badRadius.radius = -1.0;
  EXPECT_THROW(bench::crowdedSide(badRadius), std::invalid_argument);
}

TEST(GeneratorPuzzles, SameSeedGivesTheSameBytesAndAnotherSeedOtherBytes) {
  for (const PuzzleKind kind : bench::allPuzzleKinds()) {
    SCOPED_TRACE(bench::toString(kind));
    const std::string a = bench::generatePuzzle(puzzle(kind, 1));
    EXPECT_EQ(a, bench::generatePuzzle(puzzle(kind, 1)));
    EXPECT_NE(a, bench::generatePuzzle(puzzle(kind, 2)));
  }
}

TEST(GeneratorPuzzles, EveryKindAndSeedIsAdmissibleAndKeepsItsStructure) {
  for (const PuzzleKind kind : bench::allPuzzleKinds()) {
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      SCOPED_TRACE(testing::Message() << bench::toString(kind) << " seed " << seed);
      const cipher::Problem p = admitted(bench::generatePuzzle(puzzle(kind, seed)));
      const Eigen::Vector2d extent = p.workspace.max - p.workspace.min;
      EXPECT_GE(extent.minCoeff(), 3.5);
      EXPECT_LE(extent.maxCoeff(), 10.0);
      EXPECT_GE(p.robots.size(), 2u);
      EXPECT_LE(p.robots.size(), 8u);
      std::size_t parked = 0;
      for (const cipher::Robot& r : p.robots) {
        EXPECT_EQ(r.type->name, "unicycle_first_order_0_sphere");
        if (r.start == r.goal) ++parked;
      }
      switch (kind) {
        case PuzzleKind::CorridorAlcove:
          ASSERT_EQ(p.robots.size(), 2u);
          // They swap ends.
          EXPECT_LT((p.robots[0].startPosition() - p.robots[1].goalPosition()).norm(), 1e-9);
          EXPECT_EQ(p.workspace.obstacles.size(), 4u);
          break;
        case PuzzleKind::ParkedRobot:
          ASSERT_EQ(p.robots.size(), 2u);
          EXPECT_EQ(parked, 1u);
          break;
        case PuzzleKind::Window:
          EXPECT_EQ(p.robots.size(), 4u);
          EXPECT_EQ(p.workspace.obstacles.size(), 2u);
          break;
        case PuzzleKind::DoorSwap:
          EXPECT_EQ(p.robots.size() % 2, 0u);
          EXPECT_GE(p.robots.size(), 4u);
          break;
        case PuzzleKind::Roundabout: {
          EXPECT_GE(p.robots.size(), 4u);
          EXPECT_LE(p.robots.size(), 6u);
          // Each goal is the start mirrored through the centre.
          const Eigen::Vector2d centre = 0.5 * (p.workspace.min + p.workspace.max);
          for (const cipher::Robot& r : p.robots)
            EXPECT_LT((r.startPosition() + r.goalPosition() - 2.0 * centre).norm(), 1e-6);
          break;
        }
        case PuzzleKind::Forest:
          EXPECT_GE(p.robots.size(), 6u);
          EXPECT_EQ(extent, Eigen::Vector2d(10.0, 10.0));
          EXPECT_GE(p.workspace.obstacles.size(), 25u);
          break;
      }
      if (kind != PuzzleKind::ParkedRobot) {
        EXPECT_EQ(parked, 0u);
      }
    }
  }
}

TEST(GeneratorPuzzles, EveryKindIsSolvedByABaselineForSeedOne) {
  for (const PuzzleKind kind : bench::allPuzzleKinds()) {
    SCOPED_TRACE(bench::toString(kind));
    const cipher::Problem p = cipher::parseInstance(bench::generatePuzzle(puzzle(kind, 1)));
    // The composite planner for the two-robot corridors, the prioritized one elsewhere.
    cipher::PlanRequest request;
    request.planner = p.robots.size() <= 2 ? "coupled-rrt" : "decoupled-rrt";
    request.timeLimitS = 5.0;
    request.seed = 1;
    const cipher::Plan plan = cipher::runPlanner(p, request);
    ASSERT_EQ(plan.status, cipher::PlanStatus::Solved) << request.planner << ": " << plan.reason;
    const cipher::ValidationReport report = cipher::validatePlan(p, plan);
    EXPECT_TRUE(report.valid()) << (report.valid() ? "" : report.violations.front().message);
  }
}

}  // namespace
