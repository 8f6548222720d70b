<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS QoS and transports of the Cipher planning service, loaded explicitly at start by
     cipher-server and by the client library (`profiles:` in config/server.yaml, the profiles flag).
     Every value here is also the built-in default used when no file is given
     (idl/src/dds.cpp), so behaviour does not depend on the file being found.
     Roles: request = goal / cancel / result request (client -> server); reply = goal and cancel
     responses; feedback = progress; result = plans (sent as parts of at most 60 KB, never
     fragmented); status = ServerStatus (TRANSIENT_LOCAL so late joiners see every server). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <!-- UDP only: for containers without a shared /dev/shm (see docker/README.md). -->
      <transport_descriptor>
        <transport_id>cipher_shm</transport_id>
        <type>SHM</type>
        <!-- Room for several multi-MB results in flight: the 512 KB default holds eight 60 KB
             result parts, and later ones recycle buffers the reader has not taken yet (they
             must then be repaired). Docker's default /dev/shm is 64 MB; see docker/README.md. -->
        <segment_size>16777216</segment_size>
      </transport_descriptor>
      <!-- Socket buffers: the kernel caps them at net.core.wmem_max / rmem_max. -->
      <transport_descriptor>
        <transport_id>cipher_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <!-- Default: shared memory between processes of one host, UDP otherwise. -->
    <participant profile_name="cipher_participant">
      <rtps>
        <userTransports>
          <transport_id>cipher_shm</transport_id>
          <transport_id>cipher_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <!-- A killed peer is dropped after 3 s (default 20 s): its goals are cancelled and
                 clients waiting on it fail fast instead of hanging. -->
            <leaseDuration>
              <sec>3</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <participant profile_name="cipher_participant_udp">
      <rtps>
        <userTransports>
          <transport_id>cipher_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <!-- A killed peer is dropped after 3 s (default 20 s): its goals are cancelled and
                 clients waiting on it fail fast instead of hanging. -->
            <leaseDuration>
              <sec>3</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Goals, cancels and result requests. -->
    <data_writer profile_name="cipher_request_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1000</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time>
            <sec>1</sec>
          </max_blocking_time>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
      <times>
        <!-- Losses (UDP drops in a burst) are repaired after a heartbeat: 100 ms, not 3 s. -->
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_reader profile_name="cipher_request_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1000</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- Goal and cancel responses. -->
    <data_writer profile_name="cipher_reply_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1000</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time>
            <sec>1</sec>
          </max_blocking_time>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
      <times>
        <!-- Losses (UDP drops in a burst) are repaired after a heartbeat: 100 ms, not 3 s. -->
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_reader profile_name="cipher_reply_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1000</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- Progress: deep enough that a burst of events is never overwritten before it is acknowledged. -->
    <data_writer profile_name="cipher_feedback_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>2000</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time>
            <sec>1</sec>
          </max_blocking_time>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
      <times>
        <!-- Losses (UDP drops in a burst) are repaired after a heartbeat: 100 ms, not 3 s. -->
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_reader profile_name="cipher_feedback_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>2000</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- Result parts (cipher/result): every part of every result must arrive (a lost part loses
         the result), so KEEP_ALL (a full writer history blocks the write; the server retries).
         SYNCHRONOUS like every writer: a part (<= 60000 bytes) never needs fragmenting. Fast DDS
         2.9 cannot fragment samples on a writer-side filtered topic: it sizes DATA_FRAG
         fragments to the whole message and the content-filter inline QoS then overflows it
         ('Cannot add RTPS submessage ... Buffer too small', for ever); see DDS_NOTES.md. -->
    <data_writer profile_name="cipher_result_writer">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>5000</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>5000</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time>
            <sec>1</sec>
          </max_blocking_time>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
      <times>
        <!-- Losses (UDP drops in a burst) are repaired after a heartbeat: 100 ms, not 3 s. -->
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_reader profile_name="cipher_result_reader">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>5000</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>5000</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <!-- ServerStatus: the last sample of each server, kept for late joiners. -->
    <data_writer profile_name="cipher_status_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time>
            <sec>1</sec>
          </max_blocking_time>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <times>
        <!-- Losses (UDP drops in a burst) are repaired after a heartbeat: 100 ms, not 3 s. -->
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_reader profile_name="cipher_status_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

  </profiles>
</dds>
