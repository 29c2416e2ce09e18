// The station's DDS entities (see station_dds.h).
#include "station_dds.h"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <mutex>
#include <vector>

#include "rotorwash/rotorwash.h"
#include "rw/server/dds_profile.h"
#include "rw/server/dds_security.h"
#include "rw/server/icd_topics.h"

namespace rw::station {
namespace {

namespace dds = eprosima::fastdds::dds;
using core::Result;
using core::Status;
using eprosima::fastrtps::types::ReturnCode_t;
using server::IcdTopic;

IcdTopic ToIcd(InputTopic t) {
  switch (t) {
    case InputTopic::kAircraftState: return IcdTopic::kAircraftState;
    case InputTopic::kObjectSpec: return IcdTopic::kObjectSpec;
    case InputTopic::kEnvironment: return IcdTopic::kEnvironment;
    case InputTopic::kPersonnelState: return IcdTopic::kPersonnelState;
    case InputTopic::kFlowQuery: return IcdTopic::kFlowQuery;
  }
  return IcdTopic::kAircraftState;
}

const char* PolicyName(dds::QosPolicyId_t id) {
  switch (id) {
    case dds::RELIABILITY_QOS_POLICY_ID: return "reliability";
    case dds::DURABILITY_QOS_POLICY_ID: return "durability";
    case dds::DEADLINE_QOS_POLICY_ID: return "deadline";
    case dds::HISTORY_QOS_POLICY_ID: return "history";
    case dds::DATAREPRESENTATION_QOS_POLICY_ID: return "data representation";
    case dds::OWNERSHIP_QOS_POLICY_ID: return "ownership";
    case dds::LIVELINESS_QOS_POLICY_ID: return "liveliness";
    default: return "another policy";
  }
}

// Reads every sample of one topic and hands it to the recorder. Samples
// without data carry no key in Fast DDS 2.9 (get_key_value is unsupported),
// so the key is looked up from the instance handle of an earlier sample.
template <typename T>
class RecordingListener : public dds::DataReaderListener {
 public:
  using Callback = std::function<void(const T&, const std::string&)>;
  using SetKey = std::function<void(T*, const std::string&)>;
  using GetKey = std::function<std::string(const T&)>;
  RecordingListener(std::string topic, Callback cb, GetKey get_key, SetKey set_key)
      : topic_(std::move(topic)), cb_(std::move(cb)), get_key_(std::move(get_key)),
        set_key_(std::move(set_key)) {}

  void on_data_available(dds::DataReader* reader) override {
    T sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        if (info.instance_handle.isDefined()) keys_[info.instance_handle] = get_key_(sample);
        cb_(sample, "alive");
      } else {
        T keyed;
        auto it = keys_.find(info.instance_handle);
        if (it != keys_.end()) set_key_(&keyed, it->second);
        cb_(keyed, info.instance_state == dds::NOT_ALIVE_DISPOSED_INSTANCE_STATE ? "disposed"
                                                                               : "no_writers");
      }
    }
  }

  void on_requested_incompatible_qos(dds::DataReader*,
                                     const dds::RequestedIncompatibleQosStatus& status) override {
    std::fprintf(stderr, "rotorwash-station: warning: reader of %s: incompatible QoS (%s)\n",
                 topic_.c_str(), PolicyName(status.last_policy_id));
  }

 private:
  std::string topic_;
  Callback cb_;
  GetKey get_key_;
  SetKey set_key_;
  // Only touched from this reader's listener, which Fast DDS serializes.
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, std::string> keys_;
};

class WriterListener : public dds::DataWriterListener {
 public:
  explicit WriterListener(std::string topic) : topic_(std::move(topic)) {}
  void on_offered_incompatible_qos(dds::DataWriter*,
                                   const dds::OfferedIncompatibleQosStatus& status) override {
    std::fprintf(stderr, "rotorwash-station: warning: writer of %s: incompatible QoS (%s)\n",
                 topic_.c_str(), PolicyName(status.last_policy_id));
  }

 private:
  std::string topic_;
};

}  // namespace

struct StationDds::Impl {
  dds::DomainParticipant* participant = nullptr;
  dds::Publisher* publisher = nullptr;
  dds::Subscriber* subscriber = nullptr;
  std::map<InputTopic, dds::DataWriter*> writers;
  std::vector<std::unique_ptr<dds::DataReaderListener>> reader_listeners;
  std::vector<std::unique_ptr<WriterListener>> writer_listeners;
  LiveModel* live = nullptr;  // Options::live.
  const std::map<std::string, std::string>* filters = nullptr;  // Options::filters.
  bool bad_filter = false;  // A filter expression was refused.

  // The topic description a reader of topic reads: the topic, or a
  // ContentFilteredTopic of it when a filter is given for it.
  Result<dds::TopicDescription*> ReaderTopic(IcdTopic topic) {
    auto t = server::CreateIcdTopic(participant, topic);
    if (!t.ok()) return t.status();
    const server::IcdTopicInfo& info = server::TopicInfo(topic);
    const std::string short_name = std::string(info.name).substr(std::string("rotorwash/").size());
    if (filters == nullptr) return static_cast<dds::TopicDescription*>(t.value());
    const auto f = filters->find(short_name);
    if (f == filters->end()) return static_cast<dds::TopicDescription*>(t.value());
    dds::ContentFilteredTopic* cft = participant->create_contentfilteredtopic(
        std::string(info.name) + "/filtered", t.value(), f->second, {});
    if (cft == nullptr) {
      bad_filter = true;
      return Status::Error("--filter " + short_name + ": Fast DDS's SQL filter refused \"" +
                           f->second + "\" (DDS 1.4 Annex B: FIELD = 'text', FIELD LIKE 'pre%', "
                           "FIELD > 2, AND, OR, NOT, BETWEEN, parentheses; fields of " +
                           info.type_name + " as in the ICD)");
    }
    return static_cast<dds::TopicDescription*>(cft);
  }

  template <typename T>
  Status AddReader(IcdTopic topic, server::IcdRole role,
                   std::function<void(const T&, const std::string&)> cb,
                   std::function<std::string(const T&)> get_key,
                   std::function<void(T*, const std::string&)> set_key) {
    auto t = ReaderTopic(topic);
    if (!t.ok()) return t.status();
    const std::string name = server::TopicInfo(topic).name;
    auto listener = std::make_unique<RecordingListener<T>>(name, std::move(cb), std::move(get_key),
                                                           std::move(set_key));
    dds::DataReader* r = subscriber->create_datareader(
        t.value(), server::IcdReaderQos(topic, role), listener.get(),
        dds::StatusMask::data_available() << dds::StatusMask::requested_incompatible_qos());
    if (r == nullptr) return Status::Error("cannot create the reader of " + name);
    reader_listeners.push_back(std::move(listener));
    return Status::Ok();
  }
};

// Readers for each ICD type: callback into the recorder and the live model
// (if any), key get/set.
#define RW_STATION_READER(TYPE, ICD, ROLE, METHOD, KEY)                                        \
  impl->AddReader<rotorwash::TYPE>(                                                           \
      IcdTopic::ICD, server::IcdRole::ROLE,                                                   \
      [recorder, live = impl->live](const rotorwash::TYPE& s, const std::string& st) {        \
        recorder->METHOD(s, st);                                                              \
        if (live != nullptr) live->On(s, st);                                                 \
      },                                                                                      \
      [](const rotorwash::TYPE& s) { return s.KEY().to_string(); },                           \
      [](rotorwash::TYPE* s, const std::string& k) { s->KEY(k); })

Result<std::unique_ptr<StationDds>> StationDds::Create(const Options& options, Recorder* recorder,
                                                       bool* bad_filter) {
  std::unique_ptr<StationDds> self(new StationDds);
  self->impl_ = std::make_unique<Impl>();
  Impl* impl = self->impl_.get();
  impl->live = options.live;
  impl->filters = &options.filters;
  std::string error;
  server::DdsSecurityFiles security;
  if (!options.security_file.empty()) {
    auto loaded = server::LoadDdsSecurityFile(options.security_file);
    if (!loaded.ok()) return loaded.status();
    security = std::move(loaded).value();
  }
  impl->participant = server::CreateParticipantFromProfile(
      options.profile_path, server::kLoopbackParticipantProfile, options.domain_id, &error,
      nullptr, dds::StatusMask::all(), security);
  if (impl->participant == nullptr) return Status::Error(error);
  // The daemon's registration: every type's deserialize fails on a malformed
  // payload instead of throwing into a listener (icd_topics.h).
  if (Status st = server::RegisterIcdTypes(impl->participant); !st.ok()) return st;
  impl->publisher = impl->participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  impl->subscriber = impl->participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (impl->publisher == nullptr || impl->subscriber == nullptr) {
    return Status::Error("cannot create the DDS publisher / subscriber");
  }
  for (InputTopic t : {InputTopic::kAircraftState, InputTopic::kObjectSpec,
                       InputTopic::kEnvironment, InputTopic::kPersonnelState,
                       InputTopic::kFlowQuery}) {
    if (!options.create_writers) break;
    auto topic = server::CreateIcdTopic(impl->participant, ToIcd(t));
    if (!topic.ok()) return topic.status();
    auto listener = std::make_unique<WriterListener>(InputTopicName(t));
    dds::DataWriterQos qos = server::IcdWriterQos(ToIcd(t), server::IcdRole::kStation);
    if (auto o = options.writer_qos.find(t); o != options.writer_qos.end()) {
      if (o->second.reliable) {
        qos.reliability().kind =
            *o->second.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
      }
      if (o->second.transient_local) {
        qos.durability().kind = *o->second.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                                                           : dds::VOLATILE_DURABILITY_QOS;
      }
      if (o->second.deadline_s) {
        const auto deadline = static_cast<long double>(*o->second.deadline_s);
        qos.deadline().period = deadline > 0 ? eprosima::fastrtps::Duration_t(deadline)
                                             : eprosima::fastrtps::c_TimeInfinite;
      }
    }
    dds::DataWriter* w = impl->publisher->create_datawriter(
        topic.value(), qos, listener.get(),
        dds::StatusMask::offered_incompatible_qos());
    if (w == nullptr && security.enabled()) {
      // Access control refuses writers the permissions do not grant.
      const bool used = std::find(options.used_topics.begin(), options.used_topics.end(), t) !=
                        options.used_topics.end();
      const std::string why = std::string("DDS Security refused the writer of ") +
                              InputTopicName(t) + ": the permissions of " +
                              options.security_file + " do not allow publishing it";
      if (used) return Status::Error(why);
      std::fprintf(stderr, "rotorwash-station: note: %s (the script does not write it)\n",
                   why.c_str());
      continue;
    }
    if (w == nullptr) return Status::Error(std::string("cannot create the writer of ") + InputTopicName(t));
    impl->writers[t] = w;
    impl->writer_listeners.push_back(std::move(listener));
  }
  Status first_error = Status::Ok();
  auto add = [&first_error](Status r) {
    if (first_error.ok() && !r.ok()) first_error = r;
  };
  add(RW_STATION_READER(ObjectPose, kObjectPose, kStation, OnObjectPose, object_id));
  add(RW_STATION_READER(CableState, kCableState, kStation, OnCableState, object_id));
  add(RW_STATION_READER(HazardGrid, kHazardGrid, kStation, OnHazardGrid, site_id));
  add(RW_STATION_READER(PersonnelHazard, kPersonnelHazard, kStation, OnPersonnelHazard, person_id));
  add(RW_STATION_READER(WakeGeometry, kWakeGeometry, kStation, OnWakeGeometry, aircraft_id));
  add(RW_STATION_READER(FlowResult, kFlowResult, kStation, OnFlowResult, query_id));
  add(RW_STATION_READER(ServerStatus, kServerStatus, kStation, OnServerStatus, server_id));
  add(RW_STATION_READER(ServerEvent, kEvent, kStation, OnEvent, key));
  if (options.record_inputs) {
    // Read like the daemon does (its QoS requests no more than writers offer).
    add(RW_STATION_READER(AircraftState, kAircraftState, kDaemon, OnAircraftState, aircraft_id));
    add(RW_STATION_READER(ObjectSpec, kObjectSpec, kDaemon, OnObjectSpec, object_id));
    add(RW_STATION_READER(Environment, kEnvironment, kDaemon, OnEnvironment, site_id));
    add(RW_STATION_READER(PersonnelState, kPersonnelState, kDaemon, OnPersonnelState, person_id));
    add(RW_STATION_READER(FlowQuery, kFlowQuery, kDaemon, OnFlowQuery, query_id));
  }
  if (bad_filter != nullptr) *bad_filter = impl->bad_filter;
  if (!first_error.ok()) return first_error;
  impl->filters = nullptr;  // Options may not outlive Create.
  return self;
}

#undef RW_STATION_READER

StationDds::~StationDds() {
  if (impl_ == nullptr || impl_->participant == nullptr) return;
  if (abandoned_) {
    // Deliberately leaked: the process exits without telling the federation.
    (void)impl_.release();
    return;
  }
  impl_->participant->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(impl_->participant);
}

Status StationDds::Write(const RawSample& sample) {
  auto it = impl_->writers.find(sample.topic);
  if (it == impl_->writers.end()) {
    return Status::Error(std::string("no writer of ") + InputTopicName(sample.topic) +
                         " (refused by DDS Security)");
  }
  dds::DataWriter* w = it->second;
  void* data = nullptr;
  switch (sample.topic) {
    case InputTopic::kAircraftState: data = const_cast<rotorwash::AircraftState*>(&sample.aircraft); break;
    case InputTopic::kObjectSpec: data = const_cast<rotorwash::ObjectSpec*>(&sample.object); break;
    case InputTopic::kEnvironment: data = const_cast<rotorwash::Environment*>(&sample.environment); break;
    case InputTopic::kPersonnelState: data = const_cast<rotorwash::PersonnelState*>(&sample.person); break;
    case InputTopic::kFlowQuery: data = const_cast<rotorwash::FlowQuery*>(&sample.query); break;
  }
  if (!w->write(data)) {
    return Status::Error(std::string("Fast DDS refused to write a sample of ") +
                         InputTopicName(sample.topic) + " (key \"" + sample.Key() + "\")");
  }
  // The live model gets this station's own aircraft and persons here, not
  // from a reader of its own (which would count as a matched reader of the
  // writers the player waits for).
  if (impl_->live != nullptr) {
    if (sample.topic == InputTopic::kAircraftState) impl_->live->On(sample.aircraft, "alive");
    if (sample.topic == InputTopic::kPersonnelState) impl_->live->On(sample.person, "alive");
  }
  return Status::Ok();
}

Status StationDds::Dispose(InputTopic topic, const std::string& key) {
  RawSample s;
  s.topic = topic;
  void* data = nullptr;
  switch (topic) {
    case InputTopic::kAircraftState: s.aircraft.aircraft_id(key); data = &s.aircraft; break;
    case InputTopic::kObjectSpec: s.object.object_id(key); data = &s.object; break;
    case InputTopic::kEnvironment: s.environment.site_id(key); data = &s.environment; break;
    case InputTopic::kPersonnelState: s.person.person_id(key); data = &s.person; break;
    case InputTopic::kFlowQuery: s.query.query_id(key); data = &s.query; break;
  }
  auto it = impl_->writers.find(topic);
  if (it == impl_->writers.end()) {
    return Status::Error(std::string("no writer of ") + InputTopicName(topic) +
                         " (refused by DDS Security)");
  }
  const ReturnCode_t rc = it->second->dispose(data, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown);
  if (rc != ReturnCode_t::RETCODE_OK) {
    return Status::Error(std::string("cannot dispose \"") + key + "\" of " + InputTopicName(topic) +
                         " (never written by this station?)");
  }
  if (impl_->live != nullptr) {
    if (topic == InputTopic::kAircraftState) impl_->live->On(s.aircraft, "disposed");
    if (topic == InputTopic::kPersonnelState) impl_->live->On(s.person, "disposed");
  }
  return Status::Ok();
}

void StationDds::WaitForAcks(double timeout_s) {
  for (auto& [topic, w] : impl_->writers) {
    if (w->get_qos().reliability().kind == dds::RELIABLE_RELIABILITY_QOS) {
      const eprosima::fastrtps::Duration_t timeout(static_cast<long double>(timeout_s));
      (void)w->wait_for_acknowledgments(timeout);
    }
  }
}

int StationDds::Matched(InputTopic topic) const {
  auto it = impl_->writers.find(topic);
  if (it == impl_->writers.end()) return 0;
  dds::PublicationMatchedStatus status;
  it->second->get_publication_matched_status(status);
  return status.current_count;
}

}  // namespace rw::station
