// Loading Fast DDS XML profiles and creating DomainParticipants from them.
// Every participant of the project (daemon, tools, tests) is created through
// here from a profile file, by default config/dds/loopback.xml, whose
// participant profile keeps all traffic on 127.0.0.1 and shared memory.
//
// Thread safety: the functions may be called from any thread; they use the
// process-wide DomainParticipantFactory singleton, which is thread safe.
#ifndef RW_SERVER_DDS_PROFILE_H_
#define RW_SERVER_DDS_PROFILE_H_

#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <cstdint>
#include <string>

#include "rw/server/dds_security.h"

namespace rw::server {

// Name of the participant profile in config/dds/loopback.xml (also its default profile).
inline constexpr char kLoopbackParticipantProfile[] = "rotorwash_loopback";

// Returns the DDS XML profile file to use: $RW_DDS_PROFILE if set and
// non-empty, else the source tree's config/dds/loopback.xml (compile
// definition) if it exists, else /etc/rotorwashd/dds/loopback.xml.
std::string DefaultDdsProfilePath();

// Loads the XML profile file at path into the participant factory; loading
// the same path again is a no-op. Returns false and sets *error (naming the
// file) if it is missing or Fast DDS rejects it.
bool LoadDdsProfiles(const std::string& path, std::string* error);

// Loads path (see LoadDdsProfiles) and creates a participant on domain_id
// (0..232) from its participant profile profile_name, with an optional
// listener for the statuses in mask; with security files named
// (security.enabled()), the participant uses DDS Security with them
// (ApplyDdsSecurity). Returns nullptr and sets *error on failure (missing
// file, unknown profile, a security file missing, participant creation
// refused, e.g. a certificate or document that does not verify). The
// caller deletes the participant with
// DomainParticipantFactory::get_instance()->delete_participant() after
// deleting its entities.
eprosima::fastdds::dds::DomainParticipant* CreateParticipantFromProfile(
    const std::string& path, const std::string& profile_name, uint32_t domain_id,
    std::string* error, eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr,
    const eprosima::fastdds::dds::StatusMask& mask = eprosima::fastdds::dds::StatusMask::all(),
    const DdsSecurityFiles& security = {});

// Parses a DDS domain id (decimal integer in 0..232, the range the RTPS
// UDP port mapping allows) from text. Returns false and sets *error otherwise.
bool ParseDdsDomainId(const std::string& text, uint32_t* domain_id, std::string* error);

}  // namespace rw::server

#endif  // RW_SERVER_DDS_PROFILE_H_
