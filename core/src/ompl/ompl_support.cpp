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

ob::PlannerTerminationCondition toOmpl(const StopCondition& stop, std::size_t maxIterations) {
  ob::PlannerTerminationCondition stopped = toOmpl(stop);
  if (maxIterations == 0) return stopped;
  auto iterations = std::make_shared<std::size_t>(0);
  return ob::PlannerTerminationCondition(
      [iterations, maxIterations, stopped]() { return ++*iterations > maxIterations || stopped(); });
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
    : ws_(ws), obstacles_(ws), radii_(std::move(radii)), clearance_(clearance) {}

void DiskSet::setStaticDisks(std::vector<StaticDisk> disks) {
  staticDisks_ = std::move(disks);
  maxStaticRadius_ = 0.0;
  for (const StaticDisk& d : staticDisks_) maxStaticRadius_ = std::max(maxStaticRadius_, d.radius);
  gridStart_.clear();
  gridDisks_.clear();
  gridNx_ = gridNy_ = 0;
  if (staticDisks_.size() < 16) return;  // a linear scan is as fast
  // Cells of a few disk diameters, at most 256 per side and about four per disk (phase 3 sets a
  // few dozen disks once per robot: a grid over the whole workspace of cells 0.4 m wide would
  // cost more to build than the search saves). Only the speed depends on the cell size.
  const Eigen::Vector2d extent = ws_.max - ws_.min;
  gridOrigin_ = ws_.min;
  const double perDisk =
      std::sqrt(extent.x() * extent.y() / (4.0 * static_cast<double>(staticDisks_.size())));
  gridCell_ = std::max({4.0 * maxStaticRadius_, perDisk, extent.x() / 256.0, extent.y() / 256.0, 1e-6});
  gridNx_ = static_cast<int>(std::floor(extent.x() / gridCell_)) + 1;
  gridNy_ = static_cast<int>(std::floor(extent.y() / gridCell_)) + 1;
  const auto cellOf = [this](const Eigen::Vector2d& c) {
    const int x =
        std::clamp(static_cast<int>(std::floor((c.x() - gridOrigin_.x()) / gridCell_)), 0, gridNx_ - 1);
    const int y =
        std::clamp(static_cast<int>(std::floor((c.y() - gridOrigin_.y()) / gridCell_)), 0, gridNy_ - 1);
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(gridNx_) + static_cast<std::size_t>(x);
  };
  gridStart_.assign(static_cast<std::size_t>(gridNx_) * static_cast<std::size_t>(gridNy_) + 1, 0);
  for (const StaticDisk& d : staticDisks_) ++gridStart_[cellOf(d.center) + 1];
  for (std::size_t c = 1; c < gridStart_.size(); ++c) gridStart_[c] += gridStart_[c - 1];
  gridDisks_.resize(staticDisks_.size());
  std::vector<std::size_t> fill(gridStart_.begin(), gridStart_.end() - 1);
  for (std::size_t k = 0; k < staticDisks_.size(); ++k)
    gridDisks_[fill[cellOf(staticDisks_[k].center)]++] = k;
}

template <typename F>
bool DiskSet::forStaticDisksNear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double reach,
                                 F&& f) const {
  if (gridNx_ == 0) {
    for (const StaticDisk& d : staticDisks_) {
      if (!f(d)) return false;
    }
    return true;
  }
  // Centres outside the grid were clamped into its border cells, so clamping the query does too.
  const double r = reach + maxStaticRadius_;
  const auto index = [this](double v, double origin, int n) {
    return std::clamp(static_cast<int>(std::floor((v - origin) / gridCell_)), 0, n - 1);
  };
  const int x0 = index(lo.x() - r, gridOrigin_.x(), gridNx_);
  const int x1 = index(hi.x() + r, gridOrigin_.x(), gridNx_);
  const int y0 = index(lo.y() - r, gridOrigin_.y(), gridNy_);
  const int y1 = index(hi.y() + r, gridOrigin_.y(), gridNy_);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const std::size_t c =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(gridNx_) + static_cast<std::size_t>(x);
      for (std::size_t k = gridStart_[c]; k < gridStart_[c + 1]; ++k) {
        if (!f(staticDisks_[gridDisks_[k]])) return false;
      }
    }
  }
  return true;
}

bool DiskSet::valid(const double* q) const {
  const int k = count();
  for (int i = 0; i < k; ++i) {
    const Eigen::Vector2d p(q[2 * i], q[2 * i + 1]);
    if (!ws_.contains(p)) return false;
    const double r = radii_[static_cast<std::size_t>(i)] + clearance_;
    if (!obstacles_.diskClear(p, r)) return false;
    const bool clear = forStaticDisksNear(p, p, r, [&p, r](const StaticDisk& d) {
      return (p - d.center).squaredNorm() >= (r + d.radius) * (r + d.radius);
    });
    if (!clear) return false;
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
    if (!obstacles_.sweptDiskClear(a0, a1, r)) return false;
    const bool clear =
        forStaticDisksNear(a0.cwiseMin(a1), a0.cwiseMax(a1), r, [&a0, &a1, r](const StaticDisk& d) {
          return geometry::pointSegmentDistance(d.center, a0, a1) >= r + d.radius;
        });
    if (!clear) return false;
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
