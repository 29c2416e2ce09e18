// rotorwashd's frame loop, status, shutdown and reload (see daemon.h).
#include "rw/server/daemon.h"

#include <cstdio>
#include <sstream>

#include "daemon_impl.h"
#include "rw/server/input_validation.h"
#include "rw/server/systemd_notify.h"

namespace rw::server {
namespace {

// Driven clock: how long the loop waits for aircraft data before looking
// at signals again (s).
constexpr double kDrivenPollS = 0.01;

rotorwash::Severity WireSeverity(EventSeverity s) {
  switch (s) {
    case EventSeverity::kInfo: return rotorwash::Severity::INFO;
    case EventSeverity::kWarning: return rotorwash::Severity::WARNING;
    case EventSeverity::kError: return rotorwash::Severity::ERROR;
  }
  return rotorwash::Severity::ERROR;
}

rotorwash::ServerState WireState(ServerStateKind s) {
  switch (s) {
    case ServerStateKind::kStarting: return rotorwash::ServerState::STARTING;
    case ServerStateKind::kRunning: return rotorwash::ServerState::RUNNING;
    case ServerStateKind::kDegraded: return rotorwash::ServerState::DEGRADED;
    case ServerStateKind::kStopping: return rotorwash::ServerState::STOPPING;
  }
  return rotorwash::ServerState::STOPPING;
}

// The ICD topic of a site event's source.
const char* SiteEventTopic(const std::string& source) {
  if (source == "aircraft") return "rotorwash/aircraft_state";
  if (source == "personnel") return "rotorwash/personnel_state";
  if (source == "flow_query") return "rotorwash/flow_query";
  if (source == "environment") return "rotorwash/environment";
  return "rotorwash/object_spec";  // "object", "physics": an object's state.
}

std::string FormatSeconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g s", s);
  return buf;
}

}  // namespace

Daemon::Impl::Impl(const DaemonConfig& config, Clock* clock, SystemdNotifier* notifier)
    : config_(config),
      clock_(clock != nullptr ? clock : &steady_),
      notifier_(notifier),
      aircraft_(config.aircraft_timeout_s, config.hold_s),
      realtime_(clock_) {}

core::Status Daemon::Impl::Init() {
  auto site_config = BuildSiteConfig(config_);
  if (!site_config.ok()) return site_config.status();
  auto model = physics::SiteModel::Create(std::move(site_config).value());
  if (!model.ok()) return model.status().WithContext("site");
  model_ = std::move(model).value();
  pool_ = std::make_unique<ThreadPool>(config_.threads);
  state_ = model_->NewState(pool_->AsParallelFor());
  inputs_.environment.deck_height_m = model_->deck_height_m();
  inputs_.environment.air_density_kg_m3 = model_->config().world.air_density_kg_m3;

  DdsIoOptions dds;
  dds.profile_file = ResolveConfigPath(config_, config_.dds_profile_file);
  dds.profile_name = config_.dds_profile_name;
  dds.domain = static_cast<uint32_t>(config_.domain);
  dds.security = DaemonSecurityFiles(config_);
  auto io = DdsIo::Create(dds);
  if (!io.ok()) return io.status().WithContext("dds");
  io_ = std::move(io).value();
  publisher_ = std::make_unique<OutputPublisher>(io_.get(), config_.site_id, config_.server_id);
  publisher_->SetThresholds(model_->config().hazard.thresholds);
  events_ = std::make_unique<EventLog>(clock_, [this](const EventRecord& e) {
    publisher_->PublishEvent(WireSeverity(e.severity), e.source_topic, e.key, e.message,
                             e.detail, e.sim_time_s);
    std::fprintf(stderr, "rotorwashd: event %s %s: %s\n", e.source_topic.c_str(), e.key.c_str(),
                 e.detail.empty() ? e.message.c_str() : e.detail.c_str());
  });
  return core::Status::Ok();
}

bool Daemon::Impl::StopRequested() const {
  return signals_ != nullptr && signals_->stop.load() != 0;
}

double Daemon::Impl::SimTime() const { return time_origin_s_ + physics::SiteTime(*state_); }

void Daemon::Impl::Event(EventSeverity severity, const std::string& topic, const std::string& key,
                         const std::string& message, const std::string& detail) {
  events_->Report(severity, topic, key, ShortMessage(message), detail.empty() ? message : detail,
                  SimTime());
}

void Daemon::Impl::PublishStatusIfDue(double now_s, bool force) {
  if (!force && !status_.Due(now_s, config_.status_hz)) return;
  rotorwash::ServerStatus s;
  s.frame(static_cast<unsigned long long>(physics::SiteFrames(*state_)));
  s.sim_time(SimTime());
  s.frame_rate_hz(out_.frame_period_s > 0.0 ? 1.0 / out_.frame_period_s : 0.0);
  s.realtime_fraction(status_.last_fraction());
  s.realtime_fraction_p99(status_.FractionP99());
  s.overruns(status_.overruns());
  s.aircraft_count(static_cast<uint32_t>(physics::SiteAircraftCount(*state_)));
  s.object_count(static_cast<uint32_t>(physics::SiteObjectCount(*state_)));
  s.wake_elements(static_cast<uint32_t>(out_.wake_elements));
  s.eval_points(static_cast<uint32_t>(out_.eval_points));
  s.state(WireState(status_.state()));
  s.icd_version(rotorwash::kIcdVersion);
  publisher_->PublishStatus(s);
  status_.MarkPublished(now_s);
  if (notifier_ != nullptr) {
    std::ostringstream text;
    text.precision(3);
    text << s.frame_rate_hz() << " Hz, real-time fraction " << s.realtime_fraction() << " (p99 "
         << s.realtime_fraction_p99() << "), " << s.aircraft_count() << " aircraft, "
         << s.object_count() << " objects, " << s.overruns() << " overruns";
    (void)notifier_->Status(text.str());
  }
}

void Daemon::Impl::HandleLifecycle() {
  for (const std::string& id : newly_silent_) {
    Event(EventSeverity::kWarning, TopicInfo(IcdTopic::kAircraftState).name, id,
          "no state for " + FormatSeconds(config_.aircraft_timeout_s) + ": holding",
          "no AircraftState for aircraft.timeout_s; held for aircraft.hold_s, then its wake "
          "fades out over aircraft.fade_out_s");
  }
  for (const std::string& id : dropped_) publisher_->DisposeWake(id);
  newly_silent_.clear();
  dropped_.clear();
}

bool Daemon::Impl::RunFrame(double dt, double now_s, double frame_wall_s) {
  const double t_start = clock_->NowS();
  const bool driven = config_.clock == ClockMode::kDriven;
  const double frame_sim_end = SimTime() + dt;
  aircraft_.Collect(driven, now_s, frame_wall_s, frame_sim_end, &inputs_.aircraft,
                    &newly_silent_, &dropped_);
  HandleLifecycle();
  AddArrivedObjects();
  // A stop request ends an overloaded frame between its parts (here, and
  // inside Step), so SIGTERM still exits within 2 s (issue 10) when adding
  // the objects or stepping the frame takes longer.
  auto drop_frame = [this] {
    std::fprintf(stderr, "rotorwashd: stop requested during a frame: frame %lld dropped\n",
                 physics::SiteFrames(*state_) + 1);
    return false;
  };
  if (StopRequested()) return drop_frame();
  inputs_.personnel.clear();
  for (const auto& [id, p] : people_) inputs_.personnel.push_back(p);
  inputs_.queries.clear();
  for (const auto& [id, q] : queries_) inputs_.queries.push_back(q);

  physics::Step(*model_, *state_, inputs_, dt, &out_, [this] { return StopRequested(); });
  if (out_.cancelled) return drop_frame();
  const double sim_time = SimTime();

  const double t_publish = clock_->NowS();
  publisher_->PublishFrame(out_, sim_time);
  for (const physics::SiteEvent& e : out_.events) {
    Event(EventSeverity::kWarning, SiteEventTopic(e.source), e.key, e.message, "");
  }
  const int shed = status_.shed_level();
  const double grid_hz = config_.hazard_grid_hz * (shed >= 2 ? 0.25 : 1.0);
  // Output rates run on site time: the same grids and wakes in either
  // clock (driven frames come faster than the wall clock).
  if (config_.hazard_grid && out_.grid_sweep_complete &&
      sim_time - last_grid_publish_s_ >= 1.0 / grid_hz - 0.5 * dt) {
    publisher_->PublishHazardGrid(*state_, out_.frame, sim_time);
    last_grid_publish_s_ = sim_time;
  }
  if (config_.wake_geometry_hz > 0.0 && shed < 1 &&
      sim_time - last_wake_publish_s_ >= 1.0 / config_.wake_geometry_hz - 0.5 * dt) {
    wake_ids_.clear();
    for (const physics::AircraftInput& a : inputs_.aircraft) wake_ids_.push_back(a.aircraft_id);
    publisher_->PublishWakes(*state_, wake_ids_, out_.frame);
    last_wake_publish_s_ = sim_time;
  }
  io_->DrainNotices(&notices_);
  for (const DdsNotice& n : notices_) {
    const std::string what = n.offered ? "offered" : "requested";
    Event(EventSeverity::kWarning, TopicInfo(n.topic).name, "",
          "incompatible QoS " + what + ": " + n.policy,
          std::string("a ") + (n.offered ? "reader of a station requests more than the daemon's "
                                           "writer offers"
                                         : "writer of a station offers less than the daemon's "
                                           "reader requests") +
              " on " + TopicInfo(n.topic).name + ", last policy " + n.policy +
              " (see the ICD QoS table); " + std::to_string(n.total_count) + " so far");
  }
  events_->Flush(sim_time);

  const double compute_s = clock_->NowS() - t_start;
  timing_sum_.wake_s += out_.timing.wake_s;
  timing_sum_.flow_s += out_.timing.flow_s;
  timing_sum_.world_s += out_.timing.world_s;
  timing_sum_.hazard_s += out_.timing.hazard_s;
  timing_sum_.total_s += compute_s;
  publish_sum_s_ += clock_->NowS() - t_publish;
  const physics::WorldStepStats& work = physics::SiteWorld(*state_).last_step_stats();
  rows_sum_ += static_cast<double>(work.rows);
  contacts_sum_ += static_cast<double>(work.contacts);
  awake_sum_ += work.awake_objects;
  ++timed_frames_;
  const ServerStateKind before = status_.state();
  // In realtime clock the status stays STARTING for frame.startup_s of site
  // time: stations that discover a (re)started daemon a moment after its
  // first frame still see it STARTING while their transient-local objects
  // arrive, then RUNNING. In driven clock the first frame ends it (the
  // stations pace the frames, so they are there).
  const bool started = config_.clock == ClockMode::kDriven ||
                       physics::SiteTime(*state_) >= config_.startup_s - 0.5 * dt;
  if (before == ServerStateKind::kStarting && started) {
    status_.SetState(ServerStateKind::kRunning);
  }
  const bool overrun = status_.RecordFrame(compute_s, dt, clock_->NowS());
  if (overrun && before != ServerStateKind::kDegraded &&
      status_.state() == ServerStateKind::kDegraded) {
    Event(EventSeverity::kWarning, "", "",
          "frame overrun: DEGRADED, shedding load",
          "a frame took " + std::to_string(compute_s) + " s of its " + std::to_string(dt) +
              " s period; shedding wake geometry, then the hazard-grid rate");
  }
  PublishStatusIfDue(clock_->NowS(), false);
  if (notifier_ != nullptr) (void)notifier_->Watchdog();
  return true;
}

core::Status Daemon::Impl::Run(DaemonSignals* signals, const ConfigLoader& reload,
                               long long max_frames) {
  signals_ = signals;
  PublishStatusIfDue(clock_->NowS(), true);  // STARTING.
  if (notifier_ != nullptr) (void)notifier_->Ready();
  last_reload_ = signals->reload.load();
  const bool driven = config_.clock == ClockMode::kDriven;
  double period = physics::SiteFramePeriod(*model_, *state_);
  if (!driven) realtime_.Start();
  long long frames = 0;
  while (signals->stop.load() == 0 && (max_frames <= 0 || frames < max_frames)) {
    if (signals->reload.load() != last_reload_) {
      last_reload_ = signals->reload.load();
      ApplyReload(reload);
    }
    if (driven) {
      TakeInputs(clock_->NowS());
      // A scratch collection to learn the aircraft present (their rotors set the period).
      aircraft_.Collect(true, clock_->NowS(), 0.0, SimTime(), &inputs_.aircraft, &newly_silent_,
                        &dropped_);
      period = physics::SiteFramePeriod(*model_, *state_, &inputs_);
      aircraft_.ActiveSimTimes(&sim_times_);
      HandleLifecycle();
      const double now = clock_->NowS();
      // With no active aircraft left but wakes still held or fading, frames
      // go on at the wall-clock pace so the fade completes (a fault path).
      const bool fading = sim_times_.empty() &&
                          (aircraft_.size() > 0 || physics::SiteAircraftCount(*state_) > 0) &&
                          now - last_frame_wall_s_ >= period;
      if (!fading && !DrivenFrameClock::FrameReady(SimTime() + period, sim_times_)) {
        io_->WaitForData(kDrivenPollS);
        PublishStatusIfDue(clock_->NowS(), false);
        events_->Flush(SimTime());
        // Waiting for the aircraft is the driven clock's normal state, not
        // a stall: the loop is alive, so systemd's watchdog is fed.
        if (notifier_ != nullptr) (void)notifier_->Watchdog();
        continue;
      }
      last_frame_wall_s_ = now;
      if (!RunFrame(period, now, now)) break;
    } else {
      realtime_.WaitNextFrame(period);
      const double now = clock_->NowS();
      TakeInputs(now);
      aircraft_.Collect(false, now, now, SimTime(), &inputs_.aircraft, &newly_silent_, &dropped_);
      period = physics::SiteFramePeriod(*model_, *state_, &inputs_);
      if (!RunFrame(period, now, realtime_.frame_start_s() + period)) break;
    }
    ++frames;
  }
  Shutdown();
  return core::Status::Ok();
}

void Daemon::Impl::Shutdown() {
  if (timed_frames_ > 0) {
    const double k = 1e3 / static_cast<double>(timed_frames_);
    std::fprintf(stderr,
                 "rotorwashd: %lld frames, mean ms per frame: wake %.2f, flow batch %.2f, "
                 "world %.2f, hazard %.2f, publish %.2f, total %.2f (%d objects, %d wake "
                 "elements, %d eval points at the end; world per frame: %.0f rows, %.0f "
                 "contacts, %.1f objects awake)\n",
                 timed_frames_, timing_sum_.wake_s * k, timing_sum_.flow_s * k,
                 timing_sum_.world_s * k, timing_sum_.hazard_s * k, publish_sum_s_ * k,
                 timing_sum_.total_s * k, physics::SiteObjectCount(*state_), out_.wake_elements,
                 out_.eval_points, rows_sum_ * k * 1e-3, contacts_sum_ * k * 1e-3,
                 awake_sum_ * k * 1e-3);
  }
  status_.SetState(ServerStateKind::kStopping);
  if (notifier_ != nullptr) (void)notifier_->Stopping();
  PublishStatusIfDue(clock_->NowS(), true);
  // STOPPING (and the last events) must reach the stations before the
  // disposal of the status instance replaces it in the keep-last-1 history.
  io_->WaitForAcks(IcdTopic::kServerStatus, 0.5);
  io_->WaitForAcks(IcdTopic::kEvent, 0.3);
  publisher_->DisposeAll();
  // The writers send asynchronously: give the disposals a moment to go out
  // before the entities are deleted.
  io_->WaitForAcks(IcdTopic::kServerStatus, 0.3);
  steady_.SleepUntilS(steady_.NowS() + 0.05);
}

void Daemon::Impl::ApplyReload(const ConfigLoader& reload) {
  if (notifier_ != nullptr) (void)notifier_->Reloading();
  auto loaded = reload ? reload() : core::Result<DaemonConfig>(config_);
  if (!loaded.ok()) {
    Event(EventSeverity::kError, "", "", "SIGHUP: config rejected, nothing changed",
          loaded.message());
  } else {
    DaemonConfig next = std::move(loaded).value();
    // Command-line overrides stay.
    next.domain = config_.domain;
    next.dds_profile_file = config_.dds_profile_file;
    next.base_dir = config_.base_dir;
    const std::string fixed = NonLiveChanges(config_, next);
    auto thresholds = EffectiveThresholds(next);
    std::string applied = "output rates";
    if (thresholds.ok()) {
      publisher_->SetThresholds(*thresholds);
      applied += ", hazard thresholds";
    }
    config_.status_hz = next.status_hz;
    config_.wake_geometry_hz = next.wake_geometry_hz;
    config_.hazard_grid_hz = next.hazard_grid_hz;
    config_.hazard_thresholds_n = next.hazard_thresholds_n;
    std::string not_applied = fixed;
    if (!thresholds.ok()) {
      not_applied += std::string(not_applied.empty() ? "" : ", ") + "thresholds (" +
                     thresholds.message() + ")";
    }
    if (next.hazard_grid_hz > model_->config().hazard.refresh_hz) {
      not_applied += std::string(not_applied.empty() ? "" : ", ") +
                     "output.hazard_grid_hz above the start-up refresh rate";
    }
    Event(not_applied.empty() ? EventSeverity::kInfo : EventSeverity::kWarning, "", "",
          not_applied.empty() ? "SIGHUP: config reloaded" : "SIGHUP: some keys need a restart",
          "applied: " + applied + (not_applied.empty() ? "" : "; not applied (restart): " +
                                                               not_applied));
  }
  if (notifier_ != nullptr) (void)notifier_->Ready();
}

core::Result<std::unique_ptr<Daemon>> Daemon::Create(const DaemonConfig& config, Clock* clock,
                                                     SystemdNotifier* notifier) {
  auto impl = std::make_unique<Impl>(config, clock, notifier);
  core::Status s = impl->Init();
  if (!s.ok()) return s;
  return std::unique_ptr<Daemon>(new Daemon(std::move(impl)));
}

Daemon::Daemon(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Daemon::~Daemon() = default;

core::Status Daemon::Run(DaemonSignals* signals, const ConfigLoader& reload,
                         long long max_frames) {
  return impl_->Run(signals, reload, max_frames);
}

long long Daemon::frames() const { return physics::SiteFrames(*impl_->state_); }

}  // namespace rw::server
