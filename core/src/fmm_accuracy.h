// The accuracy model of the multipole method: the opening criterion theta
// and the expansion order p chosen together from the requested relative
// error and the leaf sizes, and the distance from a vortex's axis beyond
// which its core no longer changes the kernel. The fits behind them are
// the errors measured by tests/core/multipole_test.cc (fmm_accuracy.cc).
// Private to rw_core; thread safe (pure functions).
#ifndef RW_CORE_SRC_FMM_ACCURACY_H_
#define RW_CORE_SRC_FMM_ACCURACY_H_

#include "rw/core/vortex_core.h"

namespace rw::core::fmm {

// Multipole acceptance parameter: a source cell of radius R_s is far from a
// target cell of radius R_t at centre distance d if R_t + R_s < theta d. The
// expansion error then falls like theta^(p+1) per interaction. kTheta is
// the base value; ChooseMac may open it wider in exchange for an order.
inline constexpr double kTheta = 0.5;

// Leaves with fewer items than this (geometric mean of the source and target
// leaf sizes) get higher orders and the core line check (OrderFor,
// SetSegments).
inline constexpr double kSmallLeaf = 16.0;

// The opening criterion and order chosen together.
struct Mac {
  double theta;  // Acceptance parameter (dimensionless).
  int order;     // Expansion order p.
};

// Returns the opening criterion and order for the requested relative L2
// error eps (dimensionless) with leaves of source_leaf and target_leaf
// items.
Mac ChooseMac(double eps, int source_leaf, int target_leaf);

// Returns k such that the core factor F of the model differs from 1 by less
// than eps at distances h >= k r_c from a vortex's axis.
double CoreDistanceFactor(CoreModel model, double eps);

}  // namespace rw::core::fmm

#endif  // RW_CORE_SRC_FMM_ACCURACY_H_
