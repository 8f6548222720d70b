#include "cipher/kinodynamic/control_planner.hpp"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleDirectedControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "cipher/geometry/geometry.hpp"
#include "cipher/geometry/obstacle_index.hpp"
#include "cipher/kinodynamic/steering.hpp"
#include "cipher/ompl/ompl_support.hpp"
#include "cipher/planning/seeds.hpp"
#include "control_model.hpp"
#include "kino_util.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace cipher::kino {

const char* toString(ControlPlannerKind kind) {
  switch (kind) {
    case ControlPlannerKind::Sst:
      return "sst";
    case ControlPlannerKind::Rrt:
      return "rrt";
    case ControlPlannerKind::Kpiece1:
      return "kpiece";
  }
  return "sst";
}

std::optional<ControlPlannerKind> parseControlPlanner(std::string_view name) {
  for (ControlPlannerKind k :
       {ControlPlannerKind::Sst, ControlPlannerKind::Rrt, ControlPlannerKind::Kpiece1}) {
    if (name == toString(k)) return k;
  }
  return std::nullopt;
}

std::vector<std::string> controlPlannerNames() {
  return {"sst", "rrt", "kpiece"};
}

namespace {

using detail::kPi;
using detail::wrapAngle;

using detail::Actions;

using detail::boxDistance;
using detail::Model;
using detail::ModelPtr;
using detail::OtherTrack;
using detail::RobotModel;

class KinoPropagator : public oc::StatePropagator {
 public:
  KinoPropagator(oc::SpaceInformation* si, ModelPtr model)
      : oc::StatePropagator(si), model_(std::move(model)) {}

  void propagate(const ob::State* state, const oc::Control* control, double duration,
                 ob::State* result) const override {
    const double* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
    const double t = model_->time(state);
    std::vector<Eigen::VectorXd> from = model_->readAll(state);
    std::vector<Eigen::VectorXd> to(from.size());
    for (std::size_t i = 0; i < from.size(); ++i) {
      const RobotModel& m = model_->robots()[i];
      const Eigen::Map<const Eigen::VectorXd> action(u + m.actionOffset, m.actionDim);
      to[i] = m.type->propagate(from[i], action, duration);
    }
    ++steps_;
    // `result` may be `state`: everything is read before it is written.
    for (std::size_t i = 0; i < to.size(); ++i) model_->write(to[i], i, result);
    const bool ok = t >= 0.0 && model_->stepValid(from, to, model_->stepOf(t), model_->options().clearance);
    model_->setTime(result, ok ? t + duration : -1.0);
  }

  bool canPropagateBackward() const override { return false; }

  /// Steps propagated so far (a measure of the search's work).
  std::size_t steps() const { return steps_; }

 private:
  ModelPtr model_;
  mutable std::size_t steps_ = 0;
};

class KinoValidityChecker : public ob::StateValidityChecker {
 public:
  KinoValidityChecker(const ob::SpaceInformationPtr& si, ModelPtr model)
      : ob::StateValidityChecker(si), model_(std::move(model)) {}
  // The propagator has checked the step that led here; states are only ever reached by steps.
  bool isValid(const ob::State* state) const override {
    const double t = model_->time(state);
    return t >= 0.0 && t <= model_->horizon() + 1e-9;
  }

 private:
  ModelPtr model_;
};

/// Uniform states (positions optionally from the region sampler), with a time between the
/// earliest arrival at top speed and a bounded lateness.
class KinoStateSampler : public ob::StateSampler {
 public:
  KinoStateSampler(const ob::StateSpace* space, ModelPtr model, std::uint_fast32_t seed)
      : ob::StateSampler(space), model_(std::move(model)) {
    rng_.setLocalSeed(seed);
  }

  void sampleUniform(ob::State* state) override {
    const Workspace& ws = model_->workspace();
    const ControlPlanningOptions& o = model_->options();
    double earliest = 0.0;
    for (std::size_t i = 0; i < model_->count(); ++i) {
      const RobotModel& m = model_->robots()[i];
      Eigen::VectorXd s = Eigen::VectorXd::Zero(m.type->stateDim);
      if (i == 0 && o.positionSampler && rng_.uniform01() < o.biasShare) {
        s.head<2>() = o.positionSampler([this] { return rng_.uniform01(); });
      } else {
        s[0] = rng_.uniformReal(ws.min.x(), ws.max.x());
        s[1] = rng_.uniformReal(ws.min.y(), ws.max.y());
      }
      if (m.type->yawIndex >= 0) s[m.type->yawIndex] = rng_.uniformReal(-kPi, kPi);
      for (std::size_t j = 0; j < m.extra.size(); ++j)
        s[m.extra[j]] = rng_.uniformReal(m.extraLo[j], m.extraHi[j]);
      model_->write(s, i, state);
      earliest = std::max(earliest,
                          (s.head<2>() - m.robot->startPosition()).norm() / std::max(1e-6, m.type->maxSpeed));
    }
    model_->setTime(state, sampleTime(earliest));
  }

  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    space_->copyState(state, near);
    for (std::size_t i = 0; i < model_->count(); ++i) {
      Eigen::VectorXd s;
      model_->read(near, i, s);
      s[0] += rng_.uniformReal(-distance, distance);
      s[1] += rng_.uniformReal(-distance, distance);
      model_->write(s, i, state);
    }
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    sampleUniformNear(state, mean, stdDev);
  }

  double sampleTime(double earliest) {
    const double horizon = model_->horizon();
    if (earliest >= horizon) return horizon;
    return rng_.uniformReal(earliest, std::min(horizon, 2.0 * earliest + 30.0));
  }

 private:
  ModelPtr model_;
};

class SeededControlSampler : public oc::RealVectorControlUniformSampler {
 public:
  SeededControlSampler(const oc::ControlSpace* space, std::uint_fast32_t seed)
      : oc::RealVectorControlUniformSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// Reached when every robot is near its goal and the finishing manoeuvre from there works.
class KinoGoal : public ob::GoalSampleableRegion {
 public:
  KinoGoal(const ob::SpaceInformationPtr& si, ModelPtr model, std::uint_fast32_t seed)
      : ob::GoalSampleableRegion(si), model_(std::move(model)) {
    setThreshold(model_->options().goalTolerance);
    rng_.setLocalSeed(seed);
  }

  double distanceGoal(const ob::State* st) const override {
    return model_->goalDistance(model_->readAll(st));
  }

  bool isSatisfied(const ob::State* st) const override { return isSatisfied(st, nullptr); }

  bool isSatisfied(const ob::State* st, double* distance) const override {
    const std::vector<Eigen::VectorXd> q = model_->readAll(st);
    const double d = model_->goalDistance(q);
    if (distance != nullptr) *distance = d;
    if (d > model_->options().connectRadius) return false;
    const double t = model_->time(st);
    if (t < 0.0) return false;
    return model_->finish(q, model_->stepOf(t), model_->options().clearance).has_value();
  }

  void sampleGoal(ob::State* st) const override {
    double earliest = 0.0;
    for (std::size_t i = 0; i < model_->count(); ++i) {
      const RobotModel& m = model_->robots()[i];
      Eigen::VectorXd s = Eigen::VectorXd::Zero(m.type->stateDim);
      s.head<2>() = m.robot->goalPosition();
      if (m.type->yawIndex >= 0) {
        s[m.type->yawIndex] =
            model_->options().yawTolerance ? m.robot->goal[m.type->yawIndex] : rng_.uniformReal(-kPi, kPi);
      }
      model_->write(s, i, st);
      earliest = std::max(earliest,
                          (s.head<2>() - m.robot->startPosition()).norm() / std::max(1e-6, m.type->maxSpeed));
    }
    const double horizon = model_->horizon();
    model_->setTime(st, earliest >= horizon
                            ? horizon
                            : rng_.uniformReal(earliest, std::min(horizon, 2.0 * earliest + 30.0)));
  }

  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

 private:
  ModelPtr model_;
  mutable ompl::RNG rng_;
};

/// Minimum arrival time; any finite cost satisfies it, so SST stops at its first exact solution.
class MinimumTimeObjective : public ob::OptimizationObjective {
 public:
  MinimumTimeObjective(const ob::SpaceInformationPtr& si, ModelPtr model)
      : ob::OptimizationObjective(si), model_(std::move(model)) {
    description_ = "minimum time";
    setCostThreshold(infiniteCost());
  }
  ob::Cost stateCost(const ob::State* /*s*/) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(std::abs(model_->time(s2) - model_->time(s1)));
  }

 private:
  ModelPtr model_;
};

/// KPIECE1's projection: the positions of the first (at most two) robots.
class PositionProjection : public ob::ProjectionEvaluator {
 public:
  PositionProjection(const ob::StateSpace* space, ModelPtr model)
      : ob::ProjectionEvaluator(space), model_(std::move(model)) {}
  unsigned int getDimension() const override {
    return static_cast<unsigned int>(2 * std::min<std::size_t>(2, model_->count()));
  }
  void defaultCellSizes() override { cellSizes_.assign(getDimension(), model_->options().kpieceCellSize); }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    for (std::size_t i = 0; i < std::min<std::size_t>(2, model_->count()); ++i) {
      const double* p = Model::reals(state, model_->robots()[i].posSub);
      projection[static_cast<Eigen::Index>(2 * i)] = p[0];
      projection[static_cast<Eigen::Index>(2 * i + 1)] = p[1];
    }
  }

 private:
  ModelPtr model_;
};

class SeededSST : public oc::SST {
 public:
  SeededSST(const oc::SpaceInformationPtr& si, std::uint_fast32_t seed) : oc::SST(si) {
    rng_.setLocalSeed(seed);
  }
  SeededSST(const SeededSST&) = delete;
  SeededSST& operator=(const SeededSST&) = delete;
  // OMPL 1.5.2's SST::freeMemory deletes its witnesses without freeing the state and control
  // each one allocated (LeakSanitizer reports them); free those first.
  ~SeededSST() override {
    if (!witnesses_) return;
    std::vector<Motion*> witnesses;
    witnesses_->list(witnesses);
    for (Motion* w : witnesses) {
      if (w->state_ != nullptr) si_->freeState(w->state_);
      if (w->control_ != nullptr) siC_->freeControl(w->control_);
      w->state_ = nullptr;
      w->control_ = nullptr;
    }
  }
};
class SeededRRT : public oc::RRT {
 public:
  SeededRRT(const oc::SpaceInformationPtr& si, std::uint_fast32_t seed) : oc::RRT(si) {
    rng_.setLocalSeed(seed);
  }
};
class SeededKPIECE1 : public oc::KPIECE1 {
 public:
  SeededKPIECE1(const oc::SpaceInformationPtr& si, std::uint_fast32_t seed) : oc::KPIECE1(si) {
    rng_.setLocalSeed(seed);
  }
};

std::shared_ptr<ob::CompoundStateSpace> makeSpace(const Model& model, double timeWeight) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  const Workspace& ws = model.workspace();
  for (const RobotModel& m : model.robots()) {
    auto pos = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds b(2);
    b.setLow(0, ws.min.x());
    b.setHigh(0, ws.max.x());
    b.setLow(1, ws.min.y());
    b.setHigh(1, ws.max.y());
    pos->setBounds(b);
    space->addSubspace(pos, 1.0);
    if (m.yawSub >= 0) space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 0.5);
    if (m.extraSub >= 0) {
      const auto k = static_cast<unsigned int>(m.extra.size());
      auto extra = std::make_shared<ob::RealVectorStateSpace>(k);
      ob::RealVectorBounds eb(k);
      for (unsigned int j = 0; j < k; ++j) {
        eb.setLow(j, m.extraLo[j]);
        eb.setHigh(j, m.extraHi[j]);
      }
      extra->setBounds(eb);
      space->addSubspace(extra, model.options().velocityWeight);
    }
  }
  auto time = std::make_shared<ob::RealVectorStateSpace>(1);
  ob::RealVectorBounds tb(1);
  tb.setLow(0, 0.0);
  tb.setHigh(0, model.horizon() + 1.0);
  time->setBounds(tb);
  space->addSubspace(time, timeWeight);
  return space;
}

std::string validateInputs(const std::vector<Robot>& robots, const ControlPlanningOptions& o) {
  if (robots.empty()) return "no robots to plan";
  if (!(o.dt > 0.0) || !std::isfinite(o.dt)) return fmt::format("dt must be positive, got {}", o.dt);
  if (o.minSteps < 1 || o.maxSteps < o.minSteps) {
    return fmt::format("control duration [{}, {}] steps is not a valid range", o.minSteps, o.maxSteps);
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotType* t = robots[i].type.get();
    if (t == nullptr) return fmt::format("robot {} has no type", i);
    if (!canPlan(*t))
      return fmt::format("robot {}: type '{}' has no propagator or steering manoeuvre", i, t->name);
    for (int c = 2; c < t->stateDim; ++c) {
      if (c == t->yawIndex || (t->footprint.trailer && c == t->footprint.trailer->yawIndex)) continue;
      const auto k = static_cast<std::size_t>(c);
      if (!std::isfinite(t->stateLower[k]) || !std::isfinite(t->stateUpper[k])) {
        return fmt::format("robot {}: state component '{}' of type '{}' is unbounded", i, t->stateNames[k],
                           t->name);
      }
    }
    if (robots[i].start.size() != t->stateDim || robots[i].goal.size() != t->stateDim) {
      return fmt::format("robot {}: start or goal does not have {} components", i, t->stateDim);
    }
  }
  return {};
}

/// Appends `actions` to trajectory `t`, integrating them from its last state.
void extend(Trajectory& t, const RobotType& type, const Actions& actions, double dt) {
  for (const Eigen::VectorXd& u : actions) {
    t.states.push_back(type.propagate(t.states.back(), u, dt));
    t.actions.push_back(u);
  }
}

/// Re-checks assembled trajectories step by step (robots that have arrived hold still), with a
/// slightly smaller clearance to absorb the rounding between OMPL's states and these.
bool recheck(const Model& model, const std::vector<Trajectory>& trajectories) {
  const double clearance = 0.5 * model.options().clearance;
  std::size_t length = 0;
  for (const Trajectory& t : trajectories) length = std::max(length, t.states.size());
  const auto at = [&](std::size_t k) {
    std::vector<Eigen::VectorXd> q;
    for (const Trajectory& t : trajectories) q.push_back(t.states[std::min(k, t.states.size() - 1)]);
    return q;
  };
  for (std::size_t k = 0; k + 1 < length; ++k) {
    if (!model.stepValid(at(k), at(k + 1), k, clearance)) return false;
  }
  const std::vector<Eigen::VectorXd> rest = at(length - 1);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (!model.atGoal(i, rest[i])) return false;
  }
  return model.restValid(rest, length - 1, clearance);
}

// The tree's trajectories completed by the finishing manoeuvre (brake, then the primitives
// from rest) from their last states after `steps` steps, and checked again: into `result`.
bool assemble(const Model& model, const std::vector<Robot>& robots, const ControlPlanningOptions& options,
              std::vector<Trajectory> trajectories, std::size_t steps, ControlPlanningResult& result) {
  const std::size_t n = robots.size();
  const double dt = options.dt;
  const Model* const modelPtr = &model;
  std::vector<Eigen::VectorXd> last;
  for (const Trajectory& t : trajectories) last.push_back(t.states.back());
  const auto finish = modelPtr->finish(last, steps, options.clearance);
  if (!finish) {
    result.message = "the finishing manoeuvre failed on the re-integrated states (rounding)";
    return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    extend(trajectories[i], *robots[i].type, (*finish)[i], dt);
    // Braking leaves velocities of the order of 1e-17: the rest is exact.
    for (int v : robots[i].type->velocityIndices) {
      if (std::abs(trajectories[i].states.back()[v]) <= kRestTolerance)
        trajectories[i].states.back()[v] = 0.0;
    }
  }
  if (!recheck(*modelPtr, trajectories)) {
    spdlog::warn("kino: an assembled trajectory failed its own check; not returned");
    result.message = "internal: the assembled trajectory failed its own check";
    return false;
  }
  result.trajectories = std::move(trajectories);
  result.solved = true;
  return true;
}

// The control space (the types' action bounds, seeded samplers) and the space information over
// `space`: the propagator (returned in `propagator`), the step and control durations, validity.
std::shared_ptr<oc::SpaceInformation> makeSpaceInformation(
    const std::shared_ptr<const Model>& model, const ControlPlanningOptions& options,
    const std::shared_ptr<ob::CompoundStateSpace>& space, std::shared_ptr<KinoPropagator>& propagator) {
  const double dt = options.dt;
  const std::uint64_t seed = options.seed;
  auto cspace =
      std::make_shared<oc::RealVectorControlSpace>(space, static_cast<unsigned int>(model->actionDim()));
  ob::RealVectorBounds cb(static_cast<unsigned int>(model->actionDim()));
  for (const RobotModel& m : model->robots()) {
    for (Eigen::Index j = 0; j < m.actionDim; ++j) {
      cb.setLow(static_cast<unsigned int>(m.actionOffset + j),
                m.type->actionLower[static_cast<std::size_t>(j)]);
      cb.setHigh(static_cast<unsigned int>(m.actionOffset + j),
                 m.type->actionUpper[static_cast<std::size_t>(j)]);
    }
  }
  cspace->setBounds(cb);
  auto controlCounter = std::make_shared<std::uint64_t>(0);
  cspace->setControlSamplerAllocator(
      [seed, controlCounter](const oc::ControlSpace* c) -> oc::ControlSamplerPtr {
        return std::make_shared<SeededControlSampler>(c, deriveSeed32(seed, {200 + (*controlCounter)++}));
      });

  auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
  propagator = std::make_shared<KinoPropagator>(si.get(), model);
  si->setStatePropagator(propagator);
  si->setPropagationStepSize(dt);
  si->setMinMaxControlDuration(static_cast<unsigned int>(options.minSteps),
                               static_cast<unsigned int>(options.maxSteps));
  si->setStateValidityChecker(std::make_shared<KinoValidityChecker>(si, model));
  if (options.planner == ControlPlannerKind::Rrt && options.controlSamples > 1) {
    const auto k = static_cast<unsigned int>(options.controlSamples);
    si->setDirectedControlSamplerAllocator(
        [k](const oc::SpaceInformation* s) -> oc::DirectedControlSamplerPtr {
          return std::make_shared<oc::SimpleDirectedControlSampler>(s, k);
        });
  }
  si->setup();
  return si;
}

// The OMPL control planner of `options.planner`, seeded from `options.seed`.
ob::PlannerPtr makePlanner(const std::shared_ptr<oc::SpaceInformation>& si,
                           const ControlPlanningOptions& options) {
  const std::uint_fast32_t plannerSeed = deriveSeed32(options.seed, {400});
  ob::PlannerPtr planner;
  switch (options.planner) {
    case ControlPlannerKind::Sst: {
      auto sst = std::make_shared<SeededSST>(si, plannerSeed);
      sst->setGoalBias(options.goalBias);
      sst->setSelectionRadius(options.sstSelectionRadius);
      sst->setPruningRadius(options.sstPruningRadius);
      planner = sst;
      break;
    }
    case ControlPlannerKind::Rrt: {
      auto rrt = std::make_shared<SeededRRT>(si, plannerSeed);
      rrt->setGoalBias(options.goalBias);
      planner = rrt;
      break;
    }
    case ControlPlannerKind::Kpiece1: {
      auto kpiece = std::make_shared<SeededKPIECE1>(si, plannerSeed);
      kpiece->setGoalBias(options.goalBias);
      planner = kpiece;
      break;
    }
  }
  return planner;
}

// The solution's controls applied to the initial states with each type's propagator; `steps`
// counts the time steps.
std::vector<Trajectory> reintegrate(const oc::PathControl& solution, const Model& model,
                                    const std::vector<Robot>& robots, std::vector<Trajectory> trajectories,
                                    double dt, std::size_t& steps) {
  const std::size_t n = robots.size();
  const auto* path = &solution;
  for (std::size_t c = 0; c < path->getControlCount(); ++c) {
    const double* u = path->getControl(c)->as<oc::RealVectorControlSpace::ControlType>()->values;
    const long count = std::lround(path->getControlDuration(c) / dt);
    for (std::size_t i = 0; i < n; ++i) {
      const RobotModel& m = model.robots()[i];
      const Eigen::VectorXd action = Eigen::Map<const Eigen::VectorXd>(u + m.actionOffset, m.actionDim);
      extend(trajectories[i], *robots[i].type, Actions(static_cast<std::size_t>(count), action), dt);
    }
    steps += static_cast<std::size_t>(count);
  }
  return trajectories;
}

}  // namespace

bool canPlan(const RobotType& type) {
  // A first-order type without primitives (a car with a trailer) reaches its goal in the tree
  // itself: it stops at any state, so a tree state within the tolerance is a final state.
  return hasPrimitives(type) || (type.hasDynamics() && type.velocityIndices.empty() && type.stateDim >= 2 &&
                                 !type.actionLower.empty());
}

ControlPlanningResult planControl(const Workspace& workspace, const Robot& robot,
                                  const std::vector<MovingDisk>& others,
                                  const ControlPlanningOptions& options, const StopCondition& stop) {
  return planControlJoint(workspace, std::vector<Robot>{robot}, others, options, stop);
}

ControlPlanningResult planControlJoint(const Workspace& workspace, const std::vector<Robot>& robots,
                                       const std::vector<MovingDisk>& others,
                                       const ControlPlanningOptions& options, const StopCondition& stop) {
  omplx::installLogBridge();
  const auto started = std::chrono::steady_clock::now();
  ControlPlanningResult result;
  if (std::string why = validateInputs(robots, options); !why.empty()) {
    result.message = why;
    return result;
  }
  auto model = std::make_shared<const Model>(workspace, robots, others, options);
  const std::size_t n = robots.size();
  const double dt = options.dt;

  std::vector<Eigen::VectorXd> starts;
  for (const Robot& r : robots) starts.push_back(r.start);
  if (!model->stateValid(starts, 0, options.clearance)) {
    result.message = fmt::format("the start is within the clearance ({} m) of an obstacle or another robot",
                                 options.clearance);
    return result;
  }

  std::vector<Trajectory> initial(n);
  for (std::size_t i = 0; i < n; ++i) initial[i].states.push_back(robots[i].start);

  // Already close enough to steer straight there and stop?
  if (model->goalDistance(starts) <= options.connectRadius && model->finish(starts, 0, options.clearance)) {
    assemble(*model, robots, options, initial, 0, result);
    result.seconds = secondsSince(started);
    return result;
  }

  const double timeWeight = model->hasOthers() ? options.timeWeight : 0.0;
  auto space = makeSpace(*model, timeWeight);
  auto samplerCounter = std::make_shared<std::uint64_t>(0);
  const std::uint64_t seed = options.seed;
  space->setStateSamplerAllocator(
      [model, seed, samplerCounter](const ob::StateSpace* s) -> ob::StateSamplerPtr {
        return std::make_shared<KinoStateSampler>(s, model, deriveSeed32(seed, {100 + (*samplerCounter)++}));
      });
  space->registerDefaultProjection(std::make_shared<PositionProjection>(space.get(), model));

  std::shared_ptr<KinoPropagator> propagator;
  auto si = makeSpaceInformation(model, options, space, propagator);

  ob::ScopedState<> start(space);
  for (std::size_t i = 0; i < n; ++i) model->write(robots[i].start, i, start.get());
  model->setTime(start.get(), 0.0);

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(start);
  pdef->setGoal(std::make_shared<KinoGoal>(si, model, deriveSeed32(seed, {300})));
  pdef->setOptimizationObjective(std::make_shared<MinimumTimeObjective>(si, model));

  const ob::PlannerPtr planner = makePlanner(si, options);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(omplx::toOmpl(stop));
  result.propagations = propagator->steps();
  result.seconds = secondsSince(started);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
    result.stopped = stop.shouldStop();
    result.message =
        fmt::format("{} found no exact solution in {:.2f} s ({} propagation steps; {})",
                    toString(options.planner), result.seconds, result.propagations, status.asString());
    return result;
  }

  // Re-integrate the controls with the type's propagator: the trajectory then obeys it exactly.
  std::size_t steps = 0;
  std::vector<Trajectory> trajectories =
      reintegrate(*pdef->getSolutionPath()->as<oc::PathControl>(), *model, robots, initial, dt, steps);
  assemble(*model, robots, options, std::move(trajectories), steps, result);
  result.seconds = secondsSince(started);
  spdlog::debug("kino {}: {} robot(s), {} in {:.3f} s, {} propagation steps, {} plan steps",
                toString(options.planner), n, result.solved ? "solved" : result.message, result.seconds,
                result.propagations, steps);
  return result;
}

}  // namespace cipher::kino
