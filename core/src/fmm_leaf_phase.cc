#include <algorithm>
#include <type_traits>
#include <vector>

#include "fmm_engine.h"
#include "fmm_simd.h"

namespace rw::core::fmm {

namespace {

// Per-thread gathered near-field sources of one target leaf (grows only).
struct NearScratch {
  SegmentSoA<float> seg_f;
  SegmentSoA<double> seg_d;
  ParticleSoA<float> par_f;
  ParticleSoA<double> par_d;
  template <class T, bool kSegments>
  auto& Get() {
    if constexpr (kSegments && std::is_same_v<T, float>) return seg_f;
    else if constexpr (kSegments) return seg_d;
    else if constexpr (std::is_same_v<T, float>) return par_f;
    else return par_d;
  }
};

NearScratch& Near() {
  thread_local NearScratch scratch;
  return scratch;
}

}  // namespace

template <class T, bool kSegments, CoreModel kModel>
void Engine::Leaf(int id, double* out) {
  using S = Simd<T>;
  constexpr int kW = S::kWidth;
  const Cell& a = tgt_.cells[id];
  const double* l = L(id);
  constexpr int kL = Expansion::kLanes;
  if (!has_local_[id]) {
    // No far field reaches this leaf: the near field is the whole sum.
    for (int q = a.begin; q < a.end; ++q) {
      const int j = tgt_.perm[q];
      out[3 * j] = out[3 * j + 1] = out[3 * j + 2] = 0.0;
    }
  }
  for (int q0 = a.begin; q0 < a.end && has_local_[id]; q0 += kL) {
    const int n = std::min(kL, a.end - q0);
    double e[3][kL], u[3][kL];
    for (int k = 0; k < kL; ++k) {
      const int q = q0 + std::min(k, n - 1);
      for (int c = 0; c < 3; ++c) e[c][k] = tsorted_[3 * q + c] - a.c[c];
    }
    exp_.L2PBlock(l, e, u);
    for (int k = 0; k < n; ++k) {
      const int j = tgt_.perm[q0 + k];
      out[3 * j] = u[0][k];
      out[3 * j + 1] = u[1][k];
      out[3 * j + 2] = u[2][k];
    }
  }
  const int lb = p2p_.off[id], le = p2p_.off[id + 1];
  if (lb == le) return;
  int count = 0;
  for (int q = lb; q < le; ++q) {
    const Cell& sc = src_.cells[p2p_.src[q]];
    count += sc.end - sc.begin;
  }
  // A near field reaching beyond the SIMD window (MarkWideLeaves) runs the
  // scaled kernel on site-frame coordinates.
  if (wide_[id]) {
    for (int b = a.begin; b < a.end; ++b) {
      const int j = tgt_.perm[b];
      const double* x = &tpts_[3 * j];
      for (int q = lb; q < le; ++q) {
        const Cell& sc = src_.cells[p2p_.src[q]];
        for (int i = sc.begin; i < sc.end; ++i) {
          if constexpr (kSegments) {
            const SegmentSoA<double>& s = seg_d_;
            ScaledSegmentVelocity<kModel>(x, s.ax[i], s.ay[i], s.az[i], s.lx[i], s.ly[i], s.lz[i],
                                          s.g[i], s.core[i], &out[3 * j]);
          } else {
            const ParticleSoA<double>& s = par_d_;
            ScaledParticleVelocity(x, s.x[i], s.y[i], s.z[i], s.qx[i], s.qy[i], s.qz[i],
                                   &out[3 * j]);
          }
        }
      }
    }
    return;
  }
  // Gather the near sources, re-centred on this leaf, into one SoA.
  NearScratch& scratch = Near();
  const double shift[3] = {-a.c[0], -a.c[1], -a.c[2]};
  const std::vector<T>* tp;
  if constexpr (std::is_same_v<T, float>) {
    tp = tf_;
  } else {
    tp = td_;
  }
  // Sized for all n_ sources (a leaf's near list holds each source at
  // most once), so that the buffers stop growing after the first call.
  auto& near = scratch.Get<T, kSegments>();
  near.Resize(std::max(count, n_));
  near.size = count;
  int at = 0;
  for (int q = lb; q < le; ++q) {
    const Cell& sc = src_.cells[p2p_.src[q]];
    if constexpr (kSegments) {
      CopyShifted(seg_d_, sc.begin, sc.end, shift, &near, at);
    } else {
      CopyShifted(par_d_, sc.begin, sc.end, shift, &near, at);
    }
    at += sc.end - sc.begin;
  }
  for (int b = a.begin; b < a.end; b += kW) {
    const auto px = S::Load(tp[0].data() + b);
    const auto py = S::Load(tp[1].data() + b);
    const auto pz = S::Load(tp[2].data() + b);
    auto ux = S::Zero(), uy = S::Zero(), uz = S::Zero();
    if constexpr (kSegments) {
      SegmentKernel<T, kModel>(near, 0, count, px, py, pz, ux, uy, uz);
    } else {
      ParticleKernel<T>(near, 0, count, px, py, pz, ux, uy, uz);
    }
    alignas(64) T rx[kW], ry[kW], rz[kW];
    S::Store(rx, ux);
    S::Store(ry, uy);
    S::Store(rz, uz);
    const int n = std::min(kW, a.end - b);
    for (int k = 0; k < n; ++k) {
      const int j = tgt_.perm[b + k];
      out[3 * j] += static_cast<double>(rx[k]);
      out[3 * j + 1] += static_cast<double>(ry[k]);
      out[3 * j + 2] += static_cast<double>(rz[k]);
    }
  }
}

template <class T, bool kSegments, CoreModel kModel>
void Engine::LeafRange(int chunk, double* out) {
  const int lb = chunk * kLeafChunk;
  const int le = std::min(static_cast<int>(tgt_.leaves.size()), lb + kLeafChunk);
  for (int q = lb; q < le; ++q) Leaf<T, kSegments, kModel>(tgt_.leaves[q], out);
}

template <class T>
void Engine::LeafDispatch(int chunk, double* out) {
  if (kind_ == Kind::kParticles) {
    LeafRange<T, false, CoreModel::kSingular>(chunk, out);
    return;
  }
  switch (model_) {
    case CoreModel::kVatistas2: LeafRange<T, true, CoreModel::kVatistas2>(chunk, out); break;
    case CoreModel::kScully: LeafRange<T, true, CoreModel::kScully>(chunk, out); break;
    case CoreModel::kLambOseen: LeafRange<T, true, CoreModel::kLambOseen>(chunk, out); break;
    case CoreModel::kSingular: LeafRange<T, true, CoreModel::kSingular>(chunk, out); break;
  }
}

void Engine::MarkWideLeaves() {
  const double window = single_ ? float_window_ : kDoubleWindowM;
  wide_.assign(tgt_.cells.size(), 0);
  stats_.wide_leaves = 0;
  for (int id : tgt_.leaves) {
    const Cell& a = tgt_.cells[id];
    double reach = a.r;
    for (int q = p2p_.off[id]; q < p2p_.off[id + 1]; ++q) {
      const Cell& sc = src_.cells[p2p_.src[q]];
      const double dx = sc.c[0] - a.c[0], dy = sc.c[1] - a.c[1], dz = sc.c[2] - a.c[2];
      reach = std::max(reach, std::sqrt(dx * dx + dy * dy + dz * dz) + sc.r);
    }
    if (p2p_.off[id + 1] > p2p_.off[id] && !(reach <= window)) {
      wide_[id] = 1;
      ++stats_.wide_leaves;
    }
  }
}

void Engine::LeafPhase(double* out) {
  MarkWideLeaves();
  const int leaves = static_cast<int>(tgt_.leaves.size());
  const int chunks = (leaves + kLeafChunk - 1) / kLeafChunk;
  struct Ctx {
    Engine* self;
    double* out;
  } ctx{this, out};
  const Ctx* c = &ctx;
  auto body = [c](int chunk) {
    if (c->self->single_) {
      c->self->LeafDispatch<float>(chunk, c->out);
    } else {
      c->self->LeafDispatch<double>(chunk, c->out);
    }
  };
  if (chunks <= 1) {
    for (int k = 0; k < chunks; ++k) body(k);
  } else {
    options_.parallel_for(chunks, body);
  }
}

}  // namespace rw::core::fmm
