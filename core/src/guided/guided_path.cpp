#include "cipher/guided/guided_path.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include "cipher/guided/region_sampler.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace cipher {

namespace {

// Draws a share of its samples inside the robot's region-path cells, the rest uniformly
// (sampleGuided: the rule the kinodynamic control planner follows as well).
class RegionGuidedSampler : public ob::RealVectorStateSampler {
 public:
  RegionGuidedSampler(const ob::StateSpace* space, const Workspace& ws, const RegionGuide& guide,
                      std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space), ws_(ws), guide_(guide) {
    rng_.setLocalSeed(seed);
  }

  void sampleUniform(ob::State* state) override {
    const Eigen::Vector2d p = sampleGuided(guide_, ws_, [this] { return rng_.uniform01(); });
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    v[0] = p.x();
    v[1] = p.y();
  }

 private:
  const Workspace& ws_;
  const RegionGuide& guide_;
};

}  // namespace

bool touchesEndpoints(const Robot& self, const Eigen::Vector2d& center, double radius, double clearance) {
  const double keep = self.radius() + clearance + radius;
  return (center - self.startPosition()).norm() < keep || (center - self.goalPosition()).norm() < keep;
}

std::optional<std::vector<Eigen::Vector2d>> planDiskPath(
    const Workspace& ws, double radius, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
    const std::vector<omplx::DiskSet::StaticDisk>& staticDisks, const PathPlanningOptions& options,
    std::uint64_t seed, const StopCondition& stop) {
  omplx::installLogBridge();
  auto space = omplx::makePositionSpace(ws, 1);
  if (options.guide != nullptr && !options.guide->cells.empty()) {
    const RegionGuide& guide = *options.guide;
    omplx::seedSamplers(*space, seed, [&ws, &guide](const ob::StateSpace* sp, std::uint_fast32_t local) {
      return std::make_shared<RegionGuidedSampler>(sp, ws, guide, local);
    });
  } else {
    omplx::seedSamplers(*space, seed);
  }
  auto si = std::make_shared<ob::SpaceInformation>(space);
  auto disks = std::make_shared<omplx::DiskSet>(ws, std::vector<double>{radius}, options.clearance);
  disks->setStaticDisks(staticDisks);
  omplx::useDiskSet(si, disks);
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> s(space);
  ob::ScopedState<ob::RealVectorStateSpace> g(space);
  s[0] = start.x();
  s[1] = start.y();
  g[0] = goal.x();
  g[1] = goal.y();
  if (!si->isValid(s.get()) || !si->isValid(g.get())) return std::nullopt;

  std::vector<Eigen::Vector2d> polyline;
  if (si->checkMotion(s.get(), g.get())) {
    polyline = {start, goal};  // the straight line is as short as it gets
    return polyline;
  }

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g);
  auto planner = std::make_shared<omplx::SeededRRTConnect>(si, seed);
  if (options.range > 0.0) planner->setRange(options.range);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(omplx::toOmpl(stop, options.maxIterations));
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) return std::nullopt;

  og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
  omplx::SeededPathSimplifier simplifier(si, seed);
  simplifier.simplify(path, omplx::toOmpl(stop.withBudget(options.simplifyTime)));
  if (!path.check()) return std::nullopt;

  for (const Eigen::VectorXd& q : omplx::pathStates(path, 2)) polyline.emplace_back(q[0], q[1]);
  // The simplifier keeps the endpoints; pin them exactly so the plan starts and ends on the spot.
  polyline.front() = start;
  polyline.back() = goal;
  return polyline;
}

std::optional<std::vector<Eigen::Vector2d>> reducePolyline(const Workspace& ws, double radius,
                                                           double clearance,
                                                           const std::vector<Eigen::Vector2d>& positions) {
  if (positions.size() < 2) return std::nullopt;
  const omplx::DiskSet disks(ws, std::vector<double>{radius}, clearance);
  const auto clear = [&](std::size_t a, std::size_t b) {
    return disks.motionValid(positions[a].data(), positions[b].data());
  };
  if (!disks.valid(positions.front().data())) return std::nullopt;
  std::vector<Eigen::Vector2d> polyline{positions.front()};
  std::size_t at = 0;
  while (at + 1 < positions.size()) {
    if (!clear(at, at + 1)) return std::nullopt;
    std::size_t to = at + 1;
    while (to + 1 < positions.size() && clear(at, to + 1)) ++to;
    if ((positions[to] - polyline.back()).norm() > 1e-12) polyline.push_back(positions[to]);
    at = to;
  }
  if (polyline.size() < 2) polyline.push_back(positions.back());  // start and goal coincide
  return polyline;
}

}  // namespace cipher
