#pragma once

// What a user of the client library configures about the transport, without any Fast DDS header
// (cipher/protocol/dds.hpp has the participants and endpoints themselves).

#include <cstddef>
#include <string>

namespace cipher::protocol {

/// Transport / discovery settings of a participant.
struct TransportOptions {
  int domain = 0;
  /// Fast DDS XML profiles file (config/dds/profiles.xml); empty: the built-in defaults below.
  std::string profilesFile;
  /// Participant profile in that file: "cipher_participant_udp" (UDP only, the default) or
  /// "cipher_participant" (shared memory + UDP).
  std::string participantProfile = "cipher_participant_udp";
  /// Built-in defaults when no file is given: UDP only (the default) or shared memory + UDP.
  /// UDP is the default because Fast DDS 2.9's shared-memory transport can leave a server's
  /// input port dead for every later shared-memory peer after a storm of clients (100 starting
  /// together: 15-75 of 100 answered, and after it no shared-memory goal reached the server,
  /// while UDP clients still did); over loopback UDP costs at most ~0.06 ms more per goal
  /// (server/README.md, "Load").
  bool udpOnly = true;
  /// DDS-Security identity folder (scripts/security/make-identities.sh, docs/SECURITY.md);
  /// empty: security off.
  std::string securityDir;
  /// Discovery as a client (servers keep standard simple discovery: they must find each other,
  /// for unique ids):
  /// - announce this participant to the SPDP multicast group of the domain (where servers listen)
  ///   but do not listen on it, so clients never discover one another and N clients starting
  ///   together cost N discoveries instead of N^2 (each pair exchanges every endpoint); servers
  ///   answer a client's announcement unicast. Not applied when the participant profile sets its
  ///   own metatraffic locators or initial peers.
  /// - announce a lease of kClientLeaseS (servers keep 3 s, so clients notice a dead server fast):
  ///   a server drops a silent (killed) client after 30 s. Fast DDS 2.9 can abort a server when
  ///   a remote participant's lease timer fires while that participant is being removed
  ///   (assertion in PDP::check_remote_participant_liveliness); with many short-lived clients the
  ///   server's lease timers for them fire ten times less often (server/README.md, "Load").
  bool clientDiscovery = false;

  /// The lease a client announces, and how often it re-announces itself: a client does not hear
  /// servers' multicast announcements, so a server started after it finds it at its next one.
  static constexpr int kClientLeaseS = 30;
  static constexpr int kClientAnnouncementS = 1;

  /// The options of a client: clientDiscovery on.
  static TransportOptions forClient() {
    TransportOptions options;
    options.clientDiscovery = true;
    return options;
  }
};

/// Memory for results that are still arriving in parts (ResultReceiver).
struct ResultLimits {
  std::size_t maxResultBytes = std::size_t{1} << 30;    ///< one result's encoding
  std::size_t maxBufferedBytes = std::size_t{2} << 30;  ///< every partial result together
};

}  // namespace cipher::protocol
