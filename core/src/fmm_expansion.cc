#include <algorithm>
#include <cassert>
#include <cmath>

#include "fmm_expansion.h"
#include "fmm_simd.h"

namespace rw::core::fmm {

Expansion::Expansion(int p) : p_(p) {
  assert(p >= 0 && p <= kMaxOrder);
  index_.assign((p + 1) * (p + 1) * (p + 1), -1);
  std::vector<int> ti, tj, tk;
  for (int n = 0; n <= p; ++n) {
    for (int i = n; i >= 0; --i) {
      for (int j = n - i; j >= 0; --j) {
        const int k = n - i - j;
        index_[(i * (p + 1) + j) * (p + 1) + k] = static_cast<int>(ti.size());
        ti.push_back(i);
        tj.push_back(j);
        tk.push_back(k);
      }
    }
    if (n == p - 1) terms_lower_ = static_cast<int>(ti.size());
  }
  if (p == 0) terms_lower_ = 0;
  terms_ = static_cast<int>(ti.size());
  degree_.resize(terms_);
  factorial_.resize(terms_);
  pred_.assign(terms_, -1);
  pred_dir_.assign(terms_, 0);
  inv_n_.assign(terms_, 0.0);
  minus1_.assign(3 * terms_, -1);
  minus2_.assign(3 * terms_, -1);
  auto fact = [](int n) {
    double f = 1.0;
    for (int q = 2; q <= n; ++q) f *= q;
    return f;
  };
  for (int t = 0; t < terms_; ++t) {
    const int c[3] = {ti[t], tj[t], tk[t]};
    degree_[t] = c[0] + c[1] + c[2];
    factorial_[t] = fact(c[0]) * fact(c[1]) * fact(c[2]);
    for (int d = 0; d < 3; ++d) {
      int e[3] = {c[0], c[1], c[2]};
      if (e[d] >= 1) {
        e[d] -= 1;
        minus1_[3 * t + d] = Index(e[0], e[1], e[2]);
        if (pred_[t] < 0) {
          pred_[t] = minus1_[3 * t + d];
          pred_dir_[t] = d;
          inv_n_[t] = 1.0 / c[d];
        }
      }
      if (e[d] >= 1) {
        e[d] -= 1;
        minus2_[3 * t + d] = Index(e[0], e[1], e[2]);
      }
    }
  }
  count_.resize(terms_);
  first_.resize(terms_);
  m2m_first_.resize(terms_ + 1);
  for (int a = 0; a < terms_; ++a) {
    first_[a] = static_cast<int>(sum_.size());
    m2m_first_[a] = static_cast<int>(m2m_.size());
    int count = 0;
    for (int b = 0; b < terms_; ++b) {
      const int si = ti[a] + ti[b], sj = tj[a] + tj[b], sk = tk[a] + tk[b];
      if (si + sj + sk <= p) {
        // Terms are ordered by degree, so these b are the first count terms.
        assert(b == count);
        sum_.push_back(Index(si, sj, sk));
        ++count;
      }
      if (ti[b] <= ti[a] && tj[b] <= tj[a] && tk[b] <= tk[a]) {
        m2m_.push_back(b);
        m2m_.push_back(Index(ti[a] - ti[b], tj[a] - tj[b], tk[a] - tk[b]));
      }
    }
    count_[a] = count;
  }
  m2m_first_[terms_] = static_cast<int>(m2m_.size());
  grad_.assign(3 * terms_lower_, 0);
  for (int t = 0; t < terms_lower_; ++t) {
    grad_[3 * t] = Index(ti[t] + 1, tj[t], tk[t]);
    grad_[3 * t + 1] = Index(ti[t], tj[t] + 1, tk[t]);
    grad_[3 * t + 2] = Index(ti[t], tj[t], tk[t] + 1);
  }
}

namespace {
using SD = Simd<double>;
using Reg = SD::Reg;
constexpr int kW = Expansion::kLanes;
static_assert(kW % SD::kWidth == 0, "lane blocks must hold whole registers");

// Returns ((x0 + x1) + (x2 + x3)) + ((x4 + x5) + (x6 + x7)): a fixed order.
inline double LaneSum(const double* x) {
  return ((x[0] + x[1]) + (x[2] + x[3])) + ((x[4] + x[5]) + (x[6] + x[7]));
}
}  // namespace

void Expansion::P2MBlock(const double (*d)[kLanes], const double (*alpha)[kLanes], double* acc,
                         bool first) const {
  alignas(64) double pw[kMaxTerms][kW];
  alignas(64) double nd[3][kW];
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < kW; ++k) nd[c][k] = -d[c][k];
  }
  const int nt = terms_;
  double* out0 = acc;
  double* out1 = acc + static_cast<size_t>(nt) * kW;
  double* out2 = acc + static_cast<size_t>(2) * nt * kW;
  // One pass over the terms: the power (-d)^t / t! of each lane, kept for
  // the terms built on it, and its three moments added at once.
  for (int k = 0; k < kW; k += SD::kWidth) {
    const Reg a0 = SD::Load(alpha[0] + k), a1 = SD::Load(alpha[1] + k), a2 = SD::Load(alpha[2] + k);
    const Reg v[3] = {SD::Load(nd[0] + k), SD::Load(nd[1] + k), SD::Load(nd[2] + k)};
    for (int t = 0; t < nt; ++t) {
      Reg w = SD::Set(1.0);
      if (t > 0) {
        w = SD::Mul(SD::Mul(SD::Load(pw[pred_[t]] + k), v[pred_dir_[t]]), SD::Set(inv_n_[t]));
      }
      SD::Store(pw[t] + k, w);
      const size_t at = static_cast<size_t>(t) * kW + k;
      const Reg o0 = first ? SD::Zero() : SD::Load(out0 + at);
      const Reg o1 = first ? SD::Zero() : SD::Load(out1 + at);
      const Reg o2 = first ? SD::Zero() : SD::Load(out2 + at);
      SD::Store(out0 + at, SD::Fma(a0, w, o0));
      SD::Store(out1 + at, SD::Fma(a1, w, o1));
      SD::Store(out2 + at, SD::Fma(a2, w, o2));
    }
  }
}

void Expansion::P2MFinish(const double* acc, double* m) const {
  const int n = 3 * terms_;
  for (int q = 0; q < n; ++q) m[q] = LaneSum(acc + static_cast<size_t>(q) * kW);
}

void Expansion::L2PBlock(const double* l, const double (*e)[kLanes],
                         double (*u)[kLanes]) const {
  alignas(64) double pw[kMaxTerms][kW];
  alignas(64) double g[9][kW];
  for (int k = 0; k < kW; ++k) pw[0][k] = 1.0;
  for (int t = 1; t < terms_lower_; ++t) {
    const double* src = pw[pred_[t]];
    const double* v = e[pred_dir_[t]];
    const Reg s = SD::Set(inv_n_[t]);
    for (int k = 0; k < kW; k += SD::kWidth) {
      SD::Store(pw[t] + k, SD::Mul(SD::Mul(SD::Load(src + k), SD::Load(v + k)), s));
    }
  }
  const int nt = terms_;
  for (int k = 0; k < kW; k += SD::kWidth) {
    Reg acc[9];
    for (Reg& r : acc) r = SD::Zero();
    for (int t = 0; t < terms_lower_; ++t) {
      const Reg w = SD::Load(pw[t] + k);
      for (int j = 0; j < 3; ++j) {
        const int q = grad_[3 * t + j];
        acc[j] = SD::Fma(w, SD::Set(l[q]), acc[j]);
        acc[3 + j] = SD::Fma(w, SD::Set(l[nt + q]), acc[3 + j]);
        acc[6 + j] = SD::Fma(w, SD::Set(l[2 * nt + q]), acc[6 + j]);
      }
    }
    for (int q = 0; q < 9; ++q) SD::Store(g[q] + k, acc[q]);
  }
  for (int k = 0; k < kW; ++k) {
    u[0][k] = g[3 * 2 + 1][k] - g[3 * 1 + 2][k];
    u[1][k] = g[3 * 0 + 2][k] - g[3 * 2 + 0][k];
    u[2][k] = g[3 * 1 + 0][k] - g[3 * 0 + 1][k];
  }
}

namespace {

// out[c][a_g] = sum_n d[idx_g[n]] mv[c][n] for G output terms a_g sharing
// the count cnt, over the kLanes lanes (a fixed operation order per lane).
template <int G>
inline void ContractGroup(const int* const* idx, int cnt, const double (*d)[kW],
                          const double (*mv)[kMaxTerms + kW][kW], double* const* out) {
  for (int k = 0; k < kW; k += SD::kWidth) {
    Reg acc[3][G];
    for (int g = 0; g < G; ++g) {
      for (int c = 0; c < 3; ++c) acc[c][g] = SD::Zero();
    }
    for (int n = 0; n < cnt; ++n) {
      const Reg m0 = SD::Load(mv[0][n] + k);
      const Reg m1 = SD::Load(mv[1][n] + k);
      const Reg m2 = SD::Load(mv[2][n] + k);
      for (int g = 0; g < G; ++g) {
        const Reg w = SD::Load(d[idx[g][n]] + k);
        acc[0][g] = SD::Fma(w, m0, acc[0][g]);
        acc[1][g] = SD::Fma(w, m1, acc[1][g]);
        acc[2][g] = SD::Fma(w, m2, acc[2][g]);
      }
    }
    for (int g = 0; g < G; ++g) {
      for (int c = 0; c < 3; ++c) SD::Store(out[c * G + g] + k, acc[c][g]);
    }
  }
}

#if defined(__AVX512F__)
// Selects 128-bit lanes (kImm as for vshuff64x2), all lanes written.
template <int kImm>
inline __m512d Shuffle(__m512d a, __m512d b) {
  return _mm512_maskz_shuffle_f64x2(0xFF, a, b, kImm);
}
#endif

#if defined(__AVX512F__)
static_assert(kW == 8, "the register transpose is 8 x 8");

// Transposes the 8 x 8 block r in place: r[j][k] becomes r[k][j].
inline void Transpose8(__m512d* r) {
  // The zero-masking forms avoid GCC 12's false -Wmaybe-uninitialized on the
  // intrinsics' undefined pass-through (as in fmm_simd.h).
  constexpr __mmask8 kAll = 0xFF;
  __m512d u[kW];
  for (int k = 0; k < kW; k += 2) {
    u[k] = _mm512_maskz_unpacklo_pd(kAll, r[k], r[k + 1]);      // rows k, k+1: columns 0 2 4 6
    u[k + 1] = _mm512_maskz_unpackhi_pd(kAll, r[k], r[k + 1]);  // columns 1 3 5 7
  }
  const __m512d v0 = Shuffle<0x88>(u[0], u[2]);  // rows 0-3, columns 0, 4
  const __m512d v1 = Shuffle<0xDD>(u[0], u[2]);  // columns 2, 6
  const __m512d v2 = Shuffle<0x88>(u[1], u[3]);  // columns 1, 5
  const __m512d v3 = Shuffle<0xDD>(u[1], u[3]);  // columns 3, 7
  const __m512d v4 = Shuffle<0x88>(u[4], u[6]);  // rows 4-7
  const __m512d v5 = Shuffle<0xDD>(u[4], u[6]);
  const __m512d v6 = Shuffle<0x88>(u[5], u[7]);
  const __m512d v7 = Shuffle<0xDD>(u[5], u[7]);
  r[0] = Shuffle<0x88>(v0, v4);
  r[4] = Shuffle<0xDD>(v0, v4);
  r[2] = Shuffle<0x88>(v1, v5);
  r[6] = Shuffle<0xDD>(v1, v5);
  r[1] = Shuffle<0x88>(v2, v6);
  r[5] = Shuffle<0xDD>(v2, v6);
  r[3] = Shuffle<0x88>(v3, v7);
  r[7] = Shuffle<0xDD>(v3, v7);
}
#endif

// mv[c][t][lane] = m[lane][c * nt + t] for t < nq (lanes >= count: 0).
// Reads up to 7 doubles past each lane's last term (see M2LLanes).
inline void TransposeMoments(const double* const* m, int count, int nt, int nq,
                             double (*mv)[kMaxTerms + kW][kW]) {
#if defined(__AVX512F__)
  alignas(64) static const double kZeros[3 * kMaxTerms + kW] = {};
  const double* rows[kW];
  for (int k = 0; k < kW; ++k) rows[k] = k < count ? m[k] : kZeros;
  for (int c = 0; c < 3; ++c) {
    for (int t0 = 0; t0 < nq; t0 += kW) {
      __m512d r[kW];
      for (int k = 0; k < kW; ++k) r[k] = _mm512_loadu_pd(rows[k] + c * nt + t0);
      Transpose8(r);
      for (int j = 0; j < kW; ++j) _mm512_store_pd(mv[c][t0 + j], r[j]);
    }
  }
#else
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < count; ++k) {
      const double* src = m[k] + c * nt;
      for (int t = 0; t < nq; ++t) mv[c][t][k] = src[t];
    }
    for (int k = count; k < kW; ++k) {
      for (int t = 0; t < nq; ++t) mv[c][t][k] = 0.0;
    }
  }
#endif
}

// rows[k][t] += acc[t * kW + k] for t < n, k < count (equal adjacent
// rows: their lanes summed left to right, then added), or = where
// overwrite[k] (overwrite null: add everywhere).
// Reads acc up to the next multiple of kW terms; writes only t < n.
inline void ScatterAdd(const double* acc, int count, int n, double* const* rows,
                       const char* overwrite = nullptr) {
#if defined(__AVX512F__)
  for (int t0 = 0; t0 < n; t0 += kW) {
    __m512d r[kW];
    for (int j = 0; j < kW; ++j) r[j] = _mm512_loadu_pd(acc + static_cast<size_t>(t0 + j) * kW);
    Transpose8(r);  // r[k]: lane k's terms t0 .. t0 + 7
    const int left = n - t0;
    const __mmask8 mask = left >= kW ? 0xFF : static_cast<__mmask8>((1u << left) - 1u);
    // Lanes with the same destination (adjacent) are summed in registers
    // first: one read-modify-write per destination, and no store-to-load
    // forwarding stall between them.
    for (int k = 0; k < count;) {
      __m512d sum = r[k];
      int e = k + 1;
      for (; e < count && rows[e] == rows[k]; ++e) sum = _mm512_maskz_add_pd(0xFF, sum, r[e]);
      double* dst = rows[k] + t0;
      if (overwrite != nullptr && overwrite[k]) {
        _mm512_mask_storeu_pd(dst, mask, sum);
      } else {
        const __m512d old = _mm512_maskz_loadu_pd(mask, dst);
        _mm512_mask_storeu_pd(dst, mask, _mm512_maskz_add_pd(0xFF, old, sum));
      }
      k = e;
    }
  }
#else
  for (int k = 0; k < count;) {
    int e = k + 1;
    while (e < count && rows[e] == rows[k]) ++e;
    for (int t = 0; t < n; ++t) {
      double sum = acc[static_cast<size_t>(t) * kW + k];
      for (int j = k + 1; j < e; ++j) sum += acc[static_cast<size_t>(t) * kW + j];
      rows[k][t] = (overwrite != nullptr && overwrite[k]) ? sum : rows[k][t] + sum;
    }
    k = e;
  }
#endif
}

}  // namespace

void Expansion::M2LLanes(const double* const* m, const double (*r)[kLanes], int count,
                              int q, double* acc) const {
  const int nt = terms_;
  const int nq = TermsOf(q);
  alignas(64) double d[kMaxTerms][kW];
  alignas(64) double mv[3][kMaxTerms + kW][kW];
  alignas(64) double rr[3][kW];
  alignas(64) double inv_r2[kW];
  for (int k = 0; k < kW; ++k) {
    for (int c = 0; c < 3; ++c) rr[c][k] = k < count ? r[c][k] : (c == 0 ? 1.0 : 0.0);
    const double r2 = rr[0][k] * rr[0][k] + rr[1][k] * rr[1][k] + rr[2][k] * rr[2][k];
    inv_r2[k] = 1.0 / r2;
    d[0][k] = 1.0 / std::sqrt(r2);
  }
  TransposeMoments(m, count, nt, nq, mv);
  // D^n G by the recurrence of M2LBlock, for the terms of order <= q.
  for (int t = 1; t < nq; ++t) {
    const int n = degree_[t];
    const Reg c1 = SD::Set(-(2 * n - 1) / static_cast<double>(n));
    const Reg c2 = SD::Set(-(n - 1) / static_cast<double>(n));
    for (int k = 0; k < kW; k += SD::kWidth) {
      Reg s1 = SD::Zero(), s2 = SD::Zero();
      for (int i = 0; i < 3; ++i) {
        const int m1 = minus1_[3 * t + i];
        if (m1 >= 0) s1 = SD::Fma(SD::Load(rr[i] + k), SD::Load(d[m1] + k), s1);
        const int m2 = minus2_[3 * t + i];
        if (m2 >= 0) s2 = SD::Add(s2, SD::Load(d[m2] + k));
      }
      SD::Store(d[t] + k, SD::Mul(SD::Fma(c1, s1, SD::Mul(c2, s2)), SD::Load(inv_r2 + k)));
    }
  }
  for (int t = 1; t < nq; ++t) {
    const Reg f = SD::Set(factorial_[t]);
    for (int k = 0; k < kW; k += SD::kWidth) SD::Store(d[t] + k, SD::Mul(SD::Load(d[t] + k), f));
  }
  // Output terms in groups of up to 4 of one degree (they share the count of
  // input terms), so each input term's moments are loaded once per group.
  constexpr int kG = 6;
  for (int deg = 0; deg <= q; ++deg) {
    const int a_begin = TermsOf(deg - 1), a_end = TermsOf(deg);
    const int cnt = TermsOf(q - deg);
    for (int a0 = a_begin; a0 < a_end; a0 += kG) {
      const int g = std::min(kG, a_end - a0);
      const int* idx[kG];
      double* out[3 * kG];
      for (int j = 0; j < g; ++j) {
        idx[j] = &sum_[first_[a0 + j]];
        for (int c = 0; c < 3; ++c) out[c * g + j] = acc + (static_cast<size_t>(c) * nt + a0 + j) * kW;
      }
      switch (g) {
        case 1: ContractGroup<1>(idx, cnt, d, mv, out); break;
        case 2: ContractGroup<2>(idx, cnt, d, mv, out); break;
        case 3: ContractGroup<3>(idx, cnt, d, mv, out); break;
        case 4: ContractGroup<4>(idx, cnt, d, mv, out); break;
        case 5: ContractGroup<5>(idx, cnt, d, mv, out); break;
        default: ContractGroup<6>(idx, cnt, d, mv, out); break;
      }
    }
  }
}

void Expansion::M2LScatter(const double* acc, int count, int q, double* const* l) const {
  const int nt = terms_;
  for (int c = 0; c < 3; ++c) {
    double* rows[kW];
    for (int k = 0; k < count; ++k) rows[k] = l[k] + c * nt;
    ScatterAdd(acc + static_cast<size_t>(c) * nt * kW, count, TermsOf(q), rows);
  }
}

void Expansion::L2LBlock(const double* const* l, const double (*t)[kLanes], int count,
                         double* const* child, const char* overwrite) const {
  const int nt = terms_;
  alignas(64) double lv[3][kMaxTerms + kW][kW];
  alignas(64) double pw[kMaxTerms][kW];
  alignas(64) double tt[3][kW];
  alignas(64) double acc[3][kMaxTerms + kW][kW];
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < kW; ++k) tt[c][k] = k < count ? t[c][k] : 0.0;
  }
  TransposeMoments(l, count, nt, nt, lv);
  for (int c = 0; c < 3; ++c) {
    for (int a = nt; a < nt + kW; ++a) {
      for (int k = 0; k < kW; ++k) acc[c][a][k] = 0.0;  // read by ScatterAdd, unused
    }
  }
  for (int k = 0; k < kW; ++k) pw[0][k] = 1.0;
  for (int q = 1; q < nt; ++q) {
    const double* src = pw[pred_[q]];
    const double* v = tt[pred_dir_[q]];
    const Reg s = SD::Set(inv_n_[q]);
    for (int k = 0; k < kW; k += SD::kWidth) {
      SD::Store(pw[q] + k, SD::Mul(SD::Mul(SD::Load(src + k), SD::Load(v + k)), s));
    }
  }
  // acc[c][a] = sum_b lv[c][a + b] pw[b], the input terms b of order
  // <= p - |a| being the first count_[a].
  for (int a = 0; a < nt; ++a) {
    const int* idx = &sum_[first_[a]];
    const int cnt = count_[a];
    for (int k = 0; k < kW; k += SD::kWidth) {
      Reg s0 = SD::Zero(), s1 = SD::Zero(), s2 = SD::Zero();
      for (int b = 0; b < cnt; ++b) {
        const Reg w = SD::Load(pw[b] + k);
        const int q = idx[b];
        s0 = SD::Fma(w, SD::Load(lv[0][q] + k), s0);
        s1 = SD::Fma(w, SD::Load(lv[1][q] + k), s1);
        s2 = SD::Fma(w, SD::Load(lv[2][q] + k), s2);
      }
      SD::Store(acc[0][a] + k, s0);
      SD::Store(acc[1][a] + k, s1);
      SD::Store(acc[2][a] + k, s2);
    }
  }
  // acc is component-planar with a stride of kMaxTerms + kW terms.
  for (int c = 0; c < 3; ++c) {
    double* rows[kW];
    for (int k = 0; k < count; ++k) rows[k] = child[k] + c * nt;
    ScatterAdd(&acc[c][0][0], count, nt, rows, overwrite);
  }
}

void Expansion::M2MBlock(const double* const* m, const double (*s)[kLanes], int count,
                         double* const* parent) const {
  const char kWrite[kW] = {1, 1, 1, 1, 1, 1, 1, 1};
  const int nt = terms_;
  alignas(64) double mv[3][kMaxTerms + kW][kW];
  alignas(64) double pw[kMaxTerms][kW];
  alignas(64) double ns[3][kW];
  alignas(64) double acc[3][kMaxTerms + kW][kW];
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < kW; ++k) ns[c][k] = k < count ? -s[c][k] : 0.0;
  }
  TransposeMoments(m, count, nt, nt, mv);
  for (int c = 0; c < 3; ++c) {
    for (int a = nt; a < nt + kW; ++a) {
      for (int k = 0; k < kW; ++k) acc[c][a][k] = 0.0;  // read by ScatterAdd, unused
    }
  }
  for (int k = 0; k < kW; ++k) pw[0][k] = 1.0;
  for (int q = 1; q < nt; ++q) {
    const double* src = pw[pred_[q]];
    const double* v = ns[pred_dir_[q]];
    const Reg f = SD::Set(inv_n_[q]);
    for (int k = 0; k < kW; k += SD::kWidth) {
      SD::Store(pw[q] + k, SD::Mul(SD::Mul(SD::Load(src + k), SD::Load(v + k)), f));
    }
  }
  // acc[c][a] = sum_(b <= a) mv[c][b] pw[a - b] over the pairs of m2m_.
  for (int a = 0; a < nt; ++a) {
    for (int k = 0; k < kW; k += SD::kWidth) {
      Reg s0 = SD::Zero(), s1 = SD::Zero(), s2 = SD::Zero();
      for (int q = m2m_first_[a]; q < m2m_first_[a + 1]; q += 2) {
        const int b = m2m_[q];
        const Reg w = SD::Load(pw[m2m_[q + 1]] + k);
        s0 = SD::Fma(w, SD::Load(mv[0][b] + k), s0);
        s1 = SD::Fma(w, SD::Load(mv[1][b] + k), s1);
        s2 = SD::Fma(w, SD::Load(mv[2][b] + k), s2);
      }
      SD::Store(acc[0][a] + k, s0);
      SD::Store(acc[1][a] + k, s1);
      SD::Store(acc[2][a] + k, s2);
    }
  }
  for (int c = 0; c < 3; ++c) {
    double* rows[kW];
    for (int k = 0; k < count; ++k) rows[k] = parent[k] + c * nt;
    ScatterAdd(&acc[c][0][0], count, nt, rows, kWrite);
  }
}

}  // namespace rw::core::fmm
