#include "fmm_accuracy.h"

#include <algorithm>
#include <cmath>

#include "fmm_expansion.h"

namespace rw::core::fmm {

namespace {

// Margin of the chosen (theta, p) over WorstError.
constexpr double kMargin = 1.4;

// Highest order at which WorstError was checked against the tests with
// theta > 0.5.
constexpr int kMaxWideOrder = 8;

// Returns the worst relative L2 error expected at order p and acceptance
// parameter theta: the largest errors measured over every configuration of
// tests/core/multipole_test.cc (the segments cut at 0.25 leaf radii are the
// worst at theta = 0.5: 5.6e-4 at p = 4, 7.0e-5 at p = 6, i.e.
// 3.45e-2 x 0.356^p), times (theta / 0.5)^(1.1 (p + 1)): a per-interaction
// error ~ theta^(p + 1). Swept over theta = 0.55 .. 0.8 and p = 4 .. 14 (the
// order forced up from OrderFor's, leaves >= 16 items), the largest error
// measured was 0.5 .. 0.85 of this for p <= 9, but 0.9 .. 1.9 of it at
// p = 11 .. 14, where errors fall slower (hence kMaxWideOrder).
double WorstError(int p, double theta) {
  return 3.45e-2 * std::pow(0.356, p) * std::pow(theta / kTheta, 1.1 * (p + 1));
}

// Returns the expansion order for the requested relative L2 error at
// theta = kTheta. With theta = 0.5, the largest relative L2 errors measured
// over the test configurations (wake-like filaments with images, random
// segments, random particles N = 2e4 .. 1e5; tests/core/multipole_test.cc,
// BM_Particles) are 2.8e-4, 4.5e-5, 2.2e-6, 9.6e-7, 4.3e-7 and 1.9e-7 at
// p = 4, 6, 9, 10, 11, 12: err(p) ~ 1.09e-2 x 0.40^p. The order chosen keeps
// 1.5 err(p) below the request (a margin of 1.5 over the worst case seen):
// p = 4, 6, 11 for 1e-3, 1e-4, 1e-6.
//
// Those configurations use leaves of 16 .. 128 items. With smaller leaves
// more of the field comes through translations and their errors add up
// (measured on 600 random segments at 700 targets, 1e-4: 4.6e-5, 1.1e-4,
// 1.7e-4, 4.6e-4 at 16, 8, 3.9, 1 items per leaf, the geometric mean of the
// source and target leaf sizes), partly through the core factor near the
// segments' lines (hence the line check, SetSegments), partly through
// truncation: it grows about like (16 / leaf)^0.83 and an order gains a
// factor 2.5, so ceil(0.83 ln(16 / leaf) / ln 2.5) orders are added (then
// 3.9e-5 .. 2.1e-5 from 16 down to 1 item per leaf).
//
// The segments cut at 0.25 leaf radii (added to the tests later) err more
// at low orders (5.6e-4 at p = 4, 5.4e-3 at p = 2: over 3e-3 and 5e-4
// requests that this rule alone gives p = 2 and 4), so the order must also
// keep kMargin WorstError within the request; that keeps p = 4, 6, 11 at
// 1e-3, 1e-4, 1e-6 and raises it in between (3e-3: p = 3, 5e-4: p = 5).
int OrderFor(double eps, int source_leaf, int target_leaf) {
  int p = 2;
  while (p < kMaxOrder && (1.5 * 1.09e-2 * std::pow(0.40, p) > eps ||
                           kMargin * WorstError(p, kTheta) > eps)) {
    ++p;
  }
  const double leaf = std::sqrt(static_cast<double>(source_leaf) * target_leaf);
  if (leaf < kSmallLeaf) {
    p += static_cast<int>(std::ceil(0.83 * std::log(kSmallLeaf / leaf) / std::log(2.5)));
  }
  return std::min(p, kMaxOrder);
}

// Returns the relative cost of a field evaluation at (theta, p): near pairs
// fall like theta^-2.3 and the far work (P2M, M2L, L2P per target) grows
// like terms(p)^1.3. Measured on BM_SeedCase (800 segments, 1e4 targets,
// leaves 16 / 128, one thread): at theta = 0.5 the near field takes 2.1 ms
// (3.3M pairs; 2.3M at 0.6, 1.5M at 0.7) and the far field 0.30, 0.55, 0.9,
// 1.45, 2.2 ms at p = 4 .. 8.
double MacCost(double theta, int p) {
  const double terms = (p + 1.0) * (p + 2.0) * (p + 3.0) / 6.0;
  return 2.1 * std::pow(theta / kTheta, -2.3) + 0.30 * std::pow(terms / 35.0, 1.3);
}

}  // namespace

// Returns the opening criterion and order for the requested error: the
// order of OrderFor at theta = 0.5, or one order more with theta opened to
// 0.55 or 0.6 where kMargin WorstError stays within the request and the
// cost falls. The wider theta trades near pairs for an order: it pays
// where OrderFor's order has slack (1e-3: p = 5 at
// theta = 0.6 instead of p = 4 at 0.5, worst measured 5.0e-4, near pairs
// -30 %) and not at 1e-4 or 1e-6, where an order costs more than the near
// pairs it saves (BM_SeedCase at 1e-4: 3.0 ms at theta 0.5, p 6; 3.4 ms
// at 0.55, p 7; 3.9 ms at 0.6, p 8). Leaves below kSmallLeaf keep
// theta = 0.5: their field comes mostly through translations, whose cost
// this model does not describe (and 2 / 2 leaves at 0.6 reached 0.64 of
// 1e-3 with one order more).
Mac ChooseMac(double eps, int source_leaf, int target_leaf) {
  Mac best{kTheta, OrderFor(eps, source_leaf, target_leaf)};
  if (std::sqrt(static_cast<double>(source_leaf) * target_leaf) < kSmallLeaf) return best;
  const int p = best.order + 1;
  if (p > kMaxWideOrder) return best;
  double best_cost = MacCost(best.theta, best.order);
  for (double theta : {0.55, 0.6}) {
    const double cost = MacCost(theta, p);
    if (kMargin * WorstError(p, theta) <= eps && cost < best_cost) {
      best = {theta, p};
      best_cost = cost;
    }
  }
  return best;
}

double CoreDistanceFactor(CoreModel model, double eps) {
  switch (model) {
    case CoreModel::kVatistas2: return std::pow(2.0 * eps, -0.25);  // 1 - F ~ r_c^4 / (2 h^4).
    case CoreModel::kScully: return std::sqrt(1.0 / eps);           // 1 - F = r_c^2 / (r_c^2 + h^2).
    case CoreModel::kLambOseen: return std::sqrt(std::log(1.0 / eps) / kOseenAlpha);
    case CoreModel::kSingular: return 0.0;
  }
  return 0.0;
}

}  // namespace rw::core::fmm
