// cipher-dds-bench: the DDS service on loopback, against cipher-server child processes.
//  1. Overhead: round trip (goal written -> result received) minus the server's planning time,
//     median, p90 and p99, for 2-, 16- and 32-robot plans.
//  2. Burst: 200 goals from 4 clients at once against 1 and 2 servers: all answered, none lost,
//     throughput.
// --security DIR (made by `scripts/security/make-identities.sh DIR bench server-2`) runs both
// with DDS-Security: servers DIR/server and DIR/server-2, clients DIR/bench.

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "cipher/client/client.hpp"
#include "cipher/validate/validate.hpp"
#include "dds_support.hpp"  // tests/dds: lanes(), ChildServer

namespace {

using cipher::client::Client;
using cipher::client::Millis;
using cipher::testing::ChildServer;
using cipher::testing::lanes;
using Clock = std::chrono::steady_clock;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i =
      std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5));
  return v[i];
}

cipher::client::ClientOptions clientOptions(int domain, const std::string& profiles,
                                            const std::string& profile, const std::string& securityDir) {
  cipher::client::ClientOptions options;
  options.transport.domain = domain;
  options.transport.profilesFile = profiles;
  options.transport.participantProfile = profile;
  options.transport.securityDir = securityDir;
  return options;
}

// Extra cipher-server arguments: the config file, and the identity `name` under `security`.
std::vector<std::string> serverExtra(const std::string& config, const std::string& security,
                                     const std::string& name) {
  std::vector<std::string> extra = {"--config", config};
  if (!security.empty()) {
    extra.push_back("--security");
    extra.push_back(security + "/" + name);
  }
  return extra;
}

// What the command line sets.
struct Options {
  std::string serverExe = CIPHER_SERVER_EXE;
  std::string profiles = CIPHER_PROFILES_FILE;
  std::string participantProfile = "cipher_participant_udp";
  int domain = 90;
  int rounds = 50;
  int burst = 200;
  int clients = 4;
  std::string security;
};

// A cipher-server config file for this process (several benchmarks, or users, may run at once):
// one worker, a queue for the whole burst.
std::string writeServerConfig() {
  const std::string config =
      (std::filesystem::temp_directory_path() / fmt::format("cipher-dds-bench-{}.yaml", getpid())).string();
  {
    std::ofstream out(config);
    out << "workers: 1\nqueue_size: 1000\nstatus_period_s: 0.5\nlog_level: warn\n";
  }
  return config;
}

// 1. Overhead: `rounds` goals (after 3 warm-up ones) per robot count against one server; a row
// of round trip, overhead and planning time per count. 0, or the exit code of a failure.
int measureOverhead(const Options& options, const std::string& config, const std::string& clientIdentity) {
  ChildServer server(
      options.serverExe,
      cipher::testing::serverArgs(options.domain, "bench-0", options.profiles, options.participantProfile,
                                  serverExtra(config, options.security, "server")));
  Client client(clientOptions(options.domain, options.profiles, options.participantProfile, clientIdentity));
  if (!client.waitForServers(Millis(15000))) {
    fmt::print(stderr, "no server\n");
    return 3;
  }
  fmt::print(
      "| robots | goals | round trip median (ms) | round trip p90 (ms) | overhead median (ms) | "
      "overhead p90 (ms) | overhead p99 (ms) | planning median (ms) "
      "|\n|---|---|---|---|---|---|---|---|\n");
  for (int robots : {2, 16, 32}) {
    const cipher::Problem problem = lanes(robots);
    cipher::PlanRequest request;
    request.planner = "decoupled-rrt";
    request.timeLimitS = 10;
    std::vector<double> overhead;
    std::vector<double> roundTrip;
    std::vector<double> planning;
    for (int i = 0; i < options.rounds + 3; ++i) {
      request.seed = static_cast<std::uint64_t>(i + 1);
      const auto future = client.sendGoal(problem, request).result();
      const cipher::client::GoalResult& result = future.get();
      if (result.outcome != cipher::client::Outcome::Succeeded ||
          !cipher::validatePlan(problem, result.plan).valid()) {
        fmt::print(stderr, "{} robots: goal not solved: {}\n", robots, result.message);
        return 1;
      }
      if (i < 3) continue;  // warm-up
      roundTrip.push_back(result.roundTripS * 1e3);
      planning.push_back(result.plan.planningTimeS * 1e3);
      overhead.push_back((result.roundTripS - result.plan.planningTimeS) * 1e3);
    }
    fmt::print("| {} | {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} |\n", robots, options.rounds,
               percentile(roundTrip, 0.5), percentile(roundTrip, 0.9), percentile(overhead, 0.5),
               percentile(overhead, 0.9), percentile(overhead, 0.99), percentile(planning, 0.5));
  }
  return 0;
}

// 2. Burst: `burst` goals from `clients` clients at once against `servers` servers (on domain
// + servers); a row of answered, lost and duplicate goals and the throughput. 0, or the exit code
// of a failure.
int measureBurst(const Options& options, int servers, const std::string& config,
                 const std::string& clientIdentity) {
  const int d = options.domain + servers;
  std::vector<std::unique_ptr<ChildServer>> procs;
  for (int s = 0; s < servers; ++s) {
    procs.push_back(std::make_unique<ChildServer>(
        options.serverExe, cipher::testing::serverArgs(
                               d, fmt::format("burst-{}", s), options.profiles, options.participantProfile,
                               serverExtra(config, options.security, s == 0 ? "server" : "server-2"))));
  }
  std::vector<std::unique_ptr<Client>> cs;
  for (int c = 0; c < options.clients; ++c) {
    cs.push_back(std::make_unique<Client>(
        clientOptions(d, options.profiles, options.participantProfile, clientIdentity)));
    if (!cs.back()->waitForServers(Millis(15000), static_cast<std::size_t>(servers))) {
      fmt::print(stderr, "servers not found\n");
      return 3;
    }
  }
  const cipher::Problem problem = lanes(2);
  cipher::PlanRequest request;
  request.planner = "decoupled-rrt";
  request.timeLimitS = 30;
  std::vector<cipher::client::GoalHandle> handles;
  const auto start = Clock::now();
  std::vector<std::thread> senders;
  std::mutex mutex;
  for (int c = 0; c < options.clients; ++c) {
    senders.emplace_back([&, c] {
      for (int i = c; i < options.burst; i += options.clients) {
        auto h = cs[static_cast<std::size_t>(c)]->sendGoal(problem, request);
        std::lock_guard<std::mutex> lock(mutex);
        handles.push_back(h);
      }
    });
  }
  for (auto& t : senders) t.join();
  int answered = 0;
  int succeeded = 0;
  std::set<std::string> ids;
  std::map<std::string, int> perServer;
  for (const auto& h : handles) {
    if (h.result().wait_for(Millis(120000)) != std::future_status::ready) continue;
    const auto r = h.result().get();
    if (r.outcome == cipher::client::Outcome::TransportError) continue;
    ++answered;
    ids.insert(r.goalId);
    ++perServer[r.serverId];
    if (r.outcome == cipher::client::Outcome::Succeeded && cipher::validatePlan(problem, r.plan).valid())
      ++succeeded;
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  std::string split;
  for (const auto& [sid, n] : perServer) split += fmt::format("{}={} ", sid, n);
  fmt::print("| {} | {} | {} | {} | {} | {} | {} | {:.2f} | {:.1f} | {}|\n", servers, options.clients,
             options.burst, answered, succeeded, options.burst - answered,
             answered - static_cast<int>(ids.size()), wall, answered / wall, split);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cipher-dds-bench: DDS service overhead and burst throughput on loopback"};
  Options options;
  app.add_option("--server-exe", options.serverExe, "cipher-server executable")->capture_default_str();
  app.add_option("--profiles", options.profiles, "Fast DDS XML profiles")->capture_default_str();
  app.add_option("--participant-profile", options.participantProfile,
                 "cipher_participant_udp (UDP, default) or cipher_participant (SHM+UDP)")
      ->capture_default_str();
  app.add_option("--domain", options.domain, "first DDS domain id used")->capture_default_str();
  app.add_option("--rounds", options.rounds, "goals per robot count for the overhead numbers")
      ->capture_default_str();
  app.add_option("--burst", options.burst, "goals in the burst")->capture_default_str();
  app.add_option("--clients", options.clients, "clients sending the burst")->capture_default_str();
  app.add_option("--security", options.security,
                 "DDS-Security: folder of `make-identities.sh DIR bench server-2` (servers server, server-2; "
                 "clients bench)");
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::warn);

  const std::string config = writeServerConfig();
  const std::string clientIdentity = options.security.empty() ? "" : options.security + "/bench";
  fmt::print("# Cipher DDS loopback benchmark ({} transport, security {})\n\n", options.participantProfile,
             options.security.empty() ? "off" : "on");
  if (const int failed = measureOverhead(options, config, clientIdentity); failed != 0) return failed;

  // 2. Burst against 1 and 2 servers.
  fmt::print(
      "\n| servers | clients | goals | answered | succeeded | lost | duplicate | wall (s) | goals/s | "
      "per server |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (int servers : {1, 2}) {
    if (const int failed = measureBurst(options, servers, config, clientIdentity); failed != 0) return failed;
  }
  std::remove(config.c_str());
  return 0;
}
