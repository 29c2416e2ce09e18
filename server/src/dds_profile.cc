// Fast DDS XML profile loading and participant creation (see dds_profile.h).
#include "rw/server/dds_profile.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>

namespace rw::server {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// Highest domain id for which the RTPS well-known UDP ports (7400 + 250 d + ...)
// stay below 65536.
constexpr uint32_t kMaxDomainId = 232;

// Canonical paths already given to the factory, and the mutex guarding them
// (never destroyed: participants may outlive static destruction order).
std::mutex& LoadedMutex() {
  static std::mutex* const mutex = new std::mutex;
  return *mutex;
}
std::set<std::string>& LoadedPaths() {
  static std::set<std::string>* const paths = new std::set<std::string>;
  return *paths;
}

}  // namespace

std::string DefaultDdsProfilePath() {
  const char* env = std::getenv("RW_DDS_PROFILE");
  if (env != nullptr && env[0] != '\0') return env;
#ifdef RW_SOURCE_CONFIG_DIR
  const std::string source_file = std::string(RW_SOURCE_CONFIG_DIR) + "/dds/loopback.xml";
  std::error_code ec;
  if (std::filesystem::is_regular_file(source_file, ec)) return source_file;
#endif
  return "/etc/rotorwashd/dds/loopback.xml";
}

bool LoadDdsProfiles(const std::string& path, std::string* error) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    *error = path + ": DDS XML profile file does not exist or is not a regular file";
    return false;
  }
  const std::string canonical = std::filesystem::canonical(path, ec).string();
  std::lock_guard<std::mutex> lock(LoadedMutex());
  if (LoadedPaths().count(canonical) != 0) return true;
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(canonical) !=
      ReturnCode_t::RETCODE_OK) {
    *error = path + ": Fast DDS rejected the XML profile file (see the Fast DDS log for the "
                    "offending element)";
    return false;
  }
  LoadedPaths().insert(canonical);
  return true;
}

dds::DomainParticipant* CreateParticipantFromProfile(const std::string& path,
                                                     const std::string& profile_name,
                                                     uint32_t domain_id, std::string* error,
                                                     dds::DomainParticipantListener* listener,
                                                     const dds::StatusMask& mask,
                                                     const DdsSecurityFiles& security) {
  if (domain_id > kMaxDomainId) {
    *error = "DDS domain id " + std::to_string(domain_id) + " is out of range 0.." +
             std::to_string(kMaxDomainId);
    return nullptr;
  }
  if (!LoadDdsProfiles(path, error)) return nullptr;
  dds::DomainParticipantFactory* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profile_name, qos) != ReturnCode_t::RETCODE_OK) {
    *error = path + ": no participant profile named \"" + profile_name + "\"";
    return nullptr;
  }
  if (core::Status s = ApplyDdsSecurity(security, &qos); !s.ok()) {
    *error = s.message();
    return nullptr;
  }
  dds::DomainParticipant* participant =
      factory->create_participant(domain_id, qos, listener, mask);
  if (participant == nullptr) {
    *error = "Fast DDS could not create a participant on domain " + std::to_string(domain_id) +
             " from profile \"" + profile_name + "\" of " + path +
             (security.enabled()
                  ? " with DDS Security (see the Fast DDS log; e.g. the certificate is not "
                    "signed by the identity CA, does not match the private key, or the "
                    "governance or permissions do not verify against the permissions CA or "
                    "do not grant this subject the domain)"
                  : " (see the Fast DDS log; e.g. a transport could not open its sockets)");
    return nullptr;
  }
  return participant;
}

bool ParseDdsDomainId(const std::string& text, uint32_t* domain_id, std::string* error) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(begin, &end, 10);
  if (text.empty() || end == begin || *end != '\0' || errno != 0 || v < 0 ||
      v > static_cast<long long>(kMaxDomainId)) {
    *error = "DDS domain id \"" + text + "\" is not an integer in 0.." +
             std::to_string(kMaxDomainId);
    return false;
  }
  *domain_id = static_cast<uint32_t>(v);
  return true;
}

}  // namespace rw::server
