// rotorwash-bench-dds: the end-to-end benchmark over DDS (issue 10). Starts
// the real rotorwashd (its own process, realtime clock, the shipped
// config/rotorwashd.yaml unless --config) on a loopback DDS profile, acts as
// a station around a UH-60A hovering at 15 ft with 500 boxes and 10 cables of
// 20 segments (one on the hook, nine lying on the ground), and measures:
// - latency: from writing an AircraftState to receiving the ObjectPoses of
//   the frame that used it (the first and the last of the frame's poses),
//   median and p99;
// - frame period jitter: |interval between the first poses of consecutive
//   frames - the frame period|, p99;
// - the daemon's overruns and real-time fraction (ServerStatus) and its mean
//   frame cost by part (the line it prints when it stops).
// Which frame used which state: the station writes, right after each
// AircraftState, a new ObjectSpec of one probe box far from the aircraft
// whose initial x encodes the write's sequence number (a changed spec
// restarts the object, and the daemon takes every waiting sample at the start
// of a frame, so a frame's probe pose names the newest state it took). States
// go out at --state-rate-hz (default 1000 Hz), so the state a frame uses was
// written at most 1 ms before the frame took it. The probe has its own
// ObjectSpec writer: in one writer with the 510 objects written once, its
// replaced samples leave a hole in that writer's history between the objects'
// sequence numbers and the probe's that grows by one per write, and Fast DDS
// 2.9 sends the whole hole as a GAP with each new sample; the daemon's reader
// walks it number by number (in Debian's build, with its asserts on, a gettid
// system call per number), which took 40 % of a core in the daemon
// (tests/bench/README.md). A station that rewrites one object often would do
// the same; this one writes its static objects apart from the probe.
//
// Not a Google Benchmark and not a ctest test: one long measurement with a
// child process; it prints a table (and --json FILE) and asserts nothing.
// Run it through /work/isolate on a shared machine (its own network
// namespace), e.g. /work/isolate build/bin/rotorwash-bench-dds.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Geometry>

#include "rotorwash/rotorwash.h"
#include "rw/server/aircraft_catalog.h"
#include "rw/server/cli_flags.h"
#include "rw/server/daemon_config.h"
#include "rw/server/dds_profile.h"
#include "rw/server/icd_names.h"
#include "rw/server/icd_samples.h"
#include "rw/server/icd_topics.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using rw::server::IcdRole;
using rw::server::IcdTopic;
using rw::server::MakeObjectSpec;
using rw::server::MakeQuat;
using rw::server::MakeVec3;

constexpr const char* kAircraftId = "h60";
constexpr const char* kProbeId = "latency_probe";
constexpr double kHubZ = 4.572;        // 15 ft.
constexpr double kProbeX = -150.0;     // The probe box: far from the wake (m).
constexpr double kProbeStepM = 1e-3;   // Probe x per sequence code (m).
constexpr int kProbeCodes = 1000;      // Codes before they repeat (1 s at 1 kHz).

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Options {
  bool help = false;
  std::string daemon;       // rotorwashd; default: next to this executable.
  std::string config;       // Default: the shipped config/rotorwashd.yaml.
  std::string profile;      // Default: $RW_DDS_PROFILE, else config/dds/loopback.xml.
  int domain = 180;
  int boxes = 500;
  int cables = 10;
  int segments = 20;
  double state_rate_hz = 1000.0;
  double warmup_s = 20.0;
  double duration_s = 30.0;
  std::string json;
  std::string daemon_log = "rotorwash-bench-dds.rotorwashd.log";
};

std::vector<rw::server::FlagSpec> Flags(Options* o) {
  const double inf = std::numeric_limits<double>::infinity();
  return {
      {"--help", "", "print this help", &o->help},
      {"--daemon", "PATH", "the rotorwashd executable", &o->daemon, "", -inf, inf, false, false,
       "rotorwashd next to this executable"},
      {"--config", "FILE", "rotorwashd config (its clock must be realtime)", &o->config, "", -inf,
       inf, false, false, "the shipped config/rotorwashd.yaml"},
      {"--dds-profile", "FILE", "Fast DDS XML profile of both sides", &o->profile, "", -inf, inf,
       false, false, "$RW_DDS_PROFILE, else config/dds/loopback.xml"},
      {"--domain", "N", "DDS domain id", &o->domain, "", 0.0, 232.0},
      {"--boxes", "N", "0.75 m boxes, 1-600 kg, 5-30 m from the axis", &o->boxes, "", 0.0, 5000.0},
      {"--cables", "N", "cables of --segments links: one on the hook, the others on the ground",
       &o->cables, "", 0.0, 100.0},
      {"--segments", "N", "links per cable", &o->segments, "", 1.0, 100.0},
      {"--state-rate-hz", "HZ", "AircraftState (and probe) write rate", &o->state_rate_hz, "Hz",
       1.0, 5000.0},
      {"--warmup", "S", "wall time before the measurement (the wake grows to its length)",
       &o->warmup_s, "s", 0.0, 600.0},
      {"--duration", "S", "measured wall time", &o->duration_s, "s", 1.0, 3600.0},
      {"--json", "FILE", "also write the results as JSON", &o->json},
      {"--daemon-log", "FILE", "rotorwashd's stderr", &o->daemon_log},
  };
}

// What the station received of one frame's ObjectPoses.
struct FrameRecord {
  double sim_time = 0.0;
  double first_s = 0.0;  // Receive time of its first pose (steady clock, s).
  double last_s = 0.0;   // ... and of its last.
  int poses = 0;
  int probe_code = -1;   // The probe's code (-1: the probe's pose not received).
};

// Collects ObjectPoses per frame and the latest ServerStatus.
class Receiver : public fdds::DataReaderListener {
 public:
  void on_data_available(fdds::DataReader* reader) override {
    const double now = Now();
    fdds::SampleInfo info;
    std::lock_guard<std::mutex> lock(mutex_);
    if (reader->get_topicdescription()->get_name() == rw::server::TopicInfo(IcdTopic::kServerStatus).name) {
      while (reader->take_next_sample(&status_, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) ++statuses_;
      }
      return;
    }
    while (reader->take_next_sample(&pose_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || !recording_) continue;
      FrameRecord& f = frames_[pose_.frame()];
      if (f.poses == 0) {
        f.first_s = now;
        f.sim_time = pose_.sim_time();
      }
      f.last_s = now;
      ++f.poses;
      if (pose_.object_id() == kProbeId) {
        f.probe_code = static_cast<int>(std::lround((pose_.position().x() - kProbeX) / kProbeStepM));
      }
    }
  }
  void SetRecording(bool on) {
    std::lock_guard<std::mutex> lock(mutex_);
    recording_ = on;
  }
  std::map<unsigned long long, FrameRecord> Frames() {
    std::lock_guard<std::mutex> lock(mutex_);
    return frames_;
  }
  rotorwash::ServerStatus Status(long* count) {
    std::lock_guard<std::mutex> lock(mutex_);
    *count = statuses_;
    return status_;
  }

 private:
  std::mutex mutex_;
  bool recording_ = false;
  rotorwash::ObjectPose pose_;
  rotorwash::ServerStatus status_;
  long statuses_ = 0;
  std::map<unsigned long long, FrameRecord> frames_;
};

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  const double rank = std::ceil(q * static_cast<double>(v.size()));
  const size_t k = static_cast<size_t>(std::clamp(rank, 1.0, static_cast<double>(v.size()))) - 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// The objects: boxes at 5-30 m from the axis, 1.2 m apart at least (the
// placement of BM_SiteFrame, seed 1967), the hook cable, the ground cables on
// a 12 m circle, and the probe.
std::vector<rotorwash::ObjectSpec> Objects(const Options& o, const Eigen::Vector3d& hook) {
  std::vector<rotorwash::ObjectSpec> out;
  std::mt19937_64 rng(1967);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector2d> placed;
  for (int b = 0; b < o.boxes; ++b) {
    Eigen::Vector2d xy;
    bool clear = false;
    while (!clear) {
      const double r = std::sqrt(25.0 + u(rng) * (900.0 - 25.0));
      const double bearing = 2.0 * std::numbers::pi * u(rng);
      xy = r * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
      clear = true;
      for (const Eigen::Vector2d& q : placed) clear = clear && (q - xy).norm() > 1.2;
    }
    placed.push_back(xy);
    rotorwash::ObjectSpec s = MakeObjectSpec("box-" + std::to_string(b), rotorwash::ShapeKind::BOX,
                                             MakeVec3(0.75, 0.75, 0.75), std::pow(600.0, u(rng)));
    s.initial_position(MakeVec3(xy.x(), xy.y(), 0.38));
    out.push_back(s);
  }
  for (int c = 0; c < o.cables; ++c) {
    // 1/2 in, 10 ft.
    rotorwash::ObjectSpec s = MakeObjectSpec("cable-" + std::to_string(c), rotorwash::ShapeKind::CABLE,
                                             MakeVec3(0.0127, 0.0, 3.048), 2.0);
    s.cable_segments(static_cast<uint32_t>(o.segments));
    if (c == 0) {
      s.attached_to(kAircraftId);
      s.initial_position(MakeVec3(hook));
    } else {
      // Lying on the ground: the cable's axis (body -z) turned horizontal.
      const double bearing = 2.0 * std::numbers::pi * c / o.cables;
      s.initial_position(MakeVec3(12.0 * std::cos(bearing), 12.0 * std::sin(bearing), 0.01));
      const Eigen::Quaterniond q(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()));
      const Eigen::Quaterniond yaw(Eigen::AngleAxisd(bearing, Eigen::Vector3d::UnitZ()));
      s.initial_orientation(MakeQuat(yaw * q));
    }
    out.push_back(s);
  }
  return out;
}

rotorwash::ObjectSpec Probe(int code) {
  rotorwash::ObjectSpec s =
      MakeObjectSpec(kProbeId, rotorwash::ShapeKind::BOX, MakeVec3(1.0, 1.0, 1.0), 1000.0);
  s.restitution(0.0);
  s.initial_position(MakeVec3(kProbeX + code * kProbeStepM, 0.0, 0.5));
  return s;
}

std::string SelfDir() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : self.parent_path().string();
}

// The daemon's "mean ms per frame" line from its log, or "".
std::string FrameCostLine(const std::string& log) {
  std::ifstream in(log);
  std::string line, found;
  while (std::getline(in, line)) {
    if (line.find("mean ms per frame") != std::string::npos) found = line;
  }
  return found;
}

int Fail(const std::string& msg) {
  std::fprintf(stderr, "rotorwash-bench-dds: error: %s\n", msg.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  std::vector<std::string> given;
  if (rw::core::Status s = rw::server::ParseFlags(Flags(&opt), {argv + 1, argv + argc}, &given); !s.ok()) {
    std::fprintf(stderr, "rotorwash-bench-dds: error: %s\n", s.message().c_str());
    return 2;
  }
  if (opt.help) {
    Options d;
    std::printf("usage: rotorwash-bench-dds [options]\n\n%s", rw::server::FlagsUsage(Flags(&d)).c_str());
    return 0;
  }
  if (opt.daemon.empty()) opt.daemon = SelfDir() + "/rotorwashd";
  if (opt.config.empty()) opt.config = rw::server::DefaultDaemonConfigPath();
  if (opt.profile.empty()) opt.profile = rw::server::DefaultDdsProfilePath();

  // The daemon's catalog gives the UH-60A's hook and weight.
  auto daemon_config = rw::server::LoadDaemonConfig(opt.config);
  if (!daemon_config.ok()) return Fail(daemon_config.message());
  if (daemon_config->clock != rw::server::ClockMode::kRealtime) {
    return Fail(opt.config + ": frame.clock must be realtime for this benchmark");
  }
  rw::core::AircraftType type;
  std::string error;
  if (!rw::server::LoadAircraftType(rw::server::ResolveConfigPath(*daemon_config, daemon_config->aircraft_dir),
                                    "UH-60A", &type, &error)) {
    return Fail(error);
  }
  const Eigen::Vector3d hub(0.0, 0.0, kHubZ);
  const Eigen::Vector3d hook = hub + type.hook_offset_m;
  const double period = 1.0 / type.BladePassageHz();

  // The daemon, in its own process.
  const pid_t pid = fork();
  if (pid < 0) return Fail("fork failed");
  if (pid == 0) {
    std::FILE* log = std::freopen(opt.daemon_log.c_str(), "w", stderr);
    (void)log;
    const std::string domain = std::to_string(opt.domain);
    execl(opt.daemon.c_str(), opt.daemon.c_str(), "--config", opt.config.c_str(), "--dds-profile",
          opt.profile.c_str(), "--domain", domain.c_str(), static_cast<char*>(nullptr));
    std::fprintf(stderr, "cannot run %s\n", opt.daemon.c_str());
    _exit(127);
  }
  auto stop_daemon = [pid]() -> int {
    kill(pid, SIGTERM);
    int status = 0;
    for (int i = 0; i < 100; ++i) {
      if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return -1;
  };

  // The station.
  fdds::DomainParticipant* participant = rw::server::CreateParticipantFromProfile(
      opt.profile, rw::server::kLoopbackParticipantProfile, static_cast<uint32_t>(opt.domain), &error);
  if (participant == nullptr) {
    stop_daemon();
    return Fail(error);
  }
  if (auto st = rw::server::RegisterIcdTypes(participant); !st.ok()) {
    stop_daemon();
    return Fail(st.message());
  }
  fdds::Publisher* publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::Subscriber* subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  Receiver receiver;
  auto writer = [&](IcdTopic t) {
    auto topic = rw::server::CreateIcdTopic(participant, t);
    return topic.ok() ? publisher->create_datawriter(*topic, rw::server::IcdWriterQos(t, IcdRole::kStation))
                      : nullptr;
  };
  auto reader = [&](IcdTopic t) {
    auto topic = rw::server::CreateIcdTopic(participant, t);
    return topic.ok() ? subscriber->create_datareader(*topic, rw::server::IcdReaderQos(t, IcdRole::kStation),
                                                      &receiver, fdds::StatusMask::data_available())
                      : nullptr;
  };
  fdds::DataWriter* state_writer = writer(IcdTopic::kAircraftState);
  fdds::DataWriter* spec_writer = writer(IcdTopic::kObjectSpec);   // The 510 objects.
  fdds::DataWriter* probe_writer = writer(IcdTopic::kObjectSpec);  // The probe alone (file comment).
  fdds::DataReader* pose_reader = reader(IcdTopic::kObjectPose);
  fdds::DataReader* status_reader = reader(IcdTopic::kServerStatus);
  if (state_writer == nullptr || spec_writer == nullptr || probe_writer == nullptr ||
      pose_reader == nullptr || status_reader == nullptr) {
    stop_daemon();
    return Fail("cannot create the station's DDS entities");
  }
  // Wait until the daemon's readers and writers matched ours.
  const double match_deadline = Now() + 30.0;
  for (;;) {
    fdds::PublicationMatchedStatus a, b, d;
    fdds::SubscriptionMatchedStatus c;
    state_writer->get_publication_matched_status(a);
    spec_writer->get_publication_matched_status(b);
    probe_writer->get_publication_matched_status(d);
    pose_reader->get_subscription_matched_status(c);
    if (a.current_count > 0 && b.current_count > 0 && d.current_count > 0 && c.current_count > 0) break;
    if (Now() > match_deadline || waitpid(pid, nullptr, WNOHANG) == pid) {
      stop_daemon();
      return Fail("the daemon did not match within 30 s (see " + opt.daemon_log + ")");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  // The aircraft state: a hover at 15 ft, written at the state rate.
  rotorwash::AircraftState state = rw::server::MakeAircraftState(
      kAircraftId, "UH-60A", 0.0, hub, Eigen::Quaterniond::Identity(), type.default_gross_weight_n);
  std::vector<double> write_s;  // Write time of each sequence number.
  write_s.reserve(static_cast<size_t>(opt.state_rate_hz * (opt.warmup_s + opt.duration_s + 10.0)));
  const double t_start = Now();
  std::atomic<bool> run{true};
  std::atomic<bool> objects_sent{false};
  std::vector<rotorwash::ObjectSpec> objects = Objects(opt, hook);
  std::thread writer_thread([&] {
    const double step = 1.0 / opt.state_rate_hz;
    double next = Now();
    long long seq = 0;
    while (run.load()) {
      const double now = Now();
      state.sim_time(now - t_start);
      state_writer->write(&state);
      rotorwash::ObjectSpec probe = Probe(static_cast<int>(seq % kProbeCodes));
      write_s.push_back(Now());
      probe_writer->write(&probe);
      ++seq;
      if (seq == 20) {
        // The aircraft is known by now: the hook cable finds it.
        for (rotorwash::ObjectSpec& s : objects) spec_writer->write(&s);
        objects_sent.store(true);
      }
      next += step;
      const double wait = next - Now();
      if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
      if (wait < -0.1) next = Now();  // Far behind (a busy machine): no burst.
    }
  });
  std::fprintf(stderr, "rotorwash-bench-dds: daemon pid %d, %d boxes, %d cables of %d links, "
               "states at %.0f Hz; warm-up %.0f s, measuring %.0f s\n",
               static_cast<int>(pid), opt.boxes, opt.cables, opt.segments, opt.state_rate_hz,
               opt.warmup_s, opt.duration_s);
  std::this_thread::sleep_for(std::chrono::duration<double>(opt.warmup_s));
  long statuses_before = 0;
  const rotorwash::ServerStatus before = receiver.Status(&statuses_before);
  if (!objects_sent.load() || statuses_before == 0) {
    std::fprintf(stderr, "rotorwash-bench-dds: warning: no ServerStatus yet after the warm-up\n");
  }
  receiver.SetRecording(true);
  std::this_thread::sleep_for(std::chrono::duration<double>(opt.duration_s));
  receiver.SetRecording(false);
  long statuses_after = 0;
  const rotorwash::ServerStatus after = receiver.Status(&statuses_after);
  if (statuses_after == statuses_before) {
    std::fprintf(stderr, "rotorwash-bench-dds: warning: no ServerStatus during the measurement\n");
  }
  run.store(false);
  writer_thread.join();
  const int daemon_rc = stop_daemon();
  participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);

  // -- analysis ---------------------------------------------------------------
  const std::map<unsigned long long, FrameRecord> frames = receiver.Frames();
  std::vector<double> latency_first, latency_last, jitter;
  int probe_missing = 0, gaps = 0, partial = 0;
  const int expected_poses = opt.boxes + opt.cables + 1;
  const FrameRecord* prev = nullptr;
  unsigned long long prev_frame = 0;
  for (const auto& [frame, f] : frames) {
    if (f.poses < expected_poses) ++partial;
    if (prev != nullptr) {
      if (frame == prev_frame + 1) {
        jitter.push_back(std::abs((f.first_s - prev->first_s) - period));
      } else {
        gaps += static_cast<int>(frame - prev_frame - 1);
      }
    }
    prev = &f;
    prev_frame = frame;
    if (f.probe_code < 0 || f.probe_code >= kProbeCodes) {
      ++probe_missing;
      continue;
    }
    // The newest write with that code before the frame's first pose arrived.
    auto end = std::upper_bound(write_s.begin(), write_s.end(), f.first_s);
    long long k = (end - write_s.begin()) - 1;
    while (k >= 0 && k % kProbeCodes != f.probe_code) --k;
    if (k < 0) {
      ++probe_missing;
      continue;
    }
    latency_first.push_back(f.first_s - write_s[static_cast<size_t>(k)]);
    latency_last.push_back(f.last_s - write_s[static_cast<size_t>(k)]);
  }
  const double ms = 1e3;
  const double compute_p99_ms = after.realtime_fraction_p99() * period * ms;
  const unsigned long long overruns = after.overruns() - before.overruns();
  const std::string cost = FrameCostLine(opt.daemon_log);
  std::printf("rotorwash-bench-dds: UH-60A hovering at 15 ft, %d boxes, %d cables x %d links (+1 probe box), "
              "realtime clock at %.2f Hz, %s\n",
              opt.boxes, opt.cables, opt.segments, 1.0 / period, opt.profile.c_str());
  std::printf("  frames received           %zu in %.0f s (%.2f Hz), %d frame numbers missing, %d frames with "
              "fewer than %d poses\n",
              frames.size(), opt.duration_s, static_cast<double>(frames.size()) / opt.duration_s, gaps,
              partial, expected_poses);
  std::printf("  latency, first pose (ms)  median %.2f  p99 %.2f  (%zu frames)\n",
              Quantile(latency_first, 0.5) * ms, Quantile(latency_first, 0.99) * ms, latency_first.size());
  std::printf("  latency, last pose (ms)   median %.2f  p99 %.2f\n", Quantile(latency_last, 0.5) * ms,
              Quantile(latency_last, 0.99) * ms);
  std::printf("  frame period jitter (ms)  median %.3f  p99 %.3f  (%zu intervals)\n",
              Quantile(jitter, 0.5) * ms, Quantile(jitter, 0.99) * ms, jitter.size());
  std::printf("  daemon                    state %s, overruns %llu during the measurement (%llu in all), "
              "realtime_fraction p99 %.3f (compute p99 %.1f ms of %.1f ms), %u wake elements, %u eval points\n",
              rw::server::StateName(after.state()), overruns, static_cast<unsigned long long>(after.overruns()),
              after.realtime_fraction_p99(), compute_p99_ms, period * ms, after.wake_elements(),
              after.eval_points());
  std::printf("  target p99 latency <= 5 ms + compute p99 = %.1f ms: %s; no overrun: %s\n",
              5.0 + compute_p99_ms,
              Quantile(latency_last, 0.99) * ms <= 5.0 + compute_p99_ms ? "met" : "NOT met",
              overruns == 0 ? "met" : "NOT met");
  std::printf("  frame cost (rotorwashd)   %s\n", cost.empty() ? "(no summary in the log)" : cost.c_str());
  if (probe_missing > 0) std::printf("  (%d frames without a decodable probe pose)\n", probe_missing);
  if (daemon_rc != 0) std::printf("  rotorwashd exited %d (see %s)\n", daemon_rc, opt.daemon_log.c_str());
  if (!opt.json.empty()) {
    std::ofstream j(opt.json);
    j << "{\"boxes\": " << opt.boxes << ", \"cables\": " << opt.cables << ", \"segments\": " << opt.segments
      << ", \"frame_hz\": " << 1.0 / period << ", \"frames\": " << frames.size()
      << ", \"missing_frames\": " << gaps << ", \"latency_first_median_ms\": " << Quantile(latency_first, 0.5) * ms
      << ", \"latency_first_p99_ms\": " << Quantile(latency_first, 0.99) * ms
      << ", \"latency_last_median_ms\": " << Quantile(latency_last, 0.5) * ms
      << ", \"latency_last_p99_ms\": " << Quantile(latency_last, 0.99) * ms
      << ", \"jitter_p99_ms\": " << Quantile(jitter, 0.99) * ms << ", \"overruns\": " << overruns
      << ", \"realtime_fraction_p99\": " << after.realtime_fraction_p99() << "}\n";
  }
  return 0;
}
