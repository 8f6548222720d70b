#include "cipher/guided/guided_path.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace cipher {

namespace {

// Draws a share of its samples inside the robot's region-path cells, the rest uniformly.
class RegionGuidedSampler : public ob::RealVectorStateSampler {
 public:
  RegionGuidedSampler(const ob::StateSpace* space, const RegionGuide& guide, std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space), guide_(guide) {
    rng_.setLocalSeed(seed);
  }

  void sampleUniform(ob::State* state) override {
    if (guide_.cells.empty() || rng_.uniform01() >= guide_.bias) {
      ob::RealVectorStateSampler::sampleUniform(state);
      return;
    }
    const int last = static_cast<int>(guide_.cells.size()) - 1;
    const Eigen::AlignedBox2d& cell = guide_.cells[static_cast<std::size_t>(rng_.uniformInt(0, last))];
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    v[0] = rng_.uniformReal(cell.min().x(), cell.max().x());
    v[1] = rng_.uniformReal(cell.min().y(), cell.max().y());
  }

 private:
  const RegionGuide& guide_;
};

}  // namespace

std::optional<std::vector<Eigen::Vector2d>> planDiskPath(
    const Workspace& ws, double radius, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
    const std::vector<omplx::DiskSet::StaticDisk>& staticDisks, const PathPlanningOptions& options,
    std::uint64_t seed, const StopCondition& stop) {
  omplx::installLogBridge();
  auto space = omplx::makePositionSpace(ws, 1);
  if (options.guide != nullptr && !options.guide->cells.empty()) {
    const RegionGuide& guide = *options.guide;
    omplx::seedSamplers(*space, seed, [&guide](const ob::StateSpace* sp, std::uint_fast32_t local) {
      return std::make_shared<RegionGuidedSampler>(sp, guide, local);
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
  const ob::PlannerStatus status = planner->solve(omplx::toOmpl(stop));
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

}  // namespace cipher
