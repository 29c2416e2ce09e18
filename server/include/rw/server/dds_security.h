// DDS Security for the participants of the project (Fast DDS 2.9 builtin
// plugins): authentication by PKI-DH certificates (builtin.PKI-DH), access
// control by signed governance and permissions documents
// (builtin.Access-Permissions) and encryption and signing (builtin.AES-GCM-GMAC).
//
// A participant is secure when its six files are named: the identity CA, its
// identity certificate and private key, the permissions CA, the signed
// governance and the signed permissions. The daemon names them in the
// `security:` section of its config (daemon_config.h), a station in a YAML
// file of the same section (LoadDdsSecurityFile, rotorwash-station
// --security FILE). Templates of the documents and the script that makes a
// test PKI are in config/dds/secure/.
//
// Thread safety: the functions are reentrant; the loader reads files.
#ifndef RW_SERVER_DDS_SECURITY_H_
#define RW_SERVER_DDS_SECURITY_H_

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <string>
#include <vector>

#include "rw/core/status.h"

namespace rw::server {

// The six files of a secure participant (paths as given; "" = not named).
// Either all six are named (secure) or none (DDS Security off).
struct DdsSecurityFiles {
  std::string identity_ca;           // PEM certificate of the CA that signs identities.
  std::string identity_certificate;  // PEM certificate of this participant (signed by identity_ca).
  std::string private_key;           // PEM private key of that certificate (unencrypted).
  std::string permissions_ca;        // PEM certificate of the CA that signs the documents.
  std::string governance;            // S/MIME-signed governance document (.p7s).
  std::string permissions;           // S/MIME-signed permissions document of this identity.

  bool enabled() const;  // Any file named.
};

// One key of the `security:` section: its name and the file it names.
struct DdsSecurityKey {
  const char* name;                     // e.g. "identity_ca".
  std::string DdsSecurityFiles::*file;  // The member it fills.
  const char* help;                     // One sentence.
};

// The keys of the `security:` section, in file order (the daemon's config
// table has the same keys as security.<name>).
const std::vector<DdsSecurityKey>& DdsSecurityKeys();

// Checks files: none named, or all six named and each a readable regular
// file. The message names the key and the file.
core::Status CheckDdsSecurityFiles(const DdsSecurityFiles& files);

// Returns files with every relative path resolved against base_dir (absolute
// paths and "" unchanged; base_dir "" = the working directory).
DdsSecurityFiles ResolveDdsSecurityFiles(const DdsSecurityFiles& files, const std::string& base_dir);

// Checks files (CheckDdsSecurityFiles) and, if enabled, sets the participant
// properties that select the three builtin plugins and name the files (as
// file:// URIs of absolute paths) in qos. Leaves qos unchanged when not enabled.
core::Status ApplyDdsSecurity(const DdsSecurityFiles& files,
                              eprosima::fastdds::dds::DomainParticipantQos* qos);

// Loads a station's security file: YAML with one section `security:` of the
// six keys, all required; relative paths are relative to the file's
// directory. The files must exist (CheckDdsSecurityFiles).
core::Result<DdsSecurityFiles> LoadDdsSecurityFile(const std::string& path);

}  // namespace rw::server

#endif  // RW_SERVER_DDS_SECURITY_H_
