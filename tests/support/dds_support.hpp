#pragma once

// What the DDS tests (tests/dds) and the DDS benchmarks (bench/dds) both need: problems that any
// planner solves at once, and cipher-server child processes. Library cipher_dds_support.

#include <sys/types.h>

#include <chrono>
#include <csignal>  // the signals ChildServer::signal sends
#include <string>
#include <vector>

#include "cipher/model/problem.hpp"

namespace cipher::testing {

/// `robots` unicycles on parallel lanes `length` m long across an open workspace: every plan is
/// easy (so the numbers measure the service, not the planner), and a robot needs length / 0.05
/// states (v_max 0.5 m/s, dt 0.1 s).
Problem lanes(int robots, double length = 50.0);

/// The arguments of a cipher-server on `domain` with id `id` and the given profiles (log level
/// warn), followed by `extra`.
std::vector<std::string> serverArgs(int domain, const std::string& id, const std::string& profiles,
                                    const std::string& participantProfile,
                                    std::vector<std::string> extra = {});

/// A cipher-server child process, stopped with SIGTERM (SIGKILL if it ignores that) at the end.
class ChildServer {
 public:
  ChildServer(const std::string& exe, std::vector<std::string> args);
  ~ChildServer() { stop(); }
  ChildServer(const ChildServer&) = delete;
  ChildServer& operator=(const ChildServer&) = delete;

  bool started() const { return pid_ != 0; }
  pid_t pid() const { return pid_; }
  void signal(int sig) const;
  /// SIGTERM, then the exit status (-1 when it was killed by a signal, or had to be after
  /// `timeout`).
  int stop(std::chrono::milliseconds timeout = std::chrono::milliseconds(10000));

 private:
  pid_t pid_ = 0;
  int status_ = -1;
};

}  // namespace cipher::testing
