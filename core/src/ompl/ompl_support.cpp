#include "cipher/ompl/ompl_support.hpp"

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <mutex>

#include "cipher/geometry/geometry.hpp"
#include "cipher/planning/seeds.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace cipher::omplx {

namespace {

class SpdlogOutputHandler : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    switch (level) {
      case ompl::msg::LOG_ERROR:
        spdlog::warn("ompl: {}", text);
        break;  // planners recover from these
      case ompl::msg::LOG_WARN:
        spdlog::debug("ompl: {}", text);
        break;
      default:
        spdlog::trace("ompl: {}", text);
        break;
    }
  }
};

class SeededRealVectorSampler : public ob::RealVectorStateSampler {
 public:
  SeededRealVectorSampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class DiskSetValidityChecker : public ob::StateValidityChecker {
 public:
  DiskSetValidityChecker(const ob::SpaceInformationPtr& si, std::shared_ptr<const DiskSet> disks)
      : ob::StateValidityChecker(si), disks_(std::move(disks)) {}
  bool isValid(const ob::State* state) const override {
    return disks_->valid(state->as<ob::RealVectorStateSpace::StateType>()->values);
  }

 private:
  std::shared_ptr<const DiskSet> disks_;
};

class DiskSetMotionValidator : public ob::MotionValidator {
 public:
  DiskSetMotionValidator(const ob::SpaceInformationPtr& si, std::shared_ptr<const DiskSet> disks)
      : ob::MotionValidator(si), disks_(std::move(disks)) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    if (!si_->isValid(s2)) {
      ++invalid_;
      return false;
    }
    const bool ok = disks_->motionValid(values(s1), values(s2));
    (ok ? valid_ : invalid_)++;
    return ok;
  }

  // The last valid point is found by bisection on the exact check (rarely used by the planners
  // Cipher runs; RRT-Connect and the simplifier call the two-state version).
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& lastValid) const override {
    if (checkMotion(s1, s2)) return true;
    double lo = 0.0;
    double hi = 1.0;
    ob::State* probe = si_->allocState();
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      si_->getStateSpace()->interpolate(s1, s2, mid, probe);
      if (si_->isValid(probe) && disks_->motionValid(values(s1), values(probe))) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    if (lastValid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lo, lastValid.first);
    lastValid.second = lo;
    si_->freeState(probe);
    return false;
  }

 private:
  static const double* values(const ob::State* s) {
    return s->as<ob::RealVectorStateSpace::StateType>()->values;
  }
  std::shared_ptr<const DiskSet> disks_;
};

}  // namespace

void installLogBridge() {
  static std::once_flag once;
  static SpdlogOutputHandler handler;
  std::call_once(once, [] {
    ompl::msg::useOutputHandler(&handler);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  });
}

ob::PlannerTerminationCondition toOmpl(const StopCondition& stop) {
  return ob::PlannerTerminationCondition([stop] { return stop.shouldStop(); });
}

std::shared_ptr<ob::RealVectorStateSpace> makePositionSpace(const Workspace& ws, int k) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(2 * k));
  ob::RealVectorBounds bounds(static_cast<unsigned int>(2 * k));
  for (int i = 0; i < k; ++i) {
    bounds.setLow(static_cast<unsigned int>(2 * i), ws.min.x());
    bounds.setHigh(static_cast<unsigned int>(2 * i), ws.max.x());
    bounds.setLow(static_cast<unsigned int>(2 * i + 1), ws.min.y());
    bounds.setHigh(static_cast<unsigned int>(2 * i + 1), ws.max.y());
  }
  space->setBounds(bounds);
  return space;
}

void seedSamplers(ob::StateSpace& space, std::uint64_t seed, SamplerFactory factory) {
  if (!factory) {
    factory = [](const ob::StateSpace* s, std::uint_fast32_t local) -> ob::StateSamplerPtr {
      return std::make_shared<SeededRealVectorSampler>(s, local);
    };
  }
  // Samplers are allocated in a fixed order by one planning thread, so a counter gives each its
  // own reproducible stream.
  auto counter = std::make_shared<std::uint64_t>(0);
  space.setStateSamplerAllocator([seed, counter, factory](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return factory(s, deriveSeed32(seed, {(*counter)++}));
  });
}

SeededRRTConnect::SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint64_t seed)
    : og::RRTConnect(si) {
  rng_.setLocalSeed(deriveSeed32(seed, {1000}));
}

SeededPathSimplifier::SeededPathSimplifier(const ob::SpaceInformationPtr& si, std::uint64_t seed)
    : og::PathSimplifier(si) {
  rng_.setLocalSeed(deriveSeed32(seed, {2000}));
}

DiskSet::DiskSet(const Workspace& ws, std::vector<double> radii, double clearance)
    : ws_(ws), radii_(std::move(radii)), clearance_(clearance) {}

bool DiskSet::valid(const double* q) const {
  const int k = count();
  for (int i = 0; i < k; ++i) {
    const Eigen::Vector2d p(q[2 * i], q[2 * i + 1]);
    if (!ws_.contains(p)) return false;
    const double r = radii_[static_cast<std::size_t>(i)] + clearance_;
    if (!geometry::diskClearOfObstacles(p, r, ws_)) return false;
    for (const StaticDisk& d : staticDisks_) {
      if ((p - d.center).squaredNorm() < (r + d.radius) * (r + d.radius)) return false;
    }
    for (int j = i + 1; j < k; ++j) {
      const double rr = r + radii_[static_cast<std::size_t>(j)];
      if ((p - Eigen::Vector2d(q[2 * j], q[2 * j + 1])).squaredNorm() < rr * rr) return false;
    }
  }
  return true;
}

bool DiskSet::motionValid(const double* a, const double* b) const {
  const int k = count();
  for (int i = 0; i < k; ++i) {
    const Eigen::Vector2d a0(a[2 * i], a[2 * i + 1]);
    const Eigen::Vector2d a1(b[2 * i], b[2 * i + 1]);
    // The workspace is convex, so a segment with both ends inside stays inside.
    if (!ws_.contains(a0) || !ws_.contains(a1)) return false;
    const double r = radii_[static_cast<std::size_t>(i)] + clearance_;
    if (!geometry::sweptDiskClearOfObstacles(a0, a1, r, ws_)) return false;
    for (const StaticDisk& d : staticDisks_) {
      if (geometry::pointSegmentDistance(d.center, a0, a1) < r + d.radius) return false;
    }
    for (int j = i + 1; j < k; ++j) {
      const Eigen::Vector2d b0(a[2 * j], a[2 * j + 1]);
      const Eigen::Vector2d b1(b[2 * j], b[2 * j + 1]);
      if (geometry::closestApproach(a0, a1, b0, b1).distance < r + radii_[static_cast<std::size_t>(j)])
        return false;
    }
  }
  return true;
}

void useDiskSet(const ob::SpaceInformationPtr& si, std::shared_ptr<const DiskSet> disks) {
  si->setStateValidityChecker(std::make_shared<DiskSetValidityChecker>(si, disks));
  si->setMotionValidator(std::make_shared<DiskSetMotionValidator>(si, disks));
}

std::vector<Eigen::VectorXd> pathStates(const og::PathGeometric& path, int dimension) {
  std::vector<Eigen::VectorXd> out;
  out.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const double* v = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
    out.emplace_back(Eigen::Map<const Eigen::VectorXd>(v, dimension));
  }
  return out;
}

}  // namespace cipher::omplx
