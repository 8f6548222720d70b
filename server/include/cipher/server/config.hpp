#pragma once

#include <cstddef>
#include <map>
#include <set>
#include <string>

#include "cipher/planning/admission.hpp"

namespace cipher {
class PlannerRegistry;
}

namespace cipher::server {

/// Server settings: config/server.yaml (every key documented there), overridable by flags.
struct ServerConfig {
  int domain = 0;        ///< DDS domain id
  std::string serverId;  ///< unique id in the domain; empty: "<hostname>-<pid>-<n>"
  unsigned workers = 0;  ///< planning threads; 0: one per core
  /// Threads one plan may use (planners with a `threads` parameter), at most the cores not busy
  /// with other goals when it starts; a goal's own `threads` option is capped the same way.
  /// 0: the cores divided among the workers (at least 1).
  unsigned planningThreads = 0;
  std::size_t queueSize = 64;   ///< goals waiting for a worker; beyond it: REJECTED QUEUE_FULL
  std::size_t maxRobots = 256;  ///< larger problems: REJECTED TOO_MANY_ROBOTS
  /// Obstacles, workspace cells, string lengths (max_obstacles, max_workspace_cells); robots:
  /// maxRobots above. Beyond them: REJECTED LIMIT_EXCEEDED naming the field.
  AdmissionLimits limits;
  std::string defaultPlanner = "cipher";
  double defaultTimeLimitS = 30.0;                    ///< when a goal says 0
  double maxTimeLimitS = 600.0;                       ///< longer goals are clamped to it
  std::map<std::string, std::string> defaultOptions;  ///< for the default planner when a goal has none
  std::string logLevel = "info";
  std::string profilesFile;  ///< Fast DDS XML profiles; empty: built-in QoS (same values)
  std::string participantProfile = "cipher_participant_udp";  ///< UDP only (TransportOptions::udpOnly)
  double shutdownGraceS = 2.0;        ///< on SIGINT/SIGTERM running goals get this long, then are cancelled
  double statusPeriodS = 1.0;         ///< ServerStatus heartbeat
  std::size_t resultCacheSize = 256;  ///< finished results kept for ResultRequest / cancel replies
  std::size_t resultCacheBytes = std::size_t{256} << 20;  ///< ... holding at most this much memory
  /// Solved plans kept for replans by id (ReplanRequest.based_on): this long after they were
  /// sent, at most planKeepCount of them holding at most planKeepBytes (oldest out first). A
  /// replan naming one no longer kept is refused with PLAN_EXPIRED.
  double planKeepS = 600.0;
  std::size_t planKeepCount = 256;
  std::size_t planKeepBytes = std::size_t{512} << 20;
  /// How long a reply waits for the client's readers to match (a server discovering many new
  /// clients at once may match a client's readers seconds after receiving its goal); below the
  /// clients' response timeout (10 s) so the reply still reaches a waiting client.
  double clientMatchTimeoutS = 8.0;
  /// Nice increment of the planning threads (Linux): planning yields the CPU to the transport
  /// threads, so discovery and replies stay prompt while every worker plans. 0: same priority.
  int workerNiceness = 10;
  /// At start, how long to listen for another live server with the same id (then: refuse to
  /// start); 0: no check.
  double uniqueIdWaitS = 1.0;
  /// DDS-Security identity folder (docs/SECURITY.md); empty: security off.
  std::string securityDir;
  /// Identities (certificate CN, DDS-Security only) that may cancel or re-fetch anyone's goals.
  std::set<std::string> admins;
  /// Planners served (not in the file); nullptr: PlannerRegistry::builtin(). Must outlive the server.
  const PlannerRegistry* registry = nullptr;
};

/// Reads a server.yaml. Relative `profiles` and `security` paths are resolved against the file's
/// folder.
/// Throws cipher::InputError naming the file and key.
ServerConfig loadServerConfig(const std::string& path);

}  // namespace cipher::server
