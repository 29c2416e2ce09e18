// The vectorized near-field kernels shared by the direct sum (biot_savart.cc)
// and the multipole evaluator (fmm_leaf_phase.cc): straight vortex segments with a
// viscous core, and singular vector particles. Targets sit in SIMD lanes and
// the sources are broadcast one at a time, so every target's sum runs over the
// sources in their stored order: the result of a target does not depend on
// its lane, its block or the thread that ran it (bit-identical for any
// ParallelFor).
//
// Numerics: the segment kernel uses the cancellation-free form of
// (|r1|+|r2|) / (|r1||r2| (|r1||r2| + r1.r2)) for points beside the segment
// (r1.r2 < 0: |r1||r2| + r1.r2 = |r1 x r2|^2 / (|r1||r2| - r1.r2)) and
// r1 x r2 = l x r1, so points inside a vortex core keep full relative
// precision. The float kernels run on positions re-centred on a block of
// nearby targets (about 1e-7 of the block's size); blocks reaching beyond
// the float window (FloatWindowM) run in double, beyond kDoubleWindowM in
// the scaled scalar kernels.
// Private to rw_core; thread safe (pure functions over caller-owned data).
#ifndef RW_CORE_SRC_FMM_KERNELS_H_
#define RW_CORE_SRC_FMM_KERNELS_H_

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <vector>

#include "fmm_simd.h"
#include "rw/core/segments.h"
#include "rw/core/vortex_core.h"

namespace rw::core::fmm {

inline constexpr double kInv4Pi = 0.25 / std::numbers::pi;

// Straight segments in SoA form with the per-segment constants of the kernel.
template <class T>
struct SegmentSoA {
  std::vector<T> ax, ay, az;  // Start point relative to the origin (m).
  std::vector<T> lx, ly, lz;  // b - a (m).
  std::vector<T> inv_l2;      // 1 / |b - a|^2 (1/m^2), 0 for a degenerate segment.
  std::vector<T> g;           // gamma / (4 pi) (m^2/s), 0 for a degenerate segment.
  std::vector<T> core;        // Core constant: r_c^4 (Vatistas), r_c^2 (Scully), alpha / r_c^2 (Lamb-Oseen).
  int size = 0;

  // Sets the size to n, growing the buffers only when n exceeds their size.
  void Resize(int n) {
    if (n > static_cast<int>(g.size())) {
      for (auto* v : {&ax, &ay, &az, &lx, &ly, &lz, &inv_l2, &g, &core}) v->resize(n);
    }
    size = n;
  }
  // Stores segment src of s at position dst, positions relative to origin.
  void Set(int dst, const SegmentSet& s, int src, CoreModel model, const double* origin) {
    bool finite = std::isfinite(s.gamma[src]) && std::isfinite(s.core_radius[src]);
    for (int c = 0; c < 3; ++c) finite = finite && std::isfinite(s.a(c, src)) && std::isfinite(s.b(c, src));
    if (!finite) {
      // A non-finite segment contributes nothing (it must not turn every
      // velocity into NaN): zero strength at the origin.
      ax[dst] = ay[dst] = az[dst] = lx[dst] = ly[dst] = lz[dst] = T(0);
      inv_l2[dst] = g[dst] = core[dst] = T(0);
      return;
    }
    const double pax = s.a(0, src), pay = s.a(1, src), paz = s.a(2, src);
    const double l0 = s.b(0, src) - pax, l1 = s.b(1, src) - pay, l2 = s.b(2, src) - paz;
    const double len2 = l0 * l0 + l1 * l1 + l2 * l2;
    const double rc = s.core_radius[src];
    const double rc2 = rc * rc;
    ax[dst] = static_cast<T>(pax - origin[0]);
    ay[dst] = static_cast<T>(pay - origin[1]);
    az[dst] = static_cast<T>(paz - origin[2]);
    lx[dst] = static_cast<T>(l0);
    ly[dst] = static_cast<T>(l1);
    lz[dst] = static_cast<T>(l2);
    const bool ok = len2 > 0.0;
    inv_l2[dst] = ok ? static_cast<T>(1.0 / len2) : T(0);
    g[dst] = ok ? static_cast<T>(s.gamma[src] * kInv4Pi) : T(0);
    switch (model) {
      case CoreModel::kVatistas2: core[dst] = static_cast<T>(rc2 * rc2); break;
      case CoreModel::kScully: core[dst] = static_cast<T>(rc2); break;
      // rc = 0 means no core (F = 1): a huge alpha / r_c^2 makes exp() vanish.
      case CoreModel::kLambOseen:
        core[dst] = rc2 > 0.0 ? static_cast<T>(kOseenAlpha / rc2) : T(1e30); break;
      case CoreModel::kSingular: core[dst] = T(0); break;
    }
  }
};

// Vector particles (vortex blobs without core) in SoA form.
template <class T>
struct ParticleSoA {
  std::vector<T> x, y, z;     // Position relative to the origin (m).
  std::vector<T> qx, qy, qz;  // Strength alpha / (4 pi) (m^3/s).
  int size = 0;

  void Resize(int n) {
    if (n > static_cast<int>(x.size())) {
      for (auto* v : {&x, &y, &z, &qx, &qy, &qz}) v->resize(n);
    }
    size = n;
  }
};

// Copies segments [begin, end) of src to dst at [at, at + end - begin),
// adding shift (m) to the positions: re-centres the sources on a target
// block so that single-precision differences p - a keep ~1e-7 of the block
// size instead of the configuration size.
template <class T>
void CopyShifted(const SegmentSoA<double>& src, int begin, int end, const double* shift,
                 SegmentSoA<T>* dst, int at) {
  for (int q = begin; q < end; ++q, ++at) {
    dst->ax[at] = static_cast<T>(src.ax[q] + shift[0]);
    dst->ay[at] = static_cast<T>(src.ay[q] + shift[1]);
    dst->az[at] = static_cast<T>(src.az[q] + shift[2]);
    dst->lx[at] = static_cast<T>(src.lx[q]);
    dst->ly[at] = static_cast<T>(src.ly[q]);
    dst->lz[at] = static_cast<T>(src.lz[q]);
    dst->inv_l2[at] = static_cast<T>(src.inv_l2[q]);
    dst->g[at] = static_cast<T>(src.g[q]);
    dst->core[at] = static_cast<T>(src.core[q]);
  }
}

// Same for particles.
template <class T>
void CopyShifted(const ParticleSoA<double>& src, int begin, int end, const double* shift,
                 ParticleSoA<T>* dst, int at) {
  for (int q = begin; q < end; ++q, ++at) {
    dst->x[at] = static_cast<T>(src.x[q] + shift[0]);
    dst->y[at] = static_cast<T>(src.y[q] + shift[1]);
    dst->z[at] = static_cast<T>(src.z[q] + shift[2]);
    dst->qx[at] = static_cast<T>(src.qx[q]);
    dst->qy[at] = static_cast<T>(src.qy[q]);
    dst->qz[at] = static_cast<T>(src.qz[q]);
  }
}

// The segment kernel is evaluated only where the squared distance h^2 from
// the segment's line exceeds kMinH2 + kRelH2 |r1|^2: closer, l x r1 is
// rounding noise (about 2 ulp of |l||r1|, i.e. h ~ 2e-7 |r1| in float) and
// the contribution is set to zero, as on the axis. The relative term matters
// at the end point of a long segment (|r2| = 0 while the rounded l x r1 is
// not), where the kernel would otherwise compute 0 x inf.
template <class T>
constexpr T kMinH2 = std::is_same_v<T, float> ? T(1e-12) : T(1e-24);
template <class T>
constexpr T kRelH2 = std::is_same_v<T, float> ? T(1e-12) : T(1e-28);
template <class T>
constexpr T kTinyN2 = std::is_same_v<T, float> ? T(1e-30) : T(1e-300);

// Returns 1 - exp(-x) per lane for x >= 0 (the Lamb-Oseen core factor) in
// SIMD: q = exp(-y) - 1 by its Taylor series at y = min(x, x_max) / 2^k,
// then k doublings q <- q (2 + q) (exp(-2y) - 1 from exp(-y) - 1), so small
// x keep their relative precision (no 1 - exp cancellation) and the error
// grows only by ~k rounding steps. float: x_max 20 (exp(-20) = 2e-9, below
// float's resolution of 1), k = 5, degree 9 (truncation < 4e-9 relative at
// y <= 0.625); double: x_max 40 (4e-18), k = 6, degree 16 (< 2e-18).
template <class T>
inline typename Simd<T>::Reg OneMinusExpNeg(typename Simd<T>::Reg x) {
  using S = Simd<T>;
  using Reg = typename S::Reg;
  constexpr bool kFloat = std::is_same_v<T, float>;
  constexpr int kDoublings = kFloat ? 5 : 6;
  constexpr int kDegree = kFloat ? 9 : 16;
  const Reg x_max = S::Set(kFloat ? T(20) : T(40));
  const Reg y = S::Mul(S::Select(S::Gt(x, x_max), x_max, x), S::Set(T(1) / T(1 << kDoublings)));
  const Reg one = S::Set(T(1));
  // exp(-y) - 1 = -y (1 - y/2 (1 - y/3 (... (1 - y/d)))).
  Reg t = one;
  for (int n = kDegree; n >= 2; --n) t = S::Fnma(S::Mul(y, S::Set(T(1) / T(n))), t, one);
  Reg q = S::Sub(S::Zero(), S::Mul(y, t));
  for (int k = 0; k < kDoublings; ++k) q = S::Fma(q, q, S::Add(q, q));
  return S::Sub(S::Zero(), q);
}

// Adds to (ux, uy, uz) the velocity induced at the lane targets (px, py, pz)
// by segments [begin, end) of s, in index order.
template <class T, CoreModel kModel>
inline void SegmentKernel(const SegmentSoA<T>& s, int begin, int end,
                          typename Simd<T>::Reg px, typename Simd<T>::Reg py,
                          typename Simd<T>::Reg pz, typename Simd<T>::Reg& ux,
                          typename Simd<T>::Reg& uy, typename Simd<T>::Reg& uz) {
  using S = Simd<T>;
  using Reg = typename S::Reg;
  const Reg zero = S::Zero();
  const Reg one = S::Set(T(1));
  const Reg min_h2 = S::Set(kMinH2<T>);
  const Reg rel_h2 = S::Set(kRelH2<T>);
  const Reg tiny = S::Set(kTinyN2<T>);
  const T* ax = s.ax.data();
  const T* ay = s.ay.data();
  const T* az = s.az.data();
  const T* lxp = s.lx.data();
  const T* lyp = s.ly.data();
  const T* lzp = s.lz.data();
  const T* il2 = s.inv_l2.data();
  const T* gp = s.g.data();
  const T* cp = s.core.data();
  for (int i = begin; i < end; ++i) {
    const Reg lx = S::Set(lxp[i]), ly = S::Set(lyp[i]), lz = S::Set(lzp[i]);
    const Reg r1x = S::Sub(px, S::Set(ax[i]));
    const Reg r1y = S::Sub(py, S::Set(ay[i]));
    const Reg r1z = S::Sub(pz, S::Set(az[i]));
    const Reg r2x = S::Sub(r1x, lx), r2y = S::Sub(r1y, ly), r2z = S::Sub(r1z, lz);
    // c = l x r1 = r1 x r2.
    const Reg cx = S::Sub(S::Mul(ly, r1z), S::Mul(lz, r1y));
    const Reg cy = S::Sub(S::Mul(lz, r1x), S::Mul(lx, r1z));
    const Reg cz = S::Sub(S::Mul(lx, r1y), S::Mul(ly, r1x));
    const Reg c2 = S::Fma(cx, cx, S::Fma(cy, cy, S::Mul(cz, cz)));
    const Reg n1s = S::Fma(r1x, r1x, S::Fma(r1y, r1y, S::Mul(r1z, r1z)));
    const Reg n2s = S::Fma(r2x, r2x, S::Fma(r2y, r2y, S::Mul(r2z, r2z)));
    const Reg dot = S::Fma(r1x, r2x, S::Fma(r1y, r2y, S::Mul(r1z, r2z)));
    const Reg n1c = S::Max(n1s, tiny), n2c = S::Max(n2s, tiny);  // no 0 x inf
    const Reg n1 = S::Mul(n1c, S::Rsqrt(n1c));
    const Reg n2 = S::Mul(n2c, S::Rsqrt(n2c));
    const Reg n12 = S::Mul(n1, n2);
    const auto ahead = S::Ge(dot, zero);
    const Reg num = S::Select(ahead, one, S::Sub(n12, dot));
    const Reg den = S::Mul(n12, S::Select(ahead, S::Add(n12, dot), c2));
    const Reg h2 = S::Mul(c2, S::Set(il2[i]));
    Reg f;
    if constexpr (kModel == CoreModel::kVatistas2) {
      f = S::Mul(h2, S::Rsqrt(S::Fma(h2, h2, S::Set(cp[i]))));
    } else if constexpr (kModel == CoreModel::kScully) {
      f = S::Mul(h2, S::Recip(S::Add(h2, S::Set(cp[i]))));
    } else if constexpr (kModel == CoreModel::kLambOseen) {
      f = OneMinusExpNeg<T>(S::Mul(h2, S::Set(cp[i])));
    } else {
      f = one;
    }
    Reg k = S::Mul(S::Mul(S::Set(gp[i]), S::Add(n1, n2)), S::Mul(num, f));
    k = S::Mul(k, S::Recip(den));
    k = S::Select(S::Gt(h2, S::Fma(rel_h2, n1s, min_h2)), k, zero);
    ux = S::Fma(k, cx, ux);
    uy = S::Fma(k, cy, uy);
    uz = S::Fma(k, cz, uz);
  }
}

// Adds to (ux, uy, uz) the velocity u = sum q x r / |r|^3 (r = p - y) induced
// at the lane targets by particles [begin, end) of s (q already holds
// alpha / 4 pi); a particle at the target itself contributes nothing.
template <class T>
inline void ParticleKernel(const ParticleSoA<T>& s, int begin, int end,
                           typename Simd<T>::Reg px, typename Simd<T>::Reg py,
                           typename Simd<T>::Reg pz, typename Simd<T>::Reg& ux,
                           typename Simd<T>::Reg& uy, typename Simd<T>::Reg& uz) {
  using S = Simd<T>;
  using Reg = typename S::Reg;
  const Reg zero = S::Zero();
  const Reg tiny = S::Set(std::is_same_v<T, float> ? T(1e-30) : T(1e-300));
  const T* x = s.x.data();
  const T* y = s.y.data();
  const T* z = s.z.data();
  const T* qxp = s.qx.data();
  const T* qyp = s.qy.data();
  const T* qzp = s.qz.data();
  for (int i = begin; i < end; ++i) {
    const Reg rx = S::Sub(px, S::Set(x[i]));
    const Reg ry = S::Sub(py, S::Set(y[i]));
    const Reg rz = S::Sub(pz, S::Set(z[i]));
    const Reg r2 = S::Fma(rx, rx, S::Fma(ry, ry, S::Mul(rz, rz)));
    const Reg inv = S::Rsqrt(S::Max(r2, tiny));
    Reg inv3 = S::Mul(S::Mul(inv, inv), inv);
    inv3 = S::Select(S::Gt(r2, tiny), inv3, zero);
    const Reg qx = S::Set(qxp[i]), qy = S::Set(qyp[i]), qz = S::Set(qzp[i]);
    ux = S::Fma(S::Sub(S::Mul(qy, rz), S::Mul(qz, ry)), inv3, ux);
    uy = S::Fma(S::Sub(S::Mul(qz, rx), S::Mul(qx, rz)), inv3, uy);
    uz = S::Fma(S::Sub(S::Mul(qx, ry), S::Mul(qy, rx)), inv3, uz);
  }
}

// The origin of the double SoA copies of the multipole engine and the direct
// sums: the site frame itself, so that each re-centring rounds once and a
// far item moves no one else's reference point.
inline constexpr double kSiteOrigin[3] = {0.0, 0.0, 0.0};

// Coordinates (m, relative to the re-centring point of a block) up to which
// the SIMD kernels are used. Float rounds a re-centred position by
// ~6e-8 X at reach X, which changes a pair's velocity by ~6e-8 X / h at
// distance h from the segment: FloatWindowM(eps) keeps that below eps for
// h >= 0.3 m (the compact cases reach 20 .. 60 m, inside it from 1e-5 up),
// and at most kFloatWindowMaxM, where |r|^4 is still far below FLT_MAX.
// Double's |r|^4 stays below DBL_MAX up to kDoubleWindowM. Blocks reaching
// farther (a target or source far from the others) run in double, or in the
// scaled kernels below.
inline constexpr double kFloatWindowMaxM = 1e6;
inline constexpr double kDoubleWindowM = 1e60;
inline double FloatWindowM(double relative_error) {
  return std::min(kFloatWindowMaxM, 5e6 * relative_error);
}

// Adds to u (m/s) the velocity induced at x by the segment from a to a + l
// (absolute coordinates, m) with strength g = gamma / (4 pi) (m^2/s) and
// core constant core (as in SegmentSoA) of the model: the kernel of
// SegmentKernel in double, with r1 = x - a and l rescaled by powers of two
// so that no square overflows or underflows for any finite coordinates up
// to 1e307 (the result underflows to 0 only where it is below DBL_MIN).
// Slow (scalar); for the blocks outside the SIMD windows.
template <CoreModel kModel>
inline void ScaledSegmentVelocity(const double* x, double ax, double ay, double az, double lx,
                                  double ly, double lz, double g, double core, double* u) {
  const double r1[3] = {x[0] - ax, x[1] - ay, x[2] - az};
  const double m = std::max({std::abs(r1[0]), std::abs(r1[1]), std::abs(r1[2])});
  const double lm = std::max({std::abs(lx), std::abs(ly), std::abs(lz)});
  if (!(m > 0.0) || !(lm > 0.0) || g == 0.0) return;  // at the start point or degenerate
  const int e = std::ilogb(m), el = std::ilogb(lm);
  // r1' = r1 / 2^e, |r1'| in [1, 2); l = |l| lu with |l| = ls 2^el.
  const double p[3] = {std::ldexp(r1[0], -e), std::ldexp(r1[1], -e), std::ldexp(r1[2], -e)};
  double lu[3] = {std::ldexp(lx, -el), std::ldexp(ly, -el), std::ldexp(lz, -el)};
  const double ls = std::sqrt(lu[0] * lu[0] + lu[1] * lu[1] + lu[2] * lu[2]);
  for (double& v : lu) v /= ls;
  // l / 2^e, used only for r2' = r1' - l / 2^e (it may underflow: then r2' = r1').
  const int shift = el - e;
  const double lp[3] = {std::ldexp(lu[0] * ls, shift), std::ldexp(lu[1] * ls, shift),
                        std::ldexp(lu[2] * ls, shift)};
  const double q[3] = {p[0] - lp[0], p[1] - lp[1], p[2] - lp[2]};
  const double cu[3] = {lu[1] * p[2] - lu[2] * p[1], lu[2] * p[0] - lu[0] * p[2],
                        lu[0] * p[1] - lu[1] * p[0]};  // (l x r1) / (|l| 2^e)
  const double h2s = cu[0] * cu[0] + cu[1] * cu[1] + cu[2] * cu[2];  // (h / 2^e)^2
  const double n1s = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
  if (!(h2s > kRelH2<double> * n1s)) return;  // on the line (as SegmentKernel)
  const double h2 = std::ldexp(h2s, 2 * e);    // h^2 (m^2): may be inf or 0
  if (!(h2 > kMinH2<double>)) return;
  double f = 1.0;
  if constexpr (kModel == CoreModel::kVatistas2) {
    f = core > 0.0 ? 1.0 / std::sqrt(1.0 + (core / h2) / h2) : 1.0;
  } else if constexpr (kModel == CoreModel::kScully) {
    f = 1.0 / (1.0 + core / h2);
  } else if constexpr (kModel == CoreModel::kLambOseen) {
    f = 1.0 - std::exp(-core * h2);
  }
  const double n1 = std::sqrt(n1s);
  const double n2 = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  const double dot = p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
  const double n12 = n1 * n2;
  double k;
  if (dot >= 0.0) {
    // u = g (l x r1) (n1 + n2) / (n1 n2 (n1 n2 + r1.r2)) F, scaled back.
    k = std::ldexp(g * f * (n1 + n2) / (n12 * (n12 + dot)) * ls, el - 2 * e);
  } else {
    // n1 n2 + r1.r2 = |r1 x r2|^2 / (n1 n2 - r1.r2), |r1 x r2| = |l| h.
    k = std::ldexp(g * f * (n1 + n2) * (n12 - dot) / (n12 * h2s * ls), -el);
  }
  if (!std::isfinite(k)) return;
  for (int c = 0; c < 3; ++c) u[c] += k * cu[c];
}

// Adds to u (m/s) the singular particle velocity q x r / |r|^3 (q = alpha /
// 4 pi, m^3/s; r = x - y, m) with r rescaled by a power of two (no overflow
// or underflow of |r|^2 for any finite coordinates).
inline void ScaledParticleVelocity(const double* x, double yx, double yy, double yz, double qx,
                                   double qy, double qz, double* u) {
  const double r[3] = {x[0] - yx, x[1] - yy, x[2] - yz};
  const double m = std::max({std::abs(r[0]), std::abs(r[1]), std::abs(r[2])});
  if (!(m > 0.0)) return;
  const int e = std::ilogb(m);
  const double p[3] = {std::ldexp(r[0], -e), std::ldexp(r[1], -e), std::ldexp(r[2], -e)};
  const double n2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
  const double k = std::ldexp(1.0 / (n2 * std::sqrt(n2)), -2 * e);
  u[0] += k * (qy * p[2] - qz * p[1]);
  u[1] += k * (qz * p[0] - qx * p[2]);
  u[2] += k * (qx * p[1] - qy * p[0]);
}

// Adds to out (AoS xyz, m/s) the velocity induced at targets [begin, end) of
// the AoS array targets (m) by all segments of s (stored relative to origin).
template <class T, CoreModel kModel>
void DirectSegmentRange(const SegmentSoA<T>& s, const double* targets, const double* origin,
                        double* out, int begin, int end) {
  using S = Simd<T>;
  constexpr int kW = S::kWidth;
  for (int b = begin; b < end; b += kW) {
    const int n = std::min(kW, end - b);
    alignas(64) T tx[kW], ty[kW], tz[kW];
    for (int l = 0; l < kW; ++l) {
      const int j = b + std::min(l, n - 1);
      tx[l] = static_cast<T>(targets[3 * j] - origin[0]);
      ty[l] = static_cast<T>(targets[3 * j + 1] - origin[1]);
      tz[l] = static_cast<T>(targets[3 * j + 2] - origin[2]);
    }
    auto ux = S::Zero(), uy = S::Zero(), uz = S::Zero();
    SegmentKernel<T, kModel>(s, 0, s.size, S::Load(tx), S::Load(ty), S::Load(tz), ux, uy, uz);
    S::Store(tx, ux);
    S::Store(ty, uy);
    S::Store(tz, uz);
    for (int l = 0; l < n; ++l) {
      out[3 * (b + l)] += static_cast<double>(tx[l]);
      out[3 * (b + l) + 1] += static_cast<double>(ty[l]);
      out[3 * (b + l) + 2] += static_cast<double>(tz[l]);
    }
  }
}

// Same for particles.
template <class T>
void DirectParticleRange(const ParticleSoA<T>& s, const double* targets, const double* origin,
                         double* out, int begin, int end) {
  using S = Simd<T>;
  constexpr int kW = S::kWidth;
  for (int b = begin; b < end; b += kW) {
    const int n = std::min(kW, end - b);
    alignas(64) T tx[kW], ty[kW], tz[kW];
    for (int l = 0; l < kW; ++l) {
      const int j = b + std::min(l, n - 1);
      tx[l] = static_cast<T>(targets[3 * j] - origin[0]);
      ty[l] = static_cast<T>(targets[3 * j + 1] - origin[1]);
      tz[l] = static_cast<T>(targets[3 * j + 2] - origin[2]);
    }
    auto ux = S::Zero(), uy = S::Zero(), uz = S::Zero();
    ParticleKernel<T>(s, 0, s.size, S::Load(tx), S::Load(ty), S::Load(tz), ux, uy, uz);
    S::Store(tx, ux);
    S::Store(ty, uy);
    S::Store(tz, uz);
    for (int l = 0; l < n; ++l) {
      out[3 * (b + l)] += static_cast<double>(tx[l]);
      out[3 * (b + l) + 1] += static_cast<double>(ty[l]);
      out[3 * (b + l) + 2] += static_cast<double>(tz[l]);
    }
  }
}

}  // namespace rw::core::fmm

#endif  // RW_CORE_SRC_FMM_KERNELS_H_
