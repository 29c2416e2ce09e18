// The ICD topic table and its QoS (see icd_topics.h).
#include "rw/server/icd_topics.h"

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/topic/TopicDescription.hpp>

#include <algorithm>
#include <cassert>
#include <string>

#include "rotorwash/rotorwashPubSubTypes.h"
#include "rotorwash/rotorwashTypeObject.h"

namespace rw::server {
namespace {

// The generated PubSubType whose deserializer never throws. fastddsgen's
// deserialize catches only NotEnoughMemoryException: a payload with another
// encapsulation (an XCDR2 writer, a non-zero first byte) throws
// BadParamException out of the reader's take, into the daemon's frame
// thread, which terminates (tests/fuzz, input_samples). Fast DDS's take
// ignores the result of deserialize and hands the sample on as valid, so a
// payload that does not deserialize leaves a default sample (empty key),
// never a mix of this payload and the previous sample's fields: the
// converters reject it with a message.
template <typename PubSub>
class CheckedPubSubType : public PubSub {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    bool ok = false;
    try {
      ok = PubSub::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      ok = false;
    }
    if (!ok) *static_cast<typename PubSub::type*>(data) = typename PubSub::type();
    return ok;
  }
};

// Discovery announces no TypeObject or TypeInformation of the ICD types (as
// before they existed): Fast DDS 2.9's type hashes are not other vendors'
// (a Cyclone DDS station matches on the type name, ICD.md), and the
// content filter needs them only in this process's TypeObjectFactory.
template <typename PubSub>
eprosima::fastdds::dds::TypeSupport Checked() {
  auto* type = new CheckedPubSubType<PubSub>();
  type->auto_fill_type_object(false);
  type->auto_fill_type_information(false);
  return eprosima::fastdds::dds::TypeSupport(type);
}

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

constexpr IcdReliability kBE = IcdReliability::kBestEffort;
constexpr IcdReliability kRel = IcdReliability::kReliable;
constexpr IcdDurability kVol = IcdDurability::kVolatile;
constexpr IcdDurability kTL = IcdDurability::kTransientLocal;

// The ICD tables, row for row.
constexpr std::array<IcdTopicInfo, kIcdTopicCount> kTable = {{
    {IcdTopic::kAircraftState, "rotorwash/aircraft_state", "rotorwash::AircraftState",
     "aircraft_id", false, kBE, kVol, 1, 0.25},
    {IcdTopic::kObjectSpec, "rotorwash/object_spec", "rotorwash::ObjectSpec", "object_id", false,
     kRel, kTL, 1, 0.0},
    {IcdTopic::kEnvironment, "rotorwash/environment", "rotorwash::Environment", "site_id", false,
     kRel, kTL, 1, 0.0},
    {IcdTopic::kPersonnelState, "rotorwash/personnel_state", "rotorwash::PersonnelState",
     "person_id", false, kBE, kVol, 1, 0.0},
    {IcdTopic::kFlowQuery, "rotorwash/flow_query", "rotorwash::FlowQuery", "query_id", false, kRel,
     kVol, 16, 0.0},
    {IcdTopic::kObjectPose, "rotorwash/object_pose", "rotorwash::ObjectPose", "object_id", true,
     kBE, kVol, 1, 0.0},
    {IcdTopic::kCableState, "rotorwash/cable_state", "rotorwash::CableState", "object_id", true,
     kBE, kVol, 1, 0.0},
    {IcdTopic::kHazardGrid, "rotorwash/hazard_grid", "rotorwash::HazardGrid", "site_id", true,
     kRel, kVol, 1, 0.0},
    {IcdTopic::kPersonnelHazard, "rotorwash/personnel_hazard", "rotorwash::PersonnelHazard",
     "person_id", true, kRel, kVol, 1, 0.0},
    {IcdTopic::kWakeGeometry, "rotorwash/wake_geometry", "rotorwash::WakeGeometry",
     "aircraft_id", true, kBE, kVol, 1, 0.0},
    {IcdTopic::kFlowResult, "rotorwash/flow_result", "rotorwash::FlowResult", "query_id", true,
     kRel, kVol, 16, 0.0},
    {IcdTopic::kServerStatus, "rotorwash/server_status", "rotorwash::ServerStatus", "server_id",
     true, kRel, kTL, 1, 0.0},
    {IcdTopic::kEvent, "rotorwash/event", "rotorwash::ServerEvent", "", true, kRel, kTL, 100, 0.0},
}};

// A reliable writer of the daemon waits at most this long for history room
// (keep-last histories never need to wait; this bounds the worst case).
constexpr double kDaemonMaxBlockingS = 0.005;

// A reliable writer sends a HEARTBEAT (what it holds) this often while a
// reader has not acknowledged everything, so a sample lost on the network is
// asked for again and resent within about this period plus a round trip.
// Fast DDS's default of 3 s is longer than the period of the keep-last-1
// output topics (the hazard grid at 2 Hz, the status at 1 Hz): a lost sample
// was replaced in the writer's history by the next one before the reader
// asked for it, i.e. lost for good (tests/integration/netns_loss_test.py,
// 10 % loss). The timer runs only while something is unacknowledged.
constexpr double kReliableHeartbeatPeriodS = 0.1;

// Instances one writer or reader may hold. Fast DDS's default of 10 refuses
// the 11th object, person or query (write fails, the reader drops it); the
// daemon's own limits (limits.*) are far below this bound.
constexpr int32_t kMaxInstances = 100000;

// Samples per instance the daemon's writer of an every-frame topic keeps:
// frames its asynchronous sender may fall behind before one is lost. In the
// soak (32 stations, 66 objects, a DEGRADED daemon) the sender was starved
// for about one frame at a time; 8 leaves room for a longer stall while the
// history stays small (8 poses of each object, 8 states of each cable).
constexpr int kDaemonFrameBacklog = 8;

// The daemon's writers evaluate no reader's content filter (a station's
// --filter, a ContentFilteredTopic): every station filters what it
// receives. Fast DDS 2.9.1 has two faults on the writer side: its
// best-effort StatelessWriter, when the asynchronous sender batches samples
// whose filters pass different readers, sends the whole batch to the
// readers of its last sample (StatelessWriter::deliver_sample_nts), so a
// filtered station got almost none of its poses
// (tests/integration/station_filter_test.py with writer-side filtering on);
// and DataWriterImpl::process_reader_filter_info updates the writer's filter
// table from discovery without the writer's lock while a write may read it,
// so a filtered station joining could race the daemon's frame. With the
// limit at 0 (Fast DDS's default is 32) neither path exists in the daemon.
constexpr uint32_t kDaemonReaderFilters = 0;

// Resource limits consistent with a KEEP_LAST history of depth per instance.
dds::ResourceLimitsQosPolicy ResourceLimits(const IcdTopicInfo& info, int depth) {
  dds::ResourceLimitsQosPolicy r;
  r.max_instances = info.key[0] == '\0' ? 1 : kMaxInstances;
  r.max_samples_per_instance = depth;
  r.max_samples = r.max_instances * depth;
  r.allocated_samples = std::min(r.max_samples, 100);
  return r;
}

// A Fast DDS duration of s seconds (its constructor takes long double).
eprosima::fastrtps::Duration_t Seconds(double s) {
  return eprosima::fastrtps::Duration_t(static_cast<long double>(s));
}

dds::ReliabilityQosPolicyKind ReliabilityKind(IcdReliability r) {
  return r == kRel ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
}
dds::DurabilityQosPolicyKind DurabilityKind(IcdDurability d) {
  return d == kTL ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
}

}  // namespace

const std::array<IcdTopicInfo, kIcdTopicCount>& IcdTopics() { return kTable; }

const IcdTopicInfo& TopicInfo(IcdTopic topic) {
  const auto i = static_cast<size_t>(topic);
  assert(i < kTable.size() && kTable[i].topic == topic);
  return kTable[i];
}

bool FindIcdTopic(std::string_view name, IcdTopic* topic) {
  for (const IcdTopicInfo& info : kTable) {
    if (name == info.name) {
      *topic = info.topic;
      return true;
    }
  }
  return false;
}

bool RoleWrites(IcdRole role, IcdTopic topic) {
  return TopicInfo(topic).daemon_publishes == (role == IcdRole::kDaemon);
}

bool IcdEveryFrameTopic(IcdTopic topic) {
  return topic == IcdTopic::kObjectPose || topic == IcdTopic::kCableState ||
         topic == IcdTopic::kPersonnelHazard;
}

int IcdDaemonFrameBacklog() { return kDaemonFrameBacklog; }

dds::DataWriterQos IcdWriterQos(IcdTopic topic, IcdRole role) {
  const IcdTopicInfo& info = TopicInfo(topic);
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = ReliabilityKind(info.reliability);
  qos.durability().kind = DurabilityKind(info.durability);
  const bool backlog = role == IcdRole::kDaemon && IcdEveryFrameTopic(topic);
  const int depth = backlog ? kDaemonFrameBacklog : info.history_depth;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  qos.resource_limits() = ResourceLimits(info, depth);
  if (info.deadline_s > 0.0) qos.deadline().period = Seconds(info.deadline_s);
  qos.data_sharing().off();
  if (info.reliability == kRel) {
    qos.reliable_writer_qos().times.heartbeatPeriod = Seconds(kReliableHeartbeatPeriodS);
  }
  if (role == IcdRole::kDaemon) {
    qos.publish_mode().kind = dds::ASYNCHRONOUS_PUBLISH_MODE;
    qos.reliability().max_blocking_time = Seconds(kDaemonMaxBlockingS);
    qos.writer_resource_limits().reader_filters_allocation.maximum = kDaemonReaderFilters;
  }
  return qos;
}

dds::DataReaderQos IcdReaderQos(IcdTopic topic, IcdRole role) {
  const IcdTopicInfo& info = TopicInfo(topic);
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = ReliabilityKind(info.reliability);
  qos.durability().kind = DurabilityKind(info.durability);
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = info.history_depth;
  qos.resource_limits() = ResourceLimits(info, info.history_depth);
  // The daemon times out silent aircraft itself (ICD QoS notes): requesting
  // a deadline would refuse stations that offer none.
  const bool request_deadline = info.deadline_s > 0.0 && role != IcdRole::kDaemon;
  if (request_deadline) qos.deadline().period = Seconds(info.deadline_s);
  qos.data_sharing().off();
  return qos;
}

dds::TypeSupport IcdTypeSupport(IcdTopic topic) {
  switch (topic) {
    case IcdTopic::kAircraftState: return Checked<rotorwash::AircraftStatePubSubType>();
    case IcdTopic::kObjectSpec: return Checked<rotorwash::ObjectSpecPubSubType>();
    case IcdTopic::kEnvironment: return Checked<rotorwash::EnvironmentPubSubType>();
    case IcdTopic::kPersonnelState: return Checked<rotorwash::PersonnelStatePubSubType>();
    case IcdTopic::kFlowQuery: return Checked<rotorwash::FlowQueryPubSubType>();
    case IcdTopic::kObjectPose: return Checked<rotorwash::ObjectPosePubSubType>();
    case IcdTopic::kCableState: return Checked<rotorwash::CableStatePubSubType>();
    case IcdTopic::kHazardGrid: return Checked<rotorwash::HazardGridPubSubType>();
    case IcdTopic::kPersonnelHazard: return Checked<rotorwash::PersonnelHazardPubSubType>();
    case IcdTopic::kWakeGeometry: return Checked<rotorwash::WakeGeometryPubSubType>();
    case IcdTopic::kFlowResult: return Checked<rotorwash::FlowResultPubSubType>();
    case IcdTopic::kServerStatus: return Checked<rotorwash::ServerStatusPubSubType>();
    case IcdTopic::kEvent: return Checked<rotorwash::ServerEventPubSubType>();
  }
  assert(false && "unknown IcdTopic");
  return dds::TypeSupport();
}

namespace {

core::Status RegisterType(dds::DomainParticipant* participant, IcdTopic topic) {
  const IcdTopicInfo& info = TopicInfo(topic);
  if (!participant->find_type(info.type_name).empty()) return core::Status::Ok();
  dds::TypeSupport type = IcdTypeSupport(topic);
  assert(type.get_type_name() == info.type_name);
  if (participant->register_type(type) != ReturnCode_t::RETCODE_OK) {
    return core::Status::Error(std::string("Fast DDS refused to register type ") + info.type_name);
  }
  return core::Status::Ok();
}

}  // namespace

core::Status RegisterIcdTypes(dds::DomainParticipant* participant) {
  // The TypeObjects of every IDL type, into the process's TypeObjectFactory.
  static const bool type_objects = [] {
    registerrotorwashTypes();  // fastddsgen declares it at global scope.
    return true;
  }();
  (void)type_objects;
  for (const IcdTopicInfo& info : kTable) {
    core::Status s = RegisterType(participant, info.topic);
    if (!s.ok()) return s;
  }
  return core::Status::Ok();
}

core::Result<dds::Topic*> CreateIcdTopic(dds::DomainParticipant* participant, IcdTopic topic) {
  const IcdTopicInfo& info = TopicInfo(topic);
  if (dds::TopicDescription* existing = participant->lookup_topicdescription(info.name)) {
    if (auto* t = dynamic_cast<dds::Topic*>(existing)) return t;
    return core::Status::Error(std::string("topic ") + info.name +
                               " exists on the participant but is not a plain topic");
  }
  core::Status s = RegisterType(participant, topic);
  if (!s.ok()) return s;
  dds::Topic* t = participant->create_topic(info.name, info.type_name, dds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) {
    return core::Status::Error(std::string("Fast DDS could not create topic ") + info.name +
                               " of type " + info.type_name);
  }
  return t;
}

}  // namespace rw::server
