// Plan files (FORMATS.md, "Plan (output)"): formatPlan / parsePlan round trips bit-exactly,
// writes exactly the documented keys, refuses bad plan files with a named InputError, and the
// Plan / Trajectory metrics match their definitions.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "cipher/io/plan_io.hpp"
#include "cipher/model/errors.hpp"
#include "cipher/model/plan.hpp"
#include "test_helpers.hpp"

namespace cipher {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::expectError;
using test::thrown;

const char* const kSource = "plan.yaml";

Eigen::VectorXd row(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

std::uint64_t bits(double v) {
  std::uint64_t out = 0;
  std::memcpy(&out, &v, sizeof v);
  return out;
}

void expectSameRows(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b,
                    const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].size(), b[k].size()) << what << "[" << k << "]";
    for (Eigen::Index i = 0; i < a[k].size(); ++i) {
      EXPECT_EQ(bits(a[k][i]), bits(b[k][i]))
          << what << "[" << k << "][" << i << "]: " << a[k][i] << " vs " << b[k][i];
    }
  }
}

void expectSameTrajectories(const Plan& a, const Plan& b) {
  ASSERT_EQ(a.result.size(), b.result.size());
  for (std::size_t r = 0; r < a.result.size(); ++r) {
    expectSameRows(a.result[r].states, b.result[r].states, "robot " + std::to_string(r) + " states");
    expectSameRows(a.result[r].actions, b.result[r].actions, "robot " + std::to_string(r) + " actions");
  }
}

/// The keys of the top-level mapping, in file order (lines that start in column 0).
std::vector<std::string> topLevelKeys(const std::string& text) {
  std::vector<std::string> keys;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    if (!line.empty() && line[0] != ' ' && line[0] != '-' && line[0] != '#') {
      keys.push_back(line.substr(0, line.find(':')));
    }
    begin = end + 1;
  }
  return keys;
}

void expectRefused(const std::string& yaml, InputErrorCode code, int robot, const std::string& field) {
  SCOPED_TRACE(yaml);
  expectError(thrown([&] { parsePlan(yaml, kSource); }), code, robot, field, kSource);
}

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("cipher_plan_io_" + std::to_string(::getpid()) + "_" +
                                         info->test_suite_name() + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

const double kAwkward[] = {0.1,
                           1.0 / 3.0,
                           1e-300,
                           -0.0,
                           0.0,
                           1.7976931348623157e308,
                           -1.7976931348623157e308,
                           123456789.12345678,
                           1e22,
                           6.02214076e23,
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::epsilon(),
                           -2.5e-8,
                           0.30000000000000004,
                           3.141592653589793,
                           -1.0 / 7.0};

/// A solved kinodynamic-looking plan: robot 0 with actions, robot 1 without, robot 2 shorter.
Plan awkwardPlan() {
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.planner = "cipher";
  plan.planningTimeS = 0.5;
  plan.dt = 0.1;
  Trajectory withActions;
  Trajectory statesOnly;
  const std::size_t n = std::size(kAwkward);
  for (std::size_t k = 0; k < n; ++k) {
    withActions.states.push_back(row({kAwkward[k], kAwkward[(k + 1) % n], kAwkward[(k + 2) % n]}));
    statesOnly.states.push_back(row({kAwkward[(k + 3) % n], kAwkward[k], kAwkward[(k + 5) % n]}));
    if (k + 1 < n) withActions.actions.push_back(row({kAwkward[(k + 7) % n], kAwkward[(k + 4) % n]}));
  }
  Trajectory shortOne;
  shortOne.states.push_back(row({1.0 / 3.0, -0.0, 0.1}));
  plan.result = {withActions, statesOnly, shortOne};
  return plan;
}

// ---------------------------------------------------------------------------------------------
// Round trips.

TEST(PlanIoRoundTrip, AwkwardDoublesAreBitExact) {
  const Plan plan = awkwardPlan();
  const std::string text = formatPlan(plan);
  Plan back;
  ASSERT_NO_THROW(back = parsePlan(text, kSource)) << text;
  EXPECT_EQ(back.status, PlanStatus::Solved);
  EXPECT_EQ(back.planner, "cipher");
  EXPECT_EQ(bits(back.dt), bits(plan.dt));
  EXPECT_TRUE(back.reason.empty());
  expectSameTrajectories(plan, back);
  // -0.0 keeps its sign.
  ASSERT_EQ(back.result.size(), 3u);
  EXPECT_TRUE(std::signbit(back.result[2].states[0][1]));
  // Formatting what was read gives the same text.
  EXPECT_EQ(formatPlan(back), text);
}

TEST(PlanIoRoundTrip, AwkwardDtIsBitExact) {
  for (double dt : {0.1, 1.0 / 3.0, 1.0 / 30.0, 1e-300, 0.05000000000000001, 12345.678901234567}) {
    Plan plan;
    plan.status = PlanStatus::Solved;
    plan.dt = dt;
    plan.result = {Trajectory{{row({0, 0, 0}), row({0.01, 0, 0})}, {}}};
    const Plan back = parsePlan(formatPlan(plan), kSource);
    EXPECT_EQ(bits(back.dt), bits(dt)) << dt;
  }
}

TEST(PlanIoRoundTrip, PlanningTimeIsBitExact) {
  // BUG (core/src/io/plan_io.cpp, formatPlan: `planning_time_s: {:.6f}`): plan_io.hpp promises
  // "Numbers are written in shortest round-trip form, so a plan read back is bit-identical", but
  // planning_time_s is written with six decimals. Input planningTimeS = 0.123456789 is read back
  // as 0.123457; 1e-7 is written as 0.000000 and read back as 0.
  for (double t : {0.42, 0.123456789, 1.0 / 3.0, 1e-7, 3600.000001234}) {
    Plan plan;
    plan.status = PlanStatus::Failed;
    plan.planningTimeS = t;
    const Plan back = parsePlan(formatPlan(plan), kSource);
    EXPECT_EQ(bits(back.planningTimeS), bits(t)) << t << " read back as " << back.planningTimeS;
  }
}

TEST(PlanIoRoundTrip, NonFiniteNumbersReadBack) {
  // Found by tests/fuzz/plan.cpp: parsePlan reads `.nan` and `.inf`, but formatPlan wrote them
  // as fmt's `nan` / `inf`, which parsePlan refuses ("'nan' is not a number"), so a plan with a
  // non-finite number (a planner bug the validator is there to report) could not be read back.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = nan;
  plan.planningTimeS = inf;
  plan.result = {Trajectory{{row({inf, -inf, nan})}, {row({nan, 1})}}};
  const std::string text = formatPlan(plan);
  Plan back;
  ASSERT_NO_THROW(back = parsePlan(text, kSource)) << text;
  EXPECT_TRUE(std::isnan(back.dt));
  EXPECT_EQ(back.planningTimeS, inf);
  ASSERT_EQ(back.result.size(), 1u);
  ASSERT_EQ(back.result[0].states.size(), 1u);
  EXPECT_EQ(back.result[0].states[0][0], inf);
  EXPECT_EQ(back.result[0].states[0][1], -inf);
  EXPECT_TRUE(std::isnan(back.result[0].states[0][2]));
  ASSERT_EQ(back.result[0].actions.size(), 1u);
  EXPECT_TRUE(std::isnan(back.result[0].actions[0][0]));
  EXPECT_EQ(formatPlan(back), text);
}

TEST(PlanIoRoundTrip, ActionsArePresentOnlyWhenGiven) {
  const Plan plan = awkwardPlan();
  const std::string text = formatPlan(plan);
  EXPECT_EQ(text.find("actions:"), text.rfind("actions:")) << "only robot 0 has actions:\n" << text;
  const Plan back = parsePlan(text, kSource);
  ASSERT_EQ(back.result.size(), 3u);
  EXPECT_EQ(back.result[0].actions.size(), back.result[0].states.size() - 1);
  EXPECT_TRUE(back.result[1].actions.empty());
  EXPECT_TRUE(back.result[2].actions.empty());

  Plan geometric;
  geometric.status = PlanStatus::Solved;
  geometric.result = {Trajectory{{row({0, 0, 0}), row({0.05, 0, 0})}, {}}};
  EXPECT_FALSE(contains(formatPlan(geometric), "actions")) << formatPlan(geometric);
}

TEST(PlanIoRoundTrip, EveryStatusRoundTrips) {
  for (PlanStatus s : {PlanStatus::Solved, PlanStatus::Failed, PlanStatus::Timeout, PlanStatus::Cancelled,
                       PlanStatus::InvalidRequest}) {
    Plan plan;
    plan.status = s;
    plan.result = {Trajectory{{row({1, 2, 3})}, {}}};
    if (s != PlanStatus::Solved) plan.reason = toString(s);
    const std::string text = formatPlan(plan);
    EXPECT_TRUE(contains(text, std::string("status: ") + toString(s) + "\n")) << text;
    EXPECT_EQ(parsePlan(text, kSource).status, s);
  }
}

// ---------------------------------------------------------------------------------------------
// The text.

TEST(PlanIoFormat, FailedPlanWritesStatusQuotedReasonAndEmptyResult) {
  Plan plan;
  plan.status = PlanStatus::Failed;
  plan.planner = "decoupled-rrt";
  plan.planningTimeS = 1.5;
  plan.dt = 0.1;
  plan.reason = "robot 3: no path: the planner said \"stuck\" at 'corner' \\ retry # not a comment";
  const std::string text = formatPlan(plan);
  EXPECT_TRUE(contains(text, "status: failed\n")) << text;
  EXPECT_TRUE(contains(text, "reason: \"")) << "reason is double-quoted:\n" << text;
  EXPECT_TRUE(contains(text, "result: []\n")) << text;
  EXPECT_EQ(topLevelKeys(text),
            (std::vector<std::string>{"status", "planner", "planning_time_s", "dt", "reason", "result"}))
      << text;

  Plan back;
  ASSERT_NO_THROW(back = parsePlan(text, kSource)) << text;
  EXPECT_EQ(back.status, PlanStatus::Failed);
  EXPECT_EQ(back.planner, "decoupled-rrt");
  EXPECT_EQ(back.reason, plan.reason);
  EXPECT_TRUE(back.result.empty());
}

TEST(PlanIoFormat, MultiLineReasonSurvives) {
  Plan plan;
  plan.status = PlanStatus::Timeout;
  plan.reason = "line one: a\nline two: \"b\"";
  const Plan back = parsePlan(formatPlan(plan), kSource);
  EXPECT_EQ(back.reason, plan.reason) << formatPlan(plan);
}

TEST(PlanIoFormat, PlannerNameWithYamlSpecialCharactersRoundTrips) {
  // BUG (core/src/io/plan_io.cpp, formatPlan: `planner: {}` is written unquoted): a planner name
  // such as "cipher: v2" produces "planner: cipher: v2", which parsePlan refuses as MalformedYaml
  // ("illegal map value"); "#1" (read as an empty value) and "[a]" (read as a list) are refused
  // as InvalidValue "expected a string". The reason field is quoted for exactly this; the
  // planner field is not.
  for (const char* name : {"cipher: v2", "#1", "[a]"}) {
    Plan plan;
    plan.status = PlanStatus::Failed;
    plan.planner = name;
    const std::string text = formatPlan(plan);
    try {
      EXPECT_EQ(parsePlan(text, kSource).planner, name) << text;
    } catch (const InputError& e) {
      ADD_FAILURE() << "'" << name << "' written as:\n" << text << "is refused: " << e.what();
    }
  }
}

TEST(PlanIoFormat, SolvedPlanHasExactlyTheDocumentedKeys) {
  const std::string text = formatPlan(awkwardPlan());
  EXPECT_EQ(topLevelKeys(text),
            (std::vector<std::string>{"status", "planner", "planning_time_s", "dt", "result"}))
      << text;
  EXPECT_TRUE(contains(text, "status: solved\n")) << text;
  EXPECT_TRUE(contains(text, "planner: cipher\n")) << text;
  EXPECT_TRUE(contains(text, "dt: 0.1\n")) << text;
}

TEST(PlanIoFormat, ReasonOnlyWhenNotEmpty) {
  Plan plan;
  plan.status = PlanStatus::Cancelled;
  plan.reason.clear();
  const std::string text = formatPlan(plan);
  EXPECT_EQ(topLevelKeys(text),
            (std::vector<std::string>{"status", "planner", "planning_time_s", "dt", "result"}))
      << text;
  EXPECT_FALSE(contains(text, "reason")) << text;
  EXPECT_TRUE(parsePlan(text, kSource).reason.empty());
}

TEST(PlanIoFormat, StatesAreListsOfFlowLists) {
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = 0.5;
  plan.result = {Trajectory{{row({1, 2, 0.5}), row({1.25, 2, 0.5})}, {row({0.5, 0})}}};
  const std::string text = formatPlan(plan);
  EXPECT_TRUE(contains(text, "states: [[1, 2, 0.5], [1.25, 2, 0.5]]")) << text;
  EXPECT_TRUE(contains(text, "actions: [[0.5, 0]]")) << text;
}

// ---------------------------------------------------------------------------------------------
// Bad plan files.

TEST(PlanIoParse, MissingStatus) {
  expectRefused("planner: x\ndt: 0.1\nresult: []\n", InputErrorCode::MissingField, -1, "status");
}

TEST(PlanIoParse, MissingDt) {
  expectRefused("status: failed\nplanner: x\nresult: []\n", InputErrorCode::MissingField, -1, "dt");
  expectRefused("status: solved\ndt:\nresult:\n  - states: [[0, 0, 0]]\n", InputErrorCode::MissingField, -1,
                "dt");
}

TEST(PlanIoParse, UnknownStatus) {
  const std::string yaml = "status: great\ndt: 0.1\nresult: []\n";
  expectRefused(yaml, InputErrorCode::InvalidValue, -1, "status");
  const auto e = thrown([&] { parsePlan(yaml, kSource); });
  ASSERT_TRUE(e.has_value());
  EXPECT_TRUE(contains(e->what(), "great")) << e->what();
  expectRefused("status: Solved\ndt: 0.1\nresult: []\n", InputErrorCode::InvalidValue, -1, "status");
}

TEST(PlanIoParse, SolvedPlanWithoutResult) {
  expectRefused("status: solved\ndt: 0.1\n", InputErrorCode::MissingField, -1, "result");
  expectRefused("status: solved\ndt: 0.1\nresult:\n", InputErrorCode::MissingField, -1, "result");
  // An unsolved plan may omit it.
  EXPECT_TRUE(parsePlan("status: failed\ndt: 0.1\n", kSource).result.empty());
}

TEST(PlanIoParse, NonNumericStateNamesTheRobot) {
  const std::string yaml =
      "status: solved\n"
      "dt: 0.1\n"
      "result:\n"
      "  - states: [[0, 0, 0], [0.05, 0, 0]]\n"
      "  - states: [[1, 1, 0], [1, x, 0]]\n";
  const auto e = thrown([&] { parsePlan(yaml, kSource); });
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->code(), InputErrorCode::InvalidValue) << e->what();
  EXPECT_EQ(e->robot(), 1) << e->what();
  EXPECT_EQ(e->field().rfind("states", 0), 0u) << e->field();
  EXPECT_EQ(e->file(), kSource);
  EXPECT_TRUE(contains(e->what(), "robot 1:")) << e->what();
  EXPECT_TRUE(contains(e->what(), "states")) << e->what();
}

TEST(PlanIoParse, BadResultStructure) {
  expectRefused("status: solved\ndt: 0.1\nresult: {a: 1}\n", InputErrorCode::InvalidValue, -1, "result");
  expectRefused("status: solved\ndt: 0.1\nresult:\n  - states: [[0, 0, 0]]\n  - nothing\n",
                InputErrorCode::InvalidValue, 1, "result");
  expectRefused("status: solved\ndt: 0.1\nresult:\n  - actions: [[0, 0]]\n", InputErrorCode::MissingField, 0,
                "states");
  expectRefused("status: solved\ndt: fast\nresult: []\n", InputErrorCode::InvalidValue, -1, "dt");
}

TEST(PlanIoParse, MalformedYamlAndNonMapping) {
  expectRefused("status: solved\ndt: [0.1\n", InputErrorCode::MalformedYaml, -1, "");
  expectRefused("- status\n- dt\n", InputErrorCode::MalformedYaml, -1, "");
}

// ---------------------------------------------------------------------------------------------
// Files.

TEST(PlanIoFile, MissingFile) {
  TempDir dir;
  const std::string path = (dir.path() / "missing_plan.yaml").string();
  expectError(thrown([&] { loadPlan(path); }), InputErrorCode::FileNotFound, -1, "", path);
}

TEST(PlanIoFile, WriteToAnUnwritablePathThrows) {
  TempDir dir;
  // A path below a regular file cannot be created, whoever runs the test.
  const fs::path notADirectory = dir.path() / "plain_file";
  std::ofstream(notADirectory) << "x";
  const std::string path = (notADirectory / "plan.yaml").string();
  const auto e = thrown([&] { writePlan(awkwardPlan(), path); });
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->file(), path) << e->what();
  EXPECT_TRUE(contains(e->what(), path)) << e->what();

  const std::string inMissingDir = (dir.path() / "no_such_dir" / "plan.yaml").string();
  EXPECT_THROW(writePlan(awkwardPlan(), inMissingDir), InputError);
}

TEST(PlanIoFile, WriteThenLoadRoundTrips) {
  TempDir dir;
  const std::string path = (dir.path() / "plan.yaml").string();
  const Plan plan = awkwardPlan();
  writePlan(plan, path);
  const Plan back = loadPlan(path);
  EXPECT_EQ(back.status, plan.status);
  EXPECT_EQ(back.planner, plan.planner);
  EXPECT_EQ(bits(back.dt), bits(plan.dt));
  expectSameTrajectories(plan, back);

  Plan failed;
  failed.status = PlanStatus::Failed;
  failed.planner = "coupled-rrt";
  failed.reason = "time limit: 10 s";
  writePlan(failed, path);  // overwrites
  const Plan failedBack = loadPlan(path);
  EXPECT_EQ(failedBack.status, PlanStatus::Failed);
  EXPECT_EQ(failedBack.reason, failed.reason);
  EXPECT_TRUE(failedBack.result.empty());
}

TEST(PlanIoFile, MalformedFileNamesTheFile) {
  TempDir dir;
  const std::string path = (dir.path() / "bad_plan.yaml").string();
  std::ofstream(path) << "status: solved\ndt: 0.1\nresult: [[\n";
  expectError(thrown([&] { loadPlan(path); }), InputErrorCode::MalformedYaml, -1, "", path);
}

// ---------------------------------------------------------------------------------------------
// Metrics on a hand-built plan.

/// dt = 0.5. Robot 0: (0,0) -> (1,0) -> (1,2), length 3. Robot 1 rests at (5,5). Robot 2:
/// (0,0) -> (3,4) -> (3,4) -> (0,0), length 10.
Plan handBuilt() {
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.dt = 0.5;
  plan.result = {Trajectory{{row({0, 0, 0}), row({1, 0, 0}), row({1, 2, 0})}, {}},
                 Trajectory{{row({5, 5, 0})}, {}},
                 Trajectory{{row({0, 0, 0}), row({3, 4, 0}), row({3, 4, 0}), row({0, 0, 0})}, {}}};
  return plan;
}

TEST(PlanMetrics, MakespanIsLongestTrajectoryTimesDt) {
  EXPECT_DOUBLE_EQ(handBuilt().makespan(), 1.5);
  Plan one;
  one.dt = 0.1;
  one.result = {Trajectory{{row({0, 0, 0})}, {}}};
  EXPECT_EQ(one.makespan(), 0.0);
  EXPECT_EQ(Plan{}.makespan(), 0.0);
}

TEST(PlanMetrics, SumOfCostsIsTotalPathLength) {
  const Plan plan = handBuilt();
  EXPECT_DOUBLE_EQ(plan.result[0].pathLength(), 3.0);
  EXPECT_DOUBLE_EQ(plan.result[1].pathLength(), 0.0);
  EXPECT_DOUBLE_EQ(plan.result[2].pathLength(), 10.0);
  EXPECT_DOUBLE_EQ(plan.sumOfCosts(), 13.0);
  EXPECT_EQ(Plan{}.sumOfCosts(), 0.0);
}

TEST(PlanMetrics, PositionAtInterpolatesBetweenSamples) {
  const Plan plan = handBuilt();
  const Trajectory& t = plan.result[0];
  constexpr double kTol = 1e-12;
  EXPECT_TRUE(t.positionAt(0.0, plan.dt).isApprox(Eigen::Vector2d(0, 0), kTol));
  EXPECT_NEAR((t.positionAt(0.25, plan.dt) - Eigen::Vector2d(0.5, 0)).norm(), 0.0, kTol);
  EXPECT_NEAR((t.positionAt(0.1, plan.dt) - Eigen::Vector2d(0.2, 0)).norm(), 0.0, kTol);
  EXPECT_NEAR((t.positionAt(0.5, plan.dt) - Eigen::Vector2d(1, 0)).norm(), 0.0, kTol);
  EXPECT_NEAR((t.positionAt(0.75, plan.dt) - Eigen::Vector2d(1, 1)).norm(), 0.0, kTol);
  EXPECT_NEAR((t.positionAt(0.9, plan.dt) - Eigen::Vector2d(1, 1.6)).norm(), 0.0, kTol);
  EXPECT_NEAR((t.positionAt(1.0, plan.dt) - Eigen::Vector2d(1, 2)).norm(), 0.0, kTol);

  const Trajectory& back = plan.result[2];
  EXPECT_NEAR((back.positionAt(0.6, plan.dt) - Eigen::Vector2d(3, 4)).norm(), 0.0, kTol) << "waiting";
  EXPECT_NEAR((back.positionAt(1.25, plan.dt) - Eigen::Vector2d(1.5, 2)).norm(), 0.0, kTol);
}

TEST(PlanMetrics, PositionAtRestsAfterTheEndAndBeforeTheStart) {
  const Plan plan = handBuilt();
  const Trajectory& t = plan.result[0];
  EXPECT_EQ(t.positionAt(1.0001, plan.dt), Eigen::Vector2d(1, 2));
  EXPECT_EQ(t.positionAt(100.0, plan.dt), Eigen::Vector2d(1, 2));
  EXPECT_EQ(t.positionAt(-1.0, plan.dt), Eigen::Vector2d(0, 0));
  for (double time : {0.0, 0.3, 7.0}) {
    EXPECT_EQ(plan.result[1].positionAt(time, plan.dt), Eigen::Vector2d(5, 5)) << time;
  }
}

TEST(PlanMetrics, MetricsSurviveTheFileRoundTrip) {
  const Plan plan = handBuilt();
  const Plan back = parsePlan(formatPlan(plan), kSource);
  EXPECT_EQ(back.makespan(), plan.makespan());
  EXPECT_EQ(back.sumOfCosts(), plan.sumOfCosts());
}

}  // namespace
}  // namespace cipher
