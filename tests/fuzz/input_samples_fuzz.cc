// Fuzz target: every input sample type of the ICD as it arrives from the
// wire. The first byte chooses the topic (modulo 5: aircraft_state,
// object_spec, environment, personnel_state, flow_query); the rest is the
// serialized payload (the 4-byte CDR encapsulation header, then the XCDR1
// body) handed to the type support the daemon registers (IcdTypeSupport),
// so the fastddsgen deserializer is fuzzed too. A sample that deserializes
// goes through the daemon's converter (input_validation.cc, which ends in
// the site's Validate*) against the site model of the shipped
// config/rotorwashd.yaml; an accepted object is then upserted into a site
// state and removed again, as the daemon would add it. Every input must end
// in a value or a message; nothing may throw out of the type support (it
// runs inside Fast DDS's take, in the daemon's frame thread).
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "fuzz_target.h"
#include "rotorwash/rotorwash.h"
#include "rw/physics/site.h"
#include "rw/server/daemon_config.h"
#include "rw/server/icd_topics.h"
#include "rw/server/input_validation.h"

namespace {

using rw::server::IcdTopic;

// The daemon's site as the shipped config builds it (built once).
struct Site {
  rw::server::DaemonConfig config;
  std::unique_ptr<rw::physics::SiteModel> model;
  std::unique_ptr<rw::physics::SiteState> state;
  std::array<eprosima::fastdds::dds::TypeSupport, 5> types;
};

Site& TheSite() {
  static Site* const site = [] {
    auto* s = new Site;
    auto config = rw::server::LoadDaemonConfig(RW_SOURCE_DIR "/config/rotorwashd.yaml");
    if (!config.ok()) {
      std::fprintf(stderr, "fuzz: %s\n", config.status().message().c_str());
      std::abort();
    }
    s->config = *config;
    auto site_config = rw::server::BuildSiteConfig(s->config);
    if (!site_config.ok()) {
      std::fprintf(stderr, "fuzz: %s\n", site_config.status().message().c_str());
      std::abort();
    }
    auto model = rw::physics::SiteModel::Create(*site_config);
    if (!model.ok()) {
      std::fprintf(stderr, "fuzz: %s\n", model.status().message().c_str());
      std::abort();
    }
    s->model = std::move(*model);
    s->state = s->model->NewState();
    for (int i = 0; i < 5; ++i) s->types[i] = rw::server::IcdTypeSupport(static_cast<IcdTopic>(i));
    return s;
  }();
  return *site;
}

// Deserializes payload into *sample with the topic's type support and
// computes its instance key as a reader would; false if it does not
// deserialize.
template <typename T>
bool Deserialize(Site& site, IcdTopic topic, eprosima::fastrtps::rtps::SerializedPayload_t* payload,
                 T* sample) {
  auto& type = site.types[static_cast<size_t>(topic)];
  if (!type->deserialize(payload, sample)) return false;
  eprosima::fastrtps::rtps::InstanceHandle_t handle;
  type->getKey(sample, &handle, false);
  return true;
}

// A rejection carries a message, and its short form fits the event's field.
void CheckStatus(const rw::core::Status& s) {
  if (s.ok()) return;
  if (s.message().empty() || rw::server::ShortMessage(s.message()).size() > 63) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  Site& site = TheSite();
  const auto topic = static_cast<IcdTopic>(data[0] % 5);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size - 1));
  if (size > 1) std::memcpy(payload.data, data + 1, size - 1);
  payload.length = static_cast<uint32_t>(size - 1);
  const rw::physics::SiteModel& model = *site.model;
  switch (topic) {
    case IcdTopic::kAircraftState: {
      rotorwash::AircraftState s;
      rw::physics::AircraftInput in;
      if (Deserialize(site, topic, &payload, &s)) CheckStatus(rw::server::ConvertAircraftState(model, s, &in));
      break;
    }
    case IcdTopic::kObjectSpec: {
      rotorwash::ObjectSpec s;
      rw::physics::ObjectSpec spec;
      if (!Deserialize(site, topic, &payload, &s)) break;
      const rw::core::Status st = rw::server::ConvertObjectSpec(model, s, &spec);
      CheckStatus(st);
      if (st.ok()) {
        CheckStatus(rw::physics::UpsertObject(model, *site.state, spec));
        rw::physics::RemoveObject(*site.state, spec.object_id);
      }
      break;
    }
    case IcdTopic::kEnvironment: {
      rotorwash::Environment s;
      rw::core::WakeEnvironment env;
      if (Deserialize(site, topic, &payload, &s)) {
        CheckStatus(rw::server::ConvertEnvironment(model, site.config.site_id, s, &env));
      }
      break;
    }
    case IcdTopic::kPersonnelState: {
      rotorwash::PersonnelState s;
      rw::physics::PersonInput in;
      if (Deserialize(site, topic, &payload, &s)) CheckStatus(rw::server::ConvertPersonnelState(model, s, &in));
      break;
    }
    case IcdTopic::kFlowQuery: {
      rotorwash::FlowQuery s;
      rw::physics::FlowQueryInput in;
      if (Deserialize(site, topic, &payload, &s)) CheckStatus(rw::server::ConvertFlowQuery(model, s, &in));
      break;
    }
    default:
      break;
  }
  return 0;
}
