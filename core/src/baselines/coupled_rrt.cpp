#include "cipher/baselines/coupled_rrt.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <fmt/format.h>

#include <cmath>

#include "cipher/ompl/ompl_support.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace cipher {

CoupledRrtPlanner::CoupledRrtPlanner() {
  params_.declare("dt", settings_.dt, 0.01, 1.0, "plan time step (s)");
  params_.declare("clearance", settings_.clearance, 0.0, 1.0,
                  "extra distance kept from obstacles and robots (m)");
  params_.declare("rrt_range", settings_.rrtRange, 0.0, 1e6, "RRT-Connect step length (m); 0 = OMPL default");
  params_.declare("simplify_time", settings_.simplifyTime, 0.0, 1e6, "path simplification seconds");
  params_.declare("max_iterations", settings_.maxIterations, 0, 2000000000,
                  "RRT-Connect iterations at most (0 = until the deadline)");
}

namespace {

// Every composite waypoint lands on a sample time: each segment takes a whole number of steps,
// enough for its longest single-robot move at that robot's speed, and every robot moves linearly
// over it. The samples then lie on the exactly checked composite motion.
std::vector<Trajectory> timeParameterize(const Problem& problem,
                                         const std::vector<Eigen::VectorXd>& waypoints, double dt) {
  const std::size_t n = problem.robots.size();
  std::vector<Trajectory> trajectories(n);
  for (std::size_t i = 0; i < n; ++i) trajectories[i].states.push_back(problem.robots[i].start);
  for (std::size_t w = 1; w < waypoints.size(); ++w) {
    const Eigen::VectorXd& a = waypoints[w - 1];
    const Eigen::VectorXd& b = waypoints[w];
    int steps = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d =
          (b.segment<2>(static_cast<Eigen::Index>(2 * i)) - a.segment<2>(static_cast<Eigen::Index>(2 * i)))
              .norm();
      const double maxStep = problem.robots[i].type->maxSpeed * dt * (1.0 - 1e-9);
      steps = std::max(steps, static_cast<int>(std::ceil(d / maxStep)));
    }
    for (int s = 1; s <= steps; ++s) {
      const double f = static_cast<double>(s) / steps;
      const Eigen::VectorXd q = s == steps ? b : Eigen::VectorXd(a + f * (b - a));
      for (std::size_t i = 0; i < n; ++i) {
        Eigen::VectorXd state = trajectories[i].states.back();
        const Eigen::Vector2d p = q.segment<2>(static_cast<Eigen::Index>(2 * i));
        const Eigen::Vector2d d = p - state.head<2>();
        state.head<2>() = p;
        const int yaw = problem.robots[i].type->yawIndex;
        if (yaw >= 0 && d.squaredNorm() > 1e-18) state[yaw] = std::atan2(d.y(), d.x());
        trajectories[i].states.push_back(std::move(state));
      }
    }
  }
  return trajectories;
}

}  // namespace

PlannerOutput CoupledRrtPlanner::solve(const Problem& problem, const PlanningContext& context) {
  omplx::installLogBridge();
  const int n = static_cast<int>(problem.robots.size());
  PlannerOutput out;
  out.dt = settings_.dt;

  auto space = omplx::makePositionSpace(problem.workspace, n);
  omplx::seedSamplers(*space, context.seed);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  std::vector<double> radii;
  for (const Robot& r : problem.robots) radii.push_back(r.radius());
  auto disks = std::make_shared<omplx::DiskSet>(problem.workspace, radii, settings_.clearance);
  omplx::useDiskSet(si, disks);
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space);
  ob::ScopedState<ob::RealVectorStateSpace> goal(space);
  for (int i = 0; i < n; ++i) {
    const Robot& r = problem.robots[static_cast<std::size_t>(i)];
    start[static_cast<unsigned int>(2 * i)] = r.start[0];
    start[static_cast<unsigned int>(2 * i + 1)] = r.start[1];
    goal[static_cast<unsigned int>(2 * i)] = r.goal[0];
    goal[static_cast<unsigned int>(2 * i + 1)] = r.goal[1];
  }
  if (!si->isValid(start.get()) || !si->isValid(goal.get())) {
    out.status = PlanStatus::Failed;
    out.reason =
        fmt::format("the composite start or goal is within the clearance ({} m) of an obstacle or robot",
                    settings_.clearance);
    return out;
  }

  context.emit(events::PhaseStarted{"coupled-rrt"});
  const auto started = std::chrono::steady_clock::now();
  std::vector<Eigen::VectorXd> waypoints;
  if (si->checkMotion(start.get(), goal.get())) {
    waypoints = {Eigen::Map<const Eigen::VectorXd>(start->values, 2 * n),
                 Eigen::Map<const Eigen::VectorXd>(goal->values, 2 * n)};
  } else {
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal);
    auto planner = std::make_shared<omplx::SeededRRTConnect>(si, context.seed);
    if (settings_.rrtRange > 0.0) planner->setRange(settings_.rrtRange);
    planner->setProblemDefinition(pdef);
    planner->setup();
    const ob::PlannerStatus status =
        planner->solve(omplx::toOmpl(context.stop, static_cast<std::size_t>(settings_.maxIterations)));
    const double seconds = secondsSince(started);
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
      context.emit(events::PhaseFinished{"coupled-rrt", seconds, false});
      out.status = statusFor(context.stop.reason());
      out.reason =
          fmt::format("RRT-Connect in the {}-dimensional composite space found no exact solution ({})", 2 * n,
                      status.asString());
      return out;
    }
    og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
    omplx::SeededPathSimplifier simplifier(si, context.seed);
    simplifier.simplify(path, omplx::toOmpl(context.stop.withBudget(settings_.simplifyTime)));
    waypoints = omplx::pathStates(path, 2 * n);
  }
  const double seconds = secondsSince(started);
  context.emit(events::PhaseFinished{"coupled-rrt", seconds, true});

  out.trajectories = timeParameterize(problem, waypoints, settings_.dt);
  for (int i = 0; i < n; ++i) {
    // Pin the final samples exactly on the goals.
    Trajectory& t = out.trajectories[static_cast<std::size_t>(i)];
    t.states.back().head<2>() = problem.robots[static_cast<std::size_t>(i)].goalPosition();
  }
  out.status = PlanStatus::Solved;
  return out;
}

}  // namespace cipher
