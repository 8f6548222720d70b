#include "cipher/guided/guided_path.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include "cipher/guided/region_sampler.hpp"

#include <cmath>
#include <limits>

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

/// A point at most 3 clearances from `start` that is valid for `si` (with the clearance) and
/// reached from `start` by a straight step that touches nothing (without the clearance): away
/// from the nearest obstacle first, then the eight compass directions. Nothing if `start` itself
/// touches something or no such point is found.
std::optional<Eigen::Vector2d> stepOut(const Workspace& ws, double radius, const Eigen::Vector2d& start,
                                       const std::vector<omplx::DiskSet::StaticDisk>& staticDisks,
                                       double clearance, const ob::SpaceInformation& si) {
  omplx::DiskSet tight(ws, std::vector<double>{radius}, 0.0);
  tight.setStaticDisks(staticDisks);
  if (clearance <= 0.0 || !tight.valid(start.data())) return std::nullopt;
  std::vector<Eigen::Vector2d> directions;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Box& box : ws.obstacles) {
    const Eigen::Vector2d half = 0.5 * box.size;
    const Eigen::Vector2d closest = start.cwiseMax(box.center - half).cwiseMin(box.center + half);
    const double d = (start - closest).norm();
    if (d < nearest && d > 1e-12) {
      nearest = d;
      directions.assign(1, (start - closest) / d);
    }
  }
  for (int k = 0; k < 8; ++k) {
    const double a = k * 0.7853981633974483;
    directions.emplace_back(std::cos(a), std::sin(a));
  }
  ob::ScopedState<ob::RealVectorStateSpace> probe(si.getStateSpace());
  for (const double factor : {1.5, 3.0}) {
    for (const Eigen::Vector2d& u : directions) {
      const Eigen::Vector2d q = start + factor * clearance * u;
      probe[0] = q.x();
      probe[1] = q.y();
      if (si.isValid(probe.get()) && tight.motionValid(start.data(), q.data())) return q;
    }
  }
  return std::nullopt;
}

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
  if (!si->isValid(g.get())) return std::nullopt;
  if (!si->isValid(s.get())) {
    // A robot already closer than the clearance to an obstacle (a replan's start, mid-plan, where
    // the previous path hugged a corner): it first steps straight out to a point with the
    // clearance, checked without it, and the path is planned from there.
    const std::optional<Eigen::Vector2d> out =
        stepOut(ws, radius, start, staticDisks, options.clearance, *si);
    if (!out) return std::nullopt;
    auto rest = planDiskPath(ws, radius, *out, goal, staticDisks, options, seed, stop);
    if (rest) rest->insert(rest->begin(), start);
    return rest;
  }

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
