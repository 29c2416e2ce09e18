// DDS Security configuration: the daemon's security.* keys are the six of
// DdsSecurityKeys(); all or none; relative paths resolve against the config's
// directory; missing files are named; the participant QoS gets the three
// builtin plugins and the files as file:// URIs; the station's security file
// loader names what is wrong. (That Fast DDS then authenticates, controls
// access and encrypts is integration_security_access / _capture.)
#include "rw/server/dds_security.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "rw/server/daemon_config.h"

namespace {

namespace fs = std::filesystem;
using rw::server::DdsSecurityFiles;

// A fresh directory under the build tree with the six files (dummy content:
// only their presence is checked before Fast DDS reads them).
fs::path SixFiles(const std::string& name) {
  const fs::path dir = fs::path(RW_BINARY_DIR) / "dds_security_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* f : {"ca.pem", "cert.pem", "key.pem", "pca.pem", "gov.p7s", "perm.p7s"}) {
    std::ofstream(dir / f) << "x\n";
  }
  return dir;
}

const char* kSection =
    "security:\n  identity_ca: ca.pem\n  identity_certificate: cert.pem\n  private_key: key.pem\n"
    "  permissions_ca: pca.pem\n  governance: gov.p7s\n  permissions: perm.p7s\n";

TEST(DdsSecurityTest, DaemonTableHasExactlyTheSixKeys) {
  std::set<std::string> table, keys;
  for (const auto& k : rw::server::DaemonConfigTable()) {
    const std::string name = k.name;
    if (name.rfind("security.", 0) == 0) table.insert(name.substr(9));
  }
  for (const auto& k : rw::server::DdsSecurityKeys()) keys.insert(k.name);
  EXPECT_EQ(table, keys);
  EXPECT_EQ(keys.size(), 6u);
}

TEST(DdsSecurityTest, DaemonDefaultIsOff) {
  EXPECT_FALSE(rw::server::DaemonSecurityFiles(rw::server::DefaultDaemonConfig()).enabled());
}

TEST(DdsSecurityTest, DaemonSectionIsAllOrNone) {
  auto c = rw::server::ParseDaemonConfig("security: {identity_ca: ca.pem}\n", "t.yaml", "");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.message(),
            "t.yaml: security.identity_certificate is not set: DDS Security needs all six "
            "security keys or none");
}

TEST(DdsSecurityTest, DaemonPathsResolveAgainstTheConfigDirectory) {
  const fs::path dir = SixFiles("daemon");
  auto c = rw::server::ParseDaemonConfig(kSection, "t.yaml", dir.string());
  ASSERT_TRUE(c.ok()) << c.message();
  const DdsSecurityFiles f = rw::server::DaemonSecurityFiles(*c);
  EXPECT_TRUE(f.enabled());
  EXPECT_EQ(f.identity_ca, (dir / "ca.pem").string());
  EXPECT_EQ(f.permissions, (dir / "perm.p7s").string());
  EXPECT_TRUE(rw::server::CheckDdsSecurityFiles(f).ok());
}

TEST(DdsSecurityTest, MissingFileIsNamed) {
  const fs::path dir = SixFiles("missing");
  fs::remove(dir / "gov.p7s");
  auto c = rw::server::ParseDaemonConfig(kSection, "t.yaml", dir.string());
  ASSERT_TRUE(c.ok()) << c.message();
  const auto s = rw::server::CheckDdsSecurityFiles(rw::server::DaemonSecurityFiles(*c));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "security.governance: " + (dir / "gov.p7s").string() +
                             " does not exist or is not a regular file");
}

TEST(DdsSecurityTest, QosGetsTheBuiltinPluginsAndFileUris) {
  const fs::path dir = SixFiles("qos");
  std::ofstream(dir / "s.yaml") << kSection;
  auto files = rw::server::LoadDdsSecurityFile((dir / "s.yaml").string());
  ASSERT_TRUE(files.ok()) << files.message();
  eprosima::fastdds::dds::DomainParticipantQos qos;
  ASSERT_TRUE(rw::server::ApplyDdsSecurity(*files, &qos).ok());
  std::map<std::string, std::string> props;
  for (const auto& p : qos.properties().properties()) {
    if (p.name().rfind("dds.sec.", 0) == 0) props[p.name()] = p.value();  // Not Fast DDS's own.
  }
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  const std::string uri = "file://" + fs::absolute(dir).lexically_normal().string() + "/";
  EXPECT_EQ(props, (std::map<std::string, std::string>{
                       {"dds.sec.auth.plugin", "builtin.PKI-DH"},
                       {"dds.sec.access.plugin", "builtin.Access-Permissions"},
                       {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
                       {auth + "identity_ca", uri + "ca.pem"},
                       {auth + "identity_certificate", uri + "cert.pem"},
                       {auth + "private_key", uri + "key.pem"},
                       {access + "permissions_ca", uri + "pca.pem"},
                       {access + "governance", uri + "gov.p7s"},
                       {access + "permissions", uri + "perm.p7s"}}));
}

TEST(DdsSecurityTest, OffLeavesTheQosAlone) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  const size_t before = qos.properties().properties().size();
  ASSERT_TRUE(rw::server::ApplyDdsSecurity(DdsSecurityFiles{}, &qos).ok());
  EXPECT_EQ(qos.properties().properties().size(), before);
}

TEST(DdsSecurityTest, StationFileErrorsNameTheKey) {
  const fs::path dir = SixFiles("station");
  auto load = [&](const std::string& text) {
    std::ofstream(dir / "s.yaml") << text;
    auto r = rw::server::LoadDdsSecurityFile((dir / "s.yaml").string());
    return r.ok() ? std::string() : r.message();
  };
  const std::string file = (dir / "s.yaml").string();
  EXPECT_EQ(load(std::string(kSection)), "");
  EXPECT_NE(load("security: {identity_ca: ca.pem}\n").find("security.identity_certificate"),
            std::string::npos);
  EXPECT_NE(load(std::string(kSection) + "  password: x\n").find("password"), std::string::npos);
  EXPECT_NE(load("dds: {domain: 1}\n").find(file), std::string::npos);
  EXPECT_EQ(load("security:\n  identity_ca: \"\"\n  identity_certificate: \"\"\n"
                 "  private_key: \"\"\n  permissions_ca: \"\"\n  governance: \"\"\n"
                 "  permissions: \"\"\n"),
            file + ": security: names no file");
  fs::remove(dir / "key.pem");
  EXPECT_EQ(load(std::string(kSection)), file + ": security.private_key: " +
                                             (dir / "key.pem").string() +
                                             " does not exist or is not a regular file");
}

}  // namespace
