// DDS samples of the input topics turned into the site pipeline's plain
// inputs, or rejected with a message that names the key and the problem.
// The checks are the site's own (physics::Validate*: finite numbers, unit
// quaternions, known types, bounds, limits) plus what only the wire can get
// wrong: an enum value outside the IDL's, a site_id of another site, a
// deck height the site was not configured for, a rotor speed of zero meaning
// "the catalog's". Stateful checks (sim_time going backwards, a cable's
// unknown aircraft, too many people) are the caller's, which knows the
// history (aircraft_tracker.h, daemon.cc).
//
// Thread safety: the functions are pure (they read the model).
#ifndef RW_SERVER_INPUT_VALIDATION_H_
#define RW_SERVER_INPUT_VALIDATION_H_

#include <string>

#include "rotorwash/rotorwash.h"
#include "rw/core/status.h"
#include "rw/physics/site.h"

namespace rw::server {

// Returns the key of a fixed string as a std::string.
template <size_t N>
std::string KeyOf(const eprosima::fastrtps::fixed_string<N>& s) {
  return std::string(s.c_str());
}

// AircraftState -> AircraftInput at the sample's time (the caller
// extrapolates). Zero rotor speeds and thrusts mean "the catalog's" (ICD).
core::Status ConvertAircraftState(const physics::SiteModel& model,
                                  const rotorwash::AircraftState& in, physics::AircraftInput* out);

// ObjectSpec -> physics::ObjectSpec, validated by ValidateSiteObject (the
// attached aircraft's existence is the caller's check).
core::Status ConvertObjectSpec(const physics::SiteModel& model, const rotorwash::ObjectSpec& in,
                               physics::ObjectSpec* out);

// Environment -> WakeEnvironment. site_id must be this site's, and
// deck_height_m the configured one (the deck is part of the site model).
core::Status ConvertEnvironment(const physics::SiteModel& model, const std::string& site_id,
                                const rotorwash::Environment& in, core::WakeEnvironment* out);

// PersonnelState -> PersonInput.
core::Status ConvertPersonnelState(const physics::SiteModel& model,
                                   const rotorwash::PersonnelState& in, physics::PersonInput* out);

// FlowQuery -> FlowQueryInput.
core::Status ConvertFlowQuery(const physics::SiteModel& model, const rotorwash::FlowQuery& in,
                              physics::FlowQueryInput* out);

// Returns the short form of a rejection for ServerEvent.message (at most 64
// characters, cut at a word if it must be cut); the full text goes to detail.
std::string ShortMessage(const std::string& message);

}  // namespace rw::server

#endif  // RW_SERVER_INPUT_VALIDATION_H_
