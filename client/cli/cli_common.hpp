#pragma once

// What the `cipher` subcommands share: exit codes, the interrupt token, the progress display.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "cipher/client/client.hpp"
#include "cipher/planning/progress.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/planning/stop_condition.hpp"

namespace cipher::cli {

// Exit codes, shared by every subcommand.
constexpr int kSolved = 0;     // plan solved / plan valid / picture written
constexpr int kNotSolved = 1;  // planning failed, timed out or was cancelled / plan invalid
constexpr int kBadInput = 2;   // unreadable or invalid instance, plan or option
constexpr int kTransport = 3;  // no server reachable, server lost, or no answer in time (server mode)

/// Cancelled by SIGINT / SIGTERM (main installs the handler).
cipher::CancelToken& interruptToken();

/// A solved plan gets its execution dependencies (deriveDependencies; kept when a server sent
/// them) unless `skip` (then it has none).
void addDependencies(const cipher::Problem& problem, cipher::Plan& plan, bool skip);

// ---- through a DDS server (plan, replan, status, cancel) ----

/// --security of the subcommand that runs (one value: only one subcommand runs).
std::string& securityDir();

/// DDS settings. CIPHER_DDS_PROFILES names a profiles file when `profiles` is empty,
/// CIPHER_DDS_SECURITY an identity folder when --security is not given.
cipher::client::ClientOptions clientOptions(int domain, const std::string& profiles, bool shm);

/// The DDS client, or null (logged) when the transport cannot be set up (exit kTransport).
std::unique_ptr<cipher::client::Client> connect(const cipher::client::ClientOptions& options);

/// Goal options for `server` (empty: the least loaded), found within `serverTimeout` seconds;
/// resubmissions are logged.
cipher::client::GoalOptions goalOptions(const std::string& server, double serverTimeout);

/// Waits for a goal's result; Ctrl-C (interruptToken) cancels the goal on the server.
cipher::client::GoalResult awaitGoal(const cipher::client::GoalHandle& handle);

/// The exit code of a goal that got no plan file's worth of answer (transport error: kTransport;
/// rejected: kBadInput for a bad request, named by the server, else kTransport), logged; nullopt
/// for a result to write (succeeded, aborted, timed out, canceled).
std::optional<int> exitOfUnanswered(const cipher::client::GoalResult& result, const std::string& what,
                                    int domain);

/// --option NAME=VALUE flags into `request.options`; InputError (field `--option`) otherwise.
void setPlannerOptions(cipher::PlanRequest& request, const std::vector<std::string>& options);

// Shows progress events: on a terminal as one status line rewritten in place (phase changes,
// fallbacks and the verdict stay on screen), otherwise as plain log lines on stderr.
class ProgressDisplay : public cipher::ProgressObserver {
 public:
  explicit ProgressDisplay(bool terminal) : terminal_(terminal) {}
  ~ProgressDisplay() override { finish(); }
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  void onEvent(const cipher::ProgressEvent& event) override {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string text = cipher::describe(event);
    if (!terminal_) {
      spdlog::info("{}", text);
      return;
    }
    const bool keep = std::holds_alternative<cipher::events::PhaseFinished>(event) ||
                      std::holds_alternative<cipher::events::FallbackEntered>(event) ||
                      std::holds_alternative<cipher::events::MapfSolved>(event) ||
                      std::holds_alternative<cipher::events::ConflictsFound>(event) ||
                      std::holds_alternative<cipher::events::PlanValidated>(event);
    std::string line = text.substr(0, 110);
    line.resize(std::max(line.size(), width_), ' ');
    fmt::print(stderr, "\r{}", line);
    width_ = keep ? 0 : text.substr(0, 110).size();
    if (keep) fmt::print(stderr, "\n");
    std::fflush(stderr);
  }

  void finish() {
    if (terminal_ && width_ > 0) fmt::print(stderr, "\n");
    width_ = 0;
  }

 private:
  bool terminal_;
  std::size_t width_ = 0;
  std::mutex mutex_;
};

}  // namespace cipher::cli
