// The ICD's topic table (../shared/ICD.md, "Topics stations publish" and
// "Topics rotorwashd publishes") in one place: every topic's name, type,
// direction and QoS, the DataWriterQos / DataReaderQos each side uses, and
// helpers that register the ICD types and create the topics on a
// participant. The daemon and every station (rotorwash-station, the tests)
// use this table, so the two sides cannot drift apart.
//
// QoS rules (ICD "QoS notes"):
// - A writer offers exactly what the table says (reliability, durability,
//   history, and the 0.25 s deadline of aircraft_state).
// - A reader requests no more than the table says. The daemon's
//   aircraft_state reader is best effort and requests no DDS deadline (the
//   daemon detects a silent aircraft with its own timer), so a station that
//   offers no deadline still matches. Station readers of the daemon's output
//   topics request what the table offers.
// - Resource limits allow 100,000 instances per entity (Fast DDS's default
//   of 10 would refuse the 11th object), KEEP_LAST depth per instance.
// - Data sharing is off on every entity (Fast DDS 2.9 refuses it for keyed
//   types, and the ICD types are keyed); transport is whatever the
//   participant's XML profile says (UDP on 127.0.0.1 plus shared memory).
// - The daemon's writers never block the frame: asynchronous publish mode
//   (a Fast DDS thread sends) and a short max_blocking_time. Its writers of
//   the every-frame keep-last-1 topics hold the last 8 frames per instance
//   (readers keep 1), so a sender that falls behind still sends every frame.
//
// Thread safety: the table and the QoS functions are pure; RegisterIcdTypes
// and CreateIcdTopic call into a participant, which Fast DDS makes thread
// safe.
#ifndef RW_SERVER_ICD_TOPICS_H_
#define RW_SERVER_ICD_TOPICS_H_

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <array>
#include <string_view>

#include "rw/core/status.h"

namespace rw::server {

// Every topic of the ICD, in the order of its tables.
enum class IcdTopic {
  // Stations publish, the daemon subscribes.
  kAircraftState,
  kObjectSpec,
  kEnvironment,
  kPersonnelState,
  kFlowQuery,
  // The daemon publishes, stations subscribe.
  kObjectPose,
  kCableState,
  kHazardGrid,
  kPersonnelHazard,
  kWakeGeometry,
  kFlowResult,
  kServerStatus,
  kEvent,
};

// Number of IcdTopic values.
inline constexpr int kIcdTopicCount = 13;

// Which side of the ICD a participant plays: the daemon writes the output
// topics and reads the input topics; a station the other way round.
enum class IcdRole { kDaemon, kStation };

// Reliability and durability of a topic, as the ICD table names them.
enum class IcdReliability { kBestEffort, kReliable };
enum class IcdDurability { kVolatile, kTransientLocal };

// One row of the ICD table.
struct IcdTopicInfo {
  IcdTopic topic;
  const char* name;          // Topic name, e.g. "rotorwash/aircraft_state".
  const char* type_name;     // Registered type name, e.g. "rotorwash::AircraftState".
  const char* key;           // Key field ("" for the unkeyed event topic).
  bool daemon_publishes;     // True for the daemon's output topics.
  IcdReliability reliability;
  IcdDurability durability;
  int history_depth;         // KEEP_LAST depth (per instance).
  double deadline_s;         // Offered deadline (s); 0: none.
};

// Returns the table, in IcdTopic order.
const std::array<IcdTopicInfo, kIcdTopicCount>& IcdTopics();

// Returns the row of topic.
const IcdTopicInfo& TopicInfo(IcdTopic topic);

// Returns the topic whose ICD name is name (e.g. "rotorwash/event"); false
// if none.
bool FindIcdTopic(std::string_view name, IcdTopic* topic);

// Returns true if role writes topic (the daemon writes what it publishes,
// a station writes the input topics).
bool RoleWrites(IcdRole role, IcdTopic topic);

// Returns the DataWriterQos a writer of topic offers: the table's
// reliability, durability, history depth and deadline, data sharing off, and
// for a reliable topic a 0.1 s heartbeat period (a lost sample is repaired
// well within the period of every keep-last-1 topic). For the daemon's role also asynchronous publish mode and a 5 ms
// max_blocking_time, so publishing never blocks the frame, and for the
// topics written every frame (IcdEveryFrameTopic) a history of
// IcdDaemonFrameBacklog() samples per instance instead of the table's 1:
// the asynchronous sender takes its samples from that history, so while it
// is behind (starved of CPU) the frames it has not sent yet wait there
// instead of being replaced by the next frame's; only beyond that many
// frames the oldest frame goes. Readers (stations) still keep what the
// table says: what a station holds is the ICD's, it only misses fewer frames.
// The daemon's writers never evaluate a reader's content filter
// (writer_resource_limits reader_filters_allocation 0): a station's
// --filter is applied by the station's own reader (icd_topics.cc says why).
eprosima::fastdds::dds::DataWriterQos IcdWriterQos(IcdTopic topic,
                                                  IcdRole role = IcdRole::kStation);

// True for the keep-last-1 output topics the daemon writes for every
// instance every frame: object_pose, cable_state, personnel_hazard.
bool IcdEveryFrameTopic(IcdTopic topic);

// Frames the daemon's writer of an every-frame topic holds per instance
// while its sender is behind (8).
int IcdDaemonFrameBacklog();

// Returns the DataReaderQos role's reader of topic requests: never more than
// the table's writers offer. The daemon's aircraft_state reader is best
// effort and requests no deadline; every other reader requests the table's
// reliability, durability and deadline. Data sharing off.
eprosima::fastdds::dds::DataReaderQos IcdReaderQos(IcdTopic topic, IcdRole role);

// Returns a new TypeSupport of the ICD type of topic (the fastddsgen
// PubSubType, registered under its IDL name), whose deserialize never
// throws: a payload it cannot read returns false and leaves a
// default-constructed sample (empty key) for the caller's validation.
eprosima::fastdds::dds::TypeSupport IcdTypeSupport(IcdTopic topic);

// Registers the ICD type of every topic on participant (a type already
// registered under its name is kept), after putting the TypeObjects of
// every IDL type (fastddsgen -typeobject) into the process's
// TypeObjectFactory once, which Fast DDS's SQL content filter reads. Fails
// naming the type.
core::Status RegisterIcdTypes(eprosima::fastdds::dds::DomainParticipant* participant);

// Returns the topic of the table on participant, creating it (with its type
// registered) if the participant has none of that name yet. The participant
// owns the topic. Fails naming the topic.
core::Result<eprosima::fastdds::dds::Topic*> CreateIcdTopic(
    eprosima::fastdds::dds::DomainParticipant* participant, IcdTopic topic);

}  // namespace rw::server

#endif  // RW_SERVER_ICD_TOPICS_H_
