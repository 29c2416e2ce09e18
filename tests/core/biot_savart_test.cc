// Tests of the Biot-Savart segment kernel (core/src/biot_savart.cc) and the
// vectorized direct sums: analytic finite and infinite line vortices, the
// peak swirl of each core model, the batch kernels against the scalar
// reference, and bitwise independence from the ParallelFor.
#include "rw/core/biot_savart.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <thread>

#include "rw/core/induced_velocity.h"
#include "rw/core/fmm_reference.h"
#include "support/test_parallel.h"

namespace rw::core {
namespace {

constexpr double kPi = std::numbers::pi;
// Two threads sharing a chunk counter.
const ParallelFor TwoThreadFor = test::ThreadedFor(2);


// Runs the chunks in reverse order on the calling thread.
void ReverseFor(int count, const std::function<void(int)>& body) {
  for (int i = count - 1; i >= 0; --i) body(i);
}

// Swirl speed of a 2 L long segment on the z axis, centred at the origin,
// at (h, 0, 0).
double Swirl(double half_length, double h, double gamma, double rc, CoreModel model) {
  const Eigen::Vector3d v = SegmentVelocity(Eigen::Vector3d(0, 0, -half_length),
                                            Eigen::Vector3d(0, 0, half_length), gamma, rc,
                                            model, Eigen::Vector3d(h, 0, 0));
  return v.y();
}

TEST(BiotSavartTest, FiniteSegmentMatchesAnalyticFormula) {
  // On the perpendicular bisector: v = gamma / (4 pi h) 2 L / sqrt(L^2 + h^2)
  // (the angle form of Biot-Savart); only rounding differs. The scalar
  // reference form cancels in |r1||r2| + r1.r2 beside the segment, losing
  // ~1e-16 (L / h)^2; the batch kernel's form does not (1e-14 flat).
  const double gamma = 22.0, half = 1.3;
  for (double h : {0.01, 0.5, 2.0, 40.0}) {
    const double exact = gamma / (4.0 * kPi * h) * 2.0 * half / std::hypot(half, h);
    const double tol = 1e-14 * (1.0 + std::pow(half / h, 2));
    EXPECT_NEAR(Swirl(half, h, gamma, 0.0, CoreModel::kSingular), exact, tol * exact) << h;
    SegmentSet s;
    s.Reserve(1);
    s.Push(Eigen::Vector3d(0, 0, -half), Eigen::Vector3d(0, 0, half), gamma, 0.0);
    Eigen::Matrix3Xd t(3, 1), v = Eigen::Matrix3Xd::Zero(3, 1);
    t << h, 0, 0;
    AddInducedVelocityDirect(s, CoreModel::kSingular, t, v);
    EXPECT_NEAR(v(1, 0), exact, 1e-14 * exact) << h;
  }
  // Off the bisector (point beside an end): cos a1 - cos a2 form.
  const Eigen::Vector3d a(0, 0, 0), b(0, 0, 2), p(0.7, 0, 2.5);
  const double h = 0.7;
  const double cos1 = 2.5 / std::hypot(h, 2.5), cos2 = 0.5 / std::hypot(h, 0.5);
  const double exact = gamma / (4.0 * kPi * h) * (cos1 - cos2);
  EXPECT_NEAR(SegmentVelocity(a, b, gamma, 0.0, CoreModel::kSingular, p).y(), exact,
              1e-13 * std::abs(exact));
}

TEST(BiotSavartTest, LongLineIsThe2DVortex) {
  // A 2 km line at h <= 2 m: the finite length changes Gamma / (2 pi h) by
  // (h / L)^2 / 2 <= 2e-6 and Vatistas by r_c^4 / (2 h^4) <= 3e-5 at
  // h >= 10 r_c; 1e-4 bounds both.
  const double gamma = 22.0, rc = 0.05;
  for (double h : {0.5, 1.0, 2.0}) {
    const double exact = gamma / (2.0 * kPi * h);
    EXPECT_NEAR(Swirl(1000.0, h, gamma, 0.0, CoreModel::kSingular), exact, 1e-5 * exact);
    EXPECT_NEAR(Swirl(1000.0, h, gamma, rc, CoreModel::kVatistas2), exact, 1e-4 * exact);
  }
  // Right-hand rule: +z vortex, point on +x: velocity along +y.
  EXPECT_GT(Swirl(1000.0, 1.0, gamma, 0.0, CoreModel::kSingular), 0.0);
}

TEST(BiotSavartTest, PeakSwirlAtCoreRadiusMatchesCoreModels) {
  // PHYSICS.md: peak swirl at h = r_c in units of Gamma / (2 pi r_c):
  // Vatistas n = 2 0.7071, Scully 0.5, Lamb-Oseen 0.7153. The 2 km line adds
  // (r_c / L)^2 / 2 ~ 1e-8; the quoted 4 digits allow 1e-4.
  const double gamma = 22.0, rc = 0.2;
  const struct {
    CoreModel model;
    double peak;
  } cases[] = {{CoreModel::kVatistas2, 0.7071}, {CoreModel::kScully, 0.5},
               {CoreModel::kLambOseen, 0.7153}};
  for (const auto& c : cases) {
    const double unit = gamma / (2.0 * kPi * rc);
    const double at_rc = Swirl(1000.0, rc, gamma, rc, c.model) / unit;
    EXPECT_NEAR(at_rc, c.peak, 1e-4) << CoreModelName(c.model);
    // And it is the peak: smaller 5% inside and outside.
    EXPECT_LT(Swirl(1000.0, 0.95 * rc, gamma, rc, c.model) / unit, at_rc);
    EXPECT_LT(Swirl(1000.0, 1.05 * rc, gamma, rc, c.model) / unit, at_rc);
  }
}

TEST(BiotSavartTest, AxisAndDegenerateSegmentsGiveZero) {
  const Eigen::Vector3d a(0, 0, 0), b(0, 0, 1);
  for (CoreModel m : {CoreModel::kVatistas2, CoreModel::kScully, CoreModel::kLambOseen,
                      CoreModel::kSingular}) {
    EXPECT_EQ(SegmentVelocity(a, b, 5.0, 0.1, m, Eigen::Vector3d(0, 0, 0.5)).norm(), 0.0);
    EXPECT_EQ(SegmentVelocity(a, b, 5.0, 0.1, m, Eigen::Vector3d(0, 0, 3.0)).norm(), 0.0);
    EXPECT_EQ(SegmentVelocity(a, a, 5.0, 0.1, m, Eigen::Vector3d(1, 0, 0)).norm(), 0.0);
  }
  // The batch kernels too (no NaN from 0/0), double and single.
  SegmentSet s;
  s.Reserve(2);
  s.Push(a, b, 5.0, 0.1);
  s.Push(a, a, 5.0, 0.1);
  Eigen::Matrix3Xd t(3, 3);
  t << 0, 0, 0, 0, 0, 0, 0.5, 3.0, 0.0;
  Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, 3), w = v;
  AddInducedVelocityDirect(s, CoreModel::kVatistas2, t, v);
  AddInducedVelocityDirectSingle(s, CoreModel::kVatistas2, t, w);
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(v.data()[i], 0.0);
    EXPECT_EQ(w.data()[i], 0.0);
  }
}

// Regression: a wake marker is the end point of its segments; at the end
// point of a long (45 m) segment the float kernel once returned NaN (|r2| = 0
// while the rounded l x r1 was not). Markers on the line get the on-axis
// value 0 from their own segments, like the scalar reference.
TEST(BiotSavartTest, EndPointsOfLongSegmentsAreFinite) {
  SegmentSet s;
  s.Reserve(3);
  const Eigen::Vector3d a(3.1, 4.3, 7.62), b(30.7, 40.9, 0.31), c(31.9, 41.2, 0.29);
  s.Push(a, b, 22.0, 0.05);
  s.Push(b, c, 22.0, 0.05);
  s.Push(Eigen::Vector3d(-5, 2, 3), Eigen::Vector3d(-4, 3, 3), 22.0, 0.05);
  Eigen::Matrix3Xd t(3, 3);
  t.col(0) = a;
  t.col(1) = b;
  t.col(2) = c;
  Eigen::Matrix3Xd ref = Eigen::Matrix3Xd::Zero(3, 3);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      ref.col(j) += SegmentVelocity(s.a.col(i), s.b.col(i), s.gamma[i], s.core_radius[i],
                                    CoreModel::kVatistas2, t.col(j));
    }
  }
  Eigen::Matrix3Xd vd = Eigen::Matrix3Xd::Zero(3, 3), vf = vd;
  AddInducedVelocityDirect(s, CoreModel::kVatistas2, t, vd);
  AddInducedVelocityDirectSingle(s, CoreModel::kVatistas2, t, vf);
  for (int k = 0; k < 9; ++k) {
    ASSERT_TRUE(std::isfinite(vd.data()[k]) && std::isfinite(vf.data()[k])) << k;
    // Double: rounding only. Float: positions rounded to ~1e-6 m (6e-8 of
    // the 18 m half-extent) seen from 1.2 m beyond the long segment's end,
    // where the velocity (0.5 m/s) turns fast with position: ~4e-6 relative;
    // 1e-5 of 0.5 m/s bounds it.
    EXPECT_NEAR(vd.data()[k], ref.data()[k], 1e-12);
    EXPECT_NEAR(vf.data()[k], ref.data()[k], 5e-6);
  }
}

// Random segments and points, some inside cores, for the batch kernels.
struct Batch {
  SegmentSet s;
  Eigen::Matrix3Xd t;
};

Batch MakeBatch(int n, int m, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Batch b;
  b.s.Reserve(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d a(10 * u(rng), 10 * u(rng), 10 * u(rng));
    const Eigen::Vector3d d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    // Cores 0.02 .. 0.3 m: the range of tip vortices (WakeParams minimum 0.02 m).
    b.s.Push(a, a + 1.5 * d, 40 * u(rng) - 20, 0.02 + 0.28 * u(rng));
  }
  b.t.resize(3, m);
  for (int j = 0; j < m; ++j) {
    if (j % 5 == 0) {
      // Inside the core of segment j: h = 0.01 .. 0.5 r_c from its midpoint.
      const int i = j % n;
      const Eigen::Vector3d mid = 0.5 * (b.s.a.col(i) + b.s.b.col(i));
      const Eigen::Vector3d l = b.s.b.col(i) - b.s.a.col(i);
      const Eigen::Vector3d side = Eigen::Vector3d(l.y(), -l.x(), 0).normalized();
      b.t.col(j) = mid + (0.01 + 0.49 * u(rng)) * b.s.core_radius[i] * side;
    } else {
      b.t.col(j) << 10 * u(rng), 10 * u(rng), 10 * u(rng);
    }
  }
  return b;
}

// The segment kernel in long double (64-bit mantissa), naive form: its
// cancellation beside a segment costs ~5e-20 (L / h)^2 < 1e-14 here, so it
// is a reference for the double kernels.
Eigen::Vector3d SegmentVelocityLong(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    double gamma, double rc, CoreModel model,
                                    const Eigen::Vector3d& p) {
  using L = long double;
  const L r1[3] = {L(p.x()) - L(a.x()), L(p.y()) - L(a.y()), L(p.z()) - L(a.z())};
  const L r2[3] = {L(p.x()) - L(b.x()), L(p.y()) - L(b.y()), L(p.z()) - L(b.z())};
  const L c[3] = {r1[1] * r2[2] - r1[2] * r2[1], r1[2] * r2[0] - r1[0] * r2[2],
                  r1[0] * r2[1] - r1[1] * r2[0]};
  const L n1 = std::sqrt(r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2]);
  const L n2 = std::sqrt(r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2]);
  const L dot = r1[0] * r2[0] + r1[1] * r2[1] + r1[2] * r2[2];
  const L l2 = std::pow(L(b.x()) - L(a.x()), 2) + std::pow(L(b.y()) - L(a.y()), 2) +
               std::pow(L(b.z()) - L(a.z()), 2);
  const L c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  const L h2 = c2 / l2, rc2 = L(rc) * L(rc);
  L f = 1;
  if (model == CoreModel::kVatistas2) f = h2 / std::sqrt(rc2 * rc2 + h2 * h2);
  if (model == CoreModel::kScully) f = h2 / (rc2 + h2);
  if (model == CoreModel::kLambOseen) f = 1 - std::exp(-L(kOseenAlpha) * h2 / rc2);
  const L k = L(gamma) / (4 * std::numbers::pi_v<L>) * (n1 + n2) / (n1 * n2 * (n1 * n2 + dot)) * f;
  return Eigen::Vector3d(double(k * c[0]), double(k * c[1]), double(k * c[2]));
}

TEST(BiotSavartTest, BatchKernelsMatchLongDoubleReference) {
  const Batch b = MakeBatch(300, 1000, 1);
  for (CoreModel m : {CoreModel::kVatistas2, CoreModel::kScully, CoreModel::kLambOseen,
                      CoreModel::kSingular}) {
    Eigen::Matrix3Xd ref = Eigen::Matrix3Xd::Zero(3, b.t.cols());
    for (int j = 0; j < b.t.cols(); ++j) {
      for (int i = 0; i < b.s.size(); ++i) {
        ref.col(j) += SegmentVelocityLong(b.s.a.col(i), b.s.b.col(i), b.s.gamma[i],
                                          b.s.core_radius[i], m, b.t.col(j));
      }
    }
    Eigen::Matrix3Xd vd = Eigen::Matrix3Xd::Zero(3, b.t.cols()), vf = vd;
    AddInducedVelocityDirect(b.s, m, b.t, vd);
    AddInducedVelocityDirectSingle(b.s, m, b.t, vf);
    double e2d = 0, e2f = 0, r2 = 0;
    for (int k = 0; k < ref.size(); ++k) {
      e2d += std::pow(vd.data()[k] - ref.data()[k], 2);
      e2f += std::pow(vf.data()[k] - ref.data()[k], 2);
      r2 += std::pow(ref.data()[k], 2);
    }
    // Double, cancellation-free form: a few ulps per term, summed over 300
    // segments (~1e-14); 1e-13 bounds it.
    EXPECT_LT(std::sqrt(e2d / r2), 1e-13) << CoreModelName(m);
    // Single: positions rounded to ~3e-7 m (6e-8 of the 5 m half-box) against
    // the points inside cores, whose velocity peaks at h ~ r_c / 3 >= 7e-3 m:
    // ~4e-5 there, less in the L2 over all points; 5e-5 bounds it.
    EXPECT_LT(std::sqrt(e2f / r2), 5e-5) << CoreModelName(m);
  }
}

TEST(BiotSavartTest, DirectSumIndependentOfParallelFor) {
  const Batch b = MakeBatch(200, 3000, 2);  // 12 chunks of 256 targets
  for (bool single : {false, true}) {
    Eigen::Matrix3Xd v1 = Eigen::Matrix3Xd::Zero(3, b.t.cols()), v2 = v1, v3 = v1;
    auto run = [&](Eigen::Matrix3Xd& v, const ParallelFor& pf) {
      if (single) {
        AddInducedVelocityDirectSingle(b.s, CoreModel::kVatistas2, b.t, v, pf);
      } else {
        AddInducedVelocityDirect(b.s, CoreModel::kVatistas2, b.t, v, pf);
      }
    };
    run(v1, SerialFor);
    run(v2, TwoThreadFor);
    run(v3, ReverseFor);
    EXPECT_EQ(0, std::memcmp(v1.data(), v2.data(), sizeof(double) * v1.size()));
    EXPECT_EQ(0, std::memcmp(v1.data(), v3.data(), sizeof(double) * v1.size()));
  }
  // DirectEvaluator overwrites (does not add).
  DirectEvaluator ev(TwoThreadFor);
  Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Constant(3, b.t.cols(), 7.0);
  Eigen::Matrix3Xd ref = Eigen::Matrix3Xd::Zero(3, b.t.cols());
  ev.Evaluate(b.s, CoreModel::kVatistas2, b.t, v);
  AddInducedVelocityDirect(b.s, CoreModel::kVatistas2, b.t, ref);
  EXPECT_EQ(0, std::memcmp(v.data(), ref.data(), sizeof(double) * v.size()));
}

}  // namespace
}  // namespace rw::core
