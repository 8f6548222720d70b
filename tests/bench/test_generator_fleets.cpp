// The instance generator's fleets (bench/README.md, "Fleets"): every fleet's files parse, carry
// the right robot types and state sizes, keep their starts and goals clear for the fleet's
// largest footprint, and the same options give the same bytes; the default fleet still writes
// the files it wrote before fleets existed (golden files in tests/bench/data/).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "cipher/io/instance_io.hpp"
#include "cipher/model/problem.hpp"
#include "generator.hpp"
#include "generator_test_support.hpp"

namespace {

using bench::Fleet;
using bench::GeneratorOptions;
using bench::InstanceKind;

constexpr double kMargin = 0.1;  // the generator's clearance margin (bench/README.md)
constexpr double kPi = 3.14159265358979323846;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

GeneratorOptions options(Fleet fleet, InstanceKind kind = InstanceKind::MediumClutter, int size = 30,
                         int robots = 6, std::uint64_t seed = 3) {
  GeneratorOptions o;
  o.kind = kind;
  o.size = size;
  o.robots = robots;
  o.seed = seed;
  o.fleet = fleet;
  return o;
}

using bench::test::clearance;

TEST(GeneratorFleets, NamesRoundTripAndUnknownNamesAreRefused) {
  EXPECT_EQ(bench::allFleets().size(), 12u);
  std::set<std::string> names;
  for (const Fleet fleet : bench::allFleets()) {
    Fleet parsed{};
    ASSERT_TRUE(bench::parseFleet(bench::toString(fleet), parsed)) << bench::toString(fleet);
    EXPECT_EQ(parsed, fleet);
    names.insert(bench::toString(fleet));
  }
  EXPECT_EQ(names.size(), bench::allFleets().size());
  Fleet out{};
  EXPECT_FALSE(bench::parseFleet("trailers", out));
  EXPECT_FALSE(bench::parseFleet("", out));
  EXPECT_FALSE(bench::parseFleet("Sphere", out));
}

TEST(GeneratorFleets, EveryFleetParsesWithItsTypesStateSizesAndClearance) {
  for (const Fleet fleet : bench::allFleets()) {
    SCOPED_TRACE(bench::toString(fleet));
    const bench::FleetSpec spec = bench::fleetSpec(fleet);
    const double radius = bench::fleetRadius(spec);
    const std::string text = bench::generateInstance(options(fleet));
    const cipher::Problem p = cipher::parseInstance(text, "<fleet>");
    EXPECT_NO_THROW(cipher::checkProblem(p));
    ASSERT_EQ(p.robots.size(), 6u);
    EXPECT_EQ(p.robotTypes.size(), spec.rows.size());
    EXPECT_EQ(text.rfind("robot_types:", 0) == 0, !spec.rows.empty());
    const std::set<std::string> allowed(spec.types.begin(), spec.types.end());
    for (std::size_t i = 0; i < p.robots.size(); ++i) {
      SCOPED_TRACE(i);
      const cipher::Robot& r = p.robots[i];
      EXPECT_EQ(allowed.count(r.type->name), 1u) << r.type->name;
      ASSERT_EQ(r.start.size(), r.type->stateDim);
      ASSERT_EQ(r.goal.size(), r.type->stateDim);
      for (const Eigen::VectorXd* state : {&r.start, &r.goal}) {
        for (int k = 2; k < r.type->stateDim; ++k) {
          if (k == r.type->yawIndex) {
            EXPECT_GE((*state)[k], -kPi);
            EXPECT_LE((*state)[k], kPi);
          } else if (r.type->footprint.trailer && k == r.type->footprint.trailer->yawIndex) {
            EXPECT_EQ((*state)[k], (*state)[r.type->yawIndex]) << "trailer_yaw equals yaw";
          } else {
            EXPECT_EQ((*state)[k], 0.0) << "velocity component " << k;
          }
        }
        EXPECT_GE(clearance(p.workspace, state->head<2>()), radius + kMargin - 1e-9);
      }
      for (std::size_t j = 0; j < i; ++j) {
        EXPECT_GE((r.startPosition() - p.robots[j].startPosition()).norm(), 2.0 * radius + kMargin - 1e-9);
        EXPECT_GE((r.goalPosition() - p.robots[j].goalPosition()).norm(), 2.0 * radius + kMargin - 1e-9);
      }
    }
  }
}

TEST(GeneratorFleets, SingleTypeFleetsUseTheirType) {
  const std::map<Fleet, std::string> expected = {
      {Fleet::Sphere, "unicycle_first_order_0_sphere"},
      {Fleet::BoxUnicycle, "unicycle_first_order_0"},
      {Fleet::Car, "car_first_order_0"},
      {Fleet::SecondOrder, "unicycle_second_order_0"},
      {Fleet::DoubleIntegrator, "double_integrator_0"},
      {Fleet::SingleIntegrator, "single_integrator_0"},
      {Fleet::LargeDisk, "large_disk"},
      {Fleet::SmallDisk, "small_disk"},
      {Fleet::Fast, "fast_disk"},
      {Fleet::Tugger, "tugger"},
      {Fleet::Trailer, "car_first_order_with_1_trailers_0"},
  };
  const std::map<Fleet, int> stateSize = {{Fleet::SecondOrder, 5},
                                          {Fleet::DoubleIntegrator, 4},
                                          {Fleet::SingleIntegrator, 2},
                                          {Fleet::Trailer, 4}};
  for (const auto& [fleet, type] : expected) {
    SCOPED_TRACE(bench::toString(fleet));
    const cipher::Problem p = cipher::parseInstance(bench::generateInstance(options(fleet)), "<fleet>");
    for (const cipher::Robot& r : p.robots) {
      EXPECT_EQ(r.type->name, type);
      const auto it = stateSize.find(fleet);
      EXPECT_EQ(r.start.size(), it == stateSize.end() ? 3 : it->second);
    }
  }
}

TEST(GeneratorFleets, CustomRowsCarryTheirOverrides) {
  const auto typeOf = [](Fleet fleet) {
    const cipher::Problem p = cipher::parseInstance(bench::generateInstance(options(fleet)), "<fleet>");
    EXPECT_EQ(p.robotTypes.size(), 1u);
    return p.robots.at(0).type;
  };
  const cipher::RobotTypePtr large = typeOf(Fleet::LargeDisk);
  EXPECT_EQ(large->like, "unicycle_first_order_0_sphere");
  EXPECT_EQ(large->footprint.shape, cipher::FootprintShape::Disk);
  EXPECT_DOUBLE_EQ(large->footprint.radius, 1.0);
  const cipher::RobotTypePtr small = typeOf(Fleet::SmallDisk);
  EXPECT_DOUBLE_EQ(small->footprint.radius, 0.1);
  const cipher::RobotTypePtr fast = typeOf(Fleet::Fast);
  EXPECT_DOUBLE_EQ(fast->footprint.radius, 0.4);
  EXPECT_DOUBLE_EQ(fast->maxSpeed, 1.5);
  EXPECT_DOUBLE_EQ(fast->actionUpper.at(0), 1.5);
  EXPECT_DOUBLE_EQ(fast->actionUpper.at(1), 1.5);
  const cipher::RobotTypePtr tugger = typeOf(Fleet::Tugger);
  EXPECT_EQ(tugger->like, "unicycle_first_order_0");
  EXPECT_EQ(tugger->footprint.shape, cipher::FootprintShape::Box);
  EXPECT_DOUBLE_EQ(tugger->footprint.length, 1.2);
  EXPECT_DOUBLE_EQ(tugger->footprint.width, 0.7);
}

TEST(GeneratorFleets, ClearanceRadiusIsTheFleetsLargestFootprint) {
  EXPECT_DOUBLE_EQ(bench::fleetRadius(bench::fleetSpec(Fleet::Sphere)), 0.4);
  EXPECT_DOUBLE_EQ(bench::fleetRadius(bench::fleetSpec(Fleet::LargeDisk)), 1.0);
  EXPECT_DOUBLE_EQ(bench::fleetRadius(bench::fleetSpec(Fleet::SmallDisk)), 0.1);
  EXPECT_DOUBLE_EQ(bench::fleetRadius(bench::fleetSpec(Fleet::Tugger)), std::hypot(0.6, 0.35));
  EXPECT_DOUBLE_EQ(bench::fleetRadius(bench::fleetSpec(Fleet::BoxUnicycle)), std::hypot(0.25, 0.125));
  // The trailer's far corners: hitch 0.5 m plus half its 0.3 m length behind the car's position,
  // half its 0.25 m width aside (about 0.66 m, more than the car's own 0.28 m).
  EXPECT_DOUBLE_EQ(bench::fleetRadius(bench::fleetSpec(Fleet::Trailer)), std::hypot(0.5 + 0.15, 0.125));
  // The mix includes the 0.4 disk, its largest footprint.
  EXPECT_DOUBLE_EQ(bench::fleetRadius(bench::fleetSpec(Fleet::Hetero)), 0.4);
}

TEST(GeneratorFleets, TrailersStartAndEndStraightInsideAndClear) {
  // Many trailers in the tightest kinds: at every start and goal the trailer is straight behind
  // the car (trailer_yaw = yaw, far from jack-knifed), its centre lies in the workspace, and its
  // whole box keeps clear of every box and border (the centre's clearance exceeds the box's half
  // diagonal). The generator keeps the hitch R + margin clear, which implies both.
  const double halfDiagonal = 0.5 * std::hypot(0.3, 0.25);
  for (const InstanceKind kind :
       {InstanceKind::Rooms, InstanceKind::MediumClutter, InstanceKind::HighClutter}) {
    SCOPED_TRACE(bench::toString(kind));
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const std::string text = bench::generateInstance(options(Fleet::Trailer, kind, 30, 16, seed));
      const cipher::Problem p = cipher::parseInstance(text, "<trailer>");
      EXPECT_NO_THROW(cipher::checkProblem(p));
      ASSERT_EQ(p.robots.size(), 16u);
      EXPECT_TRUE(p.robotTypes.empty());
      for (const cipher::Robot& r : p.robots) {
        ASSERT_TRUE(r.type->footprint.trailer.has_value());
        const cipher::Trailer& trailer = *r.type->footprint.trailer;
        for (const Eigen::VectorXd* state : {&r.start, &r.goal}) {
          ASSERT_EQ(state->size(), 4);
          EXPECT_EQ((*state)[trailer.yawIndex], (*state)[r.type->yawIndex]);
          const double yaw = (*state)[trailer.yawIndex];
          const Eigen::Vector2d centre =
              state->head<2>() - trailer.hitchLength * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
          EXPECT_GE(clearance(p.workspace, centre), halfDiagonal) << centre.transpose();
        }
      }
    }
  }
}

TEST(GeneratorFleets, HeteroTakesEveryTypeInTurnInASeededOrder) {
  const bench::FleetSpec spec = bench::fleetSpec(Fleet::Hetero);
  ASSERT_EQ(spec.types.size(), 6u);
  std::set<std::vector<std::string>> orders;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const cipher::Problem p = cipher::parseInstance(
        bench::generateInstance(options(Fleet::Hetero, InstanceKind::Open, 30, 12, seed)), "<hetero>");
    ASSERT_EQ(p.robots.size(), 12u);
    std::map<std::string, int> counts;
    std::vector<std::string> order;
    for (std::size_t i = 0; i < p.robots.size(); ++i) {
      ++counts[p.robots[i].type->name];
      if (i < 6) order.push_back(p.robots[i].type->name);
      // Round robin: robot i + 6 has robot i's type.
      if (i >= 6) {
        EXPECT_EQ(p.robots[i].type->name, p.robots[i - 6].type->name);
      }
    }
    EXPECT_EQ(counts.size(), 6u);
    for (const auto& [name, n] : counts) EXPECT_EQ(n, 2) << name;
    orders.insert(order);
  }
  EXPECT_GT(orders.size(), 1u) << "the order should depend on the seed";
}

TEST(GeneratorFleets, SameOptionsSameBytesOtherSeedOrFleetOtherBytes) {
  for (const Fleet fleet : bench::allFleets()) {
    SCOPED_TRACE(bench::toString(fleet));
    const std::string a = bench::generateInstance(options(fleet, InstanceKind::Rooms, 20, 5, 7));
    const std::string b = bench::generateInstance(options(fleet, InstanceKind::Rooms, 20, 5, 7));
    const std::string c = bench::generateInstance(options(fleet, InstanceKind::Rooms, 20, 5, 8));
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
  }
  // A non-default fleet draws from its own stream, not the default one's positions.
  const cipher::Problem sphere = cipher::parseInstance(
      bench::generateInstance(options(Fleet::Sphere, InstanceKind::Open, 20, 3, 1)), "<sphere>");
  const cipher::Problem fast = cipher::parseInstance(
      bench::generateInstance(options(Fleet::Fast, InstanceKind::Open, 20, 3, 1)), "<fast>");
  EXPECT_NE(sphere.robots[0].start.head<2>(), fast.robots[0].start.head<2>());
}

TEST(GeneratorFleets, DefaultFleetWritesTheBytesItWroteBeforeFleets) {
  // Written by cipher-bench at aa69c4c (before fleets): `generate --kind rooms --size 20
  // --robots 4 --seed 2` and `--kind medium_clutter --size 30 --robots 6 --seed 5`.
  const std::string dir = CIPHER_BENCH_TEST_DATA_DIR;
  GeneratorOptions rooms = options(Fleet::Sphere, InstanceKind::Rooms, 20, 4, 2);
  EXPECT_EQ(bench::generateInstance(rooms), readFile(dir + "/sphere_rooms_20x20_4_seed2.yaml"));
  GeneratorOptions clutter;  // the default fleet without naming it
  clutter.kind = InstanceKind::MediumClutter;
  clutter.size = 30;
  clutter.robots = 6;
  clutter.seed = 5;
  EXPECT_EQ(bench::generateInstance(clutter), readFile(dir + "/sphere_medium_clutter_30x30_6_seed5.yaml"));
}

TEST(GeneratorFleets, TooManyLargeDisksIsAGenerationError) {
  GeneratorOptions o = options(Fleet::LargeDisk, InstanceKind::Open, 5, 20, 1);
  o.maxAttempts = 2;
  EXPECT_THROW(bench::generateInstance(o), bench::GenerationError);
}

}  // namespace
