#include "cli_common.hpp"

#include <chrono>
#include <cstdlib>
#include <future>

#include "cipher/execution/dependencies.hpp"
#include "cipher/model/errors.hpp"

namespace cipher::cli {

cipher::CancelToken& interruptToken() {
  static cipher::CancelToken token;
  return token;
}

void addDependencies(const cipher::Problem& problem, cipher::Plan& plan, bool skip) {
  if (skip || plan.status != cipher::PlanStatus::Solved) {
    plan.execution.reset();
    return;
  }
  if (!plan.execution) plan.execution = cipher::deriveDependencies(problem, plan);
}

std::string& securityDir() {
  static std::string dir;
  return dir;
}

cipher::client::ClientOptions clientOptions(int domain, const std::string& profiles, bool shm) {
  cipher::client::ClientOptions options;
  options.transport.domain = domain;
  options.transport.profilesFile = profiles;
  if (options.transport.profilesFile.empty()) {
    if (const char* env = std::getenv("CIPHER_DDS_PROFILES")) options.transport.profilesFile = env;
  }
  options.transport.udpOnly = !shm;
  if (shm) options.transport.participantProfile = "cipher_participant";
  options.transport.securityDir = securityDir();
  if (options.transport.securityDir.empty()) {
    if (const char* env = std::getenv("CIPHER_DDS_SECURITY")) options.transport.securityDir = env;
  }
  return options;
}

std::unique_ptr<cipher::client::Client> connect(const cipher::client::ClientOptions& options) {
  try {
    return std::make_unique<cipher::client::Client>(options);
  } catch (const std::exception& e) {
    spdlog::error("DDS transport error: {}", e.what());
    return nullptr;
  }
}

cipher::client::GoalOptions goalOptions(const std::string& server, double serverTimeout) {
  cipher::client::GoalOptions options;
  options.serverId = server;
  options.serverTimeout = std::chrono::milliseconds(static_cast<long long>(serverTimeout * 1000.0));
  options.onResubmit = [](const std::string& from, const std::string& to, const std::string& why) {
    spdlog::warn("{}: goal resubmitted to server {} (was on {})", why, to, from);
  };
  return options;
}

cipher::client::GoalResult awaitGoal(const cipher::client::GoalHandle& handle) {
  auto future = handle.result();
  bool cancelRequested = false;
  while (future.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
    if (interruptToken().cancelled() && !cancelRequested) {
      cancelRequested = true;
      spdlog::warn("interrupted: cancelling goal {}", handle.goalId());
      handle.cancel();
    }
  }
  return future.get();
}

std::optional<int> exitOfUnanswered(const cipher::client::GoalResult& result, const std::string& what,
                                    int domain) {
  switch (result.outcome) {
    case cipher::client::Outcome::TransportError:
      spdlog::error("{} (exit 3: start `cipher-server --domain {}` or check `cipher status --domain {}`)",
                    result.message, domain, domain);
      return kTransport;
    case cipher::client::Outcome::Rejected:
      if (result.badInput) {
        spdlog::error("{}: rejected by server {}: {}", what, result.serverId, result.message);
        return kBadInput;
      }
      spdlog::error("rejected by server {} ({}): {}", result.serverId, result.errorCode, result.message);
      return kTransport;
    default:
      return std::nullopt;
  }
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
