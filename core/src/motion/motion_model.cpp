#include "cipher/motion/motion_model.hpp"

#include <fmt/format.h>

#include <cmath>

namespace cipher {

PathFollowing MotionModel::follow(const Eigen::VectorXd& from,
                                  const std::vector<Eigen::Vector2d>& path) const {
  PathFollowing f;
  f.start = from;
  if (!settings_.kinodynamic) {
    f.samples = discretizePolyline(path, maxStep());
    return f;
  }
  kino::SteeringOptions steering;
  steering.dt = settings_.dt;
  const RobotType& type = *robot_->type;
  if (settings_.goalYaw && type.yawIndex >= 0) steering.goalYaw = robot_->goal[type.yawIndex];
  f.primitives = kino::continueAlong(type, from, path, steering);
  f.samples = f.primitives->positions();
  return f;
}

kino::PrimitiveTrack MotionModel::brake(const Eigen::VectorXd& state) const {
  if (!settings_.kinodynamic) {
    kino::PrimitiveTrack still;
    still.states.push_back(state);
    still.restable.push_back(1);
    return still;
  }
  return kino::brakeToRest(*robot_->type, state, settings_.dt);
}

Eigen::Vector2d MotionModel::restPosition(const Eigen::VectorXd& from) const {
  return brake(from).states.back().head<2>();
}

std::optional<Trajectory> MotionModel::timeAlong(const PathFollowing& following,
                                                 const std::vector<MovingDisk>& others,
                                                 VelocityTuningOptions tuning,
                                                 const StopCondition& stop) const {
  tuning.dt = settings_.dt;
  if (!following.primitives) {
    return tuneVelocity(following.samples, robot_->radius(), following.start, robot_->type->yawIndex, others,
                        tuning, stop);
  }
  tuning.canWait = following.primitives->restable;
  tuning.allowBackUp = following.primitives->reversible;
  const auto schedule = tuneSchedule(following.samples, robot_->radius(), others, tuning, stop);
  if (!schedule) return std::nullopt;
  return kino::realize(*following.primitives, *schedule);
}

std::string MotionModel::unsupportedReason(int index) const {
  if (!settings_.kinodynamic) return {};
  const RobotType& type = *robot_->type;
  if (!kino::hasPrimitives(type)) {
    return fmt::format("robot {}: type '{}' has no motion primitives", index, type.name);
  }
  for (int c : type.velocityIndices) {
    if (robot_->start[c] != 0.0) {
      return fmt::format("robot {}: start {} = {} is not at rest; kinodynamic paths start from rest", index,
                         type.stateNames[static_cast<std::size_t>(c)], robot_->start[c]);
    }
  }
  return {};
}

std::string unsupportedReason(const Problem& problem, const MotionSettings& settings) {
  for (std::size_t i = 0; i < problem.robots.size(); ++i) {
    std::string why = MotionModel(problem.robots[i], settings).unsupportedReason(static_cast<int>(i));
    if (!why.empty()) return why;
  }
  return {};
}

}  // namespace cipher
