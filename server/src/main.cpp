// `cipher-server`: the Fast DDS planning service.

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <csignal>
#include <ctime>

#include "cipher/model/errors.hpp"
#include "cipher/server/config.hpp"
#include "cipher/server/server.hpp"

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
  app.add_option("--config", configPath, "server configuration (config/server.yaml)");
  app.add_option("--domain", domain, "DDS domain id (overrides the config)");
  app.add_option("--workers", workers, "planning threads, 0 = one per core (overrides the config)");
  app.add_option("--id", serverId, "server id, unique in the domain (default: host-pid-n)");
  app.add_option("--profiles", profiles, "Fast DDS XML profiles file (overrides the config)");
  app.add_option("--participant-profile", participantProfile,
                 "participant profile: cipher_participant (SHM+UDP) or cipher_participant_udp");
  app.add_option("--log-level", logLevel, "trace, debug, info, warn, error (overrides the config)");
  app.footer("Stops gracefully on SIGINT/SIGTERM (exit 0). Exit 2 on a bad configuration, 3 on a DDS error.");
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
  spdlog::set_level(spdlog::level::from_str(config.logLevel));

  // Signals are taken synchronously by this thread; every other thread inherits the mask.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  try {
    cipher::server::Server server(config);
    int received = 0;
    while (received <= 0) {
      const timespec period{1, 0};
      received = sigtimedwait(&signals, nullptr, &period);
    }
    spdlog::info("server={} received {}, shutting down", server.id(),
                 received == SIGINT ? "SIGINT" : "SIGTERM");
    server.stop();
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 3;
  }
  return 0;
}
