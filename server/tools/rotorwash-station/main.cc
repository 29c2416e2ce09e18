// rotorwash-station: a scripted training station. Plays a YAML script
// (aircraft keyframes, objects, environment, personnel, flow queries,
// deliberately bad samples, pauses, silences, disposes, waits) against a
// running rotorwashd over DDS and records every sample it receives.
//
// Usage:
//   rotorwash-station run SCRIPT.yaml [--record DIR|FILE.sqlite] [--domain N]
//                     [--dds-profile FILE] [--record-inputs] [--skip TOPIC[,TOPIC...]]
//                     [--max-sim-time S] [--realtime] [--plots DIR]
//                     [--view auto|screen|plain|none] [--web PORT] [--web-bind ADDR]
//                     [--security FILE] [--filter TOPIC=EXPRESSION]...
//   rotorwash-station check SCRIPT.yaml
//   rotorwash-station watch ...   (watch.h)
//   rotorwash-station replay ...  (replay.h)
//   rotorwash-station report ...  (report.h)
//   --record        write DIR/<topic>.jsonl per topic, DIR/station.jsonl (the
//                   player's steps) and DIR/summary.json (recorder.h); a path
//                   ending in .sqlite or .db: one SQLite file (sqlite_recorder.h)
//   --plots         after the run, draw the report's plots of the SQLite
//                   recording into DIR (report.h)
//   --max-sim-time  end the script at this sim time (s), e.g. to run a
//                   scenario briefly in a test
//   --realtime      play the script in realtime clock (no lockstep), e.g. a
//                   driven-clock scenario against a real-time daemon
//   --domain        DDS domain id (0..232); default 0
//   --dds-profile   Fast DDS XML profile; default rw::server::DefaultDdsProfilePath()
//                   (RW_DDS_PROFILE, else config/dds/loopback.xml)
//   --record-inputs also read and record the input topics (what other stations write)
//   --skip          topics not written to files (still counted), e.g. wake_geometry
//   --view          the terminal view (views.h): auto (default: redrawn in place
//                   on a terminal, plain lines otherwise), screen, plain, none
//   --web           serve the web view on PORT (0: any free port; the address
//                   goes to stderr); --web-bind the address (default 127.0.0.1)
//   --security      DDS Security: a YAML file whose section security: names the
//                   six files (rw/server/dds_security.h); default: no security
//   --filter        read TOPIC only where EXPRESSION (Fast DDS's SQL filter,
//                   DDS 1.4 Annex B) holds, e.g.
//                   "object_pose=object_id LIKE 's03_%' OR object_id = 'go'";
//                   repeatable, one per topic; this station's reader
//                   filters (station_dds.h); a bad expression exits 2
//   check           validate the script and exit
// Script format: README.md next to this file. Exit codes: 0 the script ran
// to its end, 1 runtime failure (DDS, a wait or lockstep timed out, a command
// failed, interrupted), 2 bad command line or script.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <unistd.h>
#include <vector>

#include "player.h"
#include "recorder.h"
#include "replay.h"
#include "report.h"
#include "rw/server/dds_profile.h"
#include "live_model.h"
#include "script.h"
#include "station_cli.h"
#include "station_dds.h"
#include "views.h"
#include "watch.h"

namespace {

using rw::station::kExitBadInput;
using rw::station::kExitOk;
using rw::station::kExitRuntime;

constexpr double kInf = std::numeric_limits<double>::infinity();
// --view's words (views.h ParseTerminalMode), the first the default.
const std::vector<std::string> kViewModes = {"auto", "screen", "plain", "none"};

const char* kUsage =
    "usage: rotorwash-station run SCRIPT.yaml [--record DIR|FILE.sqlite] [--domain N]\n"
    "                         [--dds-profile FILE] [--record-inputs] [--skip TOPIC[,TOPIC...]]\n"
    "                         [--max-sim-time S] [--realtime] [--plots DIR]\n"
    "                         [--view auto|screen|plain|none] [--web PORT] [--web-bind ADDR]\n"
    "                         [--security FILE] [--filter TOPIC=EXPRESSION]...\n"
    "       rotorwash-station check SCRIPT.yaml\n"
    "       rotorwash-station watch [--record FILE|DIR] [--domain N] [--duration S] ...\n"
    "       rotorwash-station replay FILE.sqlite [--domain N] [--rate X] [--inputs] ...\n"
    "       rotorwash-station report FILE.sqlite --plots DIR\n";

std::atomic<bool> g_stop{false};

// First signal: stop at the next poll (the recording is closed cleanly);
// second: exit at once.
void OnSignal(int) {
  if (g_stop.exchange(true)) _exit(kExitRuntime);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? kExitBadInput : kExitOk;
  }
  const std::string command = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (command == "report") return rw::station::RunReport(rest);
  if (command == "replay" || command == "watch") {
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    return command == "replay" ? rw::station::RunReplay(rest, &g_stop)
                               : rw::station::RunWatch(rest, &g_stop);
  }
  if (command != "run" && command != "check") {
    return rw::station::BadCommandLine("", "unknown command \"" + command + "\"", kUsage);
  }
  std::string record_dir, plots_dir, security, skip_list, profile = rw::server::DefaultDdsProfilePath();
  std::vector<std::string> filter_args;
  int domain = 0;
  bool record_inputs = false, realtime = false, help = false;
  double max_sim_time = kInf;
  rw::station::ViewOptions views_options;
  int view = 0;
  const std::vector<rw::server::FlagSpec> flags = {
      {"--record", "DIR|FILE.sqlite", "record to DIR (JSON lines) or one SQLite file", &record_dir,
       "", -kInf, kInf, false, false, "none"},
      {"--plots", "DIR", "after the run, draw the report's plots (needs --record FILE.sqlite)",
       &plots_dir, "", -kInf, kInf, false, false, "none"},
      {"--domain", "N", "DDS domain id", &domain, "", 0, 232},
      {"--dds-profile", "FILE", "Fast DDS XML profile (RW_DDS_PROFILE, else config/dds/loopback.xml)",
       &profile},
      {"--record-inputs", "", "also read and record the input topics",
       rw::server::SwitchTarget{&record_inputs}},
      {"--skip", "TOPIC[,TOPIC...]", "topics not written to files (still counted)", &skip_list, "",
       -kInf, kInf, false, false, "none"},
      {"--max-sim-time", "S", "end the script at this sim time", &max_sim_time, "s", -kInf, kInf,
       false, false, "the script's end"},
      {"--realtime", "", "play the script in realtime clock (no lockstep)",
       rw::server::SwitchTarget{&realtime}},
      {"--view", "MODE", "the terminal view",
       rw::server::ChoiceTarget{&view, kViewModes}},
      {"--web", "PORT", "serve the web view on PORT (0: any free port)", &views_options.web_port,
       "", 0, 65535, false, false, "off"},
      {"--web-bind", "ADDR", "address of the web view (needs --web)", &views_options.web_bind},
      {"--security", "FILE", "DDS Security file (rw/server/dds_security.h)", &security, "", -kInf,
       kInf, false, false, "none"},
      {"--filter", "TOPIC=EXPRESSION",
       "read TOPIC only where the SQL filter EXPRESSION holds (repeatable, one per topic),\n"
       "e.g. \"object_pose=object_id LIKE 's03_%' OR object_id = 'go'\"",
       rw::server::ListTarget{&filter_args}, "", -kInf, kInf, false, false, "none"},
      {"--help", "", "print this help", &help},
  };
  const std::string usage = rw::station::VerbUsage(kUsage, flags);
  auto bad = [&](const std::string& m) { return rw::station::BadCommandLine(command, m, usage); };
  std::string script_path;
  std::vector<std::string> given;
  if (auto exit = rw::station::ParseVerb(command, usage, flags, help, rest, "script", &script_path, &given)) {
    return *exit;
  }
  // The words are ParseTerminalMode's, so it always accepts the one chosen.
  (void)rw::station::ParseTerminalMode(kViewModes[view], &views_options.terminal);
  const std::vector<std::string> skip = rw::station::SplitTopicList(skip_list);
  if (!plots_dir.empty() && !rw::station::IsSqlitePath(record_dir)) {
    return bad("--plots needs --record FILE.sqlite (the report reads the recording)");
  }
  if (command == "check" && given.size() > 0) return bad("check takes only the script");
  if (rw::server::FlagGiven(given, "--web-bind") && views_options.web_port < 0) {
    return bad("--web-bind needs --web PORT");
  }

  auto script = rw::station::LoadScript(script_path);
  if (!script.ok()) {
    std::fprintf(stderr, "rotorwash-station: %s\n", script.message().c_str());
    return kExitBadInput;
  }
  if (realtime) {
    script.value().clock = rw::station::ClockMode::kRealtime;
    script.value().lockstep = false;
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
      return bad("--skip: \"" + s + "\" is not a recorded topic");
    }
  }
  std::map<std::string, std::string> filters;
  for (const std::string& f : filter_args) {
    const size_t eq = f.find('=');
    if (eq == std::string::npos) return bad("--filter needs TOPIC=EXPRESSION, got \"" + f + "\"");
    const std::vector<std::string> name = rw::station::SplitTopicList(f.substr(0, eq));
    const std::string expression = f.substr(eq + 1);
    if (name.size() != 1 || std::find(topics.begin(), topics.end(), name[0]) == topics.end()) {
      return bad("--filter: \"" + f.substr(0, eq) + "\" is not a topic this station reads");
    }
    if (expression.find_first_not_of(" \t") == std::string::npos) {
      return bad("--filter " + name[0] + ": the expression is empty");
    }
    if (!filters.emplace(name[0], expression).second) {
      return bad("--filter " + name[0] + " is given twice (write one expression, with AND or OR)");
    }
  }
  auto recorder = rw::station::Recorder::Create(record_dir, topics, skip);
  if (!recorder.ok()) {
    std::fprintf(stderr, "rotorwash-station: %s\n", recorder.message().c_str());
    return kExitRuntime;
  }

  // The live views; stopped (the terminal restored) before the summary.
  rw::station::LiveModel live;
  if (script.value().clock == rw::station::ClockMode::kDriven) {
    const auto span = rw::station::PlannedSimSpan(script.value());
    live.SetProgressPlan(span.first, span.second);
  }
  auto views = rw::station::StartViews(&live, views_options);
  if (!views.ok()) {
    std::fprintf(stderr, "rotorwash-station: %s\n", views.message().c_str());
    recorder.value()->WriteSummary(kExitRuntime, views.message());
    return kExitRuntime;
  }
  recorder.value()->SetMeta("command", "run");
  recorder.value()->SetMeta("script", script_path);

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);

  int exit_code = kExitOk;
  std::string message = "ok";
  {
    rw::station::StationDds::Options options;
    options.profile_path = profile;
    options.domain_id = static_cast<uint32_t>(domain);
    options.record_inputs = record_inputs;
    options.writer_qos = script.value().writer_qos;
    options.live = &live;
    options.security_file = security;
    options.used_topics = script.value().used_topics;
    options.filters = filters;
    bool bad_filter = false;
    auto dds = rw::station::StationDds::Create(options, recorder.value().get(), &bad_filter);
    if (!dds.ok()) {
      views.value().reset();
      std::fprintf(stderr, "rotorwash-station: %s\n", dds.message().c_str());
      const int code = bad_filter ? kExitBadInput : kExitRuntime;
      recorder.value()->WriteSummary(code, dds.message());
      return code;
    }
    rw::station::Player player(script.value(), dds.value().get(), recorder.value().get(), &g_stop);
    if (max_sim_time < kInf) player.set_max_sim_time(max_sim_time);
    const rw::core::Status status = player.Run();
    if (status.ok() && player.cut()) message = "cut at --max-sim-time";
    if (!status.ok()) {
      exit_code = kExitRuntime;
      message = status.message();
      std::fprintf(stderr, "rotorwash-station: %s\n", message.c_str());
    }
    if (!player.crashed()) player.DisposeOwn();
    live.SetFinished();
    if (player.crashed()) {
      // A crashing station: nothing is disposed or unregistered (the
      // terminal is restored).
      views.value().reset();
      recorder.value()->WriteSummary(exit_code, "crashed on purpose");
      std::fflush(nullptr);
      _exit(exit_code);
    }
    // The views stop before the DDS entities that feed them are deleted
    // (the web view's clients see the end); dds goes out of scope here: the
    // entities are deleted before the recorder closes its files.
    views.value().reset();
  }
  recorder.value()->WriteSummary(exit_code, message);
  if (!plots_dir.empty()) {
    recorder.value().reset();  // Closes the recording before report reads it.
    const int report = rw::station::RunReport({record_dir, "--plots", plots_dir});
    if (exit_code == 0 && report != 0) exit_code = kExitRuntime;
  }
  return exit_code;
}
