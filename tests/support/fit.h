// Least-squares fits shared by the tests (power-law decay exponents, periods
// from zero-crossing times). Test support only.
#ifndef RW_TESTS_SUPPORT_FIT_H_
#define RW_TESTS_SUPPORT_FIT_H_

#include <cstddef>
#include <vector>

namespace rw::test {

// Returns the least-squares slope of y against x.
// REQUIRES: x.size() == y.size() and at least two distinct x.
inline double LeastSquaresSlope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace rw::test

#endif  // RW_TESTS_SUPPORT_FIT_H_
