// Instance files (FORMATS.md, "Instance (input)"): every shared instance loads, every bad request
// is refused with an InputError naming the file, the robot and the field, and formatInstance()
// writes what loadInstance() reads back unchanged.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "cipher/io/instance_io.hpp"
#include "cipher/model/errors.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/model/robot_types.hpp"
#include "test_helpers.hpp"

namespace cipher {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::expectError;
using test::thrown;

const char* const kSource = "test.yaml";

// Two first-order robots (radius 0.4) in a 10 x 10 workspace with one 2 x 2 box at (5, 5), i.e.
// the box spans [4, 6] x [4, 6]. Every line a case edits occurs exactly once.
const char* const kBase =
    "environment:\n"
    "  min: [0, 0]\n"
    "  max: [10, 10]\n"
    "  obstacles:\n"
    "    - type: box\n"
    "      center: [5, 5]\n"
    "      size: [2, 2]\n"
    "robots:\n"
    "  - type: unicycle_first_order_0_sphere\n"
    "    start: [1, 1, 0]\n"
    "    goal: [9, 9, 0]\n"
    "  - type: unicycle_first_order_0_sphere\n"
    "    start: [9, 1, 0]\n"
    "    goal: [1, 9, 0]\n";

const char* const kRobot0Start = "    start: [1, 1, 0]\n";
const char* const kRobot0Goal = "    goal: [9, 9, 0]\n";
const char* const kRobot1Type = "  - type: unicycle_first_order_0_sphere\n    start: [9, 1, 0]\n";
const char* const kRobot1Start = "    start: [9, 1, 0]\n";
const char* const kRobot1Goal = "    goal: [1, 9, 0]\n";
const char* const kObstacleBlock =
    "  obstacles:\n"
    "    - type: box\n"
    "      center: [5, 5]\n"
    "      size: [2, 2]\n";

/// `text` with the single occurrence of `from` replaced by `to`.
std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the base text";
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' occurs twice";
  if (at == std::string::npos) return text;
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

std::string base(const std::string& from, const std::string& to) {
  return replaced(kBase, from, to);
}

/// parseInstance(yaml, "test.yaml") must throw exactly this error.
void expectRefused(const std::string& yaml, InputErrorCode code, int robot, const std::string& field,
                   const ProblemLimits& limits = {}) {
  SCOPED_TRACE(yaml);
  expectError(thrown([&] { parseInstance(yaml, kSource, limits); }), code, robot, field, kSource);
}

/// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("cipher_io_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path file = path_ / name;
    std::ofstream(file) << text;
    return file.string();
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::uint64_t bits(double v) {
  std::uint64_t out = 0;
  std::memcpy(&out, &v, sizeof v);
  return out;
}

void expectSameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    EXPECT_EQ(bits(a[i]), bits(b[i])) << what << "[" << i << "]: " << a[i] << " vs " << b[i];
  }
}

void expectSameProblem(const Problem& a, const Problem& b) {
  expectSameBits(a.workspace.min, b.workspace.min, "min");
  expectSameBits(a.workspace.max, b.workspace.max, "max");
  ASSERT_EQ(a.workspace.obstacles.size(), b.workspace.obstacles.size());
  for (std::size_t i = 0; i < a.workspace.obstacles.size(); ++i) {
    expectSameBits(a.workspace.obstacles[i].center, b.workspace.obstacles[i].center,
                   "obstacle " + std::to_string(i) + " center");
    expectSameBits(a.workspace.obstacles[i].size, b.workspace.obstacles[i].size,
                   "obstacle " + std::to_string(i) + " size");
  }
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].type, b.robots[i].type) << "robot " << i;
    expectSameBits(a.robots[i].start, b.robots[i].start, "robot " + std::to_string(i) + " start");
    expectSameBits(a.robots[i].goal, b.robots[i].goal, "robot " + std::to_string(i) + " goal");
  }
}

std::string instancesDir() {
  return CIPHER_INSTANCES_DIR;
}

/// The robot type every robot of a shared family uses, from the family's folder name.
std::string familyType(const std::string& family) {
  auto endsWith = [&](const std::string& suffix) {
    return family.size() >= suffix.size() &&
           family.compare(family.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (endsWith("_second")) return "unicycle_second_order_0";
  if (endsWith("_double")) return "double_integrator_0";
  if (endsWith("_car")) return "car_first_order_0";
  return "unicycle_first_order_0_sphere";
}

/// True if the file has a top-level `robots:` key (the family files that describe only an
/// environment have none).
bool hasRobotsKey(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("robots:", 0) == 0) return true;
  }
  return false;
}

// ---------------------------------------------------------------------------------------------
// Loading the shared instances.

TEST(InstanceLoad, BaseTextOfTheseTestsLoads) {
  const Problem p = parseInstance(kBase, kSource);
  EXPECT_EQ(p.workspace.min, Eigen::Vector2d(0, 0));
  EXPECT_EQ(p.workspace.max, Eigen::Vector2d(10, 10));
  ASSERT_EQ(p.workspace.obstacles.size(), 1u);
  EXPECT_EQ(p.workspace.obstacles[0].center, Eigen::Vector2d(5, 5));
  EXPECT_EQ(p.workspace.obstacles[0].size, Eigen::Vector2d(2, 2));
  ASSERT_EQ(p.robots.size(), 2u);
  EXPECT_EQ(p.robots[0].type, findRobotType("unicycle_first_order_0_sphere"));
  EXPECT_EQ(p.robots[1].start, Eigen::Vector3d(9, 1, 0));
  EXPECT_EQ(p.robots[1].goal, Eigen::Vector3d(1, 9, 0));
}

TEST(InstanceLoad, EverySharedInstanceLoadsUnlessTheFormatRefusesIt) {
  const fs::path root = instancesDir();
  ASSERT_TRUE(fs::is_directory(root)) << root;

  int total = 0;
  int loaded = 0;
  int environmentOnly = 0;
  int refusedSpecialCase = 0;
  std::map<std::string, int> loadedPerFamily;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".yaml") continue;
    ++total;
    const fs::path rel = fs::relative(entry.path(), root);
    const std::string path = entry.path().string();
    SCOPED_TRACE(rel.string());
    const std::string family = rel.begin()->string();

    if (rel == fs::path("examples") / "simple_1_robot.yaml") {
      // Declares unicycle_second_order_0 (four-number states) with a three-number start.
      expectError(thrown([&] { loadInstance(path); }), InputErrorCode::InvalidValue, 0, "start", path);
      ++refusedSpecialCase;
      continue;
    }
    if (!hasRobotsKey(entry.path())) {
      // The family-level files describe only the environment; `robots` is a required field.
      expectError(thrown([&] { loadInstance(path); }), InputErrorCode::MissingField, -1, "robots", path);
      ++environmentOnly;
      continue;
    }

    Problem problem;
    try {
      problem = loadInstance(path);
    } catch (const InputError& e) {
      ADD_FAILURE() << "refused: " << e.what();
      continue;
    }
    ++loaded;
    ++loadedPerFamily[family];

    // seeds/<robot count>/<seed>.yaml and examples/simple_<robot count>_robots.yaml.
    std::optional<std::size_t> expectedRobots;
    std::vector<std::string> parts;
    for (const auto& part : rel) parts.push_back(part.string());
    if (parts.size() == 4 && parts[1] == "seeds") expectedRobots = std::stoul(parts[2]);
    if (family == "examples") expectedRobots = std::stoul(parts.back().substr(std::string("simple_").size()));
    if (expectedRobots) {
      EXPECT_EQ(problem.robots.size(), *expectedRobots);
    } else {
      EXPECT_EQ(parts.size(), 2u) << "a file neither under seeds/ nor a family file";
      EXPECT_FALSE(problem.robots.empty());
    }

    const std::string typeName = family == "examples" ? "unicycle_first_order_0_sphere" : familyType(family);
    const RobotTypePtr type = findRobotType(typeName);
    ASSERT_NE(type, nullptr) << typeName;
    // The second-order files give [x, y, yaw, v]; the turn rate w is then zero.
    const int dim = typeName == "unicycle_second_order_0" ? 5 : typeName == "double_integrator_0" ? 4 : 3;
    EXPECT_EQ(type->stateDim, dim) << typeName;
    for (std::size_t i = 0; i < problem.robots.size(); ++i) {
      const Robot& r = problem.robots[i];
      EXPECT_EQ(r.type, type) << "robot " << i << " is " << (r.type ? r.type->name : "null");
      EXPECT_EQ(r.start.size(), dim) << "robot " << i;
      EXPECT_EQ(r.goal.size(), dim) << "robot " << i;
      if (dim == 5) {
        EXPECT_EQ(r.start[4], 0.0) << "robot " << i;
        EXPECT_EQ(r.goal[4], 0.0) << "robot " << i;
      }
    }
  }

  // 1712 files: 21 family files with only an environment, examples/simple_1_robot.yaml, and
  // 1690 loadable instances.
  EXPECT_EQ(total, 1712);
  EXPECT_EQ(environmentOnly, 21);
  EXPECT_EQ(refusedSpecialCase, 1);
  EXPECT_EQ(loaded, 1690);
  EXPECT_EQ(loadedPerFamily.size(), 23u);
  EXPECT_EQ(loadedPerFamily["open"], 100);
  EXPECT_EQ(loadedPerFamily["rooms"], 90);
  EXPECT_EQ(loadedPerFamily["boxes_70x70"], 21);
  EXPECT_EQ(loadedPerFamily["open_70x70_car"], 5);
  EXPECT_EQ(loadedPerFamily["examples"], 4);
  EXPECT_EQ(loadedPerFamily["rooms_70x70_second"], 80);
  EXPECT_EQ(loadedPerFamily["high_clutter_70x70_double"], 80);
}

TEST(InstanceLoad, SecondOrderExampleWithThreeNumberStartIsRefusedNamingRobotZeroStart) {
  const std::string path = instancesDir() + "/examples/simple_1_robot.yaml";
  const auto e = thrown([&] { loadInstance(path); });
  expectError(e, InputErrorCode::InvalidValue, 0, "start", path);
  ASSERT_TRUE(e.has_value());
  EXPECT_TRUE(contains(e->what(), "robot 0: field 'start'")) << e->what();
}

TEST(InstanceLoad, SharedSeedHasTheDocumentedContent) {
  const Problem p = loadInstance(instancesDir() + "/open_70x70_second/seeds/2/1.yaml");
  EXPECT_EQ(p.workspace.min, Eigen::Vector2d(0, 0));
  EXPECT_EQ(p.workspace.max, Eigen::Vector2d(70, 70));
  EXPECT_TRUE(p.workspace.obstacles.empty());
  ASSERT_EQ(p.robots.size(), 2u);
  EXPECT_EQ(p.robots[0].start[0], 35.81972307743938);
  EXPECT_EQ(p.robots[0].start[1], 66.23559551158772);
  EXPECT_EQ(p.robots[1].goal[0], 2.2404845002251736);
  EXPECT_EQ(p.robots[1].goal[1], 52.57884816032294);
}

TEST(InstanceLoad, KeysInAnyOrder) {
  const std::string yaml =
      "robots:\n"
      "  - goal: [9, 9, 0.5]\n"
      "    start: [1, 2, -0.5]\n"
      "    type: unicycle_first_order_0_sphere\n"
      "environment:\n"
      "  obstacles:\n"
      "    - size: [2, 3]\n"
      "      center: [5, 6]\n"
      "      type: box\n"
      "  max: [10, 20]\n"
      "  min: [-1, -2]\n";
  const Problem p = parseInstance(yaml, kSource);
  EXPECT_EQ(p.workspace.min, Eigen::Vector2d(-1, -2));
  EXPECT_EQ(p.workspace.max, Eigen::Vector2d(10, 20));
  ASSERT_EQ(p.workspace.obstacles.size(), 1u);
  EXPECT_EQ(p.workspace.obstacles[0].center, Eigen::Vector2d(5, 6));
  EXPECT_EQ(p.workspace.obstacles[0].size, Eigen::Vector2d(2, 3));
  ASSERT_EQ(p.robots.size(), 1u);
  EXPECT_EQ(p.robots[0].start, Eigen::Vector3d(1, 2, -0.5));
  EXPECT_EQ(p.robots[0].goal, Eigen::Vector3d(9, 9, 0.5));
}

TEST(InstanceLoad, EmptyObstacleListAndFlowStyleAreAccepted) {
  const Problem p = parseInstance(
      "{environment: {min: [0, 0], max: [5, 5], obstacles: []}, robots: [{type: "
      "unicycle_first_order_0_sphere, "
      "start: [1, 1, 0], goal: [4, 4, 3.14]}]}",
      kSource);
  EXPECT_TRUE(p.workspace.obstacles.empty());
  ASSERT_EQ(p.robots.size(), 1u);
  EXPECT_EQ(p.robots[0].goal[2], 3.14);
}

// ---------------------------------------------------------------------------------------------
// Files.

TEST(InstanceFile, LoadsFromATemporaryFile) {
  TempDir dir;
  const Problem p = loadInstance(dir.write("ok.yaml", kBase));
  EXPECT_EQ(p.robots.size(), 2u);
}

TEST(InstanceFile, MissingFile) {
  TempDir dir;
  const std::string path = (dir.path() / "does_not_exist.yaml").string();
  expectError(thrown([&] { loadInstance(path); }), InputErrorCode::FileNotFound, -1, "", path);
}

TEST(InstanceFile, DirectoryIsNotAnInstanceFile) {
  TempDir dir;
  const std::string path = dir.path().string();
  expectError(thrown([&] { loadInstance(path); }), InputErrorCode::FileNotFound, -1, "", path);
}

TEST(InstanceFile, MalformedFileNamesTheFileAndLine) {
  TempDir dir;
  const std::string path = dir.write("bad.yaml", "environment:\n  min: [0, 0]\n  max: [10, 10\nrobots: []\n");
  const auto e = thrown([&] { loadInstance(path); });
  expectError(e, InputErrorCode::MalformedYaml, -1, "", path);
  ASSERT_TRUE(e.has_value());
  EXPECT_TRUE(contains(e->what(), "line 4")) << e->what();
}

TEST(InstanceFile, SemanticErrorNamesTheFile) {
  TempDir dir;
  const std::string path = dir.write("in_obstacle.yaml", base(kRobot1Start, "    start: [5, 5, 0]\n"));
  expectError(thrown([&] { loadInstance(path); }), InputErrorCode::StartInObstacle, 1, "start", path);
}

// ---------------------------------------------------------------------------------------------
// Syntax and structure.

TEST(InstanceErrors, MalformedYamlReportsTheLine) {
  // Line 10 (robot 0's start) holds the broken flow sequence.
  const std::string yaml = base(kRobot0Start, "    start: [1, 1, 0}\n");
  const auto e = thrown([&] { parseInstance(yaml, kSource); });
  expectError(e, InputErrorCode::MalformedYaml, -1, "", kSource);
  ASSERT_TRUE(e.has_value());
  EXPECT_TRUE(contains(e->what(), "line 10")) << e->what();

  const auto indent = thrown([&] { parseInstance(base("  max: [10, 10]\n", " max: [10, 10]\n"), kSource); });
  expectError(indent, InputErrorCode::MalformedYaml, -1, "", kSource);
  ASSERT_TRUE(indent.has_value());
  EXPECT_TRUE(contains(indent->what(), "line 3")) << indent->what();
}

TEST(InstanceErrors, DocumentThatIsNotAMapping) {
  expectRefused("- environment\n- robots\n", InputErrorCode::MalformedYaml, -1, "");
  expectRefused("just a string\n", InputErrorCode::MalformedYaml, -1, "");
  expectRefused("", InputErrorCode::MalformedYaml, -1, "");
  expectRefused("42\n", InputErrorCode::MalformedYaml, -1, "");
}

TEST(InstanceErrors, MissingTopLevelAndEnvironmentFields) {
  const std::string robots = std::string(kBase).substr(std::string(kBase).find("robots:"));
  expectRefused(robots, InputErrorCode::MissingField, -1, "environment");
  expectRefused(base("  min: [0, 0]\n", ""), InputErrorCode::MissingField, -1, "environment.min");
  expectRefused(base("  max: [10, 10]\n", ""), InputErrorCode::MissingField, -1, "environment.max");
  expectRefused(base(kObstacleBlock, ""), InputErrorCode::MissingField, -1, "environment.obstacles");
  expectRefused(base(kObstacleBlock, "  obstacles:\n"), InputErrorCode::MissingField, -1,
                "environment.obstacles");
  const std::string env = std::string(kBase).substr(0, std::string(kBase).find("robots:"));
  expectRefused(env, InputErrorCode::MissingField, -1, "robots");
  expectRefused(env + "robots:\n", InputErrorCode::MissingField, -1, "robots");
}

TEST(InstanceErrors, MissingRobotFields) {
  expectRefused(base(kRobot1Type, "  - start: [9, 1, 0]\n"), InputErrorCode::MissingField, 1, "type");
  expectRefused(base(kRobot1Start, ""), InputErrorCode::MissingField, 1, "start");
  expectRefused(base(kRobot1Goal, ""), InputErrorCode::MissingField, 1, "goal");
  expectRefused(base(kRobot0Goal, ""), InputErrorCode::MissingField, 0, "goal");
  expectRefused(base(kRobot0Start, "    start:\n"), InputErrorCode::MissingField, 0, "start");
}

TEST(InstanceErrors, MissingObstacleFields) {
  expectRefused(base("      size: [2, 2]\n", ""), InputErrorCode::MissingField, -1,
                "environment.obstacles[0].size");
  expectRefused(base("      center: [5, 5]\n", ""), InputErrorCode::MissingField, -1,
                "environment.obstacles[0].center");
  expectRefused(base("    - type: box\n      center: [5, 5]\n", "    - center: [5, 5]\n"),
                InputErrorCode::MissingField, -1, "environment.obstacles[0].type");
}

TEST(InstanceErrors, WrongStructureIsAnInvalidValue) {
  expectRefused(base(kObstacleBlock, "  obstacles: {}\n"), InputErrorCode::InvalidValue, -1,
                "environment.obstacles");
  expectRefused(base("  - type: unicycle_first_order_0_sphere\n    start: [9, 1, 0]\n    goal: [1, 9, 0]\n",
                     "  - just a robot\n"),
                InputErrorCode::InvalidValue, 1, "robots");
  const std::string env = std::string(kBase).substr(0, std::string(kBase).find("robots:"));
  expectRefused(env + "robots: many\n", InputErrorCode::InvalidValue, -1, "robots");
  expectRefused(base(kRobot1Type, "  - type: [a, b]\n    start: [9, 1, 0]\n"), InputErrorCode::InvalidValue,
                1, "type");
}

TEST(InstanceErrors, WrongLengthVectors) {
  expectRefused(base(kRobot0Start, "    start: [1, 1]\n"), InputErrorCode::InvalidValue, 0, "start");
  expectRefused(base(kRobot1Goal, "    goal: [1, 9, 0, 0]\n"), InputErrorCode::InvalidValue, 1, "goal");
  expectRefused(base(kRobot1Start, "    start: []\n"), InputErrorCode::InvalidValue, 1, "start");
  expectRefused(base("  min: [0, 0]\n", "  min: [0, 0, 0]\n"), InputErrorCode::InvalidValue, -1,
                "environment.min");
  expectRefused(base("  max: [10, 10]\n", "  max: [10]\n"), InputErrorCode::InvalidValue, -1,
                "environment.max");
  expectRefused(base("      center: [5, 5]\n", "      center: [5]\n"), InputErrorCode::InvalidValue, -1,
                "environment.obstacles[0].center");
  expectRefused(base("      size: [2, 2]\n", "      size: [2, 2, 2]\n"), InputErrorCode::InvalidValue, -1,
                "environment.obstacles[0].size");
}

TEST(InstanceErrors, NonNumericValues) {
  expectRefused(base(kRobot0Start, "    start: [a, 1, 0]\n"), InputErrorCode::InvalidValue, 0, "start");
  expectRefused(base(kRobot1Goal, "    goal: [1, 9, 1.5x]\n"), InputErrorCode::InvalidValue, 1, "goal");
  expectRefused(base(kRobot1Goal, "    goal: [1, 9, true]\n"), InputErrorCode::InvalidValue, 1, "goal");
  expectRefused(base(kRobot1Goal, "    goal: [1, [9], 0]\n"), InputErrorCode::InvalidValue, 1, "goal");
  expectRefused(base(kRobot1Start, "    start: nine\n"), InputErrorCode::InvalidValue, 1, "start");
  expectRefused(base(kRobot1Start, "    start: {x: 9, y: 1, yaw: 0}\n"), InputErrorCode::InvalidValue, 1,
                "start");
  expectRefused(base("  min: [0, 0]\n", "  min: [zero, 0]\n"), InputErrorCode::InvalidValue, -1,
                "environment.min");
  expectRefused(base("      size: [2, 2]\n", "      size: [two, 2]\n"), InputErrorCode::InvalidValue, -1,
                "environment.obstacles[0].size");
  // A number too large for a double is refused (not clamped); either code is a fair name for it.
  const auto huge = thrown([&] { parseInstance(base(kRobot0Start, "    start: [1, 1e400, 0]\n"), kSource); });
  ASSERT_TRUE(huge.has_value());
  EXPECT_TRUE(huge->code() == InputErrorCode::InvalidValue || huge->code() == InputErrorCode::NonFiniteNumber)
      << huge->what();
  EXPECT_EQ(huge->robot(), 0);
  EXPECT_EQ(huge->field(), "start");

  const auto e = thrown([&] { parseInstance(base(kRobot0Start, "    start: [a, 1, 0]\n"), kSource); });
  ASSERT_TRUE(e.has_value());
  EXPECT_TRUE(contains(e->what(), "'a'")) << e->what();
}

TEST(InstanceErrors, NonFiniteNumbers) {
  expectRefused(base(kRobot0Start, "    start: [.nan, 1, 0]\n"), InputErrorCode::NonFiniteNumber, 0, "start");
  expectRefused(base(kRobot1Goal, "    goal: [1, .inf, 0]\n"), InputErrorCode::NonFiniteNumber, 1, "goal");
  expectRefused(base(kRobot1Start, "    start: [9, 1, -.inf]\n"), InputErrorCode::NonFiniteNumber, 1,
                "start");
  expectRefused(base(kRobot1Start, "    start: [9, 1, .NaN]\n"), InputErrorCode::NonFiniteNumber, 1, "start");
  expectRefused(base("  max: [10, 10]\n", "  max: [.inf, 10]\n"), InputErrorCode::NonFiniteNumber, -1,
                "environment.max");
  expectRefused(base("  min: [0, 0]\n", "  min: [0, -.inf]\n"), InputErrorCode::NonFiniteNumber, -1,
                "environment.min");
  expectRefused(base("      center: [5, 5]\n", "      center: [.nan, 5]\n"), InputErrorCode::NonFiniteNumber,
                -1, "environment.obstacles[0].center");
  expectRefused(base("      size: [2, 2]\n", "      size: [2, .inf]\n"), InputErrorCode::NonFiniteNumber, -1,
                "environment.obstacles[0].size");
}

TEST(InstanceErrors, UnknownRobotType) {
  const std::string yaml = base(kRobot1Type, "  - type: flying_saucer\n    start: [9, 1, 0]\n");
  expectRefused(yaml, InputErrorCode::UnknownRobotType, 1, "type");
  const auto e = thrown([&] { parseInstance(yaml, kSource); });
  ASSERT_TRUE(e.has_value());
  EXPECT_TRUE(contains(e->what(), "flying_saucer")) << e->what();
}

TEST(InstanceErrors, UnknownObstacleType) {
  const std::string yaml = base("    - type: box\n", "    - type: circle\n");
  // BUG (core/src/io/instance_io.cpp, parseRoot, the `type != "box"` branch): an unknown
  // obstacle type is reported as InvalidValue; the error taxonomy has InvalidObstacle for a bad
  // obstacle, which is what the brief asks for. Expected InvalidObstacle, actual InvalidValue.
  expectRefused(yaml, InputErrorCode::InvalidObstacle, -1, "environment.obstacles[0].type");
  const auto e = thrown([&] { parseInstance(yaml, kSource); });
  ASSERT_TRUE(e.has_value());
  EXPECT_TRUE(contains(e->what(), "circle")) << e->what();
}

TEST(InstanceErrors, ZeroOrNegativeObstacleSize) {
  expectRefused(base("      size: [2, 2]\n", "      size: [0, 2]\n"), InputErrorCode::InvalidObstacle, -1,
                "environment.obstacles[0].size");
  expectRefused(base("      size: [2, 2]\n", "      size: [2, -1]\n"), InputErrorCode::InvalidObstacle, -1,
                "environment.obstacles[0].size");
  // The second obstacle is named by its index.
  expectRefused(base(kObstacleBlock, std::string(kObstacleBlock) +
                                         "    - type: box\n      center: [8, 5]\n      size: [-1, -1]\n"),
                InputErrorCode::InvalidObstacle, -1, "environment.obstacles[1].size");
}

TEST(InstanceErrors, WorkspaceMinMustBeBelowMax) {
  expectRefused(base("  max: [10, 10]\n", "  max: [0, 10]\n"), InputErrorCode::InvalidWorkspace, -1,
                "environment.max");
  expectRefused(base("  max: [10, 10]\n", "  max: [10, -5]\n"), InputErrorCode::InvalidWorkspace, -1,
                "environment.max");
  expectRefused(base("  min: [0, 0]\n", "  min: [20, 20]\n"), InputErrorCode::InvalidWorkspace, -1,
                "environment.max");
}

TEST(InstanceErrors, NoRobots) {
  const std::string env = std::string(kBase).substr(0, std::string(kBase).find("robots:"));
  expectRefused(env + "robots: []\n", InputErrorCode::NoRobots, -1, "robots");
}

TEST(InstanceErrors, UnknownKeysAreRefusedNotIgnored) {
  // `radius: -1` in a robot was silently ignored: a misspelt or unsupported field must be named.
  expectRefused(base(kRobot0Start, "    start: [1, 1, 0]\n    radius: -1\n"), InputErrorCode::InvalidValue, 0,
                "radius");
  expectRefused(base("      size: [2, 2]\n", "      size: [2, 2]\n      height: 3\n"),
                InputErrorCode::InvalidValue, -1, "environment.obstacles[0].height");
  expectRefused(base("  max: [10, 10]\n", "  max: [10, 10]\n  resolution: 0.1\n"),
                InputErrorCode::InvalidValue, -1, "environment.resolution");
  expectRefused(std::string(kBase) + "name: extra\n", InputErrorCode::InvalidValue, -1, "name");
  expectRefused(std::string(kBase) + "robot_type: []\n", InputErrorCode::InvalidValue, -1, "robot_type");
  EXPECT_NO_THROW(parseInstance(std::string(kBase) + "robot_types: []\n", kSource));
}

TEST(InstanceErrors, TooManyRobots) {
  ProblemLimits limits;
  limits.maxRobots = 2;
  EXPECT_EQ(parseInstance(kBase, kSource, limits).robots.size(), 2u);
  const std::string three =
      std::string(kBase) +
      "  - type: unicycle_first_order_0_sphere\n    start: [1, 5, 0]\n    goal: [9, 5, 0]\n";
  EXPECT_EQ(parseInstance(three, kSource).robots.size(), 3u);
  expectRefused(three, InputErrorCode::TooManyRobots, -1, "robots", limits);
}

TEST(InstanceErrors, StartOrGoalOutsideTheWorkspace) {
  expectRefused(base(kRobot0Start, "    start: [-0.5, 1, 0]\n"), InputErrorCode::StartOutsideWorkspace, 0,
                "start");
  expectRefused(base(kRobot1Start, "    start: [9, 10.01, 0]\n"), InputErrorCode::StartOutsideWorkspace, 1,
                "start");
  expectRefused(base(kRobot1Goal, "    goal: [11, 9, 0]\n"), InputErrorCode::GoalOutsideWorkspace, 1, "goal");
  expectRefused(base(kRobot0Goal, "    goal: [9, -1e-9, 0]\n"), InputErrorCode::GoalOutsideWorkspace, 0,
                "goal");
  // The centre on the boundary is inside ("centre inside [min, max]").
  EXPECT_NO_THROW(parseInstance(base(kRobot1Start, "    start: [10, 0, 0]\n"), kSource));
}

TEST(InstanceErrors, StartOrGoalTouchingAnObstacle) {
  // Centre inside the box.
  expectRefused(base(kRobot1Start, "    start: [5, 5, 0]\n"), InputErrorCode::StartInObstacle, 1, "start");
  // Centre outside, disk (r = 0.4) overlapping a side.
  expectRefused(base(kRobot0Start, "    start: [6.3, 5, 0]\n"), InputErrorCode::StartInObstacle, 0, "start");
  expectRefused(base(kRobot1Goal, "    goal: [5, 3.7, 0]\n"), InputErrorCode::GoalInObstacle, 1, "goal");
  // The disk clips the corner (6, 6): distance 0.283 < 0.4, although |dx|, |dy| > 0.
  expectRefused(base(kRobot0Goal, "    goal: [6.2, 6.2, 0]\n"), InputErrorCode::GoalInObstacle, 0, "goal");
  expectRefused(base(kRobot1Start, "    start: [3.8, 3.8, 0]\n"), InputErrorCode::StartInObstacle, 1,
                "start");
  // Diagonal distance 0.424 > 0.4 from the corner: clear, although inside the box grown by r.
  EXPECT_NO_THROW(parseInstance(base(kRobot0Goal, "    goal: [6.3, 6.3, 0]\n"), kSource));
  EXPECT_NO_THROW(parseInstance(base(kRobot0Start, "    start: [6.5, 5, 0]\n"), kSource));
}

TEST(InstanceErrors, StartsOverlapNamesTheSecondRobot) {
  // Distance 0.7 < 0.4 + 0.4.
  expectRefused(base(kRobot1Start, "    start: [1.7, 1, 0]\n"), InputErrorCode::StartsOverlap, 1, "start");
  // Robots 0 and 2 overlap; robot 1 is elsewhere.
  const std::string three =
      std::string(kBase) +
      "  - type: unicycle_first_order_0_sphere\n    start: [1, 1.5, 0]\n    goal: [9, 5, 0]\n";
  const auto e = thrown([&] { parseInstance(three, kSource); });
  expectError(e, InputErrorCode::StartsOverlap, 2, "start", kSource);
  ASSERT_TRUE(e.has_value());
  EXPECT_TRUE(contains(e->what(), "robot 0")) << "names the robot it overlaps: " << e->what();
  // 0.9 apart is fine.
  EXPECT_NO_THROW(parseInstance(base(kRobot1Start, "    start: [1.9, 1, 0]\n"), kSource));
}

TEST(InstanceErrors, GoalsOverlapNamesTheSecondRobot) {
  expectRefused(base(kRobot1Goal, "    goal: [9, 9.5, 0]\n"), InputErrorCode::GoalsOverlap, 1, "goal");
  // Different radii: a double integrator (r = 0.1) next to a first-order robot (r = 0.4).
  const std::string mixed =
      std::string(kBase) +
      "  - type: double_integrator_0\n    start: [1, 5, 0, 0]\n    goal: [1.45, 9, 0, 0]\n";
  expectRefused(mixed, InputErrorCode::GoalsOverlap, 2, "goal");
  EXPECT_NO_THROW(
      parseInstance(std::string(kBase) +
                        "  - type: double_integrator_0\n    start: [1, 5, 0, 0]\n    goal: [1.55, 9, 0, 0]\n",
                    kSource));
}

// ---------------------------------------------------------------------------------------------
// Types only the kinodynamic planners plan.

TEST(InstanceKinodynamicTypes, SecondOrderRobotLoadsAsAKinodynamicOnlyType) {
  const std::string yaml =
      base(kRobot1Type + std::string("    goal: [1, 9, 0]\n"),
           "  - type: unicycle_second_order_0\n    start: [9, 1, 0, 0]\n    goal: [1, 9, 0, 0]\n");
  Problem p;
  ASSERT_NO_THROW(p = parseInstance(yaml, kSource));
  ASSERT_EQ(p.robots.size(), 2u);
  EXPECT_EQ(p.robots[1].type, findRobotType("unicycle_second_order_0"));
  EXPECT_EQ(p.robots[1].start.size(), 5);  // [x, y, yaw, v] and the omitted turn rate 0
  EXPECT_EQ(p.robots[1].goal.size(), 5);
  EXPECT_EQ(p.robots[1].start[4], 0.0);

  EXPECT_TRUE(p.robots[1].type->kinodynamicOnly());
}

TEST(InstanceErrors, SecondOrderStateOfWrongLengthNamesTheAcceptedLengths) {
  const std::string yaml =
      base(kRobot1Type + std::string("    goal: [1, 9, 0]\n"),
           "  - type: unicycle_second_order_0\n    start: [9, 1, 0]\n    goal: [1, 9, 0, 0]\n");
  const auto e = thrown([&] { parseInstance(yaml, kSource); });
  expectError(e, InputErrorCode::InvalidValue, 1, "start", kSource);
  ASSERT_TRUE(e.has_value());
  EXPECT_TRUE(contains(e->what(), "expected 4 to 5 numbers")) << e->what();
}

// ---------------------------------------------------------------------------------------------
// Custom robot types (robot_types).

// kBase with a robot_types list in front and robot 0 of type `type`.
std::string withTypes(const std::string& rows, const std::string& type = "amr_large") {
  return "robot_types:\n" + rows +
         replaced(kBase, "  - type: unicycle_first_order_0_sphere\n    start: [1, 1, 0]\n",
                  "  - type: " + type + "\n    start: [1, 1, 0]\n");
}

const char* const kAmrRow =
    "  - name: amr_large\n"
    "    like: unicycle_first_order_0_sphere\n"
    "    radius: 0.5\n"
    "    v_max: 1.2\n";

TEST(RobotTypeRows, ARowOverridesFootprintAndBoundsOfItsBuiltInType) {
  const Problem p = parseInstance(withTypes(kAmrRow), kSource);
  ASSERT_EQ(p.robotTypes.size(), 1u);
  const RobotType& t = *p.robots[0].type;
  EXPECT_EQ(t.name, "amr_large");
  EXPECT_EQ(t.like, "unicycle_first_order_0_sphere");
  EXPECT_DOUBLE_EQ(t.footprint.radius, 0.5);
  EXPECT_DOUBLE_EQ(t.maxSpeed, 1.2);
  EXPECT_DOUBLE_EQ(t.actionUpper[0], 1.2);
  EXPECT_DOUBLE_EQ(t.actionLower[0], -1.2);
  EXPECT_DOUBLE_EQ(t.actionUpper[1], 0.5);  // w_max not given: the built-in value
  EXPECT_TRUE(t.geometricSupported);
  EXPECT_EQ(p.robots[1].type, findRobotType("unicycle_first_order_0_sphere"));
}

TEST(RobotTypeRows, ABoxRowOfTheBoxUnicycleAndEveryFamilysKeys) {
  const std::string rows =
      "  - name: tugger\n    like: unicycle_first_order_0\n    size: [1.2, 0.7]\n    w_max: 0.8\n"
      "  - name: fast_di\n    like: double_integrator_0\n    radius: 0.3\n    v_max: 2\n    a_max: 1.5\n"
      "  - name: truck\n    like: car_first_order_with_1_trailers_0\n    size: [1.0, 0.5]\n"
      "    trailer_size: [1.5, 0.6]\n    hitch_length: 1.2\n    wheelbase: 0.8\n"
      "    steering_max: 0.6\n    v_reverse_max: 0\n    hitch_angle_max: 1.0\n"
      "  - name: slow_second\n    like: unicycle_second_order_0\n    a_max: 0.1\n    w_dot_max: 0.2\n";
  const Problem p = parseInstance(withTypes(rows, "tugger"), kSource);
  const RobotType& tugger = *p.robots[0].type;
  EXPECT_EQ(tugger.footprint.shape, FootprintShape::Box);
  EXPECT_DOUBLE_EQ(tugger.footprint.length, 1.2);
  EXPECT_DOUBLE_EQ(tugger.footprint.width, 0.7);
  EXPECT_DOUBLE_EQ(tugger.actionUpper[1], 0.8);
  EXPECT_TRUE(tugger.kinodynamicOnly());
  const std::vector<RobotTypePtr> types = makeRobotTypes(p.robotTypes);
  ASSERT_EQ(types.size(), 4u);
  EXPECT_DOUBLE_EQ(types[1]->stateUpper[2], 2.0);
  EXPECT_DOUBLE_EQ(types[1]->actionLower[1], -1.5);
  const RobotType& truck = *types[2];
  ASSERT_TRUE(truck.footprint.trailer.has_value());
  EXPECT_DOUBLE_EQ(truck.footprint.trailer->hitchLength, 1.2);
  EXPECT_DOUBLE_EQ(truck.footprint.trailer->width, 0.6);
  EXPECT_DOUBLE_EQ(truck.wheelbase, 0.8);
  EXPECT_DOUBLE_EQ(truck.actionLower[0], 0.0);
  EXPECT_DOUBLE_EQ(truck.actionUpper[1], 0.6);
  EXPECT_DOUBLE_EQ(truck.hitchAngleMax, 1.0);
  // The propagator uses the row's own wheelbase and hitch: yaw += v tan(s) / 0.8 dt.
  const Eigen::VectorXd next = truck.propagate(Eigen::Vector4d(0, 0, 0, 0), Eigen::Vector2d(0.5, 0.5), 0.1);
  EXPECT_NEAR(next[2], 0.5 * std::tan(0.5) / 0.8 * 0.1, 1e-15);
  EXPECT_DOUBLE_EQ(types[3]->actionUpper[0], 0.1);
  EXPECT_DOUBLE_EQ(types[3]->actionLower[1], -0.2);
}

TEST(RobotTypeRows, BadRowsNameTheRowAndTheField) {
  struct Case {
    std::string rows;
    std::string field;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"  - name: a\n    like: no_such_type\n", "robot_types[0].like", "unknown built-in type"},
      {"  - name: a\n    like: unicycle_first_order_0_sphere\n    radius: -0.4\n", "robot_types[0].radius",
       "out of range"},
      {"  - name: a\n    like: unicycle_first_order_0_sphere\n    radius: 0\n", "robot_types[0].radius",
       "out of range"},
      {"  - name: a\n    like: unicycle_first_order_0_sphere\n    v_max: 0\n", "robot_types[0].v_max",
       "out of range"},
      {"  - name: a\n    like: unicycle_first_order_0\n    size: [1, -2]\n", "robot_types[0].size",
       "out of range"},
      {"  - name: a\n    like: unicycle_first_order_0\n    size: 1\n", "robot_types[0].size",
       "expected 2 numbers"},
      {"  - name: a\n    like: unicycle_first_order_0_sphere\n    max_speed: 1\n", "robot_types[0].max_speed",
       "unknown key"},
      {"  - name: a\n    like: double_integrator_0\n    size: [1, 1]\n", "robot_types[0].size",
       "unknown key"},  // no heading: no box
      {"  - name: a\n    like: unicycle_first_order_0\n    hitch_length: 1\n", "robot_types[0].hitch_length",
       "unknown key"},
      {"  - name: a\n    like: unicycle_first_order_0\n    radius: 0.3\n    size: [1, 1]\n",
       "robot_types[0].size", "not both"},
      {"  - name: a\n    like: unicycle_first_order_0\n    radius: .nan\n", "robot_types[0].radius",
       "not a finite number"},
      {"  - name: unicycle_first_order_0\n    like: unicycle_first_order_0\n", "robot_types[0].name",
       "built-in"},
      {"  - name: single_integrator\n    like: unicycle_first_order_0\n", "robot_types[0].name", "built-in"},
      {"  - name: a\n    like: unicycle_first_order_0\n  - name: a\n    like: double_integrator_0\n",
       "robot_types[1].name", "already taken"},
      {"  - name: 'a b'\n    like: unicycle_first_order_0\n", "robot_types[0].name", "at most 64"},
      {"  - like: unicycle_first_order_0\n", "robot_types[0].name", ""},
      {"  - name: a\n", "robot_types[0].like", ""},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.rows);
    const auto e =
        thrown([&] { parseInstance(withTypes(c.rows, "unicycle_first_order_0_sphere"), kSource); });
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->field(), c.field) << e->what();
    EXPECT_EQ(e->robot(), -1);
    EXPECT_NE(std::string(e->what()).find(c.says), std::string::npos) << e->what();
    EXPECT_NE(std::string(e->what()).find(kSource), std::string::npos) << e->what();
  }
  // A robot naming a type no row defines.
  expectRefused(withTypes(kAmrRow, "amr_small"), InputErrorCode::UnknownRobotType, 0, "type");
  // The row's footprint counts at admission: a 0.5 m robot 0.45 m from the box is inside it.
  expectRefused(replaced(withTypes(kAmrRow), "    start: [1, 1, 0]\n", "    start: [3.55, 5, 0]\n"),
                InputErrorCode::StartInObstacle, 0, "start");
}

TEST(RobotTypeRows, RowsRoundTripThroughFormatInstance) {
  const Problem p =
      parseInstance(withTypes(std::string(kAmrRow) +
                              "  - name: tugger\n    like: unicycle_first_order\n    size: [1.2, 0.7]\n"),
                    kSource);
  const std::string text = formatInstance(p);
  EXPECT_TRUE(contains(text, "robot_types:")) << text;
  const Problem back = parseInstance(text, kSource);
  EXPECT_EQ(formatInstance(back), text);
  EXPECT_EQ(back.robots[0].type->name, "amr_large");
  EXPECT_DOUBLE_EQ(back.robots[0].type->footprint.radius, 0.5);
}

TEST(InstanceAdmission, BoxFootprintsAreCheckedExactlyNotByTheirBoundingDisk) {
  // A 0.5 x 0.25 box unicycle heading along x, 0.2 m from the box's side: its half length is 0.25
  // but its half width only 0.125, so parallel to the wall it is clear; across it, it touches.
  const std::string along =
      replaced(replaced(kBase, "  - type: unicycle_first_order_0_sphere\n    start: [1, 1, 0]\n",
                        "  - type: unicycle_first_order_0\n    start: [5, 3.8, 0]\n"),
               kRobot0Goal, "    goal: [9, 9, 0]\n");
  EXPECT_NO_THROW(parseInstance(along, kSource));
  expectRefused(replaced(along, "    start: [5, 3.8, 0]\n", "    start: [5, 3.8, 1.5707963]\n"),
                InputErrorCode::StartInObstacle, 0, "start");
  // Two boxes side by side 0.3 m apart (bounding disks 0.28 overlap): fine; 0.2 m apart: overlap.
  const std::string pair =
      replaced(along, kRobot1Type, "  - type: unicycle_first_order_0\n    start: [5, 3.5, 0]\n");
  EXPECT_NO_THROW(parseInstance(pair, kSource));
  expectRefused(replaced(pair, "    start: [5, 3.5, 0]\n", "    start: [5, 3.6, 0]\n"),
                InputErrorCode::StartsOverlap, 1, "start");
}

TEST(InstanceAdmission, ATrailerMustNotStartJackKnifedOrOutsideTheWorkspace) {
  const std::string car =
      replaced(replaced(kBase, "  - type: unicycle_first_order_0_sphere\n    start: [1, 1, 0]\n",
                        "  - type: car_first_order_with_1_trailers_0\n    start: [2, 1, 0, 0]\n"),
               kRobot0Goal, "    goal: [8, 8, 0, 0.5]\n");
  EXPECT_NO_THROW(parseInstance(car, kSource));
  expectRefused(replaced(car, "    start: [2, 1, 0, 0]\n", "    start: [2, 1, 0, 1.0]\n"),
                InputErrorCode::InvalidValue, 0, "start");
  expectRefused(replaced(car, "    goal: [8, 8, 0, 0.5]\n", "    goal: [8, 8, 0, 3.1]\n"),
                InputErrorCode::InvalidValue, 0, "goal");
  // The trailer's centre 0.5 m behind the hitch at x = 0.3: outside x >= 0.
  expectRefused(replaced(car, "    start: [2, 1, 0, 0]\n", "    start: [0.3, 1, 0, 0]\n"),
                InputErrorCode::StartOutsideWorkspace, 0, "start");
  // The trailer box reaching into the obstacle ([4, 6] x [4, 6]) while the car is clear of it.
  expectRefused(replaced(car, "    start: [2, 1, 0, 0]\n", "    start: [6.4, 5, 0, 0]\n"),
                InputErrorCode::StartInObstacle, 0, "start");
}

// ---------------------------------------------------------------------------------------------
// formatInstance.

TEST(InstanceFormat, SharedInstanceRoundTripsExactly) {
  for (const char* rel :
       {"rooms/seeds/8/1.yaml", "high_clutter_70x70/seeds/16/3.yaml", "boxes_70x70/boxes_70x70.yaml",
        "open_70x70_double/seeds/4/2.yaml", "open_70x70_car/seeds/2/5.yaml"}) {
    SCOPED_TRACE(rel);
    const Problem original = loadInstance(instancesDir() + "/" + rel);
    const std::string text = formatInstance(original);
    Problem back;
    ASSERT_NO_THROW(back = parseInstance(text, "formatted.yaml")) << text;
    expectSameProblem(original, back);
    EXPECT_EQ(formatInstance(back), text);
  }
}

TEST(InstanceFormat, AwkwardNumbersRoundTripBitExactly) {
  Problem p;
  p.workspace.min = Eigen::Vector2d(-0.1, -1.0 / 3.0);
  p.workspace.max = Eigen::Vector2d(1e6 + 0.1, 123456.789012345678);
  Box b;
  b.center = Eigen::Vector2d(100.0 / 7.0, 2.0 / 3.0 + 50.0);
  b.size = Eigen::Vector2d(1e-3, 0.30000000000000004);
  p.workspace.obstacles.push_back(b);
  Robot r0;
  r0.type = findRobotType("unicycle_first_order_0_sphere");
  r0.start = Eigen::Vector3d(0.1, 0.2, -0.0);
  r0.goal = Eigen::Vector3d(1.0 / 3.0, 99999.99999999999, 1e-300);
  Robot r1;
  r1.type = findRobotType("unicycle_second_order_0");
  r1.start = (Eigen::VectorXd(5) << 5.0 / 3.0, 7.1, 3.141592653589793, 5e-324, 0.1).finished();
  r1.goal = (Eigen::VectorXd(5) << 12345.678901234567, 3.3, -2.5e-8, -0.0, -0.2).finished();
  p.robots = {r0, r1};
  ASSERT_NO_THROW(checkProblem(p));

  const std::string text = formatInstance(p);
  Problem back;
  ASSERT_NO_THROW(back = parseInstance(text, "formatted.yaml")) << text;
  expectSameProblem(p, back);
}

TEST(InstanceFormat, EmptyObstaclesAreWrittenAsAnEmptyList) {
  const Problem p = parseInstance(base(kObstacleBlock, "  obstacles: []\n"), kSource);
  const std::string text = formatInstance(p);
  EXPECT_TRUE(contains(text, "obstacles: []")) << text;
  expectSameProblem(p, parseInstance(text, kSource));
}

}  // namespace
}  // namespace cipher
