#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "cipher/model/plan.hpp"
#include "cipher/model/problem.hpp"
#include "cipher/model/robot_types.hpp"
#include "cipher/render/svg.hpp"

namespace cipher {
namespace {

Eigen::VectorXd pose(double x, double y, double yaw = 0.0) {
  Eigen::VectorXd s(3);
  s << x, y, yaw;
  return s;
}

Box box(double cx, double cy, double w, double h) {
  Box b;
  b.center = Eigen::Vector2d(cx, cy);
  b.size = Eigen::Vector2d(w, h);
  return b;
}

RobotTypePtr diskType() {
  const RobotTypePtr type = findRobotType("unicycle_first_order_0_sphere");
  EXPECT_NE(type, nullptr);
  return type;
}

/// A 20 x 10 workspace, three obstacles, four disk robots.
Problem fourRobotProblem() {
  Problem p;
  p.workspace.min = Eigen::Vector2d(0.0, 0.0);
  p.workspace.max = Eigen::Vector2d(20.0, 10.0);
  p.workspace.obstacles = {box(10, 5, 2, 4), box(4, 8, 1, 1), box(16, 2, 3, 1)};
  const RobotTypePtr type = diskType();
  const double starts[4][2] = {{1, 1}, {1, 9}, {19, 1}, {19, 9}};
  const double goals[4][2] = {{18, 8}, {18, 2}, {2, 8}, {2, 2}};
  for (int i = 0; i < 4; ++i) {
    Robot r;
    r.type = type;
    r.start = pose(starts[i][0], starts[i][1]);
    r.goal = pose(goals[i][0], goals[i][1], 1.0);
    p.robots.push_back(r);
  }
  return p;
}

/// Straight-line trajectories from start to goal with `steps[i]` steps for robot i.
Plan straightPlan(const Problem& problem, const std::vector<int>& steps, double dt = 0.1) {
  Plan plan;
  plan.status = PlanStatus::Solved;
  plan.planner = "test_planner";
  plan.dt = dt;
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    Trajectory t;
    const Eigen::VectorXd& a = problem.robots[i].start;
    const Eigen::VectorXd& b = problem.robots[i].goal;
    for (int k = 0; k <= steps[i]; ++k) {
      const double f = static_cast<double>(k) / steps[i];
      t.states.push_back((1.0 - f) * a + f * b);
    }
    plan.result.push_back(t);
  }
  return plan;
}

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + needle.size()))
    ++n;
  return n;
}

/// Every element (opening tag) that contains `needle`, as the tag text.
std::vector<std::string> tagsWith(const std::string& svg, const std::string& needle) {
  std::vector<std::string> tags;
  for (auto pos = svg.find(needle); pos != std::string::npos; pos = svg.find(needle, pos + 1)) {
    const auto open = svg.rfind('<', pos);
    const auto close = svg.find('>', pos);
    tags.push_back(svg.substr(open, close - open + 1));
  }
  return tags;
}

/// The value of attribute `name` in a tag, empty when absent.
std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto pos = tag.find(key);
  if (pos == std::string::npos) return {};
  const auto start = pos + key.size();
  return tag.substr(start, tag.find('"', start) - start);
}

std::vector<double> splitNumbers(const std::string& text, char sep) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto end = std::min(text.find(sep, start), text.size());
    values.push_back(std::stod(text.substr(start, end - start)));
    start = end + 1;
  }
  return values;
}

/// A small well-formedness check: tags balance, the root is one <svg> element, attribute values
/// are quoted, no stray '&' and nothing but whitespace outside the root.
::testing::AssertionResult wellFormed(const std::string& svg) {
  std::vector<std::string> stack;
  std::size_t pos = 0;
  bool rootClosed = false;
  while (pos < svg.size()) {
    if (svg[pos] == '&') {
      const auto semi = svg.find(';', pos);
      if (semi == std::string::npos || semi - pos > 6)
        return ::testing::AssertionFailure() << "stray & at " << pos;
    }
    if (svg[pos] != '<') {
      if (stack.empty() && !std::isspace(static_cast<unsigned char>(svg[pos])))
        return ::testing::AssertionFailure() << "text outside the root at " << pos;
      ++pos;
      continue;
    }
    if (rootClosed) return ::testing::AssertionFailure() << "element after the root at " << pos;
    const auto end = svg.find('>', pos);
    if (end == std::string::npos) return ::testing::AssertionFailure() << "unterminated tag at " << pos;
    const std::string tag = svg.substr(pos + 1, end - pos - 1);
    if (count(tag, "\"") % 2 != 0) return ::testing::AssertionFailure() << "unbalanced quotes: " << tag;
    if (tag.empty()) return ::testing::AssertionFailure() << "empty tag at " << pos;
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name)
        return ::testing::AssertionFailure() << "mismatched </" << name << "> at " << pos;
      stack.pop_back();
      if (stack.empty()) rootClosed = true;
    } else {
      const std::string name = tag.substr(0, tag.find_first_of(" \n/"));
      if (stack.empty() && name != "svg") return ::testing::AssertionFailure() << "root is <" << name << ">";
      if (tag.back() != '/') stack.push_back(name);
    }
    pos = end + 1;
  }
  if (!stack.empty()) return ::testing::AssertionFailure() << "<" << stack.back() << "> never closed";
  if (!rootClosed) return ::testing::AssertionFailure() << "no root element";
  return ::testing::AssertionSuccess();
}

double rootNumber(const std::string& svg, const std::string& name) {
  return std::stod(attribute(svg.substr(0, svg.find('>') + 1), name));
}

TEST(RenderSvg, SceneWithoutPlanDrawsWorkspaceObstaclesStartsAndGoals) {
  const Problem problem = fourRobotProblem();
  const std::string svg = renderSvg(problem, nullptr);

  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  ASSERT_GE(svg.size(), 6u);
  EXPECT_EQ(svg.substr(svg.size() - 6), "</svg>");
  EXPECT_TRUE(wellFormed(svg));
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find("viewBox=\"0 0 "), std::string::npos);

  EXPECT_EQ(count(svg, "class=\"workspace\""), 1u);
  EXPECT_EQ(count(svg, "class=\"obstacle\""), 3u);
  EXPECT_EQ(count(svg, "class=\"start\""), 4u);
  EXPECT_EQ(count(svg, "class=\"goal\""), 4u);
  EXPECT_EQ(count(svg, "class=\"start-label\""), 4u);
  // One start and one goal per robot index.
  for (int i = 0; i < 4; ++i) {
    const std::string id = "data-robot=\"" + std::to_string(i) + "\"";
    EXPECT_EQ(count(svg, "class=\"start\" " + id), 1u) << i;
    EXPECT_EQ(count(svg, "class=\"goal\" " + id), 1u) << i;
  }
  // Goals are dashed outlines, starts solid.
  for (const auto& tag : tagsWith(svg, "class=\"goal\""))
    EXPECT_FALSE(attribute(tag, "stroke-dasharray").empty());
  for (const auto& tag : tagsWith(svg, "class=\"start\""))
    EXPECT_TRUE(attribute(tag, "stroke-dasharray").empty());
  // Disk footprints: radius 0.4 m at the default 12 px/m.
  for (const auto& tag : tagsWith(svg, "class=\"start\"")) {
    EXPECT_EQ(tag.rfind("<circle", 0), 0u);
    EXPECT_NEAR(std::stod(attribute(tag, "r")), 0.4 * 12.0, 0.01);
  }

  EXPECT_EQ(count(svg, "class=\"path\""), 0u);
  EXPECT_EQ(count(svg, "<animate"), 0u);
  EXPECT_EQ(count(svg, "class=\"robot\""), 0u);
}

TEST(RenderSvg, ObstacleRectsMatchTheirBoxesWithYFlipped) {
  Problem problem = fourRobotProblem();
  problem.workspace.obstacles = {box(10, 5, 2, 4)};
  SvgOptions options;
  options.pixelsPerMeter = 10.0;
  const std::string svg = renderSvg(problem, nullptr, options);
  const auto ws = tagsWith(svg, "class=\"workspace\"");
  const auto obstacles = tagsWith(svg, "class=\"obstacle\"");
  ASSERT_EQ(ws.size(), 1u);
  ASSERT_EQ(obstacles.size(), 1u);
  const double wsX = std::stod(attribute(ws[0], "x"));
  const double wsY = std::stod(attribute(ws[0], "y"));
  EXPECT_NEAR(std::stod(attribute(ws[0], "width")), 200.0, 1e-6);
  EXPECT_NEAR(std::stod(attribute(ws[0], "height")), 100.0, 1e-6);
  // Box x in [9, 11], y in [3, 7]: its top edge in the picture is at (max.y - 7) * scale.
  EXPECT_NEAR(std::stod(attribute(obstacles[0], "x")) - wsX, 90.0, 1e-6);
  EXPECT_NEAR(std::stod(attribute(obstacles[0], "y")) - wsY, 30.0, 1e-6);
  EXPECT_NEAR(std::stod(attribute(obstacles[0], "width")), 20.0, 1e-6);
  EXPECT_NEAR(std::stod(attribute(obstacles[0], "height")), 40.0, 1e-6);
}

TEST(RenderSvg, YAxisPointsUp) {
  const Problem problem = fourRobotProblem();
  const std::string svg = renderSvg(problem, nullptr);
  const auto starts = tagsWith(svg, "class=\"start\"");
  ASSERT_EQ(starts.size(), 4u);
  // Robot 0 starts at y = 1, robot 1 at y = 9: robot 1 is higher up, so smaller cy.
  EXPECT_GT(std::stod(attribute(starts[0], "cy")), std::stod(attribute(starts[1], "cy")));
  EXPECT_NEAR(std::stod(attribute(starts[0], "cy")) - std::stod(attribute(starts[1], "cy")), 8.0 * 12.0,
              0.01);
  // Robot 2 starts to the right of robot 0.
  EXPECT_NEAR(std::stod(attribute(starts[2], "cx")) - std::stod(attribute(starts[0], "cx")), 18.0 * 12.0,
              0.01);
}

TEST(RenderSvg, SolvedPlanDrawsOnePathAndOneAnimatedRobotEach) {
  const Problem problem = fourRobotProblem();
  const Plan plan = straightPlan(problem, {50, 120, 80, 30});
  ASSERT_NEAR(plan.makespan(), 12.0, 1e-9);
  SvgOptions options;
  options.animationSpeed = 4.0;
  const std::string svg = renderSvg(problem, &plan, options);

  EXPECT_TRUE(wellFormed(svg));
  EXPECT_EQ(count(svg, "class=\"path\""), 4u);
  EXPECT_EQ(count(svg, "<polyline"), 4u);
  EXPECT_EQ(count(svg, "class=\"robot\""), 4u);
  EXPECT_EQ(count(svg, "<animate "), 8u);
  EXPECT_EQ(count(svg, "attributeName=\"cx\""), 4u);
  EXPECT_EQ(count(svg, "attributeName=\"cy\""), 4u);

  std::set<std::size_t> frameCounts;
  for (const auto& tag : tagsWith(svg, "<animate ")) {
    EXPECT_NEAR(std::stod(attribute(tag, "dur")), 12.0 / 4.0, 1e-3) << tag.substr(0, 120);
    EXPECT_EQ(attribute(tag, "dur").back(), 's');
    EXPECT_EQ(attribute(tag, "repeatCount"), "indefinite");
    EXPECT_EQ(attribute(tag, "calcMode"), "linear");
    frameCounts.insert(splitNumbers(attribute(tag, "values"), ';').size());
  }
  // All robots padded to the common makespan: the same number of frames, one per state here.
  ASSERT_EQ(frameCounts.size(), 1u);
  EXPECT_EQ(*frameCounts.begin(), 121u);

  // Each robot's animation starts at its start and ends at its goal (robot 3 ends early and
  // waits there).
  const auto robots = tagsWith(svg, "class=\"robot\"");
  const auto starts = tagsWith(svg, "class=\"start\"");
  const auto goals = tagsWith(svg, "class=\"goal\"");
  ASSERT_EQ(robots.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto open = svg.find(robots[i]);
    const auto close = svg.find("</circle>", open);
    const std::string body = svg.substr(open, close - open);
    const auto anims = tagsWith(body, "<animate ");
    ASSERT_EQ(anims.size(), 2u);
    const auto xs = splitNumbers(attribute(anims[0], "values"), ';');
    const auto ys = splitNumbers(attribute(anims[1], "values"), ';');
    EXPECT_NEAR(xs.front(), std::stod(attribute(starts[i], "cx")), 0.06);
    EXPECT_NEAR(ys.front(), std::stod(attribute(starts[i], "cy")), 0.06);
    EXPECT_NEAR(xs.back(), std::stod(attribute(goals[i], "cx")), 0.06);
    EXPECT_NEAR(ys.back(), std::stod(attribute(goals[i], "cy")), 0.06);
    EXPECT_NEAR(std::stod(attribute(robots[i], "r")), 0.4 * 12.0, 0.01);
  }
  // Robot 3 (30 steps) has reached its goal at frame 30 and rests there.
  const auto open3 = svg.find(robots[3]);
  const auto xs3 = splitNumbers(attribute(tagsWith(svg.substr(open3), "<animate ")[0], "values"), ';');
  for (std::size_t j = 30; j < xs3.size(); ++j) EXPECT_DOUBLE_EQ(xs3[j], xs3.back()) << j;

  // Paths end at the goals too.
  const auto paths = tagsWith(svg, "class=\"path\"");
  ASSERT_EQ(paths.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string points = attribute(paths[i], "points");
    const std::string last = points.substr(points.rfind(' ') + 1);
    EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), std::stod(attribute(goals[i], "cx")), 0.06);
  }

  // Title and legend.
  EXPECT_NE(svg.find("test_planner"), std::string::npos);
  EXPECT_NE(svg.find("status: solved"), std::string::npos);
  EXPECT_NE(svg.find("4 robots"), std::string::npos);
  EXPECT_NE(svg.find("makespan 12 s"), std::string::npos);
}

TEST(RenderSvg, AnimationDurationFollowsSpeed) {
  const Problem problem = fourRobotProblem();
  const Plan plan = straightPlan(problem, {40, 40, 40, 25}, 0.25);  // makespan 10 s
  SvgOptions options;
  options.animationSpeed = 2.5;
  const std::string svg = renderSvg(problem, &plan, options);
  const auto anims = tagsWith(svg, "<animate ");
  ASSERT_EQ(anims.size(), 8u);
  for (const auto& tag : anims) EXPECT_NEAR(std::stod(attribute(tag, "dur")), 4.0, 1e-3);
}

TEST(RenderSvg, LongTrajectoriesAreDownsampledKeepingFirstAndLastSample) {
  Problem problem = fourRobotProblem();
  problem.robots.resize(2);
  Plan plan = straightPlan(problem, {2000, 1500}, 0.05);
  // Make robot 0 wander so that its last sample differs from any interpolated neighbour.
  for (std::size_t k = 0; k < plan.result[0].states.size(); ++k)
    plan.result[0].states[k][1] += std::sin(0.01 * k);
  const std::string svg = renderSvg(problem, &plan);
  EXPECT_TRUE(wellFormed(svg));
  const auto anims = tagsWith(svg, "<animate ");
  ASSERT_EQ(anims.size(), 4u);
  std::set<std::size_t> frameCounts;
  for (const auto& tag : anims) frameCounts.insert(splitNumbers(attribute(tag, "values"), ';').size());
  ASSERT_EQ(frameCounts.size(), 1u);
  EXPECT_GE(*frameCounts.begin(), 100u);
  EXPECT_LE(*frameCounts.begin(), 400u);
  EXPECT_NEAR(std::stod(attribute(anims[0], "dur")), 100.0 / 4.0, 1e-3);

  const auto starts = tagsWith(svg, "class=\"start\"");
  const auto robots = tagsWith(svg, "class=\"robot\"");
  const double scale = 12.0;
  const double x0 = std::stod(attribute(starts[0], "cx"));
  const double y0 = std::stod(attribute(starts[0], "cy"));
  const auto xs = splitNumbers(attribute(anims[0], "values"), ';');
  const auto ys = splitNumbers(attribute(anims[1], "values"), ';');
  const Eigen::VectorXd& last = plan.result[0].states.back();
  const Eigen::VectorXd& first = plan.result[0].states.front();
  EXPECT_NEAR(xs.front(), x0, 0.06);
  EXPECT_NEAR(ys.front(), y0, 0.06);
  EXPECT_NEAR(xs.back(), x0 + (last[0] - first[0]) * scale, 0.06);
  EXPECT_NEAR(ys.back(), y0 - (last[1] - first[1]) * scale, 0.06);
  // Kept small: the whole picture of two 2000-step robots is well under 100 kB.
  EXPECT_LT(svg.size(), 100000u);
}

TEST(RenderSvg, ImageSizeFollowsPixelsPerMeter) {
  Problem problem = fourRobotProblem();
  problem.workspace.max = Eigen::Vector2d(40.0, 30.0);
  SvgOptions small;
  small.pixelsPerMeter = 15.0;
  SvgOptions large;
  large.pixelsPerMeter = 30.0;
  const std::string a = renderSvg(problem, nullptr, small);
  const std::string b = renderSvg(problem, nullptr, large);
  EXPECT_NEAR(rootNumber(b, "width") - rootNumber(a, "width"), 40.0 * 15.0, 0.01);
  EXPECT_NEAR(rootNumber(b, "height") - rootNumber(a, "height"), 30.0 * 15.0, 0.01);
  EXPECT_GE(rootNumber(a, "width"), 40.0 * 15.0);
  EXPECT_GE(rootNumber(a, "height"), 30.0 * 15.0);
  // The viewBox is in pixels: the same numbers as width and height.
  const std::string root = b.substr(0, b.find('>') + 1);
  const auto box = splitNumbers(attribute(root, "viewBox"), ' ');
  ASSERT_EQ(box.size(), 4u);
  EXPECT_DOUBLE_EQ(box[2], rootNumber(b, "width"));
  EXPECT_DOUBLE_EQ(box[3], rootNumber(b, "height"));
  // Footprints scale too.
  const auto startsB = tagsWith(b, "class=\"start\"");
  EXPECT_NEAR(std::stod(attribute(startsB[0], "r")), 0.4 * 30.0, 0.01);
  const auto ws = tagsWith(b, "class=\"workspace\"");
  EXPECT_NEAR(std::stod(attribute(ws[0], "width")), 1200.0, 1e-6);
  EXPECT_NEAR(std::stod(attribute(ws[0], "height")), 900.0, 1e-6);
}

TEST(RenderSvg, UnsolvedPlanDrawsTheSceneOnly) {
  const Problem problem = fourRobotProblem();
  Plan plan = straightPlan(problem, {10, 10, 10, 10});
  plan.status = PlanStatus::Timeout;
  plan.reason = "time limit of 1 s reached";
  const std::string svg = renderSvg(problem, &plan);
  EXPECT_TRUE(wellFormed(svg));
  EXPECT_EQ(count(svg, "class=\"start\""), 4u);
  EXPECT_EQ(count(svg, "class=\"goal\""), 4u);
  EXPECT_EQ(count(svg, "class=\"obstacle\""), 3u);
  EXPECT_EQ(count(svg, "class=\"path\""), 0u);
  EXPECT_EQ(count(svg, "<animate"), 0u);
  EXPECT_NE(svg.find("status: timeout"), std::string::npos);
  EXPECT_EQ(svg.find("makespan"), std::string::npos);
}

TEST(RenderSvg, SolvedPlanWithoutResultsDrawsTheSceneOnly) {
  const Problem problem = fourRobotProblem();
  Plan plan;
  plan.status = PlanStatus::Solved;
  const std::string svg = renderSvg(problem, &plan);
  EXPECT_TRUE(wellFormed(svg));
  EXPECT_EQ(count(svg, "class=\"start\""), 4u);
  EXPECT_EQ(count(svg, "class=\"path\""), 0u);
  EXPECT_EQ(count(svg, "<animate"), 0u);
}

TEST(RenderSvg, AnimationCanBeTurnedOff) {
  const Problem problem = fourRobotProblem();
  const Plan plan = straightPlan(problem, {10, 20, 30, 40});
  SvgOptions options;
  options.animate = false;
  const std::string svg = renderSvg(problem, &plan, options);
  EXPECT_TRUE(wellFormed(svg));
  EXPECT_EQ(count(svg, "class=\"path\""), 4u);
  EXPECT_EQ(count(svg, "<animate"), 0u);
  EXPECT_EQ(count(svg, "class=\"robot\""), 0u);
}

TEST(RenderSvg, RobotsHaveDistinctColours) {
  Problem problem;
  problem.workspace.max = Eigen::Vector2d(50.0, 50.0);
  const RobotTypePtr type = diskType();
  for (int i = 0; i < 40; ++i) {
    Robot r;
    r.type = type;
    r.start = pose(2.0 + (i % 8) * 6.0, 2.0 + (i / 8) * 2.0);
    r.goal = pose(2.0 + (i % 8) * 6.0, 40.0 + (i / 8) * 2.0);
    problem.robots.push_back(r);
  }
  const std::string svg = renderSvg(problem, nullptr);
  const auto starts = tagsWith(svg, "class=\"start\"");
  const auto goals = tagsWith(svg, "class=\"goal\"");
  ASSERT_EQ(starts.size(), 40u);
  ASSERT_EQ(goals.size(), 40u);
  std::set<std::string> colours;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const std::string colour = attribute(starts[i], "fill");
    ASSERT_EQ(colour.size(), 7u) << colour;
    EXPECT_EQ(colour[0], '#');
    EXPECT_EQ(attribute(goals[i], "stroke"), colour) << "goal " << i << " in the start's colour";
    colours.insert(colour);
  }
  EXPECT_EQ(colours.size(), 40u);
}

TEST(RenderSvg, BoxFootprintsAreRotatedRects) {
  const RobotTypePtr type = findRobotType("unicycle_second_order_0");
  ASSERT_NE(type, nullptr);
  Problem problem;
  problem.workspace.max = Eigen::Vector2d(10.0, 10.0);
  Robot r;
  r.type = type;
  r.start = Eigen::VectorXd::Zero(type->stateDim);
  r.start.head<2>() << 2.0, 2.0;
  r.goal = Eigen::VectorXd::Zero(type->stateDim);
  r.goal.head<2>() << 8.0, 8.0;
  if (type->yawIndex >= 0) r.goal[type->yawIndex] = std::acos(-1.0) / 2.0;
  problem.robots.push_back(r);
  SvgOptions options;
  options.pixelsPerMeter = 20.0;
  const std::string svg = renderSvg(problem, nullptr, options);
  EXPECT_TRUE(wellFormed(svg));
  const auto starts = tagsWith(svg, "class=\"start\"");
  const auto goals = tagsWith(svg, "class=\"goal\"");
  ASSERT_EQ(starts.size(), 1u);
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_EQ(starts[0].rfind("<rect", 0), 0u);
  EXPECT_NEAR(std::stod(attribute(starts[0], "width")), 0.5 * 20.0, 1e-6);
  EXPECT_NEAR(std::stod(attribute(starts[0], "height")), 0.25 * 20.0, 1e-6);
  if (type->yawIndex >= 0) {
    EXPECT_NE(attribute(goals[0], "transform").find("rotate(-90)"), std::string::npos);
  }
}

TEST(RenderSvg, ATrailerIsDrawnBehindItsCar) {
  Problem problem;
  problem.workspace.max = Eigen::Vector2d(10.0, 10.0);
  Robot r;
  r.type = findRobotType("car_first_order_with_1_trailers_0");
  r.start = Eigen::Vector4d(3.0, 2.0, 0.0, 0.0);
  r.goal = Eigen::Vector4d(8.0, 8.0, 0.0, 0.0);
  problem.robots.push_back(r);
  SvgOptions options;
  options.pixelsPerMeter = 20.0;
  const std::string svg = renderSvg(problem, nullptr, options);
  EXPECT_TRUE(wellFormed(svg));
  const auto starts = tagsWith(svg, "class=\"start\"");
  ASSERT_EQ(starts.size(), 2u);  // the car and its trailer
  EXPECT_NEAR(std::stod(attribute(starts[1], "width")), 0.3 * 20.0, 1e-6);
  // The trailer box sits elsewhere than the car box (0.5 m behind the hitch).
  EXPECT_NE(attribute(starts[0], "transform"), attribute(starts[1], "transform"));
}

TEST(RenderSvg, PlannerNameIsEscaped) {
  const Problem problem = fourRobotProblem();
  Plan plan = straightPlan(problem, {5, 5, 5, 5});
  plan.planner = "a<b&\"c\"";
  const std::string svg = renderSvg(problem, &plan);
  EXPECT_TRUE(wellFormed(svg));
  EXPECT_NE(svg.find("a&lt;b&amp;&quot;c&quot;"), std::string::npos);
  EXPECT_EQ(svg.find("a<b"), std::string::npos);
}

TEST(RenderSvg, OutputIsDeterministic) {
  const Problem problem = fourRobotProblem();
  const Plan plan = straightPlan(problem, {10, 20, 30, 40});
  EXPECT_EQ(renderSvg(problem, &plan), renderSvg(problem, &plan));
}

}  // namespace
}  // namespace cipher
