#include "dds_support.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>

#include "cipher/model/robot_types.hpp"

extern char** environ;

namespace cipher::testing {

Problem lanes(int robots, double length) {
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

std::vector<std::string> serverArgs(int domain, const std::string& id, const std::string& profiles,
                                    const std::string& participantProfile, std::vector<std::string> extra) {
  std::vector<std::string> args = {
      "--domain",         std::to_string(domain), "--id", id, "--profiles", profiles, "--participant-profile",
      participantProfile, "--log-level",          "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

ChildServer::ChildServer(const std::string& exe, std::vector<std::string> args) {
  args.insert(args.begin(), exe);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  if (posix_spawn(&pid_, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0) pid_ = 0;
}

void ChildServer::signal(int sig) const {
  if (pid_ != 0) kill(pid_, sig);
}

int ChildServer::stop(std::chrono::milliseconds timeout) {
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

}  // namespace cipher::testing
