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

// A bounding box (m); empty: lo > hi.
struct Box {
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity()};

  // Grows the box by the finite AoS points [begin, end) of p.
  void Add(const double* p, int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const double* x = &p[3 * i];
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) continue;
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], x[c]);
        hi[c] = std::max(hi[c], x[c]);
      }
    }
  }
  // Writes the centre (0 where the box is empty).
  void Centre(double* centre) const {
    for (int c = 0; c < 3; ++c) centre[c] = lo[c] <= hi[c] ? 0.5 * lo[c] + 0.5 * hi[c] : 0.0;
  }
  // Returns the largest coordinate distance of the box from centre (m): 0
  // for an empty box.
  double Reach(const double* centre) const {
    double r = 0.0;
    for (int c = 0; c < 3; ++c) {
      if (lo[c] > hi[c]) continue;
      r = std::max({r, std::abs(hi[c] - centre[c]), std::abs(lo[c] - centre[c])});
    }
    return r;
  }
};

// Everything a chunk of a direct sum needs (one pointer, so that the
// std::function of the ParallelFor stores it without allocating).
// The sources' double SoA holds site-frame coordinates (origin 0), so a far
// source or target moves no one else's reference point.
template <class Soa>
struct Job {
  const Soa* sources;  // Double SoA, site frame.
  Box source_box;      // Of the finite sources' points (m).
  CoreModel model;
  const double* targets;
  double* out;
  int m;
  bool single;
  double float_window_m;  // Reach (m) up to which single runs the float kernel.
};

// Adds the velocity at targets [begin, end) of job: the float kernel
// re-centred on the chunk where the chunk and the sources fit the float
// window about its centre; otherwise the double kernel in the site frame for
// the targets inside the double window (when the sources are inside it),
// and the scaled kernel for the rest. range(soa, origin, begin, end) runs
// the SIMD kernel of precision T, scaled(x, i, out) one source at one target.
template <class Soa, class FloatSoa, class FloatRange, class DoubleRange, class Scaled>
void Chunk(const Job<Soa>& job, FloatSoa* local, int begin, int end, FloatRange float_range,
           DoubleRange double_range, Scaled scaled) {
  Box box;
  box.Add(job.targets, begin, end);
  if (job.single) {
    double centre[3];
    box.Centre(centre);
    if (std::max(box.Reach(centre), job.source_box.Reach(centre)) <= job.float_window_m) {
      const double shift[3] = {-centre[0], -centre[1], -centre[2]};
      local->Resize(job.sources->size);
      CopyShifted(*job.sources, 0, job.sources->size, shift, local, 0);
      float_range(*local, centre, begin, end);
      return;
    }
  }
  const bool sources_in = job.source_box.Reach(kSiteOrigin) <= kDoubleWindowM;
  int q = begin;
  while (q < end) {
    const double* x = &job.targets[3 * q];
    const bool in = sources_in && std::abs(x[0]) <= kDoubleWindowM &&
                    std::abs(x[1]) <= kDoubleWindowM && std::abs(x[2]) <= kDoubleWindowM;
    if (!in) {
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) {
        double_range(q, q + 1);  // NaN in, NaN out (as the SIMD kernels)
      } else {
        for (int i = 0; i < job.sources->size; ++i) scaled(x, i, &job.out[3 * q]);
      }
      ++q;
      continue;
    }
    int e = q + 1;
    while (e < end && std::abs(job.targets[3 * e]) <= kDoubleWindowM &&
           std::abs(job.targets[3 * e + 1]) <= kDoubleWindowM &&
           std::abs(job.targets[3 * e + 2]) <= kDoubleWindowM) {
      ++e;
    }
    double_range(q, e);
    q = e;
  }
}

template <CoreModel kModel>
void SegmentChunk(const Job<SegmentSoA<double>>& job, int begin, int end) {
  const SegmentSoA<double>& s = *job.sources;
  Chunk(
      job, &Scratch().seg_local, begin, end,
      [&job](const SegmentSoA<float>& local, const double* centre, int b, int e) {
        DirectSegmentRange<float, kModel>(local, job.targets, centre, job.out, b, e);
      },
      [&job, &s](int b, int e) {
        DirectSegmentRange<double, kModel>(s, job.targets, kSiteOrigin, job.out, b, e);
      },
      [&s](const double* x, int i, double* out) {
        ScaledSegmentVelocity<kModel>(x, s.ax[i], s.ay[i], s.az[i], s.lx[i], s.ly[i], s.lz[i],
                                      s.g[i], s.core[i], out);
      });
}

void ParticleChunk(const Job<ParticleSoA<double>>& job, int begin, int end) {
  const ParticleSoA<double>& s = *job.sources;
  Chunk(
      job, &Scratch().par_local, begin, end,
      [&job](const ParticleSoA<float>& local, const double* centre, int b, int e) {
        DirectParticleRange<float>(local, job.targets, centre, job.out, b, e);
      },
      [&job, &s](int b, int e) {
        DirectParticleRange<double>(s, job.targets, kSiteOrigin, job.out, b, e);
      },
      [&s](const double* x, int i, double* out) {
        ScaledParticleVelocity(x, s.x[i], s.y[i], s.z[i], s.qx[i], s.qy[i], s.qz[i], out);
      });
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
                    double* out, bool single, const ParallelFor& parallel_for,
                    double float_window_m) {
  const int n = sources.size();
  if (m == 0 || n == 0) return;
  SegmentSoA<double>& soa = Scratch().seg;
  soa.Resize(n);
  for (int i = 0; i < n; ++i) soa.Set(i, sources, i, model, kSiteOrigin);
  Box box;
  box.Add(sources.a.data(), 0, n);
  box.Add(sources.b.data(), 0, n);
  const Job<SegmentSoA<double>> job{&soa, box, model, targets, out, m, single, float_window_m};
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
                     int m, double* out, bool single, const ParallelFor& parallel_for,
                     double float_window_m) {
  const int n = static_cast<int>(positions.cols());
  if (m == 0 || n == 0) return;
  ParticleSoA<double>& soa = Scratch().par;
  Box box;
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
    soa.x[i] = positions(0, i);
    soa.y[i] = positions(1, i);
    soa.z[i] = positions(2, i);
    const double p[3] = {positions(0, i), positions(1, i), positions(2, i)};
    box.Add(p, 0, 1);
    soa.qx[i] = strengths(0, i) * kInv4Pi;
    soa.qy[i] = strengths(1, i) * kInv4Pi;
    soa.qz[i] = strengths(2, i) * kInv4Pi;
  }
  const Job<ParticleSoA<double>> job{&soa, box,    CoreModel::kSingular, targets, out,
                                     m,    single, float_window_m};
  RunChunks(job, parallel_for, ParticleDispatch());
}

}  // namespace rw::core::fmm
