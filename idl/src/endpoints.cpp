#include "cipher/protocol/endpoints.hpp"

#include <cipher/msg/cipher_planningPubSubTypes.h>
#include <fmt/format.h>

#include <stdexcept>

namespace cipher::protocol {

using eprosima::fastrtps::types::ReturnCode_t;

namespace {

template <typename PubSubType>
dds::TypeSupport makeGuarded(std::size_t maxBytes = kMaxSampleBytes) {
  return dds::TypeSupport(std::make_unique<Guarded<PubSubType>>(maxBytes).release());
}

}  // namespace

Endpoints::Endpoints(const TransportOptions& options, const std::string& name,
                     dds::DomainParticipantListener* listener)
    : participant_(createParticipant(options, name, listener)) {  // types_ first: declared before it
  // The type of every topic: the one table of topic -> message type.
  // Every type guarded: a malformed sample is dropped, never thrown (guarded.hpp).
  types_.emplace(topics::kGoal, makeGuarded<msg::GoalPubSubType>(msg::MAX_GOAL_BYTES));
  types_.emplace(topics::kGoalResponse, makeGuarded<msg::GoalResponsePubSubType>());
  types_.emplace(topics::kFeedback, makeGuarded<msg::FeedbackPubSubType>());
  types_.emplace(topics::kResult, makeGuarded<msg::ResultPartPubSubType>());
  types_.emplace(topics::kResultRequest, makeGuarded<msg::ResultRequestPubSubType>());
  types_.emplace(topics::kCancelRequest, makeGuarded<msg::CancelRequestPubSubType>());
  types_.emplace(topics::kCancelResponse, makeGuarded<msg::CancelResponsePubSubType>());
  types_.emplace(topics::kServerStatus, makeGuarded<msg::ServerStatusPubSubType>());
  for (auto& [topicName, type] : types_) {
    if (type.register_type(participant_.get()) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot register DDS type " + type.get_type_name());
    }
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw std::runtime_error("cannot create the DDS publisher and subscriber");
  }
}

dds::Topic* Endpoints::topic(const char* name) {
  auto it = types_.find(name);
  if (it == types_.end()) throw std::invalid_argument(fmt::format("no protocol topic '{}'", name));
  return makeTopic(participant_.get(), name, it->second.get_type_name());
}

dds::ContentFilteredTopic* Endpoints::routedTopic(const char* name, const std::string& route,
                                                  Broadcast broadcast) {
  return makeRoutedTopic(participant_.get(), topic(name), route, broadcast);
}

dds::DataWriter* Endpoints::writer(const char* name, Role role, dds::DataWriterListener* listener) {
  dds::DataWriter* writer = publisher_->create_datawriter(topic(name), writerQos(publisher_, role), listener,
                                                          dds::StatusMask::all());
  if (writer == nullptr) throw std::runtime_error(fmt::format("cannot create a writer on {}", name));
  return writer;
}

dds::DataReader* Endpoints::reader(dds::TopicDescription* topic, Role role,
                                   dds::DataReaderListener* listener) {
  dds::DataReader* reader =
      subscriber_->create_datareader(topic, readerQos(subscriber_, role), listener, dds::StatusMask::all());
  if (reader == nullptr) throw std::runtime_error("cannot create a reader on " + topic->get_name());
  return reader;
}

}  // namespace cipher::protocol
