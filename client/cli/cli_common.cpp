#include "cli_common.hpp"

#include "cipher/execution/dependencies.hpp"
#include "cipher/model/errors.hpp"

namespace cipher::cli {

cipher::CancelToken& interruptToken() {
  static cipher::CancelToken token;
  return token;
}

void addDependencies(const cipher::Problem& problem, cipher::Plan& plan, bool skip) {
  if (skip || plan.status != cipher::PlanStatus::Solved) return;
  plan.execution = cipher::deriveDependencies(problem, plan);
}

void setPlannerOptions(cipher::PlanRequest& request, const std::vector<std::string>& options) {
  for (const std::string& option : options) {
    const auto eq = option.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw cipher::InputError(cipher::InputErrorCode::InvalidOption, "--option", -1,
                               fmt::format("'{}' is not NAME=VALUE", option));
    }
    request.options[option.substr(0, eq)] = option.substr(eq + 1);
  }
}

}  // namespace cipher::cli
