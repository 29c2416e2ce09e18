// rotorwash-bench: how fast a frame is computed, from the core's kernels and
// evaluators up to a whole site's frame through the site pipeline. The cases
// report, they do not assert timings. Counters:
//   realtime_fraction  compute time per frame / frame period (1 / 17.2 Hz);
//   rel_l2_error       relative L2 error against the direct sum;
//   interactions_per_s source-target pairs per second (direct kernel);
//   field_ms / hazard_ms flow and force/index time of the hazard grid;
//   realtime_fraction_median / _p99, wake_ms, flow_ms, ode_ms, hazard_ms
//                      the site frames' distribution and parts (BM_Site*).
// Run with --benchmark_format=json for machine-readable output; what each
// case measures and the latest table: tests/bench/README.md.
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
#include <tuple>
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
constexpr double kFrameDt = 1.0 / 17.19;   // Frame step of StepWake (s).


// A hovering UH-60A, hub at 7.62 m, wake of `turns` turns of 20 segments
// per blade (4 blades: 400 elements for 5 turns, 4000 for 50), grown to full
// length once per process and copied for every benchmark run.
// `release_steps_per_convection_step` is WakeParams' parameter of that
// name: 5 is the real-time
// (frame-step) wake the daemon runs, one Heun step per 17.2 Hz frame; 1 the
// fine-step wake, one Heun step per 18 deg azimuth step (5 per frame).
struct HoverWake {
  std::unique_ptr<WakeModel> model;
  WakeInputs inputs;
  std::unique_ptr<WakeState> grown;
};

constexpr int kFrameStep = 5;  // Release steps per convection step of the real-time wake.

// old_source_turns > 0: the multirate old sources (WakeParams
// old_source_turns, refreshed at most every old_source_max_steps frame
// steps; grown with them too).
const HoverWake& GrownWake(int turns, int release_steps_per_convection_step = kFrameStep,
                           double old_source_turns = 0.0, int old_source_max_steps = 1) {
  static std::map<std::tuple<int, int, double, int>, std::unique_ptr<HoverWake>> cache;
  auto& slot = cache[{turns, release_steps_per_convection_step, old_source_turns, old_source_max_steps}];
  if (!slot) {
    slot = std::make_unique<HoverWake>();
    WakeParams params;
    params.turns = turns;
    params.release_steps_per_convection_step = release_steps_per_convection_step;
    params.old_source_turns = old_source_turns;
    params.old_source_max_steps = old_source_max_steps;
    params.old_source_error = 1.0;  // The interval is the cap (the error is measured, not bounded).

    auto model = WakeModel::Create({rw::test::Uh60a()}, params);
    if (!model.ok()) {
      std::fprintf(stderr, "wake model: %s\n", model.message().c_str());
      std::abort();
    }
    slot->model = std::move(model).value();
    slot->inputs = slot->model->DefaultInputs();
    slot->inputs.aircraft[0].position = Eigen::Vector3d(0.0, 0.0, 7.62);
    slot->grown = slot->model->NewState();
    MultipoleEvaluator ev;
    // Grow to full length plus one turn of settling.
    const double t_full = (turns + 1) * 2.0 * std::numbers::pi / 27.0;
    while (slot->grown->time_s() < t_full) {
      StepWake(*slot->model, slot->inputs, *slot->grown, ev, kFrameDt);
    }
  }
  return *slot;
}

// Field points on a regular 25 x 25 x 16 grid filling the seed's
// 30.5 x 30.5 x 7.6 m (100 x 100 x 25 ft) box around the rotor axis.
Eigen::Matrix3Xd SeedGrid() {
  Eigen::Matrix3Xd p(3, 25 * 25 * 16);
  int j = 0;
  for (int k = 0; k < 16; ++k) {
    for (int i = 0; i < 25; ++i) {
      for (int l = 0; l < 25; ++l) {
        p.col(j++) << -15.25 + 30.5 * (i + 0.5) / 25, -15.25 + 30.5 * (l + 0.5) / 25,
            7.6 * (k + 0.5) / 16;
      }
    }
  }
  return p;
}

// m points uniformly random in the same box (fixed seed).
Eigen::Matrix3Xd RandomBoxPoints(int m) {
  std::mt19937_64 rng(2008);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::Matrix3Xd p(3, m);
  for (int j = 0; j < m; ++j) p.col(j) << -15.25 + 30.5 * u(rng), -15.25 + 30.5 * u(rng), 7.6 * u(rng);
  return p;
}

// One frame: the wake step (self-induction through a multipole evaluator)
// and the rotorwash at the fixed field points (prepared target tree).
// Counts the wake's evaluations of a frame: near pairs and targets summed
// over every call (the multipole's stats are the last call's).
class CountingEvaluator final : public InducedVelocityEvaluator {
 public:
  explicit CountingEvaluator(const MultipoleOptions& options) : ev_(options) {}
  void Evaluate(const SegmentSet& sources, CoreModel model,
                const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                Eigen::Ref<Eigen::Matrix3Xd> velocities) override {
    ev_.Evaluate(sources, model, targets, velocities);
    near_pairs += ev_.stats().near_interactions;
    target_count += targets.cols();
  }
  const MultipoleStats& stats() const { return ev_.stats(); }
  long long near_pairs = 0, target_count = 0;

 private:
  MultipoleEvaluator ev_;
};

void RunFrames(benchmark::State& state, int turns, const Eigen::Matrix3Xd& points, int threads,
               int release_steps_per_convection_step, double field_error = 1e-4,
               double old_source_turns = 0.0, int old_source_max_steps = 1) {
  const HoverWake& hw =
      GrownWake(turns, release_steps_per_convection_step, old_source_turns, old_source_max_steps);
  WakeState wake = *hw.grown;
  std::unique_ptr<TwoThreadPool> pool;
  MultipoleOptions options;
  if (threads == 2) {
    pool = std::make_unique<TwoThreadPool>();
    options.parallel_for = pool->AsParallelFor();
  }
  // Field grids are dense: bigger target leaves (128) trade near-field pairs
  // for fewer translations (measured 47 vs 54 ms at 3200 x 1e5).
  MultipoleOptions field_options = options;
  field_options.target_leaf_size = 128;
  // and source leaves of 16 (translations are cheap since the SIMD M2L):
  // measured 2.94 -> 2.81 ms (seed), 83 -> 77 ms (4000 x 1e5) vs 32.
  field_options.source_leaf_size = 16;
  // Long, stretched wake segments (4,000 elements spread along the ground)
  // are cut at 4 median leaf radii: measured 190 -> 96 ms at 4000 x 1e5
  // (near pairs 260M -> 64M); on the seed grid nothing is that long.
  field_options.piece_length_leaf_radii = 4.0;
  field_options.relative_error = field_error;
  // The wake's self-induction (markers against wake + images): the
  // frame-step wake runs it at a requested error of 1e-3 (p = 4). A 1e-3
  // velocity error moves a marker by ~0.6 mm per frame step, far below the
  // step's own truncation error (~1-10 cm per step at the markers), and the
  // ground-effect outwash of the frame-step wake with the tree at 1e-3
  // matched the fine-step wake's (direct) within 0.2-2 % at 1.5-5 R (one-off
  // run of wake_realtime_test's outwash case). Measured at 4,000 elements:
  // 1e-3 saves 10-20 % (24.6 -> 22 ms CPU per frame step); leaf sizes 16 .. 64
  // and segment pieces (4, 8 leaf radii) changed it by less than the
  // machine's noise. The fine-step variant keeps the default 1e-4.
  MultipoleOptions wake_options = options;
  if (release_steps_per_convection_step > 1) wake_options.relative_error = 1e-3;
  CountingEvaluator wake_eval(wake_options);
  MultipoleEvaluator field_eval(field_options);
  field_eval.PrepareTargets(points);
  SegmentSet segments;
  segments.Reserve(2 * hw.model->max_segments());
  Eigen::Matrix3Xd vel(3, points.cols());
  const CoreModel core = hw.model->params().core_model;
  // Warm-up frame: buffers reach their size.
  StepWake(*hw.model, hw.inputs, wake, wake_eval, kFrameDt);
  BuildWakeSegments(*hw.model, wake, &segments);
  field_eval.EvaluatePrepared(segments, core, vel);
  double seconds = 0.0, cpu_seconds = 0.0, wake_seconds = 0.0, wake_cpu_seconds = 0.0;
  wake_eval.near_pairs = wake_eval.target_count = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = ThreadCpuSeconds();
    StepWake(*hw.model, hw.inputs, wake, wake_eval, kFrameDt);
    const auto t1 = std::chrono::steady_clock::now();
    wake_cpu_seconds += ThreadCpuSeconds() - c0;
    BuildWakeSegments(*hw.model, wake, &segments);
    field_eval.EvaluatePrepared(segments, core, vel);
    benchmark::DoNotOptimize(vel.data());
    const auto t2 = std::chrono::steady_clock::now();
    seconds += std::chrono::duration<double>(t2 - t0).count();
    wake_seconds += std::chrono::duration<double>(t1 - t0).count();
    cpu_seconds += ThreadCpuSeconds() - c0;
  }
  // The achieved error of the last frame's field against the direct sum
  // (double precision, once, outside the timed loop).
  Eigen::Matrix3Xd exact = Eigen::Matrix3Xd::Zero(3, points.cols());
  AddInducedVelocityDirect(segments, core, points, exact);
  state.counters["field_achieved_error"] = rw::test::RelativeL2(vel, exact);
  const double per_frame = seconds / static_cast<double>(state.iterations());
  state.counters["realtime_fraction"] = per_frame * kFrameHz;
  state.counters["frame_ms"] = per_frame * 1e3;
  // The split of a frame: the wake step (its self-induction) and the
  // rotorwash at the field points (segment build + field evaluation).
  const double per_wake = wake_seconds / static_cast<double>(state.iterations());
  state.counters["wake_ms"] = per_wake * 1e3;
  state.counters["field_ms"] = (per_frame - per_wake) * 1e3;
  // The wake step's CPU time on the calling thread (with one thread: its
  // cost without the time it waited for a core on a shared machine).
  state.counters["wake_cpu_ms"] = wake_cpu_seconds / static_cast<double>(state.iterations()) * 1e3;
  state.counters["field_used_direct"] = field_eval.stats().used_direct ? 1 : 0;
  state.counters["wake_used_direct"] = wake_eval.stats().used_direct ? 1 : 0;
  state.counters["wake_near_pairs"] = static_cast<double>(wake_eval.stats().near_interactions);
  state.counters["wake_m2l"] = static_cast<double>(wake_eval.stats().m2l);
  // Summed over the frame's wake evaluations (every call of a frame step).
  state.counters["wake_near_pairs_per_frame"] =
      static_cast<double>(wake_eval.near_pairs) / static_cast<double>(state.iterations());
  state.counters["wake_targets_per_frame"] =
      static_cast<double>(wake_eval.target_count) / static_cast<double>(state.iterations());
  state.counters["old_source_turns"] = old_source_turns;
  state.counters["old_source_max_steps"] = old_source_max_steps;
  state.counters["field_near_pairs"] = static_cast<double>(field_eval.stats().near_interactions);
  state.counters["field_m2l"] = static_cast<double>(field_eval.stats().m2l);
  state.counters["field_tree_sources"] = field_eval.stats().tree_sources;
  // The calling thread's CPU time per frame: on a shared (oversubscribed)
  // machine this is the compute cost without the time the thread waited for
  // a core; with one thread it is the contention-free realtime fraction.
  state.counters["cpu_realtime_fraction"] =
      cpu_seconds / static_cast<double>(state.iterations()) * kFrameHz;
  state.counters["wake_elements"] = hw.model->max_segments();
  state.counters["field_points"] = static_cast<double>(points.cols());
  state.counters["threads"] = threads;
  state.counters["order"] = field_eval.stats().order;
  state.counters["theta"] = field_eval.stats().theta;
  state.counters["release_steps_per_convection_step"] = release_steps_per_convection_step;
  state.counters["field_error"] = field_error;
}

// The seed case: the cost of one frame (wake step and flow at fixed field
// points) for the UH-60A hovering in ground effect, hub 7.62 m, 400 wake
// elements, 10^4 field points; args = (threads, release steps per
// convection step: 5 = the real-time frame-step wake, 1 = the fine-step wake,
// -log10 of the field's requested relative error: 4 = the default 1e-4, 3 =
// 1e-3, a velocity error far below what the loads and the hazard index can
// resolve: drag ~ U^2 moves by 2e-3, against +-10 % in the drag coefficients).
void BM_SeedCase(benchmark::State& state) {
  static const Eigen::Matrix3Xd grid = SeedGrid();
  RunFrames(state, 5, grid, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
            std::pow(10.0, -static_cast<double>(state.range(2))));
}
BENCHMARK(BM_SeedCase)
    ->Args({1, kFrameStep, 4})
    ->Args({2, kFrameStep, 4})
    ->Args({1, 1, 4})
    ->Args({2, 1, 4})
    ->Args({1, kFrameStep, 3})
    ->Args({2, kFrameStep, 3})
    ->ArgNames({"threads", "release_steps_per_convection_step", "field_neg_log10_eps"})
    ->UseRealTime()
    ->MinTime(1.0)
    ->Unit(benchmark::kMillisecond);

// The real-time curve: how the frame's cost grows with the field points
// (10^2 .. 10^5) for 400 and 4000 wake elements; args = (turns, field
// points, release steps per convection step), one thread. The frame-step
// wake at every size, the fine-step wake at 400 x 10^4 and 4000 x 10^5.
void BM_RealtimeCurve(benchmark::State& state) {
  const Eigen::Matrix3Xd points = RandomBoxPoints(static_cast<int>(state.range(1)));
  RunFrames(state, static_cast<int>(state.range(0)), points, 1, static_cast<int>(state.range(2)));
}
BENCHMARK(BM_RealtimeCurve)
    ->ArgsProduct({{5, 50}, {100, 1000, 10000, 100000}, {kFrameStep}})
    ->Args({5, 10000, 1})
    ->Args({50, 100000, 1})
    ->ArgNames({"turns", "points", "release_steps_per_convection_step"})
    ->UseRealTime()
    ->MinTime(0.5)
    ->Unit(benchmark::kMillisecond);

// The 50-turn rows of the real-time curve with the multirate old sources
// (WakeParams::old_source_turns 20, about 3.5 R of the rings' spread at
// 25 ft; refreshed every old_source_max_steps-th frame step, the interval
// as capped, the error measured: core/README.md, "Multirate old sources");
// args = (points, old_source_max_steps), one thread, frame-step wake.
void BM_RealtimeCurveMultirate(benchmark::State& state) {
  const Eigen::Matrix3Xd points = RandomBoxPoints(static_cast<int>(state.range(0)));
  RunFrames(state, 50, points, 1, kFrameStep, 1e-4, 20.0, static_cast<int>(state.range(1)));
}
BENCHMARK(BM_RealtimeCurveMultirate)
    ->ArgsProduct({{100, 100000}, {4, 8}})
    ->ArgNames({"points", "old_source_max_steps"})
    ->UseRealTime()
    ->MinTime(0.5)
    ->Unit(benchmark::kMillisecond);

// The multipole method on its own, comparable with other FMM codes: N = M
// vector particles (strengths uniform in [-1, 1]^3, sources and separate
// targets uniform in a 100 x 100 x 25 box, fixed seed); time per evaluation
// including the tree build; rel_l2_error vs the direct sum over the first
// 2,000 targets. Args: (N, -log10 eps, threads).
struct ParticleCase {
  Eigen::Matrix3Xd pos, str, tgt, ref;
};

const ParticleCase& Particles(int n) {
  static std::map<int, std::unique_ptr<ParticleCase>> cache;
  auto& slot = cache[n];
  if (!slot) {
    slot = std::make_unique<ParticleCase>();
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    slot->pos.resize(3, n);
    slot->str.resize(3, n);
    slot->tgt.resize(3, n);
    for (int i = 0; i < n; ++i) {
      slot->pos.col(i) << 100 * u(rng), 100 * u(rng), 25 * u(rng);
      slot->str.col(i) << 2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1;
      slot->tgt.col(i) << 100 * u(rng), 100 * u(rng), 25 * u(rng);
    }
    const int k = std::min(n, 2000);
    slot->ref = Eigen::Matrix3Xd::Zero(3, k);
    AddParticleVelocityDirect(slot->pos, slot->str, slot->tgt.leftCols(k), slot->ref);
  }
  return *slot;
}

void BM_Particles(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double eps = std::pow(10.0, -static_cast<double>(state.range(1)));
  const int threads = static_cast<int>(state.range(2));
  const ParticleCase& pc = Particles(n);
  std::unique_ptr<TwoThreadPool> pool;
  MultipoleOptions options;
  options.relative_error = eps;
  options.source_leaf_size = 64;
  options.target_leaf_size = 64;
  if (threads == 2) {
    pool = std::make_unique<TwoThreadPool>();
    options.parallel_for = pool->AsParallelFor();
  }
  ParticleMultipoleEvaluator ev(options);
  Eigen::Matrix3Xd vel(3, n);
  ev.Evaluate(pc.pos, pc.str, pc.tgt, vel);  // warm-up
  for (auto _ : state) {
    ev.Evaluate(pc.pos, pc.str, pc.tgt, vel);
    benchmark::DoNotOptimize(vel.data());
  }
  state.counters["rel_l2_error"] = rw::test::RelativeL2(vel.leftCols(pc.ref.cols()), pc.ref);
  state.counters["requested_error"] = eps;
  state.counters["order"] = ev.stats().order;
  state.counters["theta"] = ev.stats().theta;
  state.counters["threads"] = threads;
}
BENCHMARK(BM_Particles)
    ->Args({10000, 3, 1})
    ->Args({10000, 4, 1})
    ->Args({10000, 6, 1})
    ->Args({100000, 3, 1})
    ->Args({100000, 4, 1})
    ->Args({100000, 4, 2})
    ->Args({100000, 6, 1})
    ->ArgNames({"N", "neg_log10_eps", "threads"})
    ->UseRealTime()
    ->MinTime(0.5)
    ->Unit(benchmark::kMillisecond);

// The direct segment kernel's throughput (the near field's cost per pair):
// 400 segments x 10^4 points, one thread; arg 0 = double (the reference),
// 1 = single precision.
void BM_DirectKernel(benchmark::State& state) {
  const bool single = state.range(0) == 1;
  const HoverWake& hw = GrownWake(5);
  SegmentSet all;
  BuildWakeSegments(*hw.model, *hw.grown, &all);
  SegmentSet s;  // the 400 real wake elements (no images)
  s.Reserve(400);
  for (int i = 0; i < all.size() && s.size() < 400; ++i) {
    s.Push(all.a.col(i), all.b.col(i), all.gamma[i], all.core_radius[i]);
  }
  const Eigen::Matrix3Xd points = SeedGrid();
  Eigen::Matrix3Xd vel = Eigen::Matrix3Xd::Zero(3, points.cols());
  for (auto _ : state) {
    if (single) {
      AddInducedVelocityDirectSingle(s, CoreModel::kVatistas2, points, vel);
    } else {
      AddInducedVelocityDirect(s, CoreModel::kVatistas2, points, vel);
    }
    benchmark::DoNotOptimize(vel.data());
  }
  const double pairs = static_cast<double>(s.size()) * static_cast<double>(points.cols());
  state.counters["interactions_per_s"] = benchmark::Counter(
      pairs * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["segments"] = s.size();
}
BENCHMARK(BM_DirectKernel)->Arg(0)->Arg(1)->ArgName("single")->MinTime(0.5)->Unit(benchmark::kMillisecond);

// Cost growth of the method at fixed core size: one self-induction
// evaluation (N segments incl. ground images at their N/2 + nodes) of a
// prescribed ground-effect wake (4 blades, 20 turns spreading along the
// ground) resolved ever finer, N ~ 1e3 .. 1e5, at the default error 1e-4,
// one thread. The slope of log(time) vs log(N) is the growth exponent
// (N log N gives ~1.1 over this range); as segments shorten at fixed core
// radius the near zone fills, so the slope measures the core as well as the
// method (BM_SiteGrowth is the growth a user meets).
SegmentSet PrescribedWake(int per_turn) {
  const int turns = 20, blades = 4;
  const double r_tip = 8.18, hub = 7.62;
  SegmentSet s;
  s.Reserve(2 * blades * turns * per_turn);
  auto node = [&](int blade, int k) {
    const double phi = 2.0 * std::numbers::pi * k / per_turn;
    const double psi = 2.0 * std::numbers::pi * blade / blades - phi;
    const double z = 0.3 + (hub - 0.3) * std::exp(-phi / (2.0 * std::numbers::pi * 1.2));
    const double r = r_tip * (0.8 + 0.2 * std::exp(-phi) + 0.25 * phi / (2.0 * std::numbers::pi));
    return Eigen::Vector3d(r * std::cos(psi), r * std::sin(psi), z);
  };
  for (int b = 0; b < blades; ++b) {
    for (int k = 0; k < turns * per_turn; ++k) {
      const double rc = 0.05 + 0.25 * k / (turns * per_turn);
      s.Push(node(b, k), node(b, k + 1), 22.0, rc);
    }
  }
  const int n = s.size();
  for (int i = 0; i < n; ++i) {
    s.Push(Eigen::Vector3d(s.a(0, i), s.a(1, i), -s.a(2, i)),
           Eigen::Vector3d(s.b(0, i), s.b(1, i), -s.b(2, i)), -s.gamma[i], s.core_radius[i]);
  }
  return s;
}

void BM_CostGrowth(benchmark::State& state) {
  const SegmentSet s = PrescribedWake(static_cast<int>(state.range(0)));
  const int markers = s.size() / 2;
  Eigen::Matrix3Xd nodes(3, markers);
  for (int i = 0; i < markers; ++i) nodes.col(i) = s.a.col(i);
  Eigen::Matrix3Xd vel(3, markers);
  MultipoleOptions options;
  options.auto_direct = false;  // the tree's own growth, also below the crossover
  MultipoleEvaluator ev(options);
  ev.Evaluate(s, CoreModel::kVatistas2, nodes, vel);  // warm-up
  for (auto _ : state) {
    ev.Evaluate(s, CoreModel::kVatistas2, nodes, vel);
    benchmark::DoNotOptimize(vel.data());
  }
  state.counters["segments"] = s.size();
  state.counters["targets"] = markers;
  state.counters["near_pairs"] = static_cast<double>(ev.stats().near_interactions);
  state.counters["m2l"] = static_cast<double>(ev.stats().m2l);
}
BENCHMARK(BM_CostGrowth)->Arg(6)->Arg(60)->Arg(600)->ArgName("per_turn")->MinTime(0.5)->Unit(benchmark::kMillisecond);

// The hazard grid's cost: the default 60 x 60 m grid at 1 m cells with 6
// stations (21,600 field points, a prepared target tree) around the hovering
// UH-60A of the seed case, the wake's segments evaluated at every station and
// turned into forces and indices; arg = wake turns (5: 400 elements, 50:
// 4,000), one thread. Counters: field_ms (flow at the stations), hazard_ms
// (force and index of every cell), cells.
void BM_HazardGrid(benchmark::State& state) {
  const HoverWake& hw = GrownWake(static_cast<int>(state.range(0)));
  const auto grid = HazardGridModel::Create(HazardGridSpec{}, PersonModel{}, HazardThresholds{});
  if (!grid.ok()) {
    state.SkipWithError(grid.message().c_str());
    return;
  }
  HazardGridState hazard(*grid);
  MultipoleOptions options;
  options.target_leaf_size = 128;  // Dense fixed targets, as in RunFrames.
  options.piece_length_leaf_radii = 4.0;
  MultipoleEvaluator ev(options);
  ev.PrepareTargets(grid->field_points());
  SegmentSet segments;
  segments.Reserve(2 * hw.model->max_segments());
  BuildWakeSegments(*hw.model, *hw.grown, &segments);
  Eigen::Matrix3Xd vel(3, grid->point_count());
  const CoreModel core = hw.model->params().core_model;
  const Eigen::Vector3d wind = hw.inputs.environment.Freestream();
  double field_s = 0.0, hazard_s = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    ev.EvaluatePrepared(segments, core, vel);
    vel.colwise() += wind;
    const auto t1 = std::chrono::steady_clock::now();
    if (const Status evaluated = EvaluateHazardGrid(*grid, vel, 1.225, &hazard); !evaluated.ok()) {
      state.SkipWithError(evaluated.message().c_str());
      break;
    }
    const auto t2 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(hazard.force_n.data());
    field_s += std::chrono::duration<double>(t1 - t0).count();
    hazard_s += std::chrono::duration<double>(t2 - t1).count();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["field_ms"] = field_s / n * 1e3;
  state.counters["hazard_ms"] = hazard_s / n * 1e3;
  state.counters["realtime_fraction"] = (field_s + hazard_s) / n * kFrameHz;
  state.counters["cells"] = grid->cell_count();
  state.counters["field_points"] = grid->point_count();
  state.counters["max_force_n"] = hazard.max_force_n;
  state.counters["wake_elements"] = hw.model->max_segments();
}
BENCHMARK(BM_HazardGrid)->Arg(5)->Arg(50)->ArgName("turns")->UseRealTime()->MinTime(0.5)->Unit(benchmark::kMillisecond);
}  // namespace
}  // namespace rw::core

BENCHMARK_MAIN();
