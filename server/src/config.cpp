#include "cipher/server/config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "cipher/model/errors.hpp"

namespace cipher::server {

namespace {

template <typename T>
void read(const YAML::Node& root, const char* key, T& out, const std::string& path) {
  const YAML::Node node = root[key];
  if (!node) return;
  try {
    out = node.as<T>();
  } catch (const YAML::Exception& e) {
    throw InputError(InputErrorCode::InvalidValue, key, -1,
                     fmt::format("cannot read '{}': {}", key, e.what()), path);
  }
}

// A size given in MB (MiB, fractions allowed) into `bytes`.
void readMegabytes(const YAML::Node& root, const char* key, std::size_t& bytes, const std::string& path) {
  double mb = static_cast<double>(bytes) / double(1 << 20);
  read(root, key, mb, path);
  if (!(mb >= 0.0) || !(mb <= 1e9)) {
    throw InputError(InputErrorCode::InvalidValue, key, -1,
                     fmt::format("{} must be a number of MB >= 0, got {}", key, mb), path);
  }
  bytes = static_cast<std::size_t>(mb * double(1 << 20));
}

}  // namespace

ServerConfig loadServerConfig(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(InputErrorCode::FileNotFound, "", -1, "no such file", path);
  } catch (const YAML::Exception& e) {
    throw InputError(InputErrorCode::MalformedYaml, "", -1, fmt::format("YAML syntax error: {}", e.what()),
                     path);
  }
  ServerConfig config;
  if (!root || root.IsNull()) return config;
  if (!root.IsMap()) throw InputError(InputErrorCode::MalformedYaml, "", -1, "expected a mapping", path);
  static const char* const known[] = {"domain",
                                      "server_id",
                                      "workers",
                                      "planning_threads",
                                      "queue_size",
                                      "max_robots",
                                      "max_obstacles",
                                      "max_workspace_cells",
                                      "default_planner",
                                      "default_time_limit_s",
                                      "max_time_limit_s",
                                      "default_options",
                                      "log_level",
                                      "profiles",
                                      "participant_profile",
                                      "shutdown_grace_s",
                                      "status_period_s",
                                      "result_cache_size",
                                      "result_cache_mb",
                                      "plan_keep_s",
                                      "plan_keep_count",
                                      "plan_keep_mb",
                                      "client_match_timeout_s",
                                      "worker_niceness",
                                      "unique_id_wait_s",
                                      "security",
                                      "admins"};
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok)
      throw InputError(InputErrorCode::InvalidValue, key, -1, fmt::format("unknown key '{}'", key), path);
  }
  read(root, "domain", config.domain, path);
  read(root, "server_id", config.serverId, path);
  read(root, "workers", config.workers, path);
  read(root, "planning_threads", config.planningThreads, path);
  read(root, "queue_size", config.queueSize, path);
  read(root, "max_robots", config.maxRobots, path);
  read(root, "max_obstacles", config.limits.maxObstacles, path);
  read(root, "max_workspace_cells", config.limits.maxWorkspaceCells, path);
  read(root, "default_planner", config.defaultPlanner, path);
  read(root, "default_time_limit_s", config.defaultTimeLimitS, path);
  read(root, "max_time_limit_s", config.maxTimeLimitS, path);
  read(root, "default_options", config.defaultOptions, path);
  read(root, "log_level", config.logLevel, path);
  read(root, "profiles", config.profilesFile, path);
  read(root, "participant_profile", config.participantProfile, path);
  read(root, "shutdown_grace_s", config.shutdownGraceS, path);
  read(root, "status_period_s", config.statusPeriodS, path);
  read(root, "result_cache_size", config.resultCacheSize, path);
  readMegabytes(root, "result_cache_mb", config.resultCacheBytes, path);
  read(root, "plan_keep_s", config.planKeepS, path);
  if (!(config.planKeepS >= 0.0) || !(config.planKeepS <= 1e9)) {
    throw InputError(InputErrorCode::InvalidValue, "plan_keep_s", -1,
                     fmt::format("plan_keep_s must be a number of seconds >= 0, got {}", config.planKeepS),
                     path);
  }
  read(root, "plan_keep_count", config.planKeepCount, path);
  readMegabytes(root, "plan_keep_mb", config.planKeepBytes, path);
  read(root, "client_match_timeout_s", config.clientMatchTimeoutS, path);
  read(root, "unique_id_wait_s", config.uniqueIdWaitS, path);
  read(root, "worker_niceness", config.workerNiceness, path);
  if (config.workerNiceness < 0 || config.workerNiceness > 19) {
    throw InputError(InputErrorCode::InvalidValue, "worker_niceness", -1,
                     fmt::format("worker_niceness must be 0..19, got {}", config.workerNiceness), path);
  }
  read(root, "security", config.securityDir, path);
  std::vector<std::string> admins;
  read(root, "admins", admins, path);
  config.admins.insert(admins.begin(), admins.end());
  if (config.domain < 0 || config.domain > 232) {
    throw InputError(InputErrorCode::InvalidValue, "domain", -1, "domain id must be in [0, 232]", path);
  }
  if (config.queueSize == 0) {
    throw InputError(InputErrorCode::InvalidValue, "queue_size", -1, "queue_size must be at least 1", path);
  }
  if (!config.profilesFile.empty() && std::filesystem::path(config.profilesFile).is_relative()) {
    config.profilesFile =
        (std::filesystem::path(path).parent_path() / config.profilesFile).lexically_normal().string();
  }
  if (!config.securityDir.empty() && std::filesystem::path(config.securityDir).is_relative()) {
    config.securityDir =
        (std::filesystem::path(path).parent_path() / config.securityDir).lexically_normal().string();
  }
  return config;
}

}  // namespace cipher::server
