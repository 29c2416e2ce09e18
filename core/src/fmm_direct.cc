#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "fmm_direct.h"
#include "fmm_kernels.h"

namespace rw::core::fmm {
namespace {

// Scratch of the direct sums, per thread: the double SoA copy of the sources
// (filled by the calling thread) and the re-centred float copy of a chunk.
struct DirectScratch {
  SegmentSoA<double> seg;
  SegmentSoA<float> seg_local;
  ParticleSoA<double> par;
  ParticleSoA<float> par_local;
};

DirectScratch& Scratch() {
  thread_local DirectScratch scratch;
  return scratch;
}

// Writes the centre of the bounding box of the finite AoS points
// [begin, end) (m), or 0 if there are none.
void BoxCentre(const double* p, int begin, int end, double* centre) {
  for (int c = 0; c < 3; ++c) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = begin; i < end; ++i) {
      const double x = p[3 * i + c];
      if (!std::isfinite(x)) continue;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    centre[c] = lo <= hi ? 0.5 * (lo + hi) : 0.0;
  }
}

// Everything a chunk of a direct sum needs (one pointer, so that the
// std::function of the ParallelFor stores it without allocating).
template <class Soa>
struct Job {
  const Soa* sources;  // Double SoA relative to origin.
  CoreModel model;
  const double* targets;
  const double* origin;
  double* out;
  int m;
  bool single;
};

template <CoreModel kModel>
void SegmentChunk(const Job<SegmentSoA<double>>& job, int begin, int end) {
  if (!job.single) {
    DirectSegmentRange<double, kModel>(*job.sources, job.targets, job.origin, job.out, begin, end);
    return;
  }
  double centre[3];
  BoxCentre(job.targets, begin, end, centre);
  const double shift[3] = {job.origin[0] - centre[0], job.origin[1] - centre[1],
                           job.origin[2] - centre[2]};
  SegmentSoA<float>& local = Scratch().seg_local;
  local.Resize(job.sources->size);
  CopyShifted(*job.sources, 0, job.sources->size, shift, &local, 0);
  DirectSegmentRange<float, kModel>(local, job.targets, centre, job.out, begin, end);
}

void ParticleChunk(const Job<ParticleSoA<double>>& job, int begin, int end) {
  if (!job.single) {
    DirectParticleRange<double>(*job.sources, job.targets, job.origin, job.out, begin, end);
    return;
  }
  double centre[3];
  BoxCentre(job.targets, begin, end, centre);
  const double shift[3] = {job.origin[0] - centre[0], job.origin[1] - centre[1],
                           job.origin[2] - centre[2]};
  ParticleSoA<float>& local = Scratch().par_local;
  local.Resize(job.sources->size);
  CopyShifted(*job.sources, 0, job.sources->size, shift, &local, 0);
  DirectParticleRange<float>(local, job.targets, centre, job.out, begin, end);
}

template <class Soa, class Fn>
void RunChunks(const Job<Soa>& job, const ParallelFor& parallel_for, Fn fn) {
  const Job<Soa>* j = &job;
  auto body = [j](int chunk) {
    const int begin = chunk * kDirectChunk;
    Fn()(*j, begin, std::min(j->m, begin + kDirectChunk));
  };
  const int chunks = (job.m + kDirectChunk - 1) / kDirectChunk;
  if (chunks == 1) {
    body(0);
  } else {
    parallel_for(chunks, body);
  }
  (void)fn;
}

struct SegmentDispatch {
  void operator()(const Job<SegmentSoA<double>>& job, int begin, int end) const {
    switch (job.model) {
      case CoreModel::kVatistas2: SegmentChunk<CoreModel::kVatistas2>(job, begin, end); break;
      case CoreModel::kScully: SegmentChunk<CoreModel::kScully>(job, begin, end); break;
      case CoreModel::kLambOseen: SegmentChunk<CoreModel::kLambOseen>(job, begin, end); break;
      case CoreModel::kSingular: SegmentChunk<CoreModel::kSingular>(job, begin, end); break;
    }
  }
};

struct ParticleDispatch {
  void operator()(const Job<ParticleSoA<double>>& job, int begin, int end) const {
    ParticleChunk(job, begin, end);
  }
};

}  // namespace

void DirectSegments(const SegmentSet& sources, CoreModel model, const double* targets, int m,
                    double* out, bool single, const ParallelFor& parallel_for) {
  const int n = sources.size();
  if (m == 0 || n == 0) return;
  double origin[3];
  BoxCentre(sources.a.data(), 0, n, origin);
  SegmentSoA<double>& soa = Scratch().seg;
  soa.Resize(n);
  for (int i = 0; i < n; ++i) soa.Set(i, sources, i, model, origin);
  const Job<SegmentSoA<double>> job{&soa, model, targets, origin, out, m, single};
  RunChunks(job, parallel_for, SegmentDispatch());
}

void AddSegmentsDirect(const SegmentSet& sources, CoreModel model,
                       const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                       Eigen::Ref<Eigen::Matrix3Xd> velocities, bool single,
                       const ParallelFor& parallel_for) {
  // The kernel reads the columns as packed xyz triples.
  assert(velocities.cols() == targets.cols());
  assert(targets.outerStride() == 3 && velocities.outerStride() == 3);
  DirectSegments(sources, model, targets.data(), static_cast<int>(targets.cols()),
                 velocities.data(), single, parallel_for);
}

void DirectParticles(const Eigen::Ref<const Eigen::Matrix3Xd>& positions,
                     const Eigen::Ref<const Eigen::Matrix3Xd>& strengths, const double* targets,
                     int m, double* out, bool single, const ParallelFor& parallel_for) {
  const int n = static_cast<int>(positions.cols());
  if (m == 0 || n == 0) return;
  double origin[3];
  for (int c = 0; c < 3; ++c) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = 0; i < n; ++i) {
      const double x = positions(c, i);
      if (!std::isfinite(x)) continue;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    origin[c] = lo <= hi ? 0.5 * (lo + hi) : 0.0;
  }
  ParticleSoA<double>& soa = Scratch().par;
  soa.Resize(n);
  for (int i = 0; i < n; ++i) {
    bool finite = true;
    for (int c = 0; c < 3; ++c) {
      finite = finite && std::isfinite(positions(c, i)) && std::isfinite(strengths(c, i));
    }
    if (!finite) {  // contributes nothing rather than NaN everywhere
      soa.x[i] = soa.y[i] = soa.z[i] = soa.qx[i] = soa.qy[i] = soa.qz[i] = 0.0;
      continue;
    }
    soa.x[i] = positions(0, i) - origin[0];
    soa.y[i] = positions(1, i) - origin[1];
    soa.z[i] = positions(2, i) - origin[2];
    soa.qx[i] = strengths(0, i) * kInv4Pi;
    soa.qy[i] = strengths(1, i) * kInv4Pi;
    soa.qz[i] = strengths(2, i) * kInv4Pi;
  }
  const Job<ParticleSoA<double>> job{&soa, CoreModel::kSingular, targets, origin, out, m, single};
  RunChunks(job, parallel_for, ParticleDispatch());
}

}  // namespace rw::core::fmm
