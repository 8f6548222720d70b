#include "cipher/planning/admission.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "cipher/planning/registry.hpp"

namespace cipher {

namespace {

void requireShort(const std::string& value, const std::string& field, std::size_t limit) {
  if (value.size() <= limit) return;
  throw InputError(InputErrorCode::LimitExceeded, field, -1,
                   fmt::format("{} is {} characters long, over the limit of {}", field, value.size(), limit));
}

// The goal heading and tolerance the plan will be validated with, for planners that aim for them.
void configureForRequest(Planner& planner, const PlanRequest& request) {
  if (request.yawTolerance >= 0.0 && planner.params().has("goal_yaw"))
    planner.params().set("goal_yaw", "true");
  // Planners that stop near the goal aim within the tolerance the plan is validated with.
  if (planner.params().has("goal_tolerance") && request.options.count("goal_tolerance") == 0) {
    planner.params().set("goal_tolerance", fmt::format("{}", request.goalTolerance));
  }
}
}  // namespace

double workspaceCells(const Problem& problem) {
  double radius = 0.0;
  for (const Robot& robot : problem.robots) {
    if (robot.type != nullptr) radius = std::max(radius, robot.type->footprint.boundingRadius());
  }
  if (!(radius > 0.0)) return 0.0;
  const double side = 5.0 * 2.0 * radius;
  const Eigen::Vector2d extent = problem.workspace.max - problem.workspace.min;
  return std::ceil(extent.x() / side) * std::ceil(extent.y() / side);
}

Admission admitRequest(const Problem& problem, const PlanRequest& request, const PlannerRegistry& registry,
                       const AdmissionLimits& limits) {
  if (problem.workspace.obstacles.size() > limits.maxObstacles) {
    throw InputError(InputErrorCode::LimitExceeded, "environment.obstacles", -1,
                     fmt::format("{} obstacles, over the limit of {}", problem.workspace.obstacles.size(),
                                 limits.maxObstacles));
  }
  ProblemLimits problemLimits;
  problemLimits.maxRobots =
      limits.maxRobots == 0 ? std::numeric_limits<std::size_t>::max() : limits.maxRobots;
  checkProblem(problem, problemLimits);
  const double cells = workspaceCells(problem);
  if (cells > static_cast<double>(limits.maxWorkspaceCells)) {
    const Eigen::Vector2d extent = problem.workspace.max - problem.workspace.min;
    throw InputError(
        InputErrorCode::LimitExceeded, "environment", -1,
        fmt::format("a {:g} x {:g} m workspace spans {:.0f} cells of 5 robot diameters, over the "
                    "limit of {} (fewer, larger cells: a smaller map or larger robots)",
                    extent.x(), extent.y(), cells, limits.maxWorkspaceCells));
  }
  if (!(request.goalTolerance > 0.0) || !std::isfinite(request.goalTolerance)) {
    throw InputError(
        InputErrorCode::InvalidValue, "goal_tolerance", -1,
        fmt::format("goal tolerance must be a positive distance, got {}", request.goalTolerance));
  }
  if (std::isnan(request.yawTolerance) || std::isinf(request.yawTolerance)) {
    throw InputError(
        InputErrorCode::InvalidValue, "yaw_tolerance", -1,
        fmt::format("yaw tolerance must be a number (negative: free), got {}", request.yawTolerance));
  }
  if (!(request.timeLimitS > 0.0) || !std::isfinite(request.timeLimitS)) {
    throw InputError(
        InputErrorCode::InvalidValue, "time_limit_s", -1,
        fmt::format("time limit must be a positive number of seconds, got {}", request.timeLimitS));
  }
  requireShort(request.planner, "planner", limits.maxStringLength);
  if (request.planner.empty()) {
    throw InputError(InputErrorCode::UnknownPlanner, "planner", -1, "the planner id is empty");
  }
  if (request.options.size() > limits.maxOptions) {
    throw InputError(
        InputErrorCode::LimitExceeded, "options", -1,
        fmt::format("{} options, over the limit of {}", request.options.size(), limits.maxOptions));
  }
  for (const auto& [name, value] : request.options) {
    requireShort(name, "options", limits.maxStringLength);
    requireShort(value, "options." + name.substr(0, limits.maxStringLength), limits.maxStringLength);
  }

  Admission admission;
  admission.plannerName = plannerFor(problem, request.planner, registry, request.yawTolerance >= 0.0);
  admission.planner = registry.create(admission.plannerName);
  Planner& planner = *admission.planner;
  planner.params().setAll(request.options);
  configureForRequest(planner, request);
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    if (!planner.supports(*problem.robots[i].type)) {
      throw InputError(InputErrorCode::UnsupportedRobotType, "type", static_cast<int>(i),
                       fmt::format("unsupported robot type '{}' for planner {}", problem.robots[i].type->name,
                                   admission.plannerName));
    }
  }
  return admission;
}

std::unique_ptr<Planner> fallbackPlanner(const std::string& name, const PlanRequest& request,
                                         const PlannerRegistry& registry) {
  if (!registry.contains(name)) return nullptr;
  std::unique_ptr<Planner> planner = registry.create(name);
  // The request's options were checked against the planner it asked for: a fallback takes those
  // it declares too and leaves the others.
  for (const auto& [option, value] : request.options) {
    if (planner->params().has(option)) planner->params().set(option, value);
  }
  configureForRequest(*planner, request);
  return planner;
}

}  // namespace cipher
