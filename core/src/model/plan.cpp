#include "cipher/model/plan.hpp"

#include <algorithm>
#include <cmath>

namespace cipher {

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved:
      return "solved";
    case PlanStatus::Failed:
      return "failed";
    case PlanStatus::Timeout:
      return "timeout";
    case PlanStatus::Cancelled:
      return "cancelled";
    case PlanStatus::InvalidRequest:
      return "invalid_request";
  }
  return "failed";
}

bool parsePlanStatus(const std::string& text, PlanStatus& out) {
  for (PlanStatus s : {PlanStatus::Solved, PlanStatus::Failed, PlanStatus::Timeout, PlanStatus::Cancelled,
                       PlanStatus::InvalidRequest}) {
    if (text == toString(s)) {
      out = s;
      return true;
    }
  }
  return false;
}

Eigen::Vector2d Trajectory::positionAt(double t, double dt) const {
  if (states.empty()) return Eigen::Vector2d::Zero();
  if (t <= 0.0) return states.front().head<2>();
  const double k = t / dt;
  const auto last = states.size() - 1;
  if (k >= static_cast<double>(last)) return states.back().head<2>();
  const auto i = static_cast<std::size_t>(std::floor(k));
  const double f = k - static_cast<double>(i);
  return (1.0 - f) * states[i].head<2>() + f * states[i + 1].head<2>();
}

double Trajectory::pathLength() const {
  double length = 0.0;
  for (std::size_t k = 1; k < states.size(); ++k)
    length += (states[k].head<2>() - states[k - 1].head<2>()).norm();
  return length;
}

double Plan::makespan() const {
  std::size_t longest = 0;
  for (const auto& t : result) longest = std::max(longest, t.states.size());
  return longest == 0 ? 0.0 : static_cast<double>(longest - 1) * dt;
}

double Plan::sumOfCosts() const {
  double sum = 0.0;
  for (const auto& t : result) sum += t.pathLength();
  return sum;
}

}  // namespace cipher
