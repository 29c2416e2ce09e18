#include "rw/core/aero_coefficients.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace rw::core {
namespace {

Status CheckNonNegative(double v, const char* name) {
  if (!std::isfinite(v) || v < 0.0) {
    return Status::Error(std::string(name) + " must be a finite number >= 0 (got " +
                         std::to_string(v) + ")");
  }
  return Status::Ok();
}

// Index i of the grid interval [x_i, x_i+1] that holds x, and the fraction t.
void Bracket(const std::vector<double>& grid, double x, int* i, double* t) {
  const int n = static_cast<int>(grid.size());
  if (n == 1) {
    *i = 0;
    *t = 0.0;
    return;
  }
  auto it = std::upper_bound(grid.begin(), grid.end(), x);
  int k = static_cast<int>(it - grid.begin()) - 1;
  k = std::clamp(k, 0, n - 2);
  *i = k;
  *t = std::clamp((x - grid[k]) / (grid[k + 1] - grid[k]), 0.0, 1.0);
}

}  // namespace

Status ValidateNewtonianBlend(const NewtonianBlendModel& m) {
  if (Status s = CheckNonNegative(m.k1, "k1"); !s.ok()) return s;
  if (Status s = CheckNonNegative(m.k2, "k2"); !s.ok()) return s;
  if (Status s = CheckNonNegative(m.cd0, "cd0"); !s.ok()) return s;
  if (Status s = CheckNonNegative(m.slender_lift_slope, "slender_lift_slope"); !s.ok()) return s;
  if (!std::isfinite(m.blend_start_rad) || !std::isfinite(m.blend_end_rad) ||
      m.blend_start_rad < 0.0 || m.blend_end_rad > std::numbers::pi / 2 + 1e-12 ||
      m.blend_start_rad >= m.blend_end_rad) {
    return Status::Error("blend_start_rad / blend_end_rad must satisfy 0 <= start < end <= pi/2");
  }
  auto suction = [](double v, const char* name) {
    if (std::isfinite(v) && v <= 0.0 && v >= -3.0) return Status::Ok();
    return Status::Error(std::string(name) + " must be a pressure coefficient in [-3, 0] (got " +
                         std::to_string(v) + ")");
  };
  if (Status s = suction(m.cp_separated, "cp_separated"); !s.ok()) return s;
  if (Status s = suction(m.cp_base, "cp_base"); !s.ok()) return s;
  if (!std::isfinite(m.suction_fade_rad) || m.suction_fade_rad <= 0.0 ||
      m.suction_fade_rad > std::numbers::pi / 2 + 1e-12) {
    return Status::Error("suction_fade_rad must be in (0, pi/2] (got " +
                         std::to_string(m.suction_fade_rad) + ")");
  }
  return Status::Ok();
}

double NewtonianBlendWeight(const NewtonianBlendModel& m, double iota) {
  if (iota <= m.blend_start_rad) return 0.0;
  if (iota >= m.blend_end_rad) return 1.0;
  const double x = (iota - m.blend_start_rad) / (m.blend_end_rad - m.blend_start_rad);
  return x * x * (3.0 - 2.0 * x);
}

AeroCoefficients PlateCoefficients(const NewtonianBlendModel& m, double alpha) {
  const double s = std::sin(alpha);
  const double c = std::cos(alpha);
  const double as = std::abs(s);
  const double ac = std::abs(c);
  const double w = NewtonianBlendWeight(m, std::asin(std::min(as, 1.0)));
  const double a = m.slender_lift_slope;
  AeroCoefficients out;
  out.cl = (1.0 - w) * a * s * c + w * m.k1 * s * as * c;
  out.cd = m.cd0 * c * c + (1.0 - w) * a * s * s * ac + w * m.k2 * as * as * as;
  return out;
}

AeroCoefficients FacePanelCoefficients(const NewtonianBlendModel& m, double iota) {
  if (iota > 0.0) return PlateCoefficients(m, iota);
  const double c = std::cos(iota);
  AeroCoefficients out;
  out.cd = m.cd0 * c * c;
  return out;
}

double SeparatedPressureCoefficient(const NewtonianBlendModel& m, double iota) {
  if (iota <= 0.0) {
    const double s = std::sin(iota), c = std::cos(iota);
    return m.cp_separated * c * c + m.cp_base * s * s;
  }
  if (iota >= m.suction_fade_rad) return 0.0;
  const double x = iota / m.suction_fade_rad;
  return m.cp_separated * (1.0 - x * x * (3.0 - 2.0 * x));
}

AeroCoefficients SharpEdgedFaceCoefficients(const NewtonianBlendModel& m, double iota) {
  AeroCoefficients out = FacePanelCoefficients(m, iota);
  const double cp = SeparatedPressureCoefficient(m, iota);
  out.cd += cp * std::sin(iota);
  out.cl += cp * std::cos(iota);
  return out;
}

AeroCoefficients CrossFlowCylinderCoefficients(const NewtonianBlendModel& m, double phi) {
  const double s = std::abs(std::sin(phi));
  const double c = std::abs(std::cos(phi));
  AeroCoefficients out;
  // Axial skin friction q A cd0 cos^2 phi acts along the axis (the side the
  // wind's axial component goes): cos phi of it along the wind, sin phi
  // across it, opposite to the normal-force lift.
  out.cd = (2.0 / 3.0) * m.k2 * s * s * s + m.cd0 * c * c * c;
  out.cl = (2.0 / 3.0) * m.k1 * s * s * c - m.cd0 * c * c * s;
  return out;
}

Status ValidateAeroTable(const AeroTable& t) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kAngleTol = 1e-6;  // Grid ends may come from degrees in text.
  const size_t na = t.alpha_rad.size();
  const size_t nb = t.beta_rad.size();
  if (na < 2) return Status::Error("aero table needs at least 2 alpha values");
  if (nb < 1) return Status::Error("aero table needs at least 1 beta value");
  for (size_t i = 0; i < na; ++i) {
    if (!std::isfinite(t.alpha_rad[i])) return Status::Error("aero table alpha is not finite");
    if (i > 0 && !(t.alpha_rad[i] > t.alpha_rad[i - 1])) {
      return Status::Error("aero table alpha values must be strictly increasing");
    }
  }
  if (std::abs(t.alpha_rad.front() + kPi) > kAngleTol ||
      std::abs(t.alpha_rad.back() - kPi) > kAngleTol) {
    return Status::Error("aero table alpha must cover -180 .. 180 deg");
  }
  for (size_t j = 0; j < nb; ++j) {
    if (!std::isfinite(t.beta_rad[j])) return Status::Error("aero table beta is not finite");
    if (j > 0 && !(t.beta_rad[j] > t.beta_rad[j - 1])) {
      return Status::Error("aero table beta values must be strictly increasing");
    }
  }
  if (nb > 1 && (std::abs(t.beta_rad.front() + kPi / 2) > kAngleTol ||
                 std::abs(t.beta_rad.back() - kPi / 2) > kAngleTol)) {
    return Status::Error("aero table beta must cover -90 .. 90 deg (or be a single value)");
  }
  const size_t n = na * nb;
  if (t.cl.size() != n || t.cd.size() != n || t.cm.size() != n) {
    return Status::Error("aero table needs one cl, cd and cm per (alpha, beta) grid node");
  }
  for (size_t k = 0; k < n; ++k) {
    if (!std::isfinite(t.cl[k]) || !std::isfinite(t.cd[k]) || !std::isfinite(t.cm[k])) {
      return Status::Error("aero table coefficients must be finite");
    }
    if (t.cd[k] < 0.0) return Status::Error("aero table cd must be >= 0");
  }
  return Status::Ok();
}

AeroCoefficients InterpolateAeroTable(const AeroTable& t, double alpha, double beta) {
  constexpr double kPi = std::numbers::pi;
  alpha = std::remainder(alpha, 2.0 * kPi);  // into [-pi, pi]
  int i = 0, j = 0;
  double ta = 0.0, tb = 0.0;
  Bracket(t.alpha_rad, alpha, &i, &ta);
  Bracket(t.beta_rad, beta, &j, &tb);
  const size_t nb = t.beta_rad.size();
  const int j1 = nb > 1 ? j + 1 : j;
  auto at = [&](const std::vector<double>& v, int ia, int jb) { return v[ia * nb + jb]; };
  auto lerp2 = [&](const std::vector<double>& v) {
    const double v0 = (1.0 - tb) * at(v, i, j) + tb * at(v, i, j1);
    const double v1 = (1.0 - tb) * at(v, i + 1, j) + tb * at(v, i + 1, j1);
    return (1.0 - ta) * v0 + ta * v1;
  };
  AeroCoefficients out;
  out.cl = lerp2(t.cl);
  out.cd = lerp2(t.cd);
  out.cm = lerp2(t.cm);
  return out;
}

}  // namespace rw::core
