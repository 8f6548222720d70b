#pragma once

// DDS-Security for Cipher participants (docs/SECURITY.md): the Fast DDS properties that switch
// on authentication (builtin.PKI-DH), access control (builtin.Access-Permissions) and encryption
// (builtin.AES-GCM-GMAC) from an identity folder made by scripts/security/make-identities.sh, and
// the authenticated certificate subject of each remote participant.

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>

namespace cipher::protocol {

/// The files of an identity folder, as absolute paths.
struct SecurityFiles {
  std::string identityCa;   ///< ca.pem: the CA that signed every identity (and both documents)
  std::string certificate;  ///< cert.pem: this participant's identity certificate
  std::string privateKey;   ///< key.pem: its private key (unencrypted PEM)
  std::string governance;   ///< governance.p7s: domain and topic rules, signed by the CA
  std::string permissions;  ///< permissions.p7s: what each subject may publish / subscribe, signed
};

/// The files of the identity folder `dir`. Throws std::runtime_error naming the first missing
/// (or unreadable) file.
SecurityFiles securityFiles(const std::string& dir);

/// Adds the DDS-Security plugin properties for the identity folder `dir` to `qos` (replacing any
/// dds.sec.* property already there). Throws std::runtime_error naming a missing file.
void applySecurity(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& dir);

/// The certificate subject of every remote participant that passed authentication, by GUID
/// prefix. Use it as (or call it from) the participant's listener: pass it to createParticipant
/// so no early discovery is missed. Thread-safe.
///
/// The subject is the `dds.cert.sn` property of the peer's identity token, in OpenSSL's
/// one-line form ("/O=Cipher/CN=client-a"). It is reported only once Fast DDS has authorized the
/// peer: during the PKI-DH handshake Fast DDS checks that this announced subject equals the
/// subject of the certificate the peer proved it holds (signed by our CA), so a peer cannot
/// claim another identity's name. Peers that announce no subject are never reported.
class PeerIdentities : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  using GuidPrefix = eprosima::fastrtps::rtps::GuidPrefix_t;

  /// The authenticated subject of the remote participant `prefix`; nullopt when unknown, not
  /// (yet) authenticated, refused or gone.
  std::optional<std::string> subjectOf(const GuidPrefix& prefix) const;
  /// The CN of that subject ("client-a"); nullopt as for subjectOf or when it has no CN.
  std::optional<std::string> commonNameOf(const GuidPrefix& prefix) const;
  /// Authenticated remote participants currently known.
  std::size_t size() const;

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant* participant,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;

 private:
  mutable std::mutex mutex_;
  std::map<GuidPrefix, std::string> announced_;  // dds.cert.sn from discovery, not yet trusted
  std::set<GuidPrefix> authorized_;
};

/// The CN of an OpenSSL one-line subject ("/O=Cipher/CN=client-a" -> "client-a"), or empty.
std::string commonName(const std::string& subject);

}  // namespace cipher::protocol
