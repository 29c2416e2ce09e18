// Tests that far points do not change the others (issue 11): compact random
// vortex segments with cores and compact random targets, plus outlier
// targets (or sources) from 1e3 to 1e300 m away, through the multipole tree,
// the prepared-target path and the direct sums. The compact targets must
// stay within the requested relative L2 error of the direct sum and of the
// run without the outliers; the outliers must get finite velocities within
// the requested error of a long-double reference (the direct sum in double
// itself overflows there: |r|^4 > DBL_MAX beyond 1e77 m).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "rw/core/biot_savart.h"
#include "rw/core/multipole.h"
#include "support/norms.h"

namespace rw::core {
namespace {

using test::RelativeL2;

// The outlier distances of the issue (m).
const double kFar[] = {1e3, 1e6, 1e9, 1e12, 1e15, 1e20, 1e100, 1e300};

// Compact sources like a piece of wake: 600 random segments in a 20 m box,
// lengths up to 2 m, circulation in [-20, 20] m^2/s, cores 0.02 .. 0.2 m;
// n of them, with room for `room` more (SegmentSet::Push requires it).
SegmentSet CompactSegments(std::mt19937_64& rng, int n = 600, int room = 0) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SegmentSet s;
  s.Reserve(n + room);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d a(20 * u(rng), 20 * u(rng), 20 * u(rng));
    const Eigen::Vector3d d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    s.Push(a, a + 2.0 * u(rng) * d.normalized(), 40.0 * u(rng) - 20.0, 0.02 + 0.18 * u(rng));
  }
  return s;
}

Eigen::Matrix3Xd CompactPoints(std::mt19937_64& rng, int m) {
  std::uniform_real_distribution<double> u(0.0, 20.0);
  Eigen::Matrix3Xd t(3, m);
  for (int j = 0; j < m; ++j) t.col(j) << u(rng), u(rng), u(rng);
  return t;
}

// A point at distance r (m) from the box centre (10, 10, 10) in a random
// direction (sign included).
Eigen::Vector3d FarPoint(std::mt19937_64& rng, double r) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Vector3d d(g(rng), g(rng), g(rng));
  d.normalize();
  // 10 m is below the rounding of r >= 1e17: the offset then vanishes.
  return Eigen::Vector3d(10, 10, 10) + r * d;
}

// The velocity (m/s) at x of every segment in long double (64-bit mantissa,
// exponent to 1e4932: no overflow for |r| <= 1e300), the cancellation-free
// form of the kernel with the Vatistas n = 2 core.
Eigen::Vector3d ReferenceVelocity(const SegmentSet& s, const Eigen::Vector3d& x) {
  using LD = long double;
  LD u[3] = {0, 0, 0};
  for (int i = 0; i < s.size(); ++i) {
    LD r1[3], l[3], r2[3];
    for (int c = 0; c < 3; ++c) {
      r1[c] = static_cast<LD>(x[c]) - static_cast<LD>(s.a(c, i));
      l[c] = static_cast<LD>(s.b(c, i)) - static_cast<LD>(s.a(c, i));
      r2[c] = r1[c] - l[c];
    }
    const LD cr[3] = {l[1] * r1[2] - l[2] * r1[1], l[2] * r1[0] - l[0] * r1[2],
                      l[0] * r1[1] - l[1] * r1[0]};  // l x r1 = r1 x r2
    const LD c2 = cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2];
    const LD l2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
    const LD n1 = std::sqrt(r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2]);
    const LD n2 = std::sqrt(r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2]);
    const LD dot = r1[0] * r2[0] + r1[1] * r2[1] + r1[2] * r2[2];
    if (c2 <= 0 || l2 <= 0) continue;
    const LD den = dot >= 0 ? n1 * n2 * (n1 * n2 + dot) : n1 * n2 * c2 / (n1 * n2 - dot);
    const LD h2 = c2 / l2, rc = static_cast<LD>(s.core_radius[i]);
    const LD f = h2 / std::sqrt(h2 * h2 + rc * rc * rc * rc);
    const LD k = static_cast<LD>(s.gamma[i]) / (4 * 3.14159265358979323846264338L) * (n1 + n2) /
                 den * f;
    for (int c = 0; c < 3; ++c) u[c] += k * cr[c];
  }
  return Eigen::Vector3d(static_cast<double>(u[0]), static_cast<double>(u[1]),
                         static_cast<double>(u[2]));
}

// The evaluation paths under test.
enum class Path { kTree, kPrepared, kDirect };

Eigen::Matrix3Xd Evaluate(const SegmentSet& s, const Eigen::Matrix3Xd& t, double eps, Path path,
                          int* wide_leaves = nullptr) {
  MultipoleOptions o;
  o.relative_error = eps;
  o.auto_direct = path == Path::kDirect;
  if (path == Path::kDirect) o.direct_max_interactions = 1e12;
  MultipoleEvaluator ev(o);
  Eigen::Matrix3Xd v(3, t.cols());
  if (path == Path::kPrepared) {
    ev.PrepareTargets(t);
    ev.EvaluatePrepared(s, CoreModel::kVatistas2, v);
  } else {
    ev.Evaluate(s, CoreModel::kVatistas2, t, v);
  }
  EXPECT_EQ(ev.stats().used_direct, path == Path::kDirect);
  if (wide_leaves != nullptr) *wide_leaves = ev.stats().wide_leaves;
  return v;
}

const char* Name(Path p) {
  return p == Path::kTree ? "tree" : p == Path::kPrepared ? "prepared" : "direct";
}

// Checks the compact targets (the first m columns of v) against ref and
// against the run without outliers (alone), and every outlier against the
// long-double reference: |v - ref| <= eps |ref| + 1e-300 m/s (the floor:
// beyond ~1e150 m the velocity, ~1e3 / r^2, is below DBL_MIN and both sides
// are 0 or subnormal).
void ExpectOutliersContained(const SegmentSet& s, const Eigen::Matrix3Xd& all, int m,
                             double eps, Path path, const Eigen::Matrix3Xd& ref,
                             const Eigen::Matrix3Xd& alone, const char* what) {
  int wide = 0;
  const Eigen::Matrix3Xd v = Evaluate(s, all, eps, path, &wide);
  const double err = RelativeL2(v.leftCols(m), ref);
  const double change = RelativeL2(v.leftCols(m), alone);
  EXPECT_LE(err, eps) << what << " " << Name(path) << " eps " << eps;
  EXPECT_LE(change, eps) << what << " " << Name(path) << " eps " << eps;
  double worst = 0.0;
  for (int j = m; j < all.cols(); ++j) {
    ASSERT_TRUE(v.col(j).allFinite()) << what << " outlier " << all.col(j).transpose();
    const Eigen::Vector3d r = ReferenceVelocity(s, all.col(j));
    const double d = (v.col(j) - r).norm();
    EXPECT_LE(d, eps * r.norm() + 1e-300)
        << what << " " << Name(path) << " outlier at " << all.col(j).norm() << " m: "
        << v.col(j).transpose() << " vs " << r.transpose();
    if (r.norm() > 1e-290) worst = std::max(worst, d / r.norm());
  }
  std::printf("  %-14s %-8s eps %.0e: compact err %.2e, change %.2e, outliers worst %.2e, "
              "wide leaves %d\n", what, Name(path), eps, err, change, worst, wide);
}

// The test: each outlier distance alone, then all of them at once on
// both sides, through every path; at 1e-3 (float near field) and 1e-6
// (double).
TEST(FmmOutliersTest, FarTargetsDoNotChangeTheOthers) {
  std::mt19937_64 rng(20261216);
  const SegmentSet s = CompactSegments(rng);
  const int m = 2000;
  const Eigen::Matrix3Xd compact = CompactPoints(rng, m);
  Eigen::Matrix3Xd ref = Eigen::Matrix3Xd::Zero(3, m);
  AddInducedVelocityDirect(s, CoreModel::kVatistas2, compact, ref);
  for (double eps : {1e-3, 1e-6}) {
    for (Path path : {Path::kTree, Path::kPrepared, Path::kDirect}) {
      const Eigen::Matrix3Xd alone = Evaluate(s, compact, eps, path);
      for (double r : kFar) {
        Eigen::Matrix3Xd all(3, m + 1);
        all.leftCols(m) = compact;
        all.col(m) = FarPoint(rng, r);
        char what[32];
        std::snprintf(what, sizeof(what), "one at %.0e m", r);
        ExpectOutliersContained(s, all, m, eps, path, ref, alone, what);
      }
      // All at once, on both sides of the box, and interleaved with the
      // compact targets (they share the direct sum's chunks of 256).
      const int k = 2 * static_cast<int>(std::size(kFar));
      Eigen::Matrix3Xd mixed(3, m + k);
      mixed.leftCols(m) = compact;
      for (int q = 0; q < k; ++q) {
        const double r = kFar[q / 2];
        mixed.col(m + q) = q % 2 == 0 ? FarPoint(rng, r) : Eigen::Vector3d(10 - r, 10, 10);
      }
      ExpectOutliersContained(s, mixed, m, eps, path, ref, alone, "all at once");
    }
  }
}

// The outliers placed first, among the compact targets of the same direct
// chunk (the first 256): their velocities and the compact ones' as above.
TEST(FmmOutliersTest, OutliersInTheFirstChunk) {
  std::mt19937_64 rng(5);
  const SegmentSet s = CompactSegments(rng);
  const int m = 600;
  const Eigen::Matrix3Xd compact = CompactPoints(rng, m);
  Eigen::Matrix3Xd ref = Eigen::Matrix3Xd::Zero(3, m);
  AddInducedVelocityDirect(s, CoreModel::kVatistas2, compact, ref);
  const int k = static_cast<int>(std::size(kFar));
  Eigen::Matrix3Xd t(3, m + k);
  for (int q = 0; q < k; ++q) t.col(q) = FarPoint(rng, kFar[q]);
  t.rightCols(m) = compact;
  for (Path path : {Path::kTree, Path::kDirect}) {
    const Eigen::Matrix3Xd alone = Evaluate(s, compact, 1e-4, path);
    const Eigen::Matrix3Xd v = Evaluate(s, t, 1e-4, path);
    EXPECT_LE(RelativeL2(v.rightCols(m), ref), 1e-4) << Name(path);
    EXPECT_LE(RelativeL2(v.rightCols(m), alone), 1e-4) << Name(path);
    for (int q = 0; q < k; ++q) {
      const Eigen::Vector3d r = ReferenceVelocity(s, t.col(q));
      EXPECT_LE((v.col(q) - r).norm(), 1e-4 * r.norm() + 1e-300) << Name(path) << " " << kFar[q];
    }
  }
}

// A far source (one segment 1e3 .. 1e300 m away) leaves the compact targets
// within the request of the long-double reference (which includes it) and
// gives finite velocities everywhere.
TEST(FmmOutliersTest, FarSourceDoesNotChangeTheOthers) {
  std::mt19937_64 rng(99);
  const int m = 800;
  const Eigen::Matrix3Xd compact = CompactPoints(rng, m);
  for (double r : kFar) {
    SegmentSet s = CompactSegments(rng, 400, /*room=*/1);  // Room for the far segment.
    const Eigen::Vector3d a = FarPoint(rng, r);
    s.Push(a, a + Eigen::Vector3d(1.0, 0.5, 0.0), 30.0, 0.1);
    Eigen::Matrix3Xd ref(3, m);
    for (int j = 0; j < m; ++j) ref.col(j) = ReferenceVelocity(s, compact.col(j));
    for (Path path : {Path::kTree, Path::kDirect}) {
      const Eigen::Matrix3Xd v = Evaluate(s, compact, 1e-4, path);
      ASSERT_TRUE(v.allFinite()) << Name(path) << " source at " << r;
      EXPECT_LE(RelativeL2(v, ref), 1e-4) << Name(path) << " source at " << r;
    }
  }
}

}  // namespace
}  // namespace rw::core
