#include "rw/core/biot_savart.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fmm_direct.h"
#include "rw/core/induced_velocity.h"

namespace rw::core {
namespace {

constexpr double kInv4Pi = 0.25 / std::numbers::pi;

// Velocity of one segment at one point with the core factor applied: the
// scalar reference form of the kernel (the batch sums use the vectorized,
// cancellation-free form in fmm_kernels.h).
template <CoreModel kModel>
inline void AccumulateSegment(double ax, double ay, double az, double bx, double by,
                              double bz, double g, double rc, double px, double py,
                              double pz, double& ux, double& uy, double& uz) {
  const double r1x = px - ax, r1y = py - ay, r1z = pz - az;
  const double r2x = px - bx, r2y = py - by, r2z = pz - bz;
  const double cx = r1y * r2z - r1z * r2y;
  const double cy = r1z * r2x - r1x * r2z;
  const double cz = r1x * r2y - r1y * r2x;
  const double c2 = cx * cx + cy * cy + cz * cz;
  const double n1 = std::sqrt(r1x * r1x + r1y * r1y + r1z * r1z);
  const double n2 = std::sqrt(r2x * r2x + r2y * r2y + r2z * r2z);
  const double n12 = n1 * n2;
  const double den = n12 * (n12 + r1x * r2x + r1y * r2y + r1z * r2z);
  const double l0x = bx - ax, l0y = by - ay, l0z = bz - az;
  const double l2 = l0x * l0x + l0y * l0y + l0z * l0z;
  // Zero on the segment's line (c2 = 0) and for degenerate segments.
  const bool valid = (c2 > 1e-24 * l2) && (den > 1e-300) && (l2 > 0.0);
  double f = 1.0;
  const double h2 = valid ? c2 / l2 : 1.0;
  const double rc2 = rc * rc;
  if constexpr (kModel == CoreModel::kVatistas2) {
    f = h2 / std::sqrt(rc2 * rc2 + h2 * h2);
  } else if constexpr (kModel == CoreModel::kScully) {
    f = h2 / (rc2 + h2);
  } else if constexpr (kModel == CoreModel::kLambOseen) {
    f = rc2 > 0.0 ? 1.0 - std::exp(-kOseenAlpha * h2 / rc2) : 1.0;
  }
  const double k = valid ? g * kInv4Pi * (n1 + n2) / den * f : 0.0;
  ux += k * cx;
  uy += k * cy;
  uz += k * cz;
}

}  // namespace

Eigen::Vector3d SegmentVelocity(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                double gamma, double rc, CoreModel model,
                                const Eigen::Vector3d& p) {
  double ux = 0.0, uy = 0.0, uz = 0.0;
  switch (model) {
    case CoreModel::kVatistas2:
      AccumulateSegment<CoreModel::kVatistas2>(a.x(), a.y(), a.z(), b.x(), b.y(), b.z(),
                                               gamma, rc, p.x(), p.y(), p.z(), ux, uy, uz);
      break;
    case CoreModel::kScully:
      AccumulateSegment<CoreModel::kScully>(a.x(), a.y(), a.z(), b.x(), b.y(), b.z(),
                                            gamma, rc, p.x(), p.y(), p.z(), ux, uy, uz);
      break;
    case CoreModel::kLambOseen:
      AccumulateSegment<CoreModel::kLambOseen>(a.x(), a.y(), a.z(), b.x(), b.y(), b.z(),
                                               gamma, rc, p.x(), p.y(), p.z(), ux, uy, uz);
      break;
    case CoreModel::kSingular:
      AccumulateSegment<CoreModel::kSingular>(a.x(), a.y(), a.z(), b.x(), b.y(), b.z(),
                                              gamma, rc, p.x(), p.y(), p.z(), ux, uy, uz);
      break;
  }
  return {ux, uy, uz};
}

void AddInducedVelocityDirect(const SegmentSet& sources, CoreModel model,
                              const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                              Eigen::Ref<Eigen::Matrix3Xd> velocities,
                              const ParallelFor& parallel_for) {
  fmm::AddSegmentsDirect(sources, model, targets, velocities, /*single=*/false, parallel_for);
}

void DirectEvaluator::Evaluate(const SegmentSet& sources, CoreModel model,
                               const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                               Eigen::Ref<Eigen::Matrix3Xd> velocities) {
  velocities.setZero();
  AddInducedVelocityDirect(sources, model, targets, velocities, parallel_for_);
}

}  // namespace rw::core
