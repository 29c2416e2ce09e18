// Tests of the hierarchical multipole evaluator (core/src/fmm_*.cc)
// against the exact direct sum: the achieved relative L2 error must be what
// was requested, on wake-like and random configurations, with targets inside
// vortex cores and within 1 cm of the ground plane; results bit-identical for
// 1 and 2 threads; direct fallback for tiny problems; no allocation per call
// after warm-up.
#include "rw/core/multipole.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

#include <Eigen/Geometry>

#include "rw/core/biot_savart.h"
#include "rw/core/fmm_reference.h"
#include "support/norms.h"
#include "support/test_parallel.h"

// Counting global operator new: the no-allocation test reads the counter.
namespace {
std::atomic<long long> g_allocations{0};
}  // namespace

// The replacements pair malloc with free by design; GCC cannot see that the
// replaced operator new is malloc and would warn.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace rw::core {
namespace {

constexpr double kPi = std::numbers::pi;
// Two threads taking chunks from a shared counter, so chunks run in a
// different order and on different threads every time.
const ParallelFor TwoThreadFor = test::ThreadedFor(2);
using test::RelativeL2;


// Wake-like sources: helical tip-vortex filaments of 4 blades of a UH-60A
// size rotor (R 8.18 m, hub 7.62 m, gamma 22 m^2/s, 20 segments per turn)
// descending toward the ground and spreading along it, core radius growing
// from 0.05 to 0.3 m with age, plus their mirror images in z = 0.
SegmentSet WakeLike(int turns) {
  const double r_tip = 8.18, hub = 7.62, gamma = 22.0;
  const int per_turn = 20, blades = 4;
  const int n = blades * per_turn * turns;
  SegmentSet s;
  s.Reserve(2 * n);
  auto node = [&](int blade, int k) {
    const double phi = 2.0 * kPi * k / per_turn;  // wake age angle
    const double psi = 2.0 * kPi * blade / blades - phi;
    const double z = 0.3 + (hub - 0.3) * std::exp(-phi / (2.0 * kPi * 1.2));
    const double r = r_tip * (0.8 + 0.2 * std::exp(-phi) + 0.25 * phi / (2.0 * kPi));
    return Eigen::Vector3d(r * std::cos(psi), r * std::sin(psi), z);
  };
  for (int b = 0; b < blades; ++b) {
    for (int k = 0; k < per_turn * turns; ++k) {
      const double rc = 0.05 + 0.25 * k / (per_turn * turns);
      s.Push(node(b, k), node(b, k + 1), gamma, rc);
    }
  }
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d a(s.a(0, i), s.a(1, i), -s.a(2, i));
    const Eigen::Vector3d b(s.b(0, i), s.b(1, i), -s.b(2, i));
    s.Push(a, b, -s.gamma[i], s.core_radius[i]);
  }
  return s;
}

// Targets on a grid near the ground (one layer 5 mm above it) plus points
// inside vortex cores (at half a core radius from segment midpoints).
Eigen::Matrix3Xd GroundTargets(const SegmentSet& s, int grid, int in_core) {
  const double heights[] = {0.005, 0.5, 1.0, 2.0, 4.0};
  const int m = grid * grid * 5 + in_core;
  Eigen::Matrix3Xd t(3, m);
  int j = 0;
  for (double z : heights) {
    for (int ix = 0; ix < grid; ++ix) {
      for (int iy = 0; iy < grid; ++iy) {
        t.col(j++) << -40.0 + 80.0 * (ix + 0.5) / grid, -40.0 + 80.0 * (iy + 0.5) / grid, z;
      }
    }
  }
  const int n = s.size() / 2;  // only the real wake (z > 0)
  for (int q = 0; q < in_core; ++q) {
    const int i = (q * 7919) % n;
    const Eigen::Vector3d a = s.a.col(i), b = s.b.col(i);
    const Eigen::Vector3d l = (b - a).normalized();
    const Eigen::Vector3d side = l.cross(Eigen::Vector3d::UnitZ()).normalized();
    t.col(j++) = 0.5 * (a + b) + 0.5 * s.core_radius[i] * side;
  }
  return t;
}

// Random segments in a 20 m box: lengths up to 2 m, circulation in
// [-20, 20] m^2/s, cores 0.02 .. 0.2 m; and random targets in the same box.
SegmentSet RandomSegments(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SegmentSet s;
  s.Reserve(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d a(20 * u(rng), 20 * u(rng), 20 * u(rng));
    const Eigen::Vector3d d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    s.Push(a, a + 2.0 * u(rng) * d.normalized(), 40.0 * u(rng) - 20.0, 0.02 + 0.18 * u(rng));
  }
  return s;
}

Eigen::Matrix3Xd RandomPoints(int m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 20.0);
  Eigen::Matrix3Xd t(3, m);
  for (int j = 0; j < m; ++j) t.col(j) << u(rng), u(rng), u(rng);
  return t;
}


Eigen::Matrix3Xd Direct(const SegmentSet& s, CoreModel model, const Eigen::Matrix3Xd& t) {
  Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, t.cols());
  AddInducedVelocityDirect(s, model, t, v);
  return v;
}

// The promise: achieved relative L2 error <= requested, for every requested
// error of the issue (1e-3, 1e-4, 1e-6), and the tree (not the direct
// fallback) must have done the work, with far-field translations for
// requests >= far_from (Scully's slow 1 - F = r_c^2 / h^2 keeps every pair
// of this 80 m domain near at 1e-6: h > 1000 r_c).
void ExpectErrorWithin(const SegmentSet& s, CoreModel model, const Eigen::Matrix3Xd& t,
                       double far_from = 1e-6) {
  const Eigen::Matrix3Xd ref = Direct(s, model, t);
  for (double eps : {1e-3, 1e-4, 1e-6}) {
    MultipoleOptions o;
    o.relative_error = eps;
    o.auto_direct = false;  // these sizes are near the direct crossover
    MultipoleEvaluator ev(o);
    Eigen::Matrix3Xd v(3, t.cols());
    ev.Evaluate(s, model, t, v);
    EXPECT_FALSE(ev.stats().used_direct);
    // Compact configurations keep every near field on the SIMD kernels.
    EXPECT_EQ(ev.stats().wide_leaves, 0);
    if (eps >= far_from) {
      EXPECT_GT(ev.stats().m2l, 0) << "far field never used: the test would not test it";
    }
    const double err = RelativeL2(v, ref);
    EXPECT_LE(err, eps) << "requested " << eps << " order " << ev.stats().order
                        << " model " << CoreModelName(model);
    std::printf("  %-10s N %5d M %5d eps %.0e: p %2d theta %.2f err %.2e m2l %lld near %.1f%%\n",
                std::string(CoreModelName(model)).c_str(), s.size(),
                static_cast<int>(t.cols()), eps, ev.stats().order, ev.stats().theta, err,
                ev.stats().m2l,
                100.0 * ev.stats().near_interactions / (double(s.size()) * t.cols()));
  }
}

TEST(MultipoleTest, WakeLikeFiveTurnsMeetsRequestedError) {
  const SegmentSet s = WakeLike(5);
  ExpectErrorWithin(s, CoreModel::kVatistas2, GroundTargets(s, 40, 300));
}

TEST(MultipoleTest, WakeLikeTwentyTurnsMeetsRequestedError) {
  const SegmentSet s = WakeLike(20);
  ExpectErrorWithin(s, CoreModel::kVatistas2, GroundTargets(s, 30, 300));
}

TEST(MultipoleTest, WakeLikeOtherCoreModelsMeetRequestedError) {
  const SegmentSet s = WakeLike(10);
  const Eigen::Matrix3Xd t = GroundTargets(s, 25, 200);
  ExpectErrorWithin(s, CoreModel::kLambOseen, t);
  ExpectErrorWithin(s, CoreModel::kScully, t, /*far_from=*/1e-4);
}

TEST(MultipoleTest, RandomSegmentsMeetRequestedError) {
  std::mt19937_64 rng(7);
  const SegmentSet s = RandomSegments(3000, rng);
  ExpectErrorWithin(s, CoreModel::kVatistas2, RandomPoints(3000, rng));
}

TEST(MultipoleTest, ParticlesMeetRequestedError) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 20000;
  Eigen::Matrix3Xd pos(3, n), str(3, n), tgt(3, n);
  for (int i = 0; i < n; ++i) {
    pos.col(i) << 100 * u(rng), 100 * u(rng), 25 * u(rng);
    str.col(i) << 2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1;
    tgt.col(i) << 100 * u(rng), 100 * u(rng), 25 * u(rng);
  }
  Eigen::Matrix3Xd ref = Eigen::Matrix3Xd::Zero(3, n);
  AddParticleVelocityDirect(pos, str, tgt, ref);
  for (double eps : {1e-3, 1e-4, 1e-6}) {
    MultipoleOptions o;
    o.relative_error = eps;
    ParticleMultipoleEvaluator ev(o);
    Eigen::Matrix3Xd v(3, n);
    ev.Evaluate(pos, str, tgt, v);
    EXPECT_FALSE(ev.stats().used_direct);
    const double err = RelativeL2(v, ref);
    EXPECT_LE(err, eps) << "order " << ev.stats().order;
    std::printf("  particles N=M=%d eps %.0e: p %d err %.2e\n", n, eps, ev.stats().order, err);
  }
}

// The opening criterion reads the cells' true extents: two unit cubes of
// random particles (radius at most sqrt(3) / 2 about their box centres)
// 3.8 m apart satisfy (R_t + R_s) < 0.5 d (1.73 < 1.9) as wholes, so the
// root pair is one translation and no pair is summed exactly. A radius
// taken as the sphere around the children's spheres (>= 1 for a cube
// halved once) would reject the root pair (2 > 1.9) and split it.
// The field is then that one translation, at rho = 1.73 / 3.8 = 0.46: its
// error is the truncation's, ~rho^(p + 1) = 4e-3 at p = 6 (measured
// 1.6e-3), not the requested 1e-4, which the accuracy model promises for
// fields whose far part is a fraction of the whole (core/README.md).
TEST(MultipoleTest, WellSeparatedCubesInteractThroughOneTranslation) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 2000;
  Eigen::Matrix3Xd pos(3, n), str(3, n), tgt(3, n);
  for (int i = 0; i < n; ++i) {
    pos.col(i) << u(rng), u(rng), u(rng);
    str.col(i) << 2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1;
    tgt.col(i) << 3.8 + u(rng), u(rng), u(rng);
  }
  MultipoleOptions o;  // 1e-4: theta 0.5
  o.auto_direct = false;
  ParticleMultipoleEvaluator ev(o);
  Eigen::Matrix3Xd v(3, n);
  ev.Evaluate(pos, str, tgt, v);
  ASSERT_EQ(0.5, ev.stats().theta);
  EXPECT_EQ(1, ev.stats().m2l);
  EXPECT_EQ(0, ev.stats().near_interactions);
  Eigen::Matrix3Xd ref = Eigen::Matrix3Xd::Zero(3, n);
  AddParticleVelocityDirect(pos, str, tgt, ref);
  EXPECT_LE(RelativeL2(v, ref), std::pow(1.73 / 3.8, ev.stats().order + 1));
}

// The particle kernel is the singular limit of the segment kernel: a short
// segment of circulation gamma and vector l is the particle alpha = gamma l.
// At distance r >> |l| they agree to O((|l| / r)^2).
TEST(MultipoleTest, ParticleKernelIsTheShortSegmentLimit) {
  SegmentSet s;
  s.Reserve(1);
  const Eigen::Vector3d a(0.3, -0.2, 0.1), l(1e-3, 2e-3, -1.5e-3);
  s.Push(a, a + l, 5.0, 0.0);
  Eigen::Matrix3Xd pos(3, 1), str(3, 1), tgt(3, 3);
  pos.col(0) = a + 0.5 * l;
  str.col(0) = 5.0 * l;
  tgt << 2.0, -1.0, 0.5, 0.7, 3.0, -2.0, -1.0, 0.4, 1.2;
  Eigen::Matrix3Xd vp = Eigen::Matrix3Xd::Zero(3, 3);
  AddParticleVelocityDirect(pos, str, tgt, vp);
  const Eigen::Matrix3Xd vs = Direct(s, CoreModel::kSingular, tgt);
  // |l| / r ~ 2e-3, so the relative difference is ~4e-6; 1e-4 allows for it.
  EXPECT_LE(RelativeL2(vp, vs), 1e-4);
}

// Same bits for one thread and two threads, for segments and particles, in
// both single (1e-3 with the wider opening criterion, 1e-4) and double (1e-6)
// precision paths.
TEST(MultipoleTest, BitIdenticalForOneAndTwoThreads) {
  const SegmentSet s = WakeLike(10);
  const Eigen::Matrix3Xd t = GroundTargets(s, 30, 300);
  for (double eps : {1e-3, 1e-4, 1e-6}) {
    MultipoleOptions o1;
    o1.relative_error = eps;
    o1.auto_direct = false;
    MultipoleOptions o2 = o1;
    o2.parallel_for = TwoThreadFor;
    MultipoleEvaluator e1(o1), e2(o2);
    Eigen::Matrix3Xd v1(3, t.cols()), v2(3, t.cols());
    e1.Evaluate(s, CoreModel::kVatistas2, t, v1);
    e2.Evaluate(s, CoreModel::kVatistas2, t, v2);
    ASSERT_FALSE(e1.stats().used_direct);
    EXPECT_EQ(0, std::memcmp(v1.data(), v2.data(), sizeof(double) * v1.size()));
    // And run to run on the same evaluator.
    e2.Evaluate(s, CoreModel::kVatistas2, t, v2);
    EXPECT_EQ(0, std::memcmp(v1.data(), v2.data(), sizeof(double) * v1.size()));
  }
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 5000;
  Eigen::Matrix3Xd pos(3, n), str(3, n);
  for (int i = 0; i < n; ++i) {
    pos.col(i) << 10 * u(rng), 10 * u(rng), 10 * u(rng);
    str.col(i) << u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5;
  }
  MultipoleOptions o1;
  o1.auto_direct = false;
  MultipoleOptions o2 = o1;
  o2.parallel_for = TwoThreadFor;
  ParticleMultipoleEvaluator p1(o1), p2(o2);
  Eigen::Matrix3Xd v1(3, n), v2(3, n);
  p1.Evaluate(pos, str, pos, v1);
  p2.Evaluate(pos, str, pos, v2);
  EXPECT_EQ(0, std::memcmp(v1.data(), v2.data(), sizeof(double) * v1.size()));
  // The direct sums too.
  Eigen::Matrix3Xd d1 = Eigen::Matrix3Xd::Zero(3, t.cols()), d2 = d1;
  AddInducedVelocityDirectSingle(s, CoreModel::kVatistas2, t, d1, SerialFor);
  AddInducedVelocityDirectSingle(s, CoreModel::kVatistas2, t, d2, TwoThreadFor);
  EXPECT_EQ(0, std::memcmp(d1.data(), d2.data(), sizeof(double) * d1.size()));
}

TEST(MultipoleTest, TinyProblemsUseDirectSummation) {
  std::mt19937_64 rng(5);
  const SegmentSet s = RandomSegments(20, rng);
  const Eigen::Matrix3Xd t = RandomPoints(50, rng);
  MultipoleEvaluator ev;  // default: direct up to 1e7 interactions
  Eigen::Matrix3Xd v(3, t.cols());
  ev.Evaluate(s, CoreModel::kVatistas2, t, v);
  EXPECT_TRUE(ev.stats().used_direct);
  // A direct call counts all its pairs as near and no translation.
  EXPECT_EQ(ev.stats().near_interactions, 20 * 50);
  EXPECT_EQ(ev.stats().m2l, 0);
  // The single-precision direct sum: rounding ~1e-6 relative; 1e-5 bounds it.
  EXPECT_LE(RelativeL2(v, Direct(s, CoreModel::kVatistas2, t)), 1e-5);
  // The prepared path too.
  MultipoleEvaluator prepared;
  prepared.PrepareTargets(t);
  Eigen::Matrix3Xd w(3, t.cols());
  prepared.EvaluatePrepared(s, CoreModel::kVatistas2, w);
  EXPECT_TRUE(prepared.stats().used_direct);
  EXPECT_EQ(0, std::memcmp(v.data(), w.data(), sizeof(double) * v.size()));
  // Turning the switch off forces the tree even for tiny problems.
  MultipoleOptions o;
  o.auto_direct = false;
  MultipoleEvaluator tree(o);
  tree.Evaluate(s, CoreModel::kVatistas2, t, v);
  EXPECT_FALSE(tree.stats().used_direct);
  EXPECT_LE(RelativeL2(v, Direct(s, CoreModel::kVatistas2, t)), o.relative_error);
  // A direct call after a tree call replaces the tree's counters (they were
  // kept, and a frame of one tree and several small direct calls summed the
  // tree's near pairs once per call).
  MultipoleOptions mixed_options;
  mixed_options.direct_max_interactions = 20.0 * 50.0;
  MultipoleEvaluator mixed(mixed_options);
  const Eigen::Matrix3Xd many = RandomPoints(400, rng);
  Eigen::Matrix3Xd vm(3, many.cols());
  mixed.Evaluate(s, CoreModel::kVatistas2, many, vm);
  ASSERT_FALSE(mixed.stats().used_direct);
  mixed.Evaluate(s, CoreModel::kVatistas2, t, v);
  EXPECT_TRUE(mixed.stats().used_direct);
  EXPECT_EQ(mixed.stats().near_interactions, 20 * 50);
  EXPECT_EQ(mixed.stats().m2l, 0);
}

// Below the crossover (1e7 pairs) the evaluator sums directly, in single
// precision at requests >= 1e-5: it must still meet the request on the wake.
TEST(MultipoleTest, DirectFallbackMeetsRequestedError) {
  const SegmentSet s = WakeLike(5);
  const Eigen::Matrix3Xd t = GroundTargets(s, 30, 300);
  const Eigen::Matrix3Xd ref = Direct(s, CoreModel::kVatistas2, t);
  for (double eps : {1e-4, 1e-6}) {
    MultipoleOptions o;
    o.relative_error = eps;
    MultipoleEvaluator ev(o);
    Eigen::Matrix3Xd v(3, t.cols());
    ev.Evaluate(s, CoreModel::kVatistas2, t, v);
    EXPECT_TRUE(ev.stats().used_direct);
    EXPECT_LE(RelativeL2(v, ref), eps);
  }
}

// Prepared (fixed) targets give the same bits as a full Evaluate, and the
// per-step path allocates nothing after a warm-up call.
TEST(MultipoleTest, PreparedTargetsMatchAndDoNotAllocate) {
  const SegmentSet s = WakeLike(5);
  const Eigen::Matrix3Xd t = GroundTargets(s, 30, 100);
  MultipoleOptions o;
  o.auto_direct = false;
  MultipoleEvaluator full(o), prepared(o);
  Eigen::Matrix3Xd v1(3, t.cols()), v2(3, t.cols());
  full.Evaluate(s, CoreModel::kVatistas2, t, v1);
  prepared.PrepareTargets(t);
  prepared.EvaluatePrepared(s, CoreModel::kVatistas2, v2);
  EXPECT_EQ(0, std::memcmp(v1.data(), v2.data(), sizeof(double) * v1.size()));

  // Warm-up done above; a moved wake (same size) must not allocate.
  SegmentSet moved = s;
  for (int i = 0; i < moved.size(); ++i) {
    moved.a(0, i) += 0.3;
    moved.b(0, i) += 0.3;
  }
  // The interaction lists are sized by the geometry: warm up on both
  // geometries of the cycle, then a further cycle must not allocate.
  prepared.EvaluatePrepared(moved, CoreModel::kVatistas2, v2);
  full.Evaluate(moved, CoreModel::kVatistas2, t, v1);
  const long long before = g_allocations.load();
  prepared.EvaluatePrepared(s, CoreModel::kVatistas2, v2);
  full.Evaluate(s, CoreModel::kVatistas2, t, v1);
  prepared.EvaluatePrepared(moved, CoreModel::kVatistas2, v2);
  full.Evaluate(moved, CoreModel::kVatistas2, t, v1);
  const long long after = g_allocations.load();
  EXPECT_EQ(before, after) << "operator new called in the per-step path";
  EXPECT_EQ(0, std::memcmp(v1.data(), v2.data(), sizeof(double) * v1.size()));
}

// Frozen groups (the other aircraft's wakes during a site's wake steps):
// three 5-turn wakes 40 m apart are frozen once; the middle one, moved
// (its next stage), is evaluated at its own nodes and on the ground grid
// against the two others. The promise is the tree's: within the requested
// error of the direct sum over the union, with the groups' trees read, not
// rebuilt; several calls against one freeze give the bits of a fresh
// freeze; Evaluate drops the groups; the direct path sums the union in the
// order sources, then groups.
TEST(MultipoleTest, FrozenGroupsMeetRequestedErrorOfTheUnion) {
  const SegmentSet one = WakeLike(5);
  auto shifted = [&](double dx, double dz) {
    SegmentSet s = one;
    for (int i = 0; i < s.size(); ++i) {
      s.a(0, i) += dx;
      s.b(0, i) += dx;
      s.a(2, i) += s.a(2, i) > 0.0 ? dz : -dz;
      s.b(2, i) += s.b(2, i) > 0.0 ? dz : -dz;
    }
    return s;
  };
  const SegmentSet left = shifted(-40.0, 0.0), middle = shifted(0.0, 0.0), right = shifted(40.0, 0.0);
  SegmentSet all;
  all.Reserve(3 * one.size());
  for (const SegmentSet* g : {&left, &middle, &right}) {
    for (int i = 0; i < g->size(); ++i) all.Push(g->a.col(i), g->b.col(i), g->gamma[i], g->core_radius[i]);
  }
  const std::vector<int> offsets = {0, one.size(), 2 * one.size(), 3 * one.size()};
  const Eigen::Matrix3Xd ground = GroundTargets(one, 20, 0);
  auto union_of = [&](const SegmentSet& own) {
    SegmentSet u;
    u.Reserve(3 * one.size());
    for (const SegmentSet* g : {&own, &left, &right}) {
      for (int i = 0; i < g->size(); ++i) u.Push(g->a.col(i), g->b.col(i), g->gamma[i], g->core_radius[i]);
    }
    return u;
  };
  for (double eps : {1e-3, 1e-4}) {
    MultipoleOptions o;
    o.relative_error = eps;
    o.auto_direct = false;
    MultipoleEvaluator ev(o), fresh(o);
    ev.SetFrozenSources(all, offsets, CoreModel::kVatistas2);
    Eigen::Matrix3Xd v1, v2;
    for (double dz : {0.05, -0.1}) {  // two stages of the middle wake against one freeze
      const SegmentSet own = shifted(0.0, dz);
      Eigen::Matrix3Xd t(3, own.size() / 2 + ground.cols());
      for (int i = 0; i < own.size() / 2; ++i) t.col(i) = own.a.col(i);
      t.rightCols(ground.cols()) = ground;
      v1.resize(3, t.cols());
      ev.EvaluateWithFrozen(own, CoreModel::kVatistas2, 1, t, v1);
      EXPECT_FALSE(ev.stats().used_direct);
      EXPECT_EQ(ev.stats().tree_sources, own.size()) << "only its own sources' tree is built";
      EXPECT_EQ(ev.stats().frozen_sources, 2 * one.size()) << "both other groups, not its own";
      const double err = RelativeL2(v1, Direct(union_of(own), CoreModel::kVatistas2, t));
      EXPECT_LE(err, eps) << "requested " << eps;
      std::printf("  frozen groups eps %.0e dz %+.2f: err %.2e m2l %lld near %lld\n", eps, dz, err,
                  ev.stats().m2l, ev.stats().near_interactions);
      fresh.SetFrozenSources(all, offsets, CoreModel::kVatistas2);
      v2.resize(3, t.cols());
      fresh.EvaluateWithFrozen(own, CoreModel::kVatistas2, 1, t, v2);
      EXPECT_EQ(0, std::memcmp(v1.data(), v2.data(), sizeof(double) * v1.size()))
          << "a later call against one freeze gives the bits of a fresh freeze";
    }
    // Evaluate drops the groups: the bits of an evaluator that never had them.
    MultipoleEvaluator plain(o);
    v1.resize(3, ground.cols());
    v2.resize(3, ground.cols());
    ev.Evaluate(middle, CoreModel::kVatistas2, ground, v1);
    plain.Evaluate(middle, CoreModel::kVatistas2, ground, v2);
    EXPECT_EQ(ev.stats().frozen_sources, 0);
    EXPECT_EQ(0, std::memcmp(v1.data(), v2.data(), sizeof(double) * v1.size()));
  }
  // Freezing again replaces the groups (the source tree does not grow), and
  // after a warm-up a freeze and an evaluation do not allocate.
  {
    MultipoleOptions o;
    o.auto_direct = false;
    MultipoleEvaluator ev(o);
    Eigen::Matrix3Xd v(3, ground.cols());
    int cells = 0;
    long long before = 0;
    for (int round = 0; round < 3; ++round) {
      if (round == 2) before = g_allocations.load();
      ev.SetFrozenSources(all, offsets, CoreModel::kVatistas2);
      ev.EvaluateWithFrozen(middle, CoreModel::kVatistas2, 1, ground, v);
      if (round == 0) cells = ev.stats().source_cells;
      EXPECT_EQ(ev.stats().source_cells, cells) << "round " << round;
    }
    EXPECT_EQ(before, g_allocations.load()) << "operator new called in the per-frame path";
  }
  // A few targets take the direct sum of the union, in the order sources
  // then groups: the bits of Evaluate on that union.
  MultipoleEvaluator ev, plain;
  ev.SetFrozenSources(all, offsets, CoreModel::kVatistas2);
  const Eigen::Matrix3Xd t = ground.leftCols(4);
  Eigen::Matrix3Xd v1(3, 4), v2(3, 4);
  ev.EvaluateWithFrozen(middle, CoreModel::kVatistas2, 1, t, v1);
  EXPECT_TRUE(ev.stats().used_direct);
  plain.Evaluate(union_of(middle), CoreModel::kVatistas2, t, v2);
  EXPECT_EQ(0, std::memcmp(v1.data(), v2.data(), sizeof(double) * v1.size()));
}

// A blown-up source (NaN) is left out and counted instead of turning every
// velocity into NaN or breaking the tree; a NaN target gets NaN only there.
TEST(MultipoleTest, NonFiniteInputsAreContained) {
  SegmentSet s = WakeLike(5);
  const Eigen::Matrix3Xd t = GroundTargets(s, 20, 0);
  SegmentSet bad = s;
  bad.a(0, 17) = std::numeric_limits<double>::quiet_NaN();
  bad.gamma[40] = std::numeric_limits<double>::infinity();
  // The reference without those two segments.
  SegmentSet without;
  without.Reserve(s.size());
  for (int i = 0; i < s.size(); ++i) {
    if (i != 17 && i != 40) without.Push(s.a.col(i), s.b.col(i), s.gamma[i], s.core_radius[i]);
  }
  const Eigen::Matrix3Xd ref = Direct(without, CoreModel::kVatistas2, t);
  Eigen::Matrix3Xd t_bad = GroundTargets(s, 20, 0);
  t_bad.col(5) = Eigen::Vector3d(1.0, 2.0, std::numeric_limits<double>::quiet_NaN());
  for (bool tree : {true, false}) {
    MultipoleOptions o;
    o.auto_direct = !tree;
    MultipoleEvaluator ev(o);
    Eigen::Matrix3Xd v(3, t.cols());
    ev.Evaluate(bad, CoreModel::kVatistas2, t_bad, v);
    EXPECT_EQ(ev.stats().used_direct, !tree);
    EXPECT_TRUE(std::isnan(v(0, 5)));
    v.col(5) = ref.col(5);
    EXPECT_TRUE(v.allFinite());
    EXPECT_LE(RelativeL2(v, ref), o.relative_error);
    if (tree) {
      EXPECT_EQ(ev.stats().nonfinite_sources, 2);
      EXPECT_EQ(ev.stats().nonfinite_targets, 1);
    }
  }
}

// Cutting long segments into pieces on their lines (piece_length_leaf_radii)
// keeps the promise: the 20-turn wake's outer segments (up to ~15 m) exceed
// 1.5 median leaf radii (8.4 m), so many are cut, and at 0.25 (1.4 m) nearly
// all are; the field grid near the ground,
// the points inside cores and the wake's own nodes (targets on the lines of
// the pieces: the self-induction case) all stay within the request. 5e-5
// and 1e-5 bracket the core line check's threshold (on below 5e-5; at 1e-5
// without it the cut wake erred 1.0e-5).
TEST(MultipoleTest, SegmentsCutIntoPiecesMeetRequestedError) {
  const SegmentSet s = WakeLike(20);
  Eigen::Matrix3Xd t = GroundTargets(s, 30, 300);
  const int field = static_cast<int>(t.cols());
  const int nodes = s.size() / 2;
  t.conservativeResize(3, field + nodes);
  for (int i = 0; i < nodes; ++i) t.col(field + i) = s.a.col(i);
  const Eigen::Matrix3Xd ref = Direct(s, CoreModel::kVatistas2, t);
  for (double radii : {0.25, 1.5}) for (double eps : {1e-3, 1e-4, 5e-5, 1e-5, 1e-6}) {
    MultipoleOptions o;
    o.relative_error = eps;
    o.auto_direct = false;
    o.piece_length_leaf_radii = radii;
    MultipoleEvaluator ev(o);
    Eigen::Matrix3Xd v(3, t.cols());
    ev.Evaluate(s, CoreModel::kVatistas2, t, v);
    EXPECT_GT(ev.stats().tree_sources, s.size()) << "nothing was cut: the test would not test it";
    EXPECT_GT(ev.stats().piece_length_m, 0.0);
    EXPECT_GT(ev.stats().m2l, 0);
    const double err = RelativeL2(v, ref);
    EXPECT_LE(err, eps) << "requested " << eps;
    // The nodes alone (the wake's self-induction) too.
    EXPECT_LE(RelativeL2(v.rightCols(nodes), ref.rightCols(nodes)), eps) << "requested " << eps;
    std::printf("  cut at %.2f m: %d -> %d sources, eps %.0e err %.2e near %.1f%%\n",
                ev.stats().piece_length_m, s.size(), ev.stats().tree_sources, eps, err,
                100.0 * ev.stats().near_interactions / (double(s.size()) * t.cols()));
  }
}

// With pieces: bit-identical for one and two threads, and no allocation
// after the warm-up on both geometries of a cycle. (1.0 median leaf radii:
// the 10-turn wake's longest segments, ~8.5 m, must exceed the cut length.)
TEST(MultipoleTest, PiecesAreDeterministicAndDoNotAllocate) {
  const SegmentSet s = WakeLike(10);
  const Eigen::Matrix3Xd t = GroundTargets(s, 30, 100);
  MultipoleOptions o1;
  o1.auto_direct = false;
  o1.piece_length_leaf_radii = 1.0;
  MultipoleOptions o2 = o1;
  o2.parallel_for = TwoThreadFor;
  MultipoleEvaluator e1(o1), e2(o2);
  e1.PrepareTargets(t);
  e2.PrepareTargets(t);
  Eigen::Matrix3Xd v1(3, t.cols()), v2(3, t.cols());
  e1.EvaluatePrepared(s, CoreModel::kVatistas2, v1);
  e2.EvaluatePrepared(s, CoreModel::kVatistas2, v2);
  ASSERT_GT(e1.stats().tree_sources, s.size());
  EXPECT_EQ(0, std::memcmp(v1.data(), v2.data(), sizeof(double) * v1.size()));
  SegmentSet moved = s;
  for (int i = 0; i < moved.size(); ++i) {
    moved.a(1, i) += 0.4;
    moved.b(1, i) += 0.4;
  }
  e1.EvaluatePrepared(moved, CoreModel::kVatistas2, v1);
  const long long before = g_allocations.load();
  e1.EvaluatePrepared(s, CoreModel::kVatistas2, v1);
  e1.EvaluatePrepared(moved, CoreModel::kVatistas2, v1);
  const long long after = g_allocations.load();
  EXPECT_EQ(before, after) << "operator new called in the per-step path";
}

// The translations run in SIMD blocks of eight (M2L pairs of any target
// cell of a chunk, M2M and L2L level by level): deep trees of one item per
// leaf, many partly filled blocks, and very unequal leaves must keep the
// promise (small leaves get higher orders and the core line check: without
// them 1 item per leaf gave 4.6e-4 at 1e-4), and the same bits on two
// threads.
TEST(MultipoleTest, ExtremeLeafSizesMeetRequestedError) {
  std::mt19937_64 rng(13);
  const SegmentSet s = RandomSegments(600, rng);
  const Eigen::Matrix3Xd t = RandomPoints(700, rng);
  const Eigen::Matrix3Xd ref = Direct(s, CoreModel::kVatistas2, t);
  const int sizes[][2] = {{1, 1}, {2, 2}, {3, 5}, {8, 8}, {2, 40}, {40, 3}};
  for (const auto& leaf : sizes) {
    for (double eps : {1e-3, 1e-4, 1e-6}) {
      MultipoleOptions o;
      o.relative_error = eps;
      o.auto_direct = false;
      o.source_leaf_size = leaf[0];
      o.target_leaf_size = leaf[1];
      MultipoleOptions o2 = o;
      o2.parallel_for = TwoThreadFor;
      MultipoleEvaluator ev(o), ev2(o2);
      Eigen::Matrix3Xd v(3, t.cols()), v2(3, t.cols());
      ev.Evaluate(s, CoreModel::kVatistas2, t, v);
      ev2.Evaluate(s, CoreModel::kVatistas2, t, v2);
      EXPECT_GT(ev.stats().m2l, 0) << "far field never used: the test would not test it";
      const double err = RelativeL2(v, ref);
      EXPECT_LE(err, eps) << "leaves " << leaf[0] << " / " << leaf[1] << " requested " << eps;
      EXPECT_EQ(0, std::memcmp(v.data(), v2.data(), sizeof(double) * v.size()));
      std::printf("  leaves %3d / %3d eps %.0e: p %2d err %.2e m2l %lld\n", leaf[0], leaf[1], eps,
                  ev.stats().order, err, ev.stats().m2l);
    }
  }
}

// The opening criterion widens (theta 0.5 -> 0.6, one order more) only where
// the error model allows it and it pays: at 1e-3 with leaves of >= 16 items.
// The error tests above run at 1e-3 with the default leaves, so they check
// the wide criterion's promise; this test keeps them from silently testing
// only theta = 0.5. Near pairs must fall with the wider criterion (same
// request, so the same core gap): near pairs scale like theta^-2.3 on wake
// geometries, 0.66 of theta = 0.5's at 0.6, so < 0.9 leaves room for the
// core gap's floor.
TEST(MultipoleTest, OpeningCriterionWidensOnlyWhereItPays) {
  const SegmentSet s = WakeLike(5);
  const Eigen::Matrix3Xd t = GroundTargets(s, 40, 300);
  auto run = [&](double eps, int order, int leaf) {
    MultipoleOptions o;
    o.relative_error = eps;
    o.order = order;
    o.auto_direct = false;
    o.source_leaf_size = leaf;
    o.target_leaf_size = leaf;
    MultipoleEvaluator ev(o);
    Eigen::Matrix3Xd v(3, t.cols());
    ev.Evaluate(s, CoreModel::kVatistas2, t, v);
    return ev.stats();
  };
  const MultipoleStats wide = run(1e-3, 0, 32);
  EXPECT_GT(wide.theta, 0.5);
  // The same order forced keeps the base criterion (order overrides are for
  // convergence studies at theta = 0.5).
  const MultipoleStats base = run(1e-3, wide.order, 32);
  EXPECT_EQ(0.5, base.theta);
  EXPECT_LT(wide.near_interactions, 0.9 * base.near_interactions);
  EXPECT_EQ(0.5, run(1e-4, 0, 32).theta);
  EXPECT_EQ(0.5, run(1e-6, 0, 32).theta);
  EXPECT_EQ(0.5, run(1e-3, 0, 4).theta);  // small leaves
}

TEST(MultipoleTest, BadOptionsGetAClearMessage) {
  // Returns the message of a failed Create (a Create that succeeds fails the test).
  auto error_of = [](const auto& created) {
    EXPECT_FALSE(created.ok());
    return created.message();
  };
  std::string error;
  MultipoleOptions o;
  o.relative_error = 0.0;
  error = error_of(MultipoleEvaluator::Create(o));
  EXPECT_NE(std::string::npos, error.find("relative_error")) << error;
  o = MultipoleOptions();
  o.source_leaf_size = 0;
  error = error_of(ParticleMultipoleEvaluator::Create(o));
  EXPECT_NE(std::string::npos, error.find("source_leaf_size")) << error;
  o = MultipoleOptions();
  o.order = 99;
  error = error_of(MultipoleEvaluator::Create(o));
  EXPECT_NE(std::string::npos, error.find("order")) << error;
  for (double bad : {-1.0, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    o = MultipoleOptions();
    o.piece_length_leaf_radii = bad;
    error = error_of(MultipoleEvaluator::Create(o));
    EXPECT_NE(std::string::npos, error.find("piece_length_leaf_radii")) << error;
  }
  EXPECT_TRUE(MultipoleEvaluator::Create(MultipoleOptions()).ok());
}

// The expansion converges: with the order forced, the error falls with p
// (a check of the translation operators independent of the error model).
TEST(MultipoleTest, ErrorFallsWithOrder) {
  std::mt19937_64 rng(9);
  const SegmentSet s = RandomSegments(2000, rng);
  const Eigen::Matrix3Xd t = RandomPoints(2000, rng);
  const Eigen::Matrix3Xd ref = Direct(s, CoreModel::kVatistas2, t);
  double previous = 1.0;
  for (int p : {2, 4, 6, 8}) {
    MultipoleOptions o;
    o.relative_error = 1e-7;  // double near field, so only the expansion errs
    o.order = p;
    o.auto_direct = false;
    MultipoleEvaluator ev(o);
    Eigen::Matrix3Xd v(3, t.cols());
    ev.Evaluate(s, CoreModel::kVatistas2, t, v);
    const double err = RelativeL2(v, ref);
    // Each two orders must gain at least a factor 2 (theta^2 = 0.25 predicts 4).
    EXPECT_LT(err, 0.5 * previous) << "p " << p;
    previous = err;
  }
}

}  // namespace
}  // namespace rw::core
