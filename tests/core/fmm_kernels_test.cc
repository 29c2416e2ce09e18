// Tests of the SIMD segment kernels (core/src/fmm_kernels.h) for every core
// model against a long-double evaluation of the same formula, from deep
// inside the core (0.05 r_c) to far outside (1000 r_c): the double kernel to
// 1e-12, the float kernel to 2e-5 (its positions round by ~3e-8 m here,
// 6e-6 of the smallest distance, 5 mm). The Lamb-Oseen factor 1 - exp(-x)
// is a SIMD series with doublings, not std::exp: this is its accuracy check.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "rw/core/biot_savart.h"
#include "rw/core/fmm_reference.h"
#include "rw/core/vortex_core.h"

namespace rw::core {
namespace {

// Long-double velocity (m/s) at x of the segment a -> b (gamma, core rc).
Eigen::Vector3d Reference(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double gamma,
                          double rc, CoreModel model, const Eigen::Vector3d& x) {
  using LD = long double;
  LD r1[3], l[3], r2[3];
  for (int c = 0; c < 3; ++c) {
    r1[c] = static_cast<LD>(x[c]) - static_cast<LD>(a[c]);
    l[c] = static_cast<LD>(b[c]) - static_cast<LD>(a[c]);
    r2[c] = r1[c] - l[c];
  }
  const LD cr[3] = {l[1] * r1[2] - l[2] * r1[1], l[2] * r1[0] - l[0] * r1[2],
                    l[0] * r1[1] - l[1] * r1[0]};
  const LD c2 = cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2];
  const LD l2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
  const LD n1 = std::sqrt(r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2]);
  const LD n2 = std::sqrt(r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2]);
  const LD dot = r1[0] * r2[0] + r1[1] * r2[1] + r1[2] * r2[2];
  const LD den = dot >= 0 ? n1 * n2 * (n1 * n2 + dot) : n1 * n2 * c2 / (n1 * n2 - dot);
  const LD h2 = c2 / l2, rc2 = static_cast<LD>(rc) * static_cast<LD>(rc);
  LD f = 1;
  switch (model) {
    case CoreModel::kVatistas2: f = h2 / std::sqrt(h2 * h2 + rc2 * rc2); break;
    case CoreModel::kScully: f = h2 / (h2 + rc2); break;
    case CoreModel::kLambOseen: f = -std::expm1(-static_cast<LD>(kOseenAlpha) * h2 / rc2); break;
    case CoreModel::kSingular: break;
  }
  const LD k = static_cast<LD>(gamma) / (4 * 3.14159265358979323846264338L) * (n1 + n2) / den * f;
  return Eigen::Vector3d(static_cast<double>(k * cr[0]), static_cast<double>(k * cr[1]),
                         static_cast<double>(k * cr[2]));
}

TEST(FmmKernelsTest, EveryCoreModelMatchesTheLongDoubleKernel) {
  const Eigen::Vector3d a(-0.5, 0.0, 0.0), b(0.5, 0.0, 0.0);
  const double gamma = 20.0, rc = 0.1;
  SegmentSet s;
  s.Reserve(1);
  s.Push(a, b, gamma, rc);
  for (CoreModel model : {CoreModel::kVatistas2, CoreModel::kScully, CoreModel::kLambOseen,
                          CoreModel::kSingular}) {
    double worst_double = 0.0, worst_float = 0.0;
    for (double h_rc : {0.05, 0.2, 0.5, 1.0, 1.5, 2.0, 2.7, 3.5, 5.0, 10.0, 100.0, 1000.0}) {
      Eigen::Matrix3Xd x(3, 1);
      x(0, 0) = 0.1;
      x(1, 0) = h_rc * rc * 0.6;
      x(2, 0) = h_rc * rc * 0.8;
      const Eigen::Vector3d ref = Reference(a, b, gamma, rc, model, x.col(0));
      Eigen::Matrix3Xd vd = Eigen::Matrix3Xd::Zero(3, 1), vf = Eigen::Matrix3Xd::Zero(3, 1);
      AddInducedVelocityDirect(s, model, x, vd);
      AddInducedVelocityDirectSingle(s, model, x, vf);
      const double ed = (vd.col(0) - ref).norm() / ref.norm();
      const double ef = (vf.col(0) - ref).norm() / ref.norm();
      EXPECT_LE(ed, 1e-12) << CoreModelName(model) << " h/rc " << h_rc;
      EXPECT_LE(ef, 2e-5) << CoreModelName(model) << " h/rc " << h_rc;
      worst_double = std::max(worst_double, ed);
      worst_float = std::max(worst_float, ef);
    }
    std::printf("  %-10s worst relative error: double %.1e, float %.1e\n",
                std::string(CoreModelName(model)).c_str(), worst_double, worst_float);
  }
}

}  // namespace
}  // namespace rw::core
