#include "cipher/protocol/dds.hpp"

#include "cipher/protocol/security.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/Locator.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>

#include <cstdint>
#include <mutex>
#include <set>
#include <stdexcept>

namespace cipher::protocol {

using eprosima::fastrtps::types::ReturnCode_t;

namespace {
// Filter expressions of the routing filter: the route alone, or the route and "*".
constexpr const char* kRouteOnly = "route";
constexpr const char* kRouteOrBroadcast = "route or broadcast";
}  // namespace

void ParticipantDeleter::operator()(dds::DomainParticipant* participant) const {
  if (participant == nullptr) return;
  participant->set_listener(nullptr);
  if (participant->delete_contained_entities() != ReturnCode_t::RETCODE_OK) {
    spdlog::warn("dds: could not delete the entities of participant {}",
                 participant->get_qos().name().to_string());
  }
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant);
}

bool loadProfiles(const std::string& path) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  if (loaded.count(path) != 0) return true;
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) !=
      ReturnCode_t::RETCODE_OK) {
    return false;
  }
  loaded.insert(path);
  return true;
}

namespace {
// Shared-memory segment of each participant: room for several multi-MB results in flight
// (the 512 KB default holds eight 60 KB result parts; more are recycled before the reader took
// them and must be repaired). UDP socket buffers: the kernel caps them at net.core.[rw]mem_max.
constexpr std::uint32_t kShmSegmentBytes = 16U * 1024U * 1024U;
constexpr std::uint32_t kPortMutationTries = 1000;
constexpr std::uint32_t kUdpBufferBytes = 4U * 1024U * 1024U;

// TransportOptions::clientDiscovery: the client lease; metatraffic unicast only (every interface,
// the participant's well-known unicast port: port 0 and address "any" are filled in by Fast DDS),
// no metatraffic multicast listening, and the domain's SPDP multicast group as the one initial peer.
void applyClientDiscovery(dds::DomainParticipantQos& qos, int domain) {
  auto& builtin = qos.wire_protocol().builtin;
  builtin.discovery_config.leaseDuration = eprosima::fastrtps::Duration_t(TransportOptions::kClientLeaseS, 0);
  builtin.discovery_config.leaseDuration_announcementperiod =
      eprosima::fastrtps::Duration_t(TransportOptions::kClientAnnouncementS, 0);
  if (!builtin.metatrafficUnicastLocatorList.empty() || !builtin.metatrafficMulticastLocatorList.empty() ||
      !builtin.initialPeersList.empty()) {
    return;  // the profile decides
  }
  eprosima::fastrtps::rtps::Locator_t unicast;  // UDPv4, 0.0.0.0, port 0
  unicast.kind = LOCATOR_KIND_UDPv4;
  builtin.metatrafficUnicastLocatorList.push_back(unicast);
  eprosima::fastrtps::rtps::Locator_t group;
  group.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(group, 239, 255, 0, 1);
  group.port = qos.wire_protocol().port.getMulticastPort(static_cast<std::uint32_t>(domain));
  builtin.initialPeersList.push_back(group);
}

}  // namespace

ParticipantPtr createParticipant(const TransportOptions& options, const std::string& name,
                                 dds::DomainParticipantListener* listener) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  bool fromProfile = false;
  if (!options.profilesFile.empty()) {
    if (!loadProfiles(options.profilesFile)) {
      throw std::runtime_error(fmt::format("cannot load Fast DDS profiles {}", options.profilesFile));
    }
    if (factory->get_participant_qos_from_profile(options.participantProfile, qos) !=
        ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(
          fmt::format("no participant profile '{}' in {}", options.participantProfile, options.profilesFile));
    }
    fromProfile = true;
  }
  if (!fromProfile) {
    // The same values as config/dds/profiles.xml.
    auto& discovery = qos.wire_protocol().builtin.discovery_config;
    discovery.leaseDuration = eprosima::fastrtps::Duration_t(3, 0);
    discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(1, 0);
    qos.transport().use_builtin_transports = false;
    if (!options.udpOnly) {
      auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
      shm->segment_size(kShmSegmentBytes);
      qos.transport().user_transports.push_back(shm);
    }
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->sendBufferSize = kUdpBufferBytes;
    udp->receiveBufferSize = kUdpBufferBytes;
    qos.transport().user_transports.push_back(udp);
  }
  // Every participant on a host starts probing ports at participant id 0 and moves up one id
  // (two ports) per port in use, 100 times by default: with 100 clients and a server on one
  // host the last client found no free metatraffic port in range and never heard a server
  // ("no Cipher server", 0 participants discovered, about one client in 200).
  if (qos.wire_protocol().builtin.mutation_tries < kPortMutationTries) {
    qos.wire_protocol().builtin.mutation_tries = kPortMutationTries;
  }
  if (options.clientDiscovery) applyClientDiscovery(qos, options.domain);
  qos.name(name);
  if (!options.securityDir.empty()) applySecurity(qos, options.securityDir);
  ParticipantPtr participant(
      factory->create_participant(static_cast<dds::DomainId_t>(options.domain), qos, listener,
                                  listener != nullptr ? dds::StatusMask::none() : dds::StatusMask::all()));
  if (!participant) {
    throw std::runtime_error(
        fmt::format("cannot create a DDS participant on domain {}{}", options.domain,
                    options.securityDir.empty() ? "" : " with the security folder " + options.securityDir));
  }
  if (participant->register_content_filter_factory(kRouteFilterClass, &RouteFilterFactory::instance()) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot register the routing content filter");
  }
  return participant;
}

namespace {

// Result parts a writer (reader) keeps unacknowledged (untaken): about 300 MB of plans.
constexpr std::int32_t kResultPartsInFlight = 5000;

const char* roleName(Role role) {
  switch (role) {
    case Role::Request:
      return "request";
    case Role::Reply:
      return "reply";
    case Role::Feedback:
      return "feedback";
    case Role::Result:
      return "result";
    case Role::Status:
      return "status";
  }
  return "request";
}

template <typename Qos>
void applyCommon(Qos& qos, Role role) {
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(1, 0);
  // Unbounded sequences make the generated max sizes huge; allocate by actual sample size.
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  switch (role) {
    case Role::Status:
      qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 1;
      break;
    case Role::Feedback:
      qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 2000;
      break;
    case Role::Result:
      // Result parts: none may be overwritten before it is acknowledged (a lost part loses the
      // whole result), so KEEP_ALL; a full writer history blocks the write (the server retries).
      qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
      qos.resource_limits().max_samples = kResultPartsInFlight;
      qos.resource_limits().max_instances = 1;
      qos.resource_limits().max_samples_per_instance = kResultPartsInFlight;
      break;
    case Role::Request:
    case Role::Reply:
      qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 1000;
      break;
  }
}

// Writers repair losses (UDP drops under a burst) after a heartbeat: 100 ms instead of 3 s.
void applyWriterTimes(dds::DataWriterQos& qos) {
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100000000);
}

}  // namespace

dds::DataWriterQos writerQos(dds::Publisher* publisher, Role role) {
  dds::DataWriterQos qos = publisher->get_default_datawriter_qos();
  const std::string profile = fmt::format("cipher_{}_writer", roleName(role));
  if (publisher->get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    applyCommon(qos, role);
    applyWriterTimes(qos);
  }
  // Readers filter routed topics themselves (always: XML profiles cannot set this). Fast DDS 2.9
  // evaluates writer-side filters on a map that discovery changes without the writer's lock:
  // a server writing feedback while clients come and go crashed in
  // ReaderFilterCollection::update_filter_info (server/README.md, "Load"). The cost: every
  // matched client receives every reply and drops those not routed to it.
  qos.writer_resource_limits().reader_filters_allocation.initial = 0;
  qos.writer_resource_limits().reader_filters_allocation.maximum = 0;
  // Every writer is SYNCHRONOUS (the default): results go out in parts that never need
  // fragmenting, so no asynchronous writer (and none of its 2.9 deadlocks) is needed.
  return qos;
}

dds::DataReaderQos readerQos(dds::Subscriber* subscriber, Role role) {
  dds::DataReaderQos qos = subscriber->get_default_datareader_qos();
  const std::string profile = fmt::format("cipher_{}_reader", roleName(role));
  if (subscriber->get_datareader_qos_from_profile(profile, qos) == ReturnCode_t::RETCODE_OK) return qos;
  applyCommon(qos, role);
  return qos;
}

dds::Topic* makeTopic(dds::DomainParticipant* participant, const std::string& name,
                      const std::string& typeName) {
  // A participant has each topic once: a second reader or writer on it shares it.
  if (auto* existing = dynamic_cast<dds::Topic*>(participant->lookup_topicdescription(name))) return existing;
  dds::Topic* topic = participant->create_topic(name, typeName, dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error(fmt::format("cannot create topic {}", name));
  return topic;
}

dds::ContentFilteredTopic* makeRoutedTopic(dds::DomainParticipant* participant, dds::Topic* topic,
                                           const std::string& route, Broadcast broadcast) {
  // Filtered topic names are local to the participant; one per (topic, route).
  const std::string name = fmt::format("{}/route/{}", topic->get_name(), route);
  // The expression says whether "*" passes too (RouteFilterFactory reads it).
  const char* expression = broadcast == Broadcast::Accepted ? kRouteOrBroadcast : kRouteOnly;
  dds::ContentFilteredTopic* filtered =
      participant->create_contentfilteredtopic(name, topic, expression, {route}, kRouteFilterClass);
  if (filtered == nullptr) throw std::runtime_error(fmt::format("cannot create filtered topic {}", name));
  return filtered;
}

void MatchedPeers::update(const void* endpoint, const dds::InstanceHandle_t& remote, int change) {
  auto& counts = counts_[endpoint];
  const GuidPrefix_t peer = prefixOf(remote);
  counts[peer] += change;
  if (counts[peer] <= 0) counts.erase(peer);
}

bool MatchedPeers::has(const void* endpoint, const GuidPrefix_t& peer) const {
  auto it = counts_.find(endpoint);
  return it != counts_.end() && it->second.count(peer) != 0;
}

GuidPrefix_t prefixOf(const dds::InstanceHandle_t& handle) {
  return eprosima::fastrtps::rtps::iHandle2GUID(handle).guidPrefix;
}

std::string toString(const GuidPrefix_t& prefix) {
  std::string text;
  for (unsigned char byte : prefix.value) text += fmt::format("{:02x}", byte);
  return text;
}

std::string routeOf(const eprosima::fastrtps::rtps::SerializedPayload_t& payload) {
  if (payload.data == nullptr || payload.length < 8) return {};
  try {
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload.data), payload.length);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    cdr.read_encapsulation();
    std::string route;
    cdr >> route;
    return route;
  } catch (const std::exception&) {
    return {};
  }
}

namespace {

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
class RouteFilter final : public dds::IContentFilter {
 public:
  RouteFilter(std::string route, bool broadcast) : route_(std::move(route)), broadcast_(broadcast) {}
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo& /*info*/,
                const GUID_t& /*reader*/) const override {
    const std::string route = routeOf(payload);
    return route == route_ || (broadcast_ && route == kBroadcast);
  }
  void set(std::string route, bool broadcast) {
    route_ = std::move(route);
    broadcast_ = broadcast;
  }

 private:
  std::string route_;
  bool broadcast_;
};
#pragma GCC diagnostic pop

}  // namespace

ReturnCode_t RouteFilterFactory::create_content_filter(const char* /*filter_class_name*/,
                                                       const char* /*type_name*/,
                                                       const dds::TopicDataType* /*data_type*/,
                                                       const char* filter_expression,
                                                       const ParameterSeq& filter_parameters,
                                                       dds::IContentFilter*& filter_instance) {
  if (filter_parameters.length() != 1) return ReturnCode_t::RETCODE_BAD_PARAMETER;
  std::string route = filter_parameters[0];
  // Parameters arrive as written in the expression parameters, possibly quoted.
  if (route.size() >= 2 && route.front() == '\'' && route.back() == '\'')
    route = route.substr(1, route.size() - 2);
  const bool broadcast = filter_expression != nullptr && std::string(filter_expression) == kRouteOrBroadcast;
  if (route.empty() || route == kBroadcast) return ReturnCode_t::RETCODE_BAD_PARAMETER;
  if (filter_instance != nullptr) {
    static_cast<RouteFilter*>(filter_instance)->set(std::move(route), broadcast);
  } else {
    // Ownership passes to Fast DDS, which hands it back to delete_content_filter.
    filter_instance = std::make_unique<RouteFilter>(std::move(route), broadcast).release();
  }
  return ReturnCode_t::RETCODE_OK;
}

ReturnCode_t RouteFilterFactory::delete_content_filter(const char* /*filter_class_name*/,
                                                       dds::IContentFilter* filter_instance) {
  std::unique_ptr<RouteFilter> owned(static_cast<RouteFilter*>(filter_instance));
  return ReturnCode_t::RETCODE_OK;
}

RouteFilterFactory& RouteFilterFactory::instance() {
  static RouteFilterFactory factory;
  return factory;
}

}  // namespace cipher::protocol
