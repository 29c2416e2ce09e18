// rotorwash-bench: the whole-site cases (BM_SiteFrame, BM_SiteWorld500,
// BM_SiteGrowth); the binary and its other cases: rotorwash_bench.cc.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <thread>
#include <vector>

#include "support/norms.h"
#include "support/catalog_aircraft.h"
#include "rw/core/aircraft_type.h"
#include "rw/core/biot_savart.h"
#include "rw/core/fmm_reference.h"
#include "rw/core/hazard.h"
#include "rw/core/multipole.h"
#include "rw/core/status.h"
#include "rw/core/wake.h"
#include "rw/physics/site.h"

#include "bench/bench_threads.h"

namespace rw::core {
namespace {

constexpr double kFrameHz = 17.2;          // Seed frame rate (UH-60A blade passage).


// Whole-site frames: the site pipeline (rw/physics/site.h) that the daemon
// and the tools run, one physics::Step per frame, from the aircraft to the
// objects, the hazard grid and the personnel.

// One or more UH-60As hovering with their hubs 15 ft (4.572 m) above the
// ground, 40 m apart along x, each with its own objects and personnel, and
// one hazard grid over their shares.
struct SiteLayout {
  int aircraft = 1;
  int boxes_per_aircraft = 100;       // 0.75 m cubes, 1-600 kg (log-uniform).
  double box_min_radius_m = 5.0;      // Boxes at 5..box_max_radius_m from their aircraft's axis.
  double box_max_radius_m = 30.0;
  bool cable = true;                  // One 10 ft, 20-link cable on each hook.
  int ground_cables = 0;              // 10 ft, 20-link cables lying on a 12 m circle round each axis.
  int personnel_per_aircraft = 8;     // At 15-25 m from the axis, facing it.
  double grid_share_x_m = 60.0;       // Each aircraft's share of the grid along x (m).
  double grid_y_m = 60.0;             // The grid's extent along y (m).
  // true: every wake keeps the turns a lone aircraft needs for its own grid
  // share (fixed_turns); false: the site's policy sizes it from the whole
  // grid (its corners are the served region).
  bool wake_per_share = false;
  // The wake's far-wake coarsening (core::WakeParams coarse2_turns,
  // coarse4_turns, coarse_targets_only) from the ages at which TurnsToReach
  // expects the rings of this hover to reach the radii below: 0, the full
  // wake as the site's policy gives it (the default: filaments merged 2:1
  // from 3.5 R and 4:1 from 4 R, core::WakeParams merge2_turns); 1, sources
  // and markers 2:1 from 2.5 R and 4:1 from 4 R; 2, the evaluated markers
  // only (every segment a source), 2:1 from 4 R; 3, every filament to the
  // wake's end (no merge, no coarsening: the site before the merge).
  int coarse_far_wake = 0;
  int solver_threads = 1;             // WorldParams::solver_threads.
};

constexpr double kSiteHub = 4.572;        // Hub height (m): 15 ft.
constexpr double kSiteSpacing = 40.0;     // Between neighbouring aircraft (m).

double AircraftX(const SiteLayout& l, int a) { return kSiteSpacing * (a - 0.5 * (l.aircraft - 1)); }

// A site and its state grown to full wake length with the objects just
// released into it; runs restore it.
struct GrownSite {
  std::unique_ptr<physics::SiteModel> model;
  physics::FrameInputs inputs;
  std::vector<physics::ObjectSpec> objects;
  physics::SiteSnapshot grown;
  double dt = 0.0;
  double turns = 0.0;
};

physics::SiteConfig SiteConfigFor(const SiteLayout& l) {
  physics::SiteConfig c;
  c.aircraft_types = {rw::test::Uh60a()};
  c.wake.release_steps_per_convection_step = 0;  // One convection step per frame.
  c.evaluator = physics::SiteEvaluator::kMultipole;
  c.relative_error = 1e-3;  // The daemon's default (config/rotorwashd.yaml wake.field_relative_error).
  c.hazard.enabled = true;  // HazardGridSpec, PersonModel, HazardThresholds: config/hazard.yaml's values.
  c.hazard.grid.extent_x_m = l.grid_share_x_m * l.aircraft;
  c.hazard.grid.extent_y_m = l.grid_y_m;
  c.hazard.refresh_hz = 2.0;
  c.world.solver_threads = l.solver_threads;
  c.limits.max_objects =
      std::max(c.limits.max_objects, l.aircraft * (l.boxes_per_aircraft + 1 + l.ground_cables));
  if (l.coarse_far_wake == 3) {
    c.wake.merge2_turns = 400.0;  // Beyond every wake's length: inactive.
  } else if (l.coarse_far_wake != 0) {
    const core::RotorSpec& r = c.aircraft_types[0].rotors[0];
    const double v_h = core::HoverInducedVelocity(c.aircraft_types[0].default_gross_weight_n, r.radius_m, 1.225);
    auto age_at = [&](double radii) {
      return core::TurnsToReach(r, c.wake, kSiteHub, v_h, radii * r.radius_m) - c.wake.fade_turns - 1.0;
    };
    if (l.coarse_far_wake == 1) {
      c.wake.coarse2_turns = age_at(2.5);  // 11.0 turns.
      c.wake.coarse4_turns = age_at(4.0);  // 28.9 turns.
    } else {
      c.wake.coarse2_turns = age_at(4.0);
      c.wake.coarse_targets_only = true;
    }
  }
  // Served region: empty, so the grid's corners (SiteModel::Create).
  if (l.wake_per_share) {
    physics::SiteConfig lone = c;
    const double hx = 0.5 * l.grid_share_x_m, hy = 0.5 * l.grid_y_m;
    lone.served_region_m = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
    c.wake_policy.fixed_turns =
        physics::SiteWakeTurns(lone, c.aircraft_types[0], {0.0, 0.0, kSiteHub}, 0.0, 1.225);
  }
  return c;
}

// Builds the site of a layout, grows its wakes (frames with no objects, on
// two threads), releases the objects and saves the state. Once per layout
// and process.
const GrownSite& Site(const SiteLayout& l, const std::string& key) {
  static std::map<std::string, std::unique_ptr<GrownSite>> cache;
  auto& slot = cache[key];
  if (slot) return *slot;
  slot = std::make_unique<GrownSite>();
  GrownSite& g = *slot;
  core::Result<std::unique_ptr<physics::SiteModel>> made = physics::SiteModel::Create(SiteConfigFor(l));
  if (!made.ok()) {
    std::fprintf(stderr, "site model: %s\n", made.message().c_str());
    std::abort();
  }
  g.model = std::move(made).value();
  const physics::SiteModel& model = *g.model;
  std::mt19937_64 rng(1967);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector2d> placed;
  for (int a = 0; a < l.aircraft; ++a) {
    const Eigen::Vector3d hub(AircraftX(l, a), 0.0, kSiteHub);
    physics::AircraftInput in;
    in.aircraft_id = "uh60-" + std::to_string(a);
    in.type_name = "UH-60A";
    in.pose.position = hub;
    g.inputs.aircraft.push_back(in);
    for (int b = 0; b < l.boxes_per_aircraft; ++b) {
      // Uniform over the annulus, 1.2 m clear of every box placed (none
      // starts in contact with another).
      Eigen::Vector2d xy;
      bool clear = false;
      while (!clear) {
        const double r2min = l.box_min_radius_m * l.box_min_radius_m;
        const double r = std::sqrt(r2min + u(rng) * (l.box_max_radius_m * l.box_max_radius_m - r2min));
        const double bearing = 2.0 * std::numbers::pi * u(rng);
        xy = hub.head<2>() + r * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
        clear = true;
        for (const Eigen::Vector2d& q : placed) clear = clear && (q - xy).norm() > 1.2;
      }
      placed.push_back(xy);
      physics::ObjectSpec s;
      s.object_id = "box-" + std::to_string(a) + "-" + std::to_string(b);
      s.dimensions = {0.75, 0.75, 0.75};
      s.mass_kg = std::pow(600.0, u(rng));
      s.initial_position = {xy.x(), xy.y(), 0.38};
      g.objects.push_back(s);
    }
    if (l.cable) {
      physics::ObjectSpec c;
      c.object_id = "sling-" + std::to_string(a);
      c.shape = physics::ShapeKind::kCable;
      c.dimensions = {0.0127, 0.0, 3.048};
      c.mass_kg = 2.0;
      c.cable_segments = 20;
      c.attached_to = in.aircraft_id;
      c.initial_position = physics::HookPosition(model.config().aircraft_types[0], hub, in.pose.orientation);
      g.objects.push_back(c);
    }
    for (int k = 0; k < l.ground_cables; ++k) {
      // Lying on the ground (the cable's axis, body -z, turned horizontal),
      // as rotorwash-bench-dds places its cables after the hook's.
      const double bearing = 2.0 * std::numbers::pi * (k + 1) / (l.ground_cables + 1);
      physics::ObjectSpec c;
      c.object_id = "ground-cable-" + std::to_string(a) + "-" + std::to_string(k);
      c.shape = physics::ShapeKind::kCable;
      c.dimensions = {0.0127, 0.0, 3.048};
      c.mass_kg = 2.0;
      c.cable_segments = 20;
      c.initial_position = {hub.x() + 12.0 * std::cos(bearing), 12.0 * std::sin(bearing), 0.01};
      c.initial_orientation = Eigen::AngleAxisd(bearing, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX());
      g.objects.push_back(c);
    }
    for (int k = 0; k < l.personnel_per_aircraft; ++k) {
      const double bearing = 2.0 * std::numbers::pi * (k + 0.5) / l.personnel_per_aircraft;
      const double r = 15.0 + 10.0 * k / std::max(1, l.personnel_per_aircraft - 1);
      physics::PersonInput p;
      p.person_id = "crew-" + std::to_string(a) + "-" + std::to_string(k);
      p.feet_m = {hub.x() + r * std::cos(bearing), r * std::sin(bearing), 0.0};
      p.heading_rad = bearing + std::numbers::pi;
      g.inputs.personnel.push_back(p);
    }
  }
  TwoThreadPool pool;
  std::unique_ptr<physics::SiteState> state = model.NewState(pool.AsParallelFor());
  g.dt = physics::SiteFramePeriod(model, *state, &g.inputs);
  g.turns = physics::SiteWakeTurns(model.config(), model.config().aircraft_types[0],
                                   g.inputs.aircraft[0].pose.position, 0.0, 1.225);
  if (l.wake_per_share) g.turns = model.config().wake_policy.fixed_turns;
  // Full length plus one turn of settling.
  const int warmup = static_cast<int>(std::ceil((g.turns + 1.0) * 2.0 * std::numbers::pi / 27.0 / g.dt));
  physics::FrameOutputs out;
  for (int f = 0; f < warmup; ++f) physics::Step(model, *state, g.inputs, g.dt, &out);
  for (const physics::ObjectSpec& s : g.objects) {
    if (core::Status st = physics::UpsertObject(model, *state, s); !st.ok()) {
      std::fprintf(stderr, "site object: %s\n", st.message().c_str());
      std::abort();
    }
  }
  physics::SaveState(*state, &g.grown);
  return g;
}

// A fresh state of the site on parallel_for, restored to the grown snapshot
// (the same objects added first, as RestoreState requires).
std::unique_ptr<physics::SiteState> RestoredSite(const GrownSite& g, core::ParallelFor parallel_for) {
  std::unique_ptr<physics::SiteState> state = g.model->NewState(std::move(parallel_for));
  for (const physics::ObjectSpec& s : g.objects) (void)physics::UpsertObject(*g.model, *state, s);
  if (core::Status st = physics::RestoreState(*g.model, g.grown, *state); !st.ok()) {
    std::fprintf(stderr, "site restore: %s\n", st.message().c_str());
    std::abort();
  }
  return state;
}

// What a run of frames measured.
struct SiteRun {
  std::vector<double> realtime_fraction;  // Per frame: Step's wall time / frame period.
  std::vector<double> cpu_realtime_fraction;  // Per frame: the calling thread's CPU time / frame period.
  physics::FrameTiming sum;               // Parts summed over the frames (s).
  physics::FrameOutputs last;
};

// Steps the restored site one frame per benchmark iteration (manual time:
// the Step call alone).
SiteRun RunSiteFrames(benchmark::State& state, const GrownSite& g, int threads) {
  std::unique_ptr<TwoThreadPool> pool;
  core::ParallelFor pf = core::SerialFor;
  if (threads == 2) {
    pool = std::make_unique<TwoThreadPool>();
    pf = pool->AsParallelFor();
  }
  std::unique_ptr<physics::SiteState> site = RestoredSite(g, pf);
  SiteRun run;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = ThreadCpuSeconds();
    physics::Step(*g.model, *site, g.inputs, g.dt, &run.last);
    const double cpu = ThreadCpuSeconds() - c0;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(wall);
    run.realtime_fraction.push_back(wall / g.dt);
    run.cpu_realtime_fraction.push_back(cpu / g.dt);
    const physics::FrameTiming& t = run.last.timing;
    run.sum.wake_s += t.wake_s;
    run.sum.flow_s += t.flow_s;
    run.sum.world_s += t.world_s;
    run.sum.hazard_s += t.hazard_s;
    run.sum.total_s += t.total_s;
  }
  return run;
}

// Returns the q-quantile (0..1) of v (nearest rank).
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const double rank = std::ceil(q * static_cast<double>(v.size()));
  const size_t k = static_cast<size_t>(std::clamp(rank, 1.0, static_cast<double>(v.size()))) - 1;
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

void ReportSiteRun(benchmark::State& state, const GrownSite& g, const SiteRun& run, int threads) {
  const double n = static_cast<double>(run.realtime_fraction.size());
  state.counters["realtime_fraction_median"] = Quantile(run.realtime_fraction, 0.5);
  state.counters["realtime_fraction_p99"] = Quantile(run.realtime_fraction, 0.99);
  state.counters["realtime_fraction_mean"] = run.sum.total_s / n / g.dt;
  // With one thread: the frame's cost without the time it waited for a core
  // on a shared machine.
  state.counters["cpu_realtime_fraction_median"] = Quantile(run.cpu_realtime_fraction, 0.5);
  state.counters["cpu_realtime_fraction_p99"] = Quantile(run.cpu_realtime_fraction, 0.99);
  state.counters["wake_ms"] = run.sum.wake_s / n * 1e3;
  state.counters["flow_ms"] = run.sum.flow_s / n * 1e3;
  state.counters["ode_ms"] = run.sum.world_s / n * 1e3;
  state.counters["hazard_ms"] = run.sum.hazard_s / n * 1e3;
  state.counters["frames"] = n;
  state.counters["threads"] = threads;
  state.counters["wake_turns"] = g.turns;
  state.counters["wake_elements"] = run.last.wake_elements;
  state.counters["eval_points"] = run.last.eval_points;
  state.counters["objects"] = static_cast<double>(run.last.objects.size());
  state.counters["frame_hz"] = 1.0 / g.dt;
  // The last frame's evaluation work (deterministic counts).
  const physics::EvaluationCounts& w = run.last.wake_counts;
  const physics::EvaluationCounts& f = run.last.flow_counts;
  state.counters["wake_calls"] = w.calls;
  state.counters["wake_tree_calls"] = w.tree_calls;
  state.counters["wake_targets"] = static_cast<double>(w.targets);
  state.counters["wake_tree_sources"] = static_cast<double>(w.tree_sources);
  state.counters["wake_frozen_sources"] = static_cast<double>(w.frozen_sources);
  state.counters["wake_near_pairs"] = static_cast<double>(w.near_pairs);
  state.counters["wake_m2l"] = static_cast<double>(w.m2l);
  state.counters["wake_direct_pairs"] = static_cast<double>(w.direct_pairs);
  state.counters["flow_tree_sources"] = static_cast<double>(f.tree_sources);
  state.counters["flow_near_pairs"] = static_cast<double>(f.near_pairs);
  state.counters["flow_m2l"] = static_cast<double>(f.m2l);
  state.counters["flow_direct_pairs"] = static_cast<double>(f.direct_pairs);
}

// The daemon's default site: one UH-60A hovering at 15 ft with the wake the
// site policy gives for the 60 x 60 m hazard grid (its corners are the
// served region), 100 boxes, one 20-link 10 ft cable on the hook, the grid
// (1 m cells, 6 stations) refreshed at 2 Hz in slices, 8 personnel; the
// wake one convection step per frame, multipole at 1e-3. Frame by frame
// from the grown wake with the objects just released; args = threads, and
// coarse = 0 for the site's default (filaments merged 2:1 from 3.5 R and
// 4:1 from 4 R), 1 or 2 for a far-wake coarsening instead
// (SiteLayout::coarse_far_wake; 1 lowers the mean outwash at 4-5 R by
// ~20 %, 2 by ~3 % at 5 R), 3 for every filament to the wake's end (no
// merge: the site before the merge became its default), core/README.md.
// Counters: realtime_fraction median / p99 / mean over the frames, and the
// mean per frame of each part of Step (wake_ms, flow_ms: the one evaluation
// batch, ode_ms, hazard_ms).
void BM_SiteFrame(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  SiteLayout l;
  l.coarse_far_wake = static_cast<int>(state.range(1));
  const GrownSite& g = Site(l, "default-coarse" + std::to_string(l.coarse_far_wake));
  const SiteRun run = RunSiteFrames(state, g, threads);
  ReportSiteRun(state, g, run, threads);
}
BENCHMARK(BM_SiteFrame)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({1, 2})
    ->Args({2, 2})
    ->Args({1, 3})
    ->Args({2, 3})
    ->ArgNames({"threads", "coarse"})
    ->Iterations(1000)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// The world of rotorwash-bench-dds through the site pipeline: the default
// site (BM_SiteFrame's, coarse 0) with 500 boxes (the same placement and
// masses as the DDS bench's) and 10 cables of 20 links, the hook's and nine
// lying on a 12 m circle. Arg = threads (the evaluators' and the world's
// solver_threads). Counters as BM_SiteFrame's, plus
// the world's solver work per frame (World::last_step_stats, mean over the
// frames): ode_rows, ode_rows_cubed (the islands dWorldStep solves),
// ode_iterative_rows (those dWorldQuickStep steps), ode_contacts,
// ode_islands, awake objects at the end of the last frame.
void BM_SiteWorld500(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  SiteLayout l;
  l.boxes_per_aircraft = 500;
  l.ground_cables = 9;
  l.solver_threads = threads;
  const GrownSite& g = Site(l, "world500-" + std::to_string(threads));
  std::unique_ptr<TwoThreadPool> pool;
  core::ParallelFor pf = core::SerialFor;
  if (threads == 2) {
    pool = std::make_unique<TwoThreadPool>();
    pf = pool->AsParallelFor();
  }
  std::unique_ptr<physics::SiteState> site = RestoredSite(g, pf);
  SiteRun run;
  double rows = 0.0, rows_cubed = 0.0, contacts = 0.0, islands = 0.0, iterative_rows = 0.0;
  double awake = 0.0, awake_late = 0.0;
  int frame = 0;
  // The boxes' outcome (physics/README.md): thrown, rose more than 0.25 m at
  // some frame; blown, not thrown and ended more than 0.5 m from the start;
  // else stays. Mean travel (end minus start) by mass band 1-10 / 10-100 /
  // 100-600 kg.
  const physics::World& world = physics::SiteWorld(*site);
  std::vector<physics::ObjectHandle> boxes;
  std::vector<Eigen::Vector3d> start;
  std::vector<double> top, mass;
  for (const physics::ObjectSpec& s : g.objects) {
    if (s.shape != physics::ShapeKind::kBox) continue;
    const physics::ObjectHandle h = world.Find(s.object_id);
    physics::ObjectPose p;
    if (!world.Pose(h, &p)) continue;
    boxes.push_back(h);
    start.push_back(p.position);
    top.push_back(p.position.z());
    mass.push_back(s.mass_kg);
  }
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = ThreadCpuSeconds();
    physics::Step(*g.model, *site, g.inputs, g.dt, &run.last);
    const double cpu = ThreadCpuSeconds() - c0;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(wall);
    run.realtime_fraction.push_back(wall / g.dt);
    run.cpu_realtime_fraction.push_back(cpu / g.dt);
    const physics::FrameTiming& t = run.last.timing;
    run.sum.wake_s += t.wake_s;
    run.sum.flow_s += t.flow_s;
    run.sum.world_s += t.world_s;
    run.sum.hazard_s += t.hazard_s;
    run.sum.total_s += t.total_s;
    const physics::WorldStepStats& w = physics::SiteWorld(*site).last_step_stats();
    rows += static_cast<double>(w.rows);
    rows_cubed += w.rows_cubed;
    contacts += static_cast<double>(w.contacts);
    islands += static_cast<double>(w.islands);
    iterative_rows += static_cast<double>(w.iterative_rows);
    awake += w.awake_objects;
    if (++frame > 35) awake_late += w.awake_objects;
    for (size_t i = 0; i < boxes.size(); ++i) {
      physics::ObjectPose p;
      if (world.Pose(boxes[i], &p)) top[i] = std::max(top[i], p.position.z());
    }
  }
  int thrown = 0, blown = 0, stay = 0;
  double travel[3] = {0, 0, 0}, band[3] = {0, 0, 0};
  for (size_t i = 0; i < boxes.size(); ++i) {
    physics::ObjectPose p;
    if (!world.Pose(boxes[i], &p)) continue;
    const double moved = (p.position - start[i]).norm();
    if (top[i] - start[i].z() > 0.25) {
      ++thrown;
    } else if (moved > 0.5) {
      ++blown;
    } else {
      ++stay;
    }
    const int b = mass[i] < 10.0 ? 0 : (mass[i] < 100.0 ? 1 : 2);
    travel[b] += moved;
    band[b] += 1.0;
  }
  state.counters["boxes_thrown"] = thrown;
  state.counters["boxes_blown"] = blown;
  state.counters["boxes_stay"] = stay;
  state.counters["travel_1_10kg_m"] = band[0] > 0 ? travel[0] / band[0] : 0.0;
  state.counters["travel_10_100kg_m"] = band[1] > 0 ? travel[1] / band[1] : 0.0;
  state.counters["travel_100_600kg_m"] = band[2] > 0 ? travel[2] / band[2] : 0.0;
  ReportSiteRun(state, g, run, threads);
  const double n = static_cast<double>(run.realtime_fraction.size());
  state.counters["ode_rows"] = rows / n;
  state.counters["ode_rows_cubed"] = rows_cubed / n;
  state.counters["ode_contacts"] = contacts / n;
  state.counters["ode_islands"] = islands / n;
  state.counters["ode_iterative_rows"] = iterative_rows / n;
  state.counters["awake_objects"] = physics::SiteWorld(*site).last_step_stats().awake_objects;
  state.counters["awake_mean"] = awake / n;
  state.counters["awake_mean_last35"] = frame > 35 ? awake_late / (frame - 35) : 0.0;
}
BENCHMARK(BM_SiteWorld500)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Iterations(70)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// Cost growth with the site: 1, 2, 4, 8 UH-60As hovering at 15 ft, 40 m
// apart in a row, each with 12 boxes (5-18 m from its axis), one person
// and a 40 x 40 m share of the hazard grid (2 Hz slices); every wake keeps
// the turns a lone aircraft needs for its share, and each sees the others'
// wakes. Arg = aircraft, one thread. Counters as BM_SiteFrame's, plus
// ms_per_aircraft (mean Step wall time / aircraft) and ratio_to_one (that
// over the one-aircraft case's, when it ran first in the process: 1 is
// linear), and the same from the thread's CPU time (cpu_ms_per_aircraft,
// cpu_ratio_to_one: without the waits of a shared machine).
void BM_SiteGrowth(benchmark::State& state) {
  static std::map<int, double> per_aircraft_ms, per_aircraft_cpu_ms;
  SiteLayout l;
  l.aircraft = static_cast<int>(state.range(0));
  l.boxes_per_aircraft = 12;
  l.box_max_radius_m = 18.0;
  l.cable = false;
  l.personnel_per_aircraft = 1;
  l.grid_share_x_m = kSiteSpacing;
  l.grid_y_m = kSiteSpacing;
  l.wake_per_share = true;
  const GrownSite& g = Site(l, "growth-" + std::to_string(l.aircraft));
  const SiteRun run = RunSiteFrames(state, g, 1);
  ReportSiteRun(state, g, run, 1);
  const double ms = run.sum.total_s / static_cast<double>(run.realtime_fraction.size()) / l.aircraft * 1e3;
  per_aircraft_ms[l.aircraft] = ms;
  state.counters["aircraft"] = l.aircraft;
  state.counters["ms_per_aircraft"] = ms;
  if (per_aircraft_ms.count(1) != 0) state.counters["ratio_to_one"] = ms / per_aircraft_ms[1];
  double cpu_s = 0.0;
  for (double f : run.cpu_realtime_fraction) cpu_s += f * g.dt;
  const double cpu_ms = cpu_s / static_cast<double>(run.cpu_realtime_fraction.size()) / l.aircraft * 1e3;
  per_aircraft_cpu_ms[l.aircraft] = cpu_ms;
  state.counters["cpu_ms_per_aircraft"] = cpu_ms;
  if (per_aircraft_cpu_ms.count(1) != 0) {
    state.counters["cpu_ratio_to_one"] = cpu_ms / per_aircraft_cpu_ms[1];
  }
}
BENCHMARK(BM_SiteGrowth)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->ArgName("aircraft")
    ->Iterations(100)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);


}  // namespace
}  // namespace rw::core
