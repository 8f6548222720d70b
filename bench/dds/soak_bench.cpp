// cipher-dds-soak: does a server's memory stay flat over many goals? One cipher-server child
// process (one worker, the shipped result cache bounds), one client keeping `window` goals in
// flight until `goals` have been answered; the server's resident memory (VmRSS) is sampled every
// `goals / samples` goals. Every answer is checked (succeeded and validated, or a typed
// rejection); a lost goal fails the run.

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <deque>
#include <fstream>
#include <string>

#include "cipher/client/client.hpp"
#include "cipher/validate/validate.hpp"
#include "dds_support.hpp"  // cipher_dds_support (tests/support): lanes(), ChildServer

namespace {

using cipher::client::Client;
using cipher::client::Millis;
using Clock = std::chrono::steady_clock;

// Resident memory of a process in MB (0 when it cannot be read).
double residentMb(pid_t pid) {
  std::ifstream status(fmt::format("/proc/{}/status", pid));
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cipher-dds-soak: server memory over many goals on loopback"};
  std::string serverExe = CIPHER_SERVER_EXE;
  std::string profiles = CIPHER_PROFILES_FILE;
  std::string participantProfile = "cipher_participant_udp";
  int domain = 95;
  int goals = 10000;
  int window = 8;
  int samples = 20;
  int robots = 4;
  app.add_option("--server-exe", serverExe, "cipher-server executable")->capture_default_str();
  app.add_option("--profiles", profiles, "Fast DDS XML profiles")->capture_default_str();
  app.add_option("--participant-profile", participantProfile,
                 "cipher_participant_udp (UDP, default) or cipher_participant (SHM+UDP)")
      ->capture_default_str();
  app.add_option("--domain", domain, "DDS domain id")->capture_default_str();
  app.add_option("--goals", goals, "goals to send")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--window", window, "goals in flight at once")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--samples", samples, "memory samples")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--robots", robots, "robots per goal")->capture_default_str()->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::warn);

  cipher::testing::ChildServer server(
      serverExe,
      cipher::testing::serverArgs(domain, "soak", profiles, participantProfile, {"--workers", "1"}));
  cipher::client::ClientOptions options;
  options.transport.domain = domain;
  options.transport.profilesFile = profiles;
  options.transport.participantProfile = participantProfile;
  Client client(options);
  if (!client.waitForServers(Millis(15000))) {
    fmt::print(stderr, "no server\n");
    return 3;
  }
  const cipher::Problem problem = cipher::testing::lanes(robots, 20.0);
  cipher::PlanRequest request;
  request.planner = "decoupled-rrt";
  request.timeLimitS = 10;

  fmt::print("# cipher-dds-soak: {} goals of {} robots, {} in flight, one server (1 worker)\n\n", goals,
             robots, window);
  fmt::print("| goals answered | server RSS (MB) | elapsed (s) |\n|---|---|---|\n");
  const auto start = Clock::now();
  const int every = std::max(1, goals / samples);
  fmt::print("| 0 | {:.1f} | 0.0 |\n", residentMb(server.pid()));
  std::deque<cipher::client::GoalHandle> inFlight;
  int sent = 0;
  int answered = 0;
  int succeeded = 0;
  int rejected = 0;
  double firstMb = 0.0;
  double lastMb = 0.0;
  while (answered < goals) {
    while (sent < goals && static_cast<int>(inFlight.size()) < window) {
      request.seed = static_cast<std::uint64_t>(sent + 1);
      inFlight.push_back(client.sendGoal(problem, request));
      ++sent;
    }
    const auto result = inFlight.front().result().get();
    inFlight.pop_front();
    ++answered;
    if (result.outcome == cipher::client::Outcome::Succeeded) {
      if (!cipher::validatePlan(problem, result.plan).valid()) {
        fmt::print(stderr, "goal {}: a plan that fails validation\n", result.goalId);
        return 1;
      }
      ++succeeded;
    } else if (result.outcome == cipher::client::Outcome::Rejected) {
      ++rejected;
    } else {
      fmt::print(stderr, "goal {}: {} ({})\n", result.goalId, cipher::client::toString(result.outcome),
                 result.message);
      return 1;
    }
    if (answered % every == 0) {
      lastMb = residentMb(server.pid());
      if (firstMb == 0.0) firstMb = lastMb;
      fmt::print("| {} | {:.1f} | {:.1f} |\n", answered, lastMb,
                 std::chrono::duration<double>(Clock::now() - start).count());
    }
  }
  fmt::print(
      "\nanswered {} of {}: {} succeeded (validated), {} rejected; server RSS {:.1f} MB after {} goals, "
      "{:.1f} MB after {} ({:+.1f} MB)\n",
      answered, goals, succeeded, rejected, firstMb, every, lastMb, goals, lastMb - firstMb);
  return 0;
}
