#pragma once

// What the DDS tests (tests/dds) and the loopback benchmark (bench/dds) both need: problems that
// any planner solves at once, and cipher-server child processes.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "cipher/model/problem.hpp"
#include "cipher/model/robot_types.hpp"

extern char** environ;

namespace cipher::testing {

/// `robots` unicycles on parallel lanes `length` m long across an open workspace: every plan is
/// easy (so the numbers measure the service, not the planner), and a robot needs length / 0.05
/// states (v_max 0.5 m/s, dt 0.1 s).
inline Problem lanes(int robots, double length = 50.0) {
  Problem problem;
  problem.workspace.min = Eigen::Vector2d(0, 0);
  problem.workspace.max = Eigen::Vector2d(length + 10.0, 3.0 + 1.6 * robots);
  const RobotTypePtr type = findRobotType("unicycle_first_order_0_sphere");
  for (int i = 0; i < robots; ++i) {
    Robot r;
    r.type = type;
    r.start = Eigen::Vector3d(5, 2 + 1.6 * i, 0);
    r.goal = Eigen::Vector3d(5 + length, 2 + 1.6 * i, 0);
    problem.robots.push_back(r);
  }
  return problem;
}

/// The arguments of a cipher-server on `domain` with id `id` and the given profiles (log level
/// warn), followed by `extra`.
inline std::vector<std::string> serverArgs(int domain, const std::string& id, const std::string& profiles,
                                           const std::string& participantProfile,
                                           std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {
      "--domain",         std::to_string(domain), "--id", id, "--profiles", profiles, "--participant-profile",
      participantProfile, "--log-level",          "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

/// A cipher-server child process, stopped with SIGTERM (SIGKILL if it ignores that) at the end.
class ChildServer {
 public:
  ChildServer(const std::string& exe, std::vector<std::string> args) {
    args.insert(args.begin(), exe);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0) pid_ = 0;
  }
  ~ChildServer() { stop(); }
  ChildServer(const ChildServer&) = delete;
  ChildServer& operator=(const ChildServer&) = delete;

  bool started() const { return pid_ != 0; }
  pid_t pid() const { return pid_; }
  void signal(int sig) const {
    if (pid_ != 0) kill(pid_, sig);
  }
  /// SIGTERM, then the exit status (-1 when it was killed by a signal, or had to be after
  /// `timeout`).
  int stop(std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
    if (pid_ == 0) return status_;
    kill(pid_, SIGTERM);
    const auto giveUp = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > giveUp) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        pid_ = 0;
        return status_ = -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    pid_ = 0;
    return status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = 0;
  int status_ = -1;
};

}  // namespace cipher::testing
