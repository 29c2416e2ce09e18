// Chunked, parallel direct sums over the vectorized kernels of
// fmm_kernels.h: the body of AddInducedVelocityDirect (double precision) and
// of the single-precision reference sums declared in rw/core/fmm_reference.h.
// Private to rw_core. Thread safe: scratch buffers are thread_local and grow
// only (no allocation once they reached the largest source count).
#ifndef RW_CORE_SRC_FMM_DIRECT_H_
#define RW_CORE_SRC_FMM_DIRECT_H_

#include <Eigen/Core>

#include "fmm_kernels.h"
#include "rw/core/parallel.h"
#include "rw/core/segments.h"
#include "rw/core/vortex_core.h"

namespace rw::core::fmm {

// Targets per parallel chunk: a fixed size, so chunking never depends on the
// thread count, and a multiple of every SIMD width (64-target chunks
// balanced two threads no better on the seed case and cost 7% in
// re-centring copies).
inline constexpr int kDirectChunk = 256;

// Adds to out[3 j + c] (m/s) the velocity induced at targets[3 j + c] (m),
// j in [0, m), by all segments of sources; single selects the float kernel
// for the chunks whose targets and sources fit float_window_m (m) about the
// chunk's centre (the others run in double, see fmm_kernels.h).
void DirectSegments(const SegmentSet& sources, CoreModel model, const double* targets, int m,
                    double* out, bool single, const ParallelFor& parallel_for,
                    double float_window_m = kFloatWindowMaxM);

// Adds to velocities.col(j) (m/s) the velocity induced at targets.col(j) (m)
// by all segments of sources (DirectSegments on Eigen columns).
// REQUIRES: velocities.cols() == targets.cols(), both packed (outer stride 3).
void AddSegmentsDirect(const SegmentSet& sources, CoreModel model,
                       const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                       Eigen::Ref<Eigen::Matrix3Xd> velocities, bool single,
                       const ParallelFor& parallel_for);

// Adds to out the velocity (1/4 pi) sum alpha x r / |r|^3 of the particles
// (positions, m; strengths alpha, m^3/s) at the m AoS targets.
void DirectParticles(const Eigen::Ref<const Eigen::Matrix3Xd>& positions,
                     const Eigen::Ref<const Eigen::Matrix3Xd>& strengths, const double* targets,
                     int m, double* out, bool single, const ParallelFor& parallel_for,
                     double float_window_m = kFloatWindowMaxM);

}  // namespace rw::core::fmm

#endif  // RW_CORE_SRC_FMM_DIRECT_H_
