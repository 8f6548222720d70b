#pragma once

// The DDS entities every Cipher process sets up the same way (server and client): one
// participant with every protocol type registered, one publisher, one subscriber, and checked
// creation of the topics, readers and writers of idl/cipher_planning.idl.

#include <map>
#include <string>

#include "cipher/protocol/dds.hpp"
#include "cipher/protocol/guarded.hpp"

namespace cipher::protocol {

class Endpoints {
 public:
  /// Creates the participant `name` (createParticipant), registers the type of every topic and
  /// creates the publisher and subscriber. Throws std::runtime_error on failure.
  Endpoints(const TransportOptions& options, const std::string& name);

  dds::DomainParticipant* participant() const { return participant_.get(); }
  dds::Subscriber* subscriber() const { return subscriber_; }

  /// The topic `name` (one of `topics::`) with its protocol type. Throws on failure.
  dds::Topic* topic(const char* name);
  /// `name` filtered to samples routed to `route` (makeRoutedTopic).
  dds::ContentFilteredTopic* routedTopic(const char* name, const std::string& route,
                                         Broadcast broadcast = Broadcast::Refused);

  /// Malformed samples this process dropped (every reader takes through takeNext with this).
  MalformedSamples& malformed() { return malformed_; }

  /// A writer on topic `name` with the QoS of `role`, reporting every status to `listener`.
  dds::DataWriter* writer(const char* name, Role role, dds::DataWriterListener* listener = nullptr);
  /// A reader on `topic` (topic() or routedTopic()) with the QoS of `role`.
  dds::DataReader* reader(dds::TopicDescription* topic, Role role, dds::DataReaderListener* listener);

  /// Deletes the participant and everything in it (the destructor does too); the entity
  /// pointers handed out are invalid afterwards.
  void reset() { participant_.reset(); }

 private:
  MalformedSamples malformed_;
  std::map<std::string, dds::TypeSupport> types_;  // by topic name; outlive the participant
  ParticipantPtr participant_;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
};

}  // namespace cipher::protocol
