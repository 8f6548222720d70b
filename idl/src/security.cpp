#include "cipher/protocol/security.hpp"

#include "cipher/protocol/dds.hpp"

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace cipher::protocol {

namespace fs = std::filesystem;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

std::string requireFile(const fs::path& dir, const char* name) {
  const fs::path path = dir / name;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw std::runtime_error(
        fmt::format("security: missing {} in {} (make the folder with "
                    "scripts/security/make-identities.sh)",
                    name, dir.string()));
  }
  if (!std::ifstream(path).good()) {
    throw std::runtime_error(fmt::format("security: cannot read {}", path.string()));
  }
  return fs::absolute(path).lexically_normal().string();
}

}  // namespace

SecurityFiles securityFiles(const std::string& dir) {
  std::error_code ec;
  if (dir.empty() || !fs::is_directory(dir, ec)) {
    throw std::runtime_error(fmt::format("security: '{}' is not a folder", dir));
  }
  SecurityFiles files;
  files.identityCa = requireFile(dir, "ca.pem");
  files.certificate = requireFile(dir, "cert.pem");
  files.privateKey = requireFile(dir, "key.pem");
  files.governance = requireFile(dir, "governance.p7s");
  files.permissions = requireFile(dir, "permissions.p7s");
  return files;
}

void applySecurity(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& dir) {
  const SecurityFiles files = securityFiles(dir);
  const auto uri = [](const std::string& path) { return "file://" + path; };
  const std::vector<std::pair<std::string, std::string>> settings = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri(files.identityCa)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(files.certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", uri(files.privateKey)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(files.identityCa)},
      {"dds.sec.access.builtin.Access-Permissions.governance", uri(files.governance)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", uri(files.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
  auto& properties = qos.properties().properties();
  properties.erase(std::remove_if(properties.begin(), properties.end(),
                                  [](const rtps::Property& p) { return p.name().rfind("dds.sec.", 0) == 0; }),
                   properties.end());
  for (const auto& [name, value] : settings) properties.emplace_back(name, value);
}

std::string commonName(const std::string& subject) {
  // One-line form "/O=Cipher/CN=client-a": the CN runs to the next '/' (identity names made by
  // make-identities.sh never contain one).
  const auto start = subject.find("/CN=");
  if (start == std::string::npos) return {};
  const auto begin = start + 4;
  const auto end = subject.find('/', begin);
  return subject.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

std::optional<std::string> PeerIdentities::subjectOf(const GuidPrefix& prefix) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (authorized_.count(prefix) == 0) return std::nullopt;
  auto it = announced_.find(prefix);
  if (it == announced_.end() || it->second.empty()) return std::nullopt;
  return it->second;
}

std::optional<std::string> PeerIdentities::commonNameOf(const GuidPrefix& prefix) const {
  auto subject = subjectOf(prefix);
  if (!subject) return std::nullopt;
  std::string cn = commonName(*subject);
  if (cn.empty()) return std::nullopt;
  return cn;
}

std::size_t PeerIdentities::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t n = 0;
  for (const auto& prefix : authorized_) n += announced_.count(prefix);
  return n;
}

void PeerIdentities::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* /*participant*/,
                                              rtps::ParticipantDiscoveryInfo&& info) {
  const GuidPrefix prefix = info.info.m_guid.guidPrefix;
  std::lock_guard<std::mutex> lock(mutex_);
  switch (info.status) {
    case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
    case rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT: {
      std::string subject;
      for (const auto& property : info.info.identity_token_.properties()) {
        if (property.name() == "dds.cert.sn") subject = property.value();
      }
      if (subject.empty()) {
        announced_.erase(prefix);
      } else {
        auto [it, inserted] = announced_.emplace(prefix, subject);
        // The handshake checked the first subject announced; a changed one is not trusted.
        if (!inserted && it->second != subject) {
          spdlog::warn("security: participant {} announced a new subject; forgetting it", toString(prefix));
          announced_.erase(it);
          authorized_.erase(prefix);
        }
      }
      break;
    }
    case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
    case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
      announced_.erase(prefix);
      authorized_.erase(prefix);
      break;
  }
}

void PeerIdentities::onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant* /*participant*/,
                                                 rtps::ParticipantAuthenticationInfo&& info) {
  const GuidPrefix prefix = info.guid.guidPrefix;
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) {
    authorized_.insert(prefix);
  } else {
    authorized_.erase(prefix);
  }
}

}  // namespace cipher::protocol
