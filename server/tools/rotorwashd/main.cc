// rotorwashd: the real-time rotorwash physics server (see README.md, "The
// daemon"). Usage:
//   rotorwashd [--config FILE] [--dds-profile FILE] [--domain N] [--check-config]
// Exit status: 0 after a clean stop (SIGTERM / SIGINT) or a valid
// --check-config; 2 for a bad command line or config; 1 if the daemon could
// not start (e.g. DDS) or a second signal forced the exit.
//
// Signals (Redis style: the handler only sets a flag): the first SIGTERM or
// SIGINT makes the frame loop publish STOPPING, dispose its instances and
// return; a second one exits at once; if the clean stop takes longer than
// 1.9 s the process exits anyway. SIGHUP re-reads the config file and
// applies what can change live (output rates, hazard thresholds).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "rw/physics/site.h"
#include "rw/server/daemon.h"
#include "rw/server/daemon_config.h"
#include "rw/server/dds_profile.h"
#include "rw/server/systemd_notify.h"

namespace {

rw::server::DaemonSignals g_signals;

extern "C" void OnStopSignal(int /*signo*/) {
  if (g_signals.stop.fetch_add(1) > 0) _exit(1);  // Second signal: at once.
}
extern "C" void OnHangup(int /*signo*/) { g_signals.reload.fetch_add(1); }

void InstallHandlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof(sa));
  sigemptyset(&sa.sa_mask);
  sa.sa_handler = OnStopSignal;
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
  sa.sa_handler = OnHangup;
  sigaction(SIGHUP, &sa, nullptr);
}

void Usage(FILE* out) {
  std::fprintf(out,
               "usage: rotorwashd [--config FILE] [--dds-profile FILE] [--domain N] "
               "[--check-config]\n"
               "  --config FILE       daemon config (default %s)\n"
               "  --dds-profile FILE  Fast DDS XML profile (default: $RW_DDS_PROFILE, else the "
               "config's dds.profile_file)\n"
               "  --domain N          DDS domain id 0..232 (default: the config's dds.domain)\n"
               "  --check-config      validate the config and the files it names; exit 0 or 2\n"
               "config keys:\n%s",
               rw::server::DefaultDaemonConfigPath().c_str(),
               rw::server::DaemonConfigHelp().c_str());
}

struct Args {
  std::string config_path;
  std::string dds_profile;
  std::string domain;
  bool check_config = false;
};

// Returns false (with a message on stderr) for a bad command line.
bool ParseArgs(int argc, char** argv, Args* args, bool* help) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "rotorwashd: %s needs a value\n", a.c_str());
        return false;
      }
      *out = argv[++i];
      return true;
    };
    if (a == "--config") {
      if (!value(&args->config_path)) return false;
    } else if (a == "--dds-profile") {
      if (!value(&args->dds_profile)) return false;
    } else if (a == "--domain") {
      if (!value(&args->domain)) return false;
    } else if (a == "--check-config") {
      args->check_config = true;
    } else if (a == "--help" || a == "-h") {
      *help = true;
    } else {
      std::fprintf(stderr, "rotorwashd: unknown argument \"%s\" (see --help)\n", a.c_str());
      return false;
    }
  }
  return true;
}

// Loads the config and applies the command-line overrides.
rw::core::Result<rw::server::DaemonConfig> LoadConfig(const Args& args) {
  auto config = rw::server::LoadDaemonConfig(args.config_path);
  if (!config.ok()) return config.status();
  rw::server::DaemonConfig c = std::move(config).value();
  if (!args.domain.empty()) {
    uint32_t domain = 0;
    std::string error;
    if (!rw::server::ParseDdsDomainId(args.domain, &domain, &error)) {
      return rw::core::Status::Error("--domain: " + error);
    }
    c.domain = static_cast<int>(domain);
  }
  const char* env = std::getenv("RW_DDS_PROFILE");
  if (!args.dds_profile.empty()) {
    c.dds_profile_file = args.dds_profile;
  } else if (env != nullptr && env[0] != '\0') {
    c.dds_profile_file = env;
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  bool help = false;
  if (!ParseArgs(argc, argv, &args, &help)) return 2;
  if (help) {
    Usage(stdout);
    return 0;
  }
  if (args.config_path.empty()) args.config_path = rw::server::DefaultDaemonConfigPath();
  auto config = LoadConfig(args);
  if (!config.ok()) {
    std::fprintf(stderr, "rotorwashd: %s\n", config.message().c_str());
    return 2;
  }
  if (args.check_config) {
    auto site = rw::server::BuildSiteConfig(*config);
    if (site.ok()) {
      auto model = rw::physics::SiteModel::Create(std::move(site).value());
      if (!model.ok()) site = model.status();
    }
    if (!site.ok()) {
      std::fprintf(stderr, "rotorwashd: %s\n", site.message().c_str());
      return 2;
    }
    const rw::core::Status security =
        rw::server::CheckDdsSecurityFiles(rw::server::DaemonSecurityFiles(*config));
    if (!security.ok()) {
      std::fprintf(stderr, "rotorwashd: %s: %s\n", args.config_path.c_str(),
                   security.message().c_str());
      return 2;
    }
    std::printf("rotorwashd: %s is valid\n", args.config_path.c_str());
    return 0;
  }

  InstallHandlers();
  rw::server::SystemdNotifier notifier;
  auto daemon = rw::server::Daemon::Create(*config, nullptr, &notifier);
  if (!daemon.ok()) {
    std::fprintf(stderr, "rotorwashd: %s\n", daemon.message().c_str());
    return 1;
  }
  std::fprintf(stderr, "rotorwashd: serving site \"%s\" on DDS domain %d (%s clock)\n",
               config->site_id.c_str(), config->domain,
               config->clock == rw::server::ClockMode::kDriven ? "driven" : "realtime");
  // Guarantees the exit within 2 s of the first stop signal, whatever a
  // frame or Fast DDS is doing.
  std::thread guard([] {
    while (g_signals.stop.load() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(1900));
    std::fprintf(stderr, "rotorwashd: clean stop took too long, exiting\n");
    _exit(1);
  });
  guard.detach();
  const rw::core::Status s =
      (*daemon)->Run(&g_signals, [&args] { return LoadConfig(args); });
  daemon->reset();
  if (!s.ok()) {
    std::fprintf(stderr, "rotorwashd: %s\n", s.message().c_str());
    return 1;
  }
  std::fprintf(stderr, "rotorwashd: stopped\n");
  return 0;
}
