// DDS Security files and participant properties (see dds_security.h).
#include "rw/server/dds_security.h"

#include <filesystem>
#include <fstream>

#include "yaml_fields.h"

namespace rw::server {
namespace {

using core::Status;

// Prefixes of the Fast DDS 2.9 builtin plugins' properties.
constexpr char kAuth[] = "dds.sec.auth.builtin.PKI-DH.";
constexpr char kAccess[] = "dds.sec.access.builtin.Access-Permissions.";

// The property of each key (the plugin's prefix and its name there).
std::string PropertyOf(const std::string& key) {
  if (key == "identity_ca" || key == "identity_certificate" || key == "private_key") {
    return kAuth + key;
  }
  return kAccess + key;
}

std::string FileUri(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(path, ec);
  return "file://" + (ec ? path : abs.lexically_normal().string());
}

class SecurityFileParser : public YamlFields {
 public:
  using YamlFields::YamlFields;
  bool Parse(const YAML::Node& root, DdsSecurityFiles* out) {
    if (!root.IsMap()) return Fail("(top level)", "must be a map with the section security");
    if (!CheckKeys(root, "", {"security"}) || !CheckSection(root, "security")) return false;
    if (!Has(root, "security")) return Fail("security", "is missing");
    const YAML::Node section = root["security"];
    if (!section.IsMap()) return Fail("security", "must be a map");
    std::vector<std::string> names;
    for (const DdsSecurityKey& k : DdsSecurityKeys()) names.push_back(k.name);
    if (!CheckKeys(section, "security.", names)) return false;
    for (const DdsSecurityKey& k : DdsSecurityKeys()) {
      if (!GetString(section, k.name, "security.", &(out->*(k.file)))) return false;
    }
    return true;
  }
};

}  // namespace

bool DdsSecurityFiles::enabled() const {
  for (const DdsSecurityKey& k : DdsSecurityKeys()) {
    if (!(this->*(k.file)).empty()) return true;
  }
  return false;
}

const std::vector<DdsSecurityKey>& DdsSecurityKeys() {
  static const std::vector<DdsSecurityKey>* const keys = new std::vector<DdsSecurityKey>{
      {"identity_ca", &DdsSecurityFiles::identity_ca,
       "PEM certificate of the CA that signs the participants' identities."},
      {"identity_certificate", &DdsSecurityFiles::identity_certificate,
       "PEM certificate of this participant, signed by identity_ca."},
      {"private_key", &DdsSecurityFiles::private_key,
       "PEM private key of identity_certificate (unencrypted; keep it mode 0600)."},
      {"permissions_ca", &DdsSecurityFiles::permissions_ca,
       "PEM certificate of the CA that signs governance and permissions."},
      {"governance", &DdsSecurityFiles::governance,
       "Governance document signed by permissions_ca (openssl smime, .p7s)."},
      {"permissions", &DdsSecurityFiles::permissions,
       "Permissions document of this identity signed by permissions_ca (.p7s)."},
  };
  return *keys;
}

Status CheckDdsSecurityFiles(const DdsSecurityFiles& files) {
  if (!files.enabled()) return Status::Ok();
  for (const DdsSecurityKey& k : DdsSecurityKeys()) {
    const std::string& path = files.*(k.file);
    const std::string key = std::string("security.") + k.name;
    if (path.empty()) {
      return Status::Error(key + " is not set: DDS Security needs all six files (identity_ca, "
                                 "identity_certificate, private_key, permissions_ca, governance, "
                                 "permissions) or none");
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      return Status::Error(key + ": " + path + " does not exist or is not a regular file");
    }
    std::ifstream in(path);
    if (!in) return Status::Error(key + ": " + path + " cannot be read");
  }
  return Status::Ok();
}

DdsSecurityFiles ResolveDdsSecurityFiles(const DdsSecurityFiles& files,
                                         const std::string& base_dir) {
  DdsSecurityFiles out = files;
  if (base_dir.empty()) return out;
  for (const DdsSecurityKey& k : DdsSecurityKeys()) {
    std::string& path = out.*(k.file);
    if (!path.empty() && std::filesystem::path(path).is_relative()) {
      path = (std::filesystem::path(base_dir) / path).string();
    }
  }
  return out;
}

Status ApplyDdsSecurity(const DdsSecurityFiles& files,
                        eprosima::fastdds::dds::DomainParticipantQos* qos) {
  if (Status s = CheckDdsSecurityFiles(files); !s.ok()) return s;
  if (!files.enabled()) return Status::Ok();
  auto& props = qos->properties().properties();
  props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  for (const DdsSecurityKey& k : DdsSecurityKeys()) {
    props.emplace_back(PropertyOf(k.name), FileUri(files.*(k.file)));
  }
  return Status::Ok();
}

core::Result<DdsSecurityFiles> LoadDdsSecurityFile(const std::string& path) {
  DdsSecurityFiles files;
  std::string error;
  if (!LoadYamlConfig<SecurityFileParser>(path, "security file", &files, &error)) {
    return Status::Error(error);
  }
  files = ResolveDdsSecurityFiles(files, std::filesystem::path(path).parent_path().string());
  if (!files.enabled()) return Status::Error(path + ": security: names no file");
  if (Status s = CheckDdsSecurityFiles(files); !s.ok()) return s.WithContext(path);
  return files;
}

}  // namespace rw::server
