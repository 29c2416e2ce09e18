// The daemon's DDS entities: one participant created from the XML profile
// (CreateParticipantFromProfile: a freshly constructed DomainParticipantQos
// would ignore the profile), one reader per input topic and one writer per
// output topic of the ICD table with the table's QoS (icd_topics.h), and the
// listeners that report incompatible QoS on any of them.
//
// Data flow: the frame thread takes samples at the start of a frame
// (TakeNext) and writes its outputs (Write); DDS threads only signal that
// data arrived (WaitForData) and queue QoS notices (DrainNotices). Writers
// use asynchronous publish mode, so Write never blocks the frame on the
// network.
//
// Thread safety: TakeNext, Write, Dispose and WaitForData are for the frame
// thread; DrainNotices may be called from any thread.
#ifndef RW_SERVER_DDS_IO_H_
#define RW_SERVER_DDS_IO_H_

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <array>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "rotorwash/rotorwash.h"
#include "rw/core/status.h"
#include "rw/server/dds_security.h"
#include "rw/server/icd_topics.h"

namespace rw::server {

// Returns the key of an input sample.
inline std::string SampleKey(const rotorwash::AircraftState& s) { return s.aircraft_id().c_str(); }
inline std::string SampleKey(const rotorwash::ObjectSpec& s) { return s.object_id().c_str(); }
inline std::string SampleKey(const rotorwash::Environment& s) { return s.site_id().c_str(); }
inline std::string SampleKey(const rotorwash::PersonnelState& s) { return s.person_id().c_str(); }
inline std::string SampleKey(const rotorwash::FlowQuery& s) { return s.query_id().c_str(); }

// Where the participant comes from.
struct DdsIoOptions {
  std::string profile_file;   // Fast DDS XML profile file.
  std::string profile_name;   // Participant profile in it.
  uint32_t domain = 0;        // 0..232.
  DdsSecurityFiles security;  // DDS Security (dds_security.h); none named: off.
};

// Something a DDS thread saw that the integrator must know.
struct DdsNotice {
  IcdTopic topic;
  bool offered = false;      // true: a writer of ours offered less than a reader requested.
  std::string policy;        // The last incompatible policy, e.g. "RELIABILITY".
  uint32_t total_count = 0;  // Incompatible matches seen on this entity so far.
};

// What a taken sample means.
struct SampleMeta {
  bool valid = false;     // The sample carries data.
  bool disposed = false;  // The instance was disposed (valid == false).
  bool no_writers = false;  // Its last writer is gone (valid == false).
  std::string key;        // Key of a disposed instance (known if it was seen with data).
};

// Returns the ICD name of a QoS policy id ("RELIABILITY", ...).
std::string QosPolicyName(uint32_t policy_id);

class DdsIo {
 public:
  // Creates the participant, topics, readers and writers. Fails naming
  // what could not be created.
  static core::Result<std::unique_ptr<DdsIo>> Create(const DdsIoOptions& options);
  // Deletes every entity.
  ~DdsIo();
  DdsIo(const DdsIo&) = delete;
  DdsIo& operator=(const DdsIo&) = delete;

  // Takes the next sample of an input topic into *sample (T is its ICD
  // type); returns false if none is waiting.
  template <typename T>
  bool TakeNext(IcdTopic topic, T* sample, SampleMeta* meta) {
    return TakeRaw(topic, sample, meta, [](const void* s) -> std::string {
      return SampleKey(*static_cast<const T*>(s));
    });
  }

  // Writes a sample of an output topic; returns false if Fast DDS refused it.
  bool Write(IcdTopic topic, void* sample);
  // Disposes the instance of sample's key on an output topic.
  bool Dispose(IcdTopic topic, void* sample);

  // Waits up to timeout_s (s) until every sample written on a reliable
  // output topic was acknowledged by its matched readers; false on timeout.
  bool WaitForAcks(IcdTopic topic, double timeout_s);

  // Waits until some reader has data or timeout_s (s) passes.
  void WaitForData(double timeout_s);
  // Moves the notices queued by DDS threads into *out (cleared first).
  void DrainNotices(std::vector<DdsNotice>* out);
  // Returns the readers matched (writers of stations we hear) of a topic.
  int MatchedWriters(IcdTopic topic) const;

  eprosima::fastdds::dds::DomainParticipant* participant() { return participant_; }

 private:
  class Listener;
  DdsIo() = default;

  bool TakeRaw(IcdTopic topic, void* sample, SampleMeta* meta,
               std::string (*key_of)(const void*));
  void Notify();
  void PushNotice(DdsNotice notice);

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::array<eprosima::fastdds::dds::DataReader*, kIcdTopicCount> readers_{};
  std::array<eprosima::fastdds::dds::DataWriter*, kIcdTopicCount> writers_{};
  std::unique_ptr<Listener> listener_;
  // Keys of the instances seen with data, per reader (to name disposals).
  std::array<std::map<eprosima::fastrtps::rtps::InstanceHandle_t, std::string>, kIcdTopicCount>
      keys_;

  std::mutex mutex_;  // Guards the fields below (DDS threads write them).
  std::condition_variable data_cv_;
  bool data_pending_ = false;
  std::vector<DdsNotice> notices_;
};

}  // namespace rw::server

#endif  // RW_SERVER_DDS_IO_H_
