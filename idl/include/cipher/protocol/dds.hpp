#pragma once

// Fast DDS plumbing shared by the server and the client: RAII ownership of participants, topic
// names, QoS (from the XML profiles when loaded, else the same values in code), the routing
// content filter and GUID helpers.

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "cipher/protocol/transport_options.hpp"

namespace cipher::protocol {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::GuidPrefix_t;

/// Topic names (one per message type of idl/cipher_planning.idl).
namespace topics {
inline constexpr const char* kGoal = "cipher/goal";
inline constexpr const char* kGoalResponse = "cipher/goal_response";
inline constexpr const char* kFeedback = "cipher/feedback";
inline constexpr const char* kResult = "cipher/result";
inline constexpr const char* kResultRequest = "cipher/result_request";
inline constexpr const char* kCancelRequest = "cipher/cancel_request";
inline constexpr const char* kCancelResponse = "cipher/cancel_response";
inline constexpr const char* kServerStatus = "cipher/server_status";
}  // namespace topics

/// Name of the routing content filter class (see RouteFilterFactory).
inline constexpr const char* kRouteFilterClass = "CIPHER_ROUTE";
/// A request addressed to every server.
inline constexpr const char* kBroadcast = "*";
/// The longest client or server id either side accepts (a route is an id).
inline constexpr std::size_t kMaxIdLength = 256;
/// Readers drop unread any sample larger than this (the goal reader: msg::MAX_GOAL_BYTES).
/// Samples are never fragmented (idl/cipher_planning.idl, RESULT_PART_BYTES): anything larger than
/// one RTPS message is not ours.
inline constexpr std::size_t kMaxSampleBytes = 65536;

/// Deletes a participant and everything it contains (topics, publishers, writers, ...): the one
/// place where Fast DDS factory objects are released. Owners declare their listeners before the
/// participant so the participant (and with it every reader calling them) goes first.
struct ParticipantDeleter {
  void operator()(dds::DomainParticipant* participant) const;
};
using ParticipantPtr = std::unique_ptr<dds::DomainParticipant, ParticipantDeleter>;

/// Loads an XML profiles file once per process (later calls with the same path are no-ops).
/// Returns false when the file cannot be loaded.
bool loadProfiles(const std::string& path);

/// Creates a participant named `name` on `options.domain` with the discovery settings every
/// Cipher process uses (3 s lease, so a killed peer is noticed within a few seconds) and
/// registers the routing filter factory. Throws std::runtime_error on failure.
ParticipantPtr createParticipant(const TransportOptions& options, const std::string& name,
                                 dds::DomainParticipantListener* listener = nullptr);

/// Endpoint roles; each has a profile `cipher_<role>_writer` / `cipher_<role>_reader` in the XML.
enum class Role { Request, Reply, Feedback, Result, Status };

/// QoS of a writer (reader) for `role`: from the XML profile when loaded, else built in code with
/// the same values (RELIABLE everywhere, dynamic memory for unbounded types, synchronous writers
/// (results travel in parts), TRANSIENT_LOCAL for the status). Writers never evaluate content
/// filters, with or without the XML (which cannot say so): readers do.
dds::DataWriterQos writerQos(dds::Publisher* publisher, Role role);
dds::DataReaderQos readerQos(dds::Subscriber* subscriber, Role role);

/// The type support of a generated PubSubType (TypeSupport owns it from here on).
template <typename PubSubType>
dds::TypeSupport makeType() {
  return dds::TypeSupport(std::make_unique<PubSubType>().release());
}

/// The participant's topic `name` (created on first use) of the registered type `typeName`.
/// Throws on failure.
dds::Topic* makeTopic(dds::DomainParticipant* participant, const std::string& name,
                      const std::string& typeName);

/// Which routes a routed topic lets through besides its own.
enum class Broadcast { Refused, Accepted };

/// A topic filtered to samples whose routing field (first string member) equals `route` (or "*"
/// with Broadcast::Accepted: requests to every server; replies are never broadcast). Evaluated by
/// the reader on every sample it receives (writers do not filter, see writerQos), so no other
/// client's (or server's) sample is ever taken here; readers still check the route and the
/// sender of every sample they take.
dds::ContentFilteredTopic* makeRoutedTopic(dds::DomainParticipant* participant, dds::Topic* topic,
                                           const std::string& route,
                                           Broadcast broadcast = Broadcast::Refused);

/// Reader listener forwarding to callbacks (data available, matched) so owners need no subclass.
class ReaderListener : public dds::DataReaderListener {
 public:
  std::function<void(dds::DataReader*)> onData;
  std::function<void(dds::DataReader*, const dds::SubscriptionMatchedStatus&)> onMatched;

  void on_data_available(dds::DataReader* reader) override {
    if (onData) onData(reader);
  }
  void on_subscription_matched(dds::DataReader* reader,
                               const dds::SubscriptionMatchedStatus& status) override {
    if (onMatched) onMatched(reader, status);
  }
};

/// Writer listener forwarding publication-matched events.
class WriterListener : public dds::DataWriterListener {
 public:
  std::function<void(dds::DataWriter*, const dds::PublicationMatchedStatus&)> onMatched;

  void on_publication_matched(dds::DataWriter* writer, const dds::PublicationMatchedStatus& status) override {
    if (onMatched) onMatched(writer, status);
  }
};

/// Which remote participants each local endpoint is matched with, counted from its publication
/// (subscription) matched statuses. Not thread-safe.
class MatchedPeers {
 public:
  /// `change` (current_count_change) for the remote endpoint `remote` of `endpoint`.
  void update(const void* endpoint, const dds::InstanceHandle_t& remote, int change);
  bool has(const void* endpoint, const GuidPrefix_t& peer) const;

 private:
  std::map<const void*, std::map<GuidPrefix_t, int>> counts_;
};

/// The participant GUID prefix of a remote endpoint's instance handle.
GuidPrefix_t prefixOf(const dds::InstanceHandle_t& handle);
std::string toString(const GuidPrefix_t& prefix);

// Fast DDS's filter interfaces have no virtual destructor (Fast DDS never deletes through them).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
/// Filter on the first string member of a CDR payload (see cipher_planning.idl "Routing").
class RouteFilterFactory final : public dds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char* filter_class_name, const char* type_name,
                                     const dds::TopicDataType* data_type, const char* filter_expression,
                                     const ParameterSeq& filter_parameters,
                                     dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(const char* filter_class_name,
                                     dds::IContentFilter* filter_instance) override;

  static RouteFilterFactory& instance();
};
#pragma GCC diagnostic pop

/// The routing string (first CDR string member) of a serialized sample, or empty when the
/// payload cannot be read.
std::string routeOf(const eprosima::fastrtps::rtps::SerializedPayload_t& payload);

}  // namespace cipher::protocol
