// Reference and benchmark kernels of the multipole method, not used by the
// server: the multipole evaluator for singular vector particles (the
// classical N-body test of the method) and the single-precision direct sums
// the tests and tests/bench/ check the evaluators against. The server's
// evaluator, its options and its counters are in rw/core/multipole.h.
// An evaluator keeps scratch state: not thread safe (one per thread); the
// direct sums are thread safe (per-thread scratch).
#ifndef RW_CORE_FMM_REFERENCE_H_
#define RW_CORE_FMM_REFERENCE_H_

#include <Eigen/Core>
#include <memory>

#include "rw/core/multipole.h"
#include "rw/core/parallel.h"
#include "rw/core/segments.h"
#include "rw/core/status.h"
#include "rw/core/vortex_core.h"

namespace rw::core {

// The multipole evaluator for singular vector particles:
// u(x) = (1/4 pi) sum_i alpha_i x (x - y_i) / |x - y_i|^3.
class ParticleMultipoleEvaluator final {
 public:
  // Returns an evaluator, or the error of ValidateMultipoleOptions if options
  // are invalid.
  static Result<std::unique_ptr<ParticleMultipoleEvaluator>> Create(
      const MultipoleOptions& options);
  // REQUIRES: ValidateMultipoleOptions(options).ok() (asserted).
  explicit ParticleMultipoleEvaluator(const MultipoleOptions& options = {});
  ~ParticleMultipoleEvaluator();
  ParticleMultipoleEvaluator(const ParticleMultipoleEvaluator&) = delete;
  ParticleMultipoleEvaluator& operator=(const ParticleMultipoleEvaluator&) = delete;

  // Writes to velocities.col(j) (m/s) the velocity induced at targets.col(j)
  // (m) by particles at positions (m) with strengths alpha (m^3/s). A
  // particle at a target contributes nothing there.
  // REQUIRES: positions.cols() == strengths.cols(),
  // velocities.cols() == targets.cols(), finite coordinates.
  void Evaluate(const Eigen::Ref<const Eigen::Matrix3Xd>& positions,
                const Eigen::Ref<const Eigen::Matrix3Xd>& strengths,
                const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                Eigen::Ref<Eigen::Matrix3Xd> velocities);

  // Returns the counters of the last evaluation.
  const MultipoleStats& stats() const;

 private:
  std::unique_ptr<fmm::Engine> engine_;
};

// Adds to velocities.col(j) (m/s) the velocity induced at targets.col(j) (m)
// by every segment, by direct summation with the single-precision kernel
// (relative error about 1e-6; twice the SIMD lanes of the double
// AddInducedVelocityDirect, tests/bench/ times both). Same chunking and
// determinism.
// REQUIRES: velocities.cols() == targets.cols().
void AddInducedVelocityDirectSingle(const SegmentSet& sources, CoreModel model,
                                    const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                                    Eigen::Ref<Eigen::Matrix3Xd> velocities,
                                    const ParallelFor& parallel_for = SerialFor);

// Adds to velocities.col(j) (m/s) the singular particle velocity
// (1/4 pi) sum alpha x r / |r|^3 at targets.col(j) (m), by direct summation in
// double (single = false) or single precision.
// REQUIRES: positions.cols() == strengths.cols(), velocities.cols() == targets.cols().
void AddParticleVelocityDirect(const Eigen::Ref<const Eigen::Matrix3Xd>& positions,
                               const Eigen::Ref<const Eigen::Matrix3Xd>& strengths,
                               const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                               Eigen::Ref<Eigen::Matrix3Xd> velocities, bool single = false,
                               const ParallelFor& parallel_for = SerialFor);

}  // namespace rw::core

#endif  // RW_CORE_FMM_REFERENCE_H_
