// `cipher-server`: the Fast DDS planning service.

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <mutex>
#include <optional>
#include <thread>

#include "cipher/model/errors.hpp"
#include "cipher/server/config.hpp"
#include "cipher/server/server.hpp"

namespace {

/// Exit status when the shutdown itself hangs (see ShutdownWatchdog).
constexpr int kShutdownHung = 4;

/// Last resort against a shutdown that never ends (e.g. a Fast DDS 2.9 writer deadlocked
/// against a leaving reader, seen once with the asynchronous result writer, DDS_NOTES.md):
/// armed when the first SIGINT/SIGTERM arrives, it ends the process with exit status 4 when the
/// graceful stop takes longer than `limit`, or at once on a second SIGINT/SIGTERM. Goals still
/// running are then lost without an answer (their clients fail with a transport error when the
/// lease runs out).
class ShutdownWatchdog {
 public:
  ShutdownWatchdog(std::chrono::milliseconds limit, const sigset_t& signals)
      : signals_(signals), deadline_(std::chrono::steady_clock::now() + limit), thread_([this] { run(); }) {}
  ~ShutdownWatchdog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  ShutdownWatchdog(const ShutdownWatchdog&) = delete;
  ShutdownWatchdog& operator=(const ShutdownWatchdog&) = delete;

 private:
  void run() {
    while (true) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        if (changed_.wait_for(lock, std::chrono::milliseconds(100), [this] { return done_; })) return;
      }
      const timespec now{0, 0};
      if (sigtimedwait(&signals_, nullptr, &now) > 0) giveUp("a second SIGINT/SIGTERM arrived");
      if (std::chrono::steady_clock::now() > deadline_)
        giveUp("the graceful shutdown did not finish in time");
    }
  }
  [[noreturn]] static void giveUp(const char* why) {
    spdlog::critical("{}: exiting now without finishing the shutdown (exit {})", why, kShutdownHung);
    spdlog::default_logger()->flush();
    std::_Exit(kShutdownHung);
  }

  sigset_t signals_;
  std::chrono::steady_clock::time_point deadline_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace

int main(int argc, char** argv) {
  auto logger = spdlog::stderr_color_mt("cipher-server");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%^%l%$] [%t] %v");

  CLI::App app{"cipher-server: multi-robot motion planning over Fast DDS"};
  std::string configPath;
  int domain = -1;
  int workers = -1;
  std::string serverId;
  std::string logLevel;
  std::string profiles;
  std::string participantProfile;
  std::string security;
  app.add_option("--config", configPath, "server configuration (config/server.yaml)");
  app.add_option("--domain", domain, "DDS domain id (overrides the config)");
  app.add_option("--workers", workers, "planning threads, 0 = one per core (overrides the config)");
  app.add_option("--id", serverId, "server id, unique in the domain (default: host-pid-n)");
  app.add_option("--profiles", profiles, "Fast DDS XML profiles file (overrides the config)");
  app.add_option(
      "--participant-profile", participantProfile,
      "participant profile: cipher_participant_udp (UDP, default) or cipher_participant (SHM+UDP)");
  app.add_option("--security", security,
                 "DDS-Security identity folder (scripts/security/make-identities.sh; overrides the config)");
  app.add_option("--log-level", logLevel, "trace, debug, info, warn, error (overrides the config)");
  app.footer(
      "Stops gracefully on SIGINT/SIGTERM (exit 0). Exit 2 on a bad configuration, 3 on a DDS error, 4 when "
      "the\n"
      "graceful stop hangs (shutdown_grace_s + 12.5 s) or a second SIGINT/SIGTERM arrives during it.");
  CLI11_PARSE(app, argc, argv);

  cipher::server::ServerConfig config;
  try {
    if (!configPath.empty()) config = cipher::server::loadServerConfig(configPath);
  } catch (const cipher::InputError& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  if (domain >= 0) config.domain = domain;
  if (workers >= 0) config.workers = static_cast<unsigned>(workers);
  if (!serverId.empty()) config.serverId = serverId;
  if (!logLevel.empty()) config.logLevel = logLevel;
  if (!profiles.empty()) config.profilesFile = profiles;
  if (!participantProfile.empty()) config.participantProfile = participantProfile;
  if (!security.empty()) config.securityDir = security;
  spdlog::set_level(spdlog::level::from_str(config.logLevel));

  // Signals are taken synchronously by this thread; every other thread inherits the mask.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  try {
    std::optional<ShutdownWatchdog> watchdog;  // outlives the server: covers its destruction too
    cipher::server::Server server(config);
    int received = 0;
    while (received <= 0) {
      const timespec period{1, 0};
      received = sigtimedwait(&signals, nullptr, &period);
    }
    spdlog::info("server={} received {}, shutting down", server.id(),
                 received == SIGINT ? "SIGINT" : "SIGTERM");
    // The stop takes at most the grace period, the 2.5 s of acknowledgement waits and the
    // workers' cancel latency; 10 s more is a hang.
    watchdog.emplace(
        std::chrono::milliseconds(static_cast<long long>(config.shutdownGraceS * 1000.0) + 12500), signals);
    server.stop();
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 3;
  }
  return 0;
}
