// rotorwash-station: a scripted training station. Plays a YAML script
// (aircraft keyframes, objects, environment, personnel, flow queries,
// deliberately bad samples, pauses, silences, disposes, waits) against a
// running rotorwashd over DDS and records every sample it receives.
//
// Usage:
//   rotorwash-station run SCRIPT.yaml [--record DIR] [--domain N]
//                     [--dds-profile FILE] [--record-inputs] [--skip TOPIC[,TOPIC...]]
//                     [--security FILE]
//   rotorwash-station check SCRIPT.yaml
//   --record        write DIR/<topic>.jsonl per topic, DIR/station.jsonl (the
//                   player's steps) and DIR/summary.json (recorder.h)
//   --domain        DDS domain id (0..232); default 0
//   --dds-profile   Fast DDS XML profile; default rw::server::DefaultDdsProfilePath()
//                   (RW_DDS_PROFILE, else config/dds/loopback.xml)
//   --record-inputs also read and record the input topics (what other stations write)
//   --skip          topics not written to files (still counted), e.g. wake_geometry
//   --security      DDS Security: a YAML file whose section security: names the
//                   six files (rw/server/dds_security.h); default: no security
//   check           validate the script and exit
// Script format: README.md next to this file. Exit codes: 0 the script ran
// to its end, 1 runtime failure (DDS, a wait or lockstep timed out, a command
// failed, interrupted), 2 bad command line or script.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

#include "player.h"
#include "recorder.h"
#include "rw/server/dds_profile.h"
#include "script.h"
#include "station_dds.h"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitRuntime = 1;
constexpr int kExitBadInput = 2;

const char* kUsage =
    "usage: rotorwash-station run SCRIPT.yaml [--record DIR] [--domain N] [--dds-profile FILE]\n"
    "                         [--record-inputs] [--skip TOPIC[,TOPIC...]] [--security FILE]\n"
    "       rotorwash-station check SCRIPT.yaml\n";

std::atomic<bool> g_stop{false};

// First signal: stop at the next poll (the recording is closed cleanly);
// second: exit at once.
void OnSignal(int) {
  if (g_stop.exchange(true)) _exit(kExitRuntime);
}

int BadInput(const std::string& message) {
  std::fprintf(stderr, "rotorwash-station: %s\n%s", message.c_str(), kUsage);
  return kExitBadInput;
}

std::vector<std::string> SplitCommas(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= s.size()) {
    const size_t comma = s.find(',', start);
    const std::string part = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!part.empty()) out.push_back(part);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? kExitBadInput : kExitOk;
  }
  const std::string command = args[0];
  if (command != "run" && command != "check") return BadInput("unknown command \"" + command + "\"");
  std::string script_path, record_dir, security, profile = rw::server::DefaultDdsProfilePath();
  uint32_t domain = 0;
  bool record_inputs = false;
  std::vector<std::string> skip;
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= args.size()) return false;
      *out = args[++i];
      return true;
    };
    std::string v;
    if (a == "--record") {
      if (!value(&record_dir)) return BadInput("--record needs a directory");
    } else if (a == "--domain") {
      std::string error;
      if (!value(&v)) return BadInput("--domain needs a number");
      if (!rw::server::ParseDdsDomainId(v, &domain, &error)) return BadInput(error);
    } else if (a == "--dds-profile") {
      if (!value(&profile)) return BadInput("--dds-profile needs a file");
    } else if (a == "--security") {
      if (!value(&security)) return BadInput("--security needs a file");
    } else if (a == "--record-inputs") {
      record_inputs = true;
    } else if (a == "--skip") {
      if (!value(&v)) return BadInput("--skip needs topic names");
      for (const auto& t : SplitCommas(v)) skip.push_back(t.rfind("rotorwash/", 0) == 0 ? t.substr(10) : t);
    } else if (!a.empty() && a[0] == '-') {
      return BadInput("unknown option " + a);
    } else if (script_path.empty()) {
      script_path = a;
    } else {
      return BadInput("more than one script given (" + script_path + ", " + a + ")");
    }
  }
  if (script_path.empty()) return BadInput("no script given");
  if (command == "check" && (!record_dir.empty() || record_inputs || !skip.empty() ||
                             !security.empty())) {
    return BadInput("check takes only the script");
  }

  auto script = rw::station::LoadScript(script_path);
  if (!script.ok()) {
    std::fprintf(stderr, "rotorwash-station: %s\n", script.message().c_str());
    return kExitBadInput;
  }
  if (command == "check") {
    std::printf("%s: ok (%zu aircraft, %zu steps)\n", script_path.c_str(),
                script.value().aircraft.size(), script.value().steps.size());
    return kExitOk;
  }

  std::vector<std::string> topics = {"object_pose", "cable_state", "hazard_grid", "personnel_hazard",
                                     "wake_geometry", "flow_result", "server_status", "event"};
  if (record_inputs) {
    for (const char* t : {"aircraft_state", "object_spec", "environment", "personnel_state", "flow_query"}) {
      topics.push_back(t);
    }
  }
  for (const auto& s : skip) {
    if (std::find(topics.begin(), topics.end(), s) == topics.end()) {
      return BadInput("--skip: \"" + s + "\" is not a recorded topic");
    }
  }
  auto recorder = rw::station::Recorder::Create(record_dir, topics, skip);
  if (!recorder.ok()) {
    std::fprintf(stderr, "rotorwash-station: %s\n", recorder.message().c_str());
    return kExitRuntime;
  }

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);

  int exit_code = kExitOk;
  std::string message = "ok";
  {
    rw::station::StationDds::Options options;
    options.profile_path = profile;
    options.domain_id = domain;
    options.record_inputs = record_inputs;
    options.writer_qos = script.value().writer_qos;
    options.security_file = security;
    options.used_topics = script.value().used_topics;
    auto dds = rw::station::StationDds::Create(options, recorder.value().get());
    if (!dds.ok()) {
      std::fprintf(stderr, "rotorwash-station: %s\n", dds.message().c_str());
      recorder.value()->WriteSummary(kExitRuntime, dds.message());
      return kExitRuntime;
    }
    rw::station::Player player(script.value(), dds.value().get(), recorder.value().get(), &g_stop);
    const rw::core::Status status = player.Run();
    if (!status.ok()) {
      exit_code = kExitRuntime;
      message = status.message();
      std::fprintf(stderr, "rotorwash-station: %s\n", message.c_str());
    }
    if (!player.crashed()) player.DisposeOwn();
    if (player.crashed()) {
      // A crashing station: nothing is disposed or unregistered.
      recorder.value()->WriteSummary(exit_code, "crashed on purpose");
      std::fflush(nullptr);
      _exit(exit_code);
    }
    // dds goes out of scope here: the entities are deleted before the
    // recorder closes its files.
  }
  recorder.value()->WriteSummary(exit_code, message);
  return exit_code;
}
