// rotorwash-station watch (see watch.h).
#include "watch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <thread>

#include "live_model.h"
#include "recorder.h"
#include "rw/server/dds_profile.h"
#include "station_dds.h"
#include "views.h"

namespace rw::station {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kExitOk = 0;
constexpr int kExitRuntime = 1;
constexpr int kExitBadInput = 2;

const char* kWatchUsage =
    "usage: rotorwash-station watch [--record FILE|DIR] [--domain N] [--dds-profile FILE]\n"
    "                               [--duration S] [--skip TOPIC[,TOPIC...]]\n"
    "                               [--web PORT] [--web-bind ADDR]\n";

int Bad(const std::string& message) {
  std::fprintf(stderr, "rotorwash-station watch: %s\n%s", message.c_str(), kWatchUsage);
  return kExitBadInput;
}

// Prints the status line and the events that came since the last call.
void Print(const Observed& o, double seconds, size_t* events_printed) {
  for (; *events_printed < o.events.size(); ++*events_printed) {
    const auto& e = o.events[*events_printed];
    std::printf("[%7.2f s] event %s %s %s: %s\n", seconds, e.severity.c_str(), e.source_topic.c_str(),
                e.key.c_str(), e.message.c_str());
  }
  std::string counts;
  for (const auto& [topic, n] : o.count) counts += " " + topic + "=" + std::to_string(n);
  std::printf("[%7.2f s] server %s %.1f Hz, sim_time %s;%s\n", seconds,
              o.status_state.empty() ? "(none yet)" : o.status_state.c_str(), o.daemon_frame_rate_hz,
              o.output_sim_time ? std::to_string(*o.output_sim_time).c_str() : "-",
              counts.empty() ? " nothing received" : counts.c_str());
  std::fflush(stdout);
}

}  // namespace

int RunWatch(const std::vector<std::string>& args, const std::atomic<bool>* stop) {
  std::string record, profile = server::DefaultDdsProfilePath();
  uint32_t domain = 0;
  double duration = 0;
  std::vector<std::string> skip;
  std::set<std::string> seen;
  // The web view only: watch prints its own plain lines.
  ViewOptions views_options;
  views_options.terminal = ViewOptions::Terminal::kNone;
  bool web_bind_given = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kWatchUsage, stdout);
      return kExitOk;
    }
    if (!a.empty() && a[0] == '-' && !seen.insert(a).second) return Bad(a + " given twice");
    auto value = [&](std::string* out) {
      if (i + 1 >= args.size() || args[i + 1].empty()) return false;
      *out = args[++i];
      return true;
    };
    std::string v, error;
    if (a == "--record") {
      if (!value(&record)) return Bad("--record needs a file or directory");
    } else if (a == "--domain") {
      if (!value(&v)) return Bad("--domain needs a number");
      if (!server::ParseDdsDomainId(v, &domain, &error)) return Bad(error);
    } else if (a == "--dds-profile") {
      if (!value(&profile)) return Bad("--dds-profile needs a file");
    } else if (a == "--duration") {
      char* end = nullptr;
      if (!value(&v)) return Bad("--duration needs seconds");
      duration = std::strtod(v.c_str(), &end);
      if (*end != '\0' || !std::isfinite(duration) || duration <= 0) {
        return Bad("--duration needs seconds > 0, got \"" + v + "\"");
      }
    } else if (a == "--skip") {
      if (!value(&v)) return Bad("--skip needs topic names");
      size_t start = 0;
      while (start <= v.size()) {
        const size_t comma = v.find(',', start);
        std::string t = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (t.rfind("rotorwash/", 0) == 0) t = t.substr(10);
        if (!t.empty()) skip.push_back(t);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    } else if (a == "--web") {
      if (!value(&v)) return Bad("--web needs a port");
      char* end = nullptr;
      const long port = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || port < 0 || port > 65535) {
        return Bad("--web: \"" + v + "\" is not a port (0..65535; 0: any free port)");
      }
      views_options.web_port = static_cast<int>(port);
    } else if (a == "--web-bind") {
      if (!value(&views_options.web_bind)) return Bad("--web-bind needs an address");
      web_bind_given = true;
    } else {
      return Bad("unknown argument " + a);
    }
  }
  if (web_bind_given && views_options.web_port < 0) return Bad("--web-bind needs --web PORT");
  const std::vector<std::string> topics = {
      "object_pose", "cable_state", "hazard_grid", "personnel_hazard", "wake_geometry",
      "flow_result", "server_status", "event", "aircraft_state", "object_spec",
      "environment", "personnel_state", "flow_query"};
  for (const auto& s : skip) {
    if (std::find(topics.begin(), topics.end(), s) == topics.end()) {
      return Bad("--skip: \"" + s + "\" is not a recorded topic");
    }
  }
  auto recorder = Recorder::Create(record, topics, skip);
  if (!recorder.ok()) {
    std::fprintf(stderr, "rotorwash-station watch: %s\n", recorder.message().c_str());
    return kExitRuntime;
  }
  recorder.value()->SetMeta("command", "watch");
  LiveModel live;
  auto views = StartViews(&live, views_options);
  if (!views.ok()) {
    std::fprintf(stderr, "rotorwash-station watch: %s\n", views.message().c_str());
    recorder.value()->WriteSummary(kExitRuntime, views.message());
    return kExitRuntime;
  }
  {
    StationDds::Options options;
    options.profile_path = profile;
    options.domain_id = domain;
    options.record_inputs = true;
    options.create_writers = false;
    options.live = &live;
    auto dds = StationDds::Create(options, recorder.value().get());
    if (!dds.ok()) {
      std::fprintf(stderr, "rotorwash-station watch: %s\n", dds.message().c_str());
      recorder.value()->WriteSummary(kExitRuntime, dds.message());
      return kExitRuntime;
    }
    const auto start = Clock::now();
    size_t events_printed = 0;
    auto next_print = start + std::chrono::seconds(1);
    while (!stop->load()) {
      const auto now = Clock::now();
      const double seconds = std::chrono::duration<double>(now - start).count();
      if (duration > 0 && seconds >= duration) break;
      if (now >= next_print) {
        Print(recorder.value()->Snapshot(), seconds, &events_printed);
        recorder.value()->Flush();
        next_print += std::chrono::seconds(1);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    Print(recorder.value()->Snapshot(), std::chrono::duration<double>(Clock::now() - start).count(),
          &events_printed);
    // dds goes out of scope here: no sample arrives while the recording closes.
  }
  recorder.value()->WriteSummary(kExitOk, stop->load() ? "stopped by a signal" : "duration reached");
  return kExitOk;
}

}  // namespace rw::station
