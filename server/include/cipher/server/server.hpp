#pragma once

#include <memory>
#include <string>

#include "cipher/server/config.hpp"

namespace cipher::server {

/// The Fast DDS planning service: receives goals addressed to its id, checks them, queues them
/// (bounded), plans them on a worker pool with cipher::runPlanner (each goal with its own
/// deadline and cancel token; every plan validated), streams progress and answers each goal with
/// exactly one result. Publishes its ServerStatus (TRANSIENT_LOCAL) so clients can pick the least
/// loaded server. Construction starts it; stop() (or the destructor) shuts it down gracefully.
class Server {
 public:
  /// Throws std::runtime_error when the DDS entities cannot be created.
  explicit Server(ServerConfig config);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Stops accepting goals, cancels queued ones, gives running ones `shutdownGraceS` to finish
  /// and then cancels them; every goal is answered before the entities are deleted. Idempotent.
  void stop();

  const std::string& id() const;
  const ServerConfig& config() const;

  struct Counters {
    std::size_t queued = 0;
    std::size_t active = 0;
    unsigned long long completed = 0;
    unsigned long long rejected = 0;
    std::size_t cachedResults = 0;     ///< finished results kept for ResultRequest
    std::size_t cachedBytes = 0;       ///< their memory (OutgoingResult::memoryBytes)
    unsigned long long malformed = 0;  ///< samples dropped because they did not decode
  };
  Counters counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cipher::server
